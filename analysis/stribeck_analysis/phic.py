"""Critical volume fraction phi_c from the peak of xi_Z(phi).

The paper's rule: phi_c is where the finite difference of xi_Z over phi changes sign from
+ to -, interpolated between the sampled volume fractions. Here the slopes
``(x[i+1]-x[i])/(phi[i+1]-phi[i])`` sit at the midpoints; between the last positive slope
and the first non-positive one the slope is interpolated linearly to zero (exact for a
parabolic peak).

xi_Z is noisy, so

1. every phi needs at least two independent samples of xi_Z. The independent unit is the
   *run* (its own packing): the pieces of one run's window share that packing and are
   not independent samples, so a caller gives one xi_Z per run (see
   ``cli._curves``). Their mean and standard error ``std(ddof=1)/sqrt(n)`` are used, the
   std floored by the scatter pooled over all phi (see :func:`xi_table`);
2. where the same packing seeds recur over the phi grid (a campaign's seeds 1, 2, 3 at
   every phi), a seed may sit systematically above or below the others at every phi.
   :func:`xi_table` given the seeds removes such multiplicative seed effects (a two-way
   fit of ``log xi_Z = a(phi) + b(seed)``) and counts the degrees of freedom they take;
3. each sign change (candidate peak) gets a *significance*: its prominence in units of the
   combined standard error, the smaller of the rise from the lowest point on its left and
   on its right, each side searched up to the nearest higher point (topographic
   prominence), ``(x_peak - x_base)/sqrt(se_peak^2 + se_base^2)``;
4. the best candidate is accepted only if its significance exceeds the value that the
   best candidate of *pure noise* of the same shape (the same phi count, samples per phi
   and seed layout, flat xi_Z) exceeds with probability ``false_alarm`` (1 %): the
   threshold is simulated (:func:`null_threshold`, ``N_NULL`` noise curves), so it
   accounts for picking the best of several bumps; and it must be at least ``dominance``
   (2) times the runner-up's. Otherwise :class:`NoPeakError` or
   :class:`AmbiguousPeakError` says why.

The uncertainty of phi_c combines in quadrature a statistical and a spacing term. The
statistical term is a parametric bootstrap: ``N_BOOT`` curves are drawn from
``N(mean, se)`` at every phi, and phi_c is recomputed for each at its highest interior
node; its standard deviation is the error. (Propagating the errors of the three points
around the peak linearly is not enough: with noisy xi_Z the peak moves from node to node,
which a linearisation cannot see.) The spacing term is ``dm/2``, half the
interval ``dm`` between the two midpoints that bracket the zero. Linear interpolation of
the slope is exact for a parabolic peak and errs by < 0.1 ``dm`` for Gaussian ones; for a
skewed peak whose fall is twice as wide as its rise it errs by up to 0.34 ``dm`` (checked
in the tests), three times as wide up to 0.53 ``dm``. So ``dm/2`` bounds the
interpolation error unless the peak is strongly skewed at the scale of the grid.
"""

import functools
import math
from dataclasses import dataclass

import numpy as np

FALSE_ALARM = 0.01
DOMINANCE = 2.0
N_BOOT = 2000
N_NULL = 4000


class PhiCError(ValueError):
    """No phi_c can be reported from these data."""


class InsufficientDataError(PhiCError):
    """Too few volume fractions or samples per volume fraction."""


class NoPeakError(PhiCError):
    """xi_Z has no significant + to - slope change."""


class AmbiguousPeakError(PhiCError):
    """Two or more candidate peaks of similar significance."""


@dataclass
class XiTable:
    """xi_Z per volume fraction: mean, standard error and number of samples."""

    phi: np.ndarray
    mean: np.ndarray
    se: np.ndarray
    n: np.ndarray
    std: np.ndarray
    seed_factors: dict = None
    layout: tuple = None


def _seed_effects(idx, seeds, logx, iters=50):
    """Least-squares ``log x = a[idx] + b[seed]`` with ``sum b = 0``: the b per sample."""
    keys, sidx = np.unique(seeds, return_inverse=True)
    b = np.zeros(len(keys))
    a = np.zeros(idx.max() + 1)
    for _ in range(iters):
        a = np.bincount(idx, logx - b[sidx]) / np.bincount(idx)
        b_new = np.bincount(sidx, logx - a[idx]) / np.bincount(sidx)
        b_new -= b_new.mean()
        if np.max(np.abs(b_new - b)) < 1e-12:
            b = b_new
            break
        b = b_new
    return keys, b, sidx


def xi_table(phi, xi, decimals=6, seeds=None):
    """Combine xi_Z samples (one per run) per volume fraction.

    Parameters
    ----------
    phi, xi : array_like
        One entry per sample; equal phi (after rounding to ``decimals``) are pooled.
    decimals : int
        Rounding used to decide that two phi are the same.
    seeds : array_like, optional
        The packing seed of each sample. Where at least two seeds each recur at two or
        more phi and every xi_Z is positive, multiplicative seed effects are removed
        (module doc, point 2): each sample is divided by its seed's factor
        ``exp(b(seed))`` (geometric mean 1), and the pooled scatter loses the
        ``n_seeds - 1`` degrees of freedom the factors took.

    Returns
    -------
    XiTable
        Sorted by phi. ``std`` is the sample scatter at each phi; ``se`` is
        ``max(std, pooled std)/sqrt(n)``, where the pooled std combines all phi: with two
        or three samples per phi a chance small scatter would otherwise make a peak look
        significant. Both are nan where only one sample exists. ``seed_factors`` maps each
        seed to the factor removed (None: no correction); ``layout`` is the shape
        :func:`null_threshold` simulates.
    """
    phi, xi = np.round(np.asarray(phi, float), decimals), np.asarray(xi, float)
    keys, idx = np.unique(phi, return_inverse=True)
    factors, lost, slab = None, 0, None
    if seeds is not None:
        seeds = np.asarray(seeds)
        recurring = [s for s in np.unique(seeds) if len(np.unique(idx[seeds == s])) >= 2]
        if len(recurring) >= 2 and len(recurring) == len(np.unique(seeds)) and np.all(xi > 0):
            skeys, b, sidx = _seed_effects(idx, seeds, np.log(xi))
            xi = xi / np.exp(b[sidx])
            factors = {k.item() if hasattr(k, "item") else k: float(math.exp(v))
                       for k, v in zip(skeys, b)}
            lost, slab = len(skeys) - 1, tuple(int(i) for i in sidx)
    groups = [xi[idx == k] for k in range(len(keys))]
    n = np.array([len(g) for g in groups])
    std = np.array([np.std(g, ddof=1) if len(g) > 1 else math.nan for g in groups])
    dof = np.where(n > 1, n - 1, 0)
    tot = dof.sum() - lost
    pooled = math.sqrt(np.nansum(dof * std ** 2) / tot) if tot > 0 else math.nan
    se = np.fmax(std, pooled) / np.sqrt(n)
    se[n < 2] = math.nan
    layout = (tuple(int(i) for i in idx), slab)
    return XiTable(keys, np.array([g.mean() for g in groups]), se, n, std, factors, layout)


@dataclass
class PhiC:
    """Result of :func:`find_phic`.

    Attributes
    ----------
    value, err : float
        phi_c and its total uncertainty.
    err_stat, err_spacing : float
        Parts of ``err`` from the xi_Z errors and from the phi spacing.
    significance : float
        Prominence of the chosen peak in standard errors.
    candidates : list of tuple
        ``(phi_c, significance)`` of every sign change, best first.
    n_samples : int
        Fewest xi_Z samples at the three volume fractions used.
    threshold : float
        The significance a peak had to exceed (:func:`null_threshold`).
    """

    value: float
    err: float
    err_stat: float
    err_spacing: float
    significance: float
    candidates: list
    n_samples: int
    threshold: float = math.nan


def _prominence(x, s, i):
    sides = []
    for step in (-1, 1):
        lo, j = i, i + step
        while 0 <= j < len(x) and x[j] <= x[i]:
            lo = j if x[j] < x[lo] else lo
            j += step
        sides.append((x[i] - x[lo]) / math.hypot(s[i], s[lo]) if lo != i else 0.0)
    return min(sides)


def _zero(phi, x, k):
    """Zero of the slope interpolated linearly between the midpoints around node k.

    ``x`` may be 2-d (one curve per row) with ``k`` an index array (one per row).
    """
    p0, p1, p2 = phi[k - 1], phi[k], phi[k + 1]
    x = np.atleast_2d(x)
    rows = np.arange(len(x))
    a = (x[rows, k] - x[rows, k - 1]) / (p1 - p0)
    b = (x[rows, k + 1] - x[rows, k]) / (p2 - p1)
    dm = 0.5 * (p2 - p0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return 0.5 * (p0 + p1) + a / (a - b) * dm, dm


def _bootstrap_err(phi, x, s, n_boot=N_BOOT, seed=0):
    """Spread of the estimate over curves resampled from N(x, s): the peak node may move."""
    rng = np.random.default_rng(seed)
    xs = x + s * rng.standard_normal((n_boot, len(x)))
    k = np.argmax(xs, axis=1)
    inner = (k > 0) & (k < len(x) - 1)
    if inner.sum() < 2:
        return math.inf
    z, _ = _zero(phi, xs[inner], k[inner])
    z = z[np.isfinite(z)]
    return float(np.std(z, ddof=1)) if len(z) > 1 else math.inf


def _candidates(phi, x, s):
    """``(significance, phi_c, dm, node)`` of every + to - slope change, best first."""
    slope = np.diff(x) / np.diff(phi)
    cands = []
    for j in range(len(slope) - 1):
        if slope[j] > 0 >= slope[j + 1]:
            value, dm = _zero(phi, x, np.array([j + 1]))
            cands.append((_prominence(x, s, j + 1), float(value[0]), dm[0], j + 1))
    cands.sort(key=lambda c: -c[0])
    return cands


@functools.lru_cache(maxsize=256)
def _null_significances(layout, trials):
    idx, seeds = np.asarray(layout[0]), layout[1]
    phi = np.arange(idx.max() + 1) * 0.01       # the significance ignores the spacing
    rng = np.random.default_rng(20261214)
    best = np.zeros(trials)
    for t in range(trials):
        xi = np.exp(0.05 * rng.standard_normal(len(idx)))   # flat xi_Z, 5 % noise
        tab = xi_table(phi[idx], xi, seeds=None if seeds is None else np.asarray(seeds))
        c = _candidates(tab.phi, tab.mean, tab.se)
        best[t] = c[0][0] if c else 0.0
    return best


def null_threshold(table, false_alarm=FALSE_ALARM, trials=N_NULL):
    """Significance that the best candidate of pure noise exceeds with ``false_alarm``.

    Pure noise of the table's shape: ``table.layout`` (phi index and seed of each
    sample, as :func:`xi_table` records it; a table built by hand counts ``table.n``
    samples per phi without seeds), flat xi_Z with independent relative noise, put
    through :func:`xi_table` and the candidate search as real data are. The significance
    does not depend on the noise level nor on the phi spacing, only on this shape.
    Simulated once per shape (``trials`` curves, fixed random seed) and cached.
    """
    layout = table.layout
    if layout is None:
        layout = (tuple(int(i) for i in np.repeat(np.arange(len(table.n)), table.n)), None)
    best = _null_significances(layout, trials)
    return float(np.quantile(best, 1.0 - false_alarm))


def find_phic(table, false_alarm=FALSE_ALARM, dominance=DOMINANCE, min_significance=None):
    """phi_c from the peak of xi_Z(phi) (see the module doc for the rule).

    Parameters
    ----------
    table : XiTable
        From :func:`xi_table`.
    false_alarm : float
        Probability that pure noise of the table's shape passes the significance
        threshold (:func:`null_threshold`).
    dominance : float
        Smallest ratio of the best significance to the runner-up's.
    min_significance : float, optional
        A fixed threshold instead of the simulated one.

    Returns
    -------
    PhiC

    Raises
    ------
    InsufficientDataError
        Fewer than 3 volume fractions, or a phi with fewer than 2 samples.
    NoPeakError
        No + to - sign change of the slope, or none significant.
    AmbiguousPeakError
        The best peak does not stand out from the runner-up.
    """
    phi, x, s = table.phi, table.mean, table.se
    if len(phi) < 3:
        raise InsufficientDataError(f"need >= 3 volume fractions, got {len(phi)}")
    few = phi[table.n < 2]
    if len(few):
        raise InsufficientDataError(
            f"phi = {', '.join(f'{p:g}' for p in few)}: only one xi_Z sample; need >= 2 "
            "(more seeds or pieces of the window) to know the noise")
    cands = _candidates(phi, x, s)
    if not cands:
        edge = "highest" if np.argmax(x) == len(x) - 1 else "lowest"
        raise NoPeakError(f"xi_Z has no + to - slope change between phi = {phi[0]:g} and "
                          f"{phi[-1]:g} (maximum at the {edge} phi): extend the phi range")
    listing = ", ".join(f"phi={c[1]:.4f} (sig {c[0]:.1f})" for c in cands)
    best = cands[0]
    threshold = (null_threshold(table, false_alarm) if min_significance is None
                 else float(min_significance))
    if best[0] < threshold:
        raise NoPeakError(f"no significant peak: best candidate {listing.split(', ')[0]} "
                          f"< {threshold:.2f} standard errors (what pure noise of this shape "
                          f"exceeds with probability {false_alarm:g}); candidates: {listing}")
    if len(cands) > 1 and best[0] < dominance * cands[1][0]:
        raise AmbiguousPeakError(f"ambiguous peaks: best is not {dominance:g}x the "
                                 f"runner-up; candidates: {listing}")
    sig, value, dm, k = best
    err_stat = _bootstrap_err(phi, x, s)
    err_spacing = float(dm) / 2
    return PhiC(value, math.hypot(err_stat, err_spacing), err_stat, err_spacing,
                float(sig), [(float(c[1]), float(c[0])) for c in cands],
                int(table.n[k - 1:k + 2].min()), threshold)


def seeds_needed(per_seed_std, target_se):
    """Independent samples needed for a standard error ``target_se``.

    The standard error of a mean of n independent samples of scatter ``per_seed_std`` is
    ``per_seed_std/sqrt(n)``, so ``n = ceil((per_seed_std/target_se)**2)``. For pieces of
    one window the same holds with n = strain window / strain per piece as long as a piece
    is much longer than the correlation strain: more strain per seed works like more
    seeds.

    Parameters
    ----------
    per_seed_std : float or array_like
        Measured scatter of xi_Z between samples at one phi (``XiTable.std``).
    target_se : float
        Wanted standard error.

    Returns
    -------
    int or numpy.ndarray
    """
    return np.ceil((np.asarray(per_seed_std) / target_se) ** 2).astype(int)


def phic_samples_needed(result, target_err):
    """Samples per phi needed to bring the error of phi_c down to ``target_err``.

    Only the statistical part shrinks, as ``1/sqrt(n)`` (the standard error of each xi_Z
    mean does; phi_c follows once the peak node is settled, and faster before, so the
    estimate errs on the safe side); the spacing part does not. Hence
    ``n = ceil(n_now * (err_stat / sqrt(target_err**2 - err_spacing**2))**2)``.

    Parameters
    ----------
    result : PhiC
        A measured phi_c.
    target_err : float
        Wanted total error of phi_c.

    Returns
    -------
    int
        Samples (seeds x pieces) per volume fraction; multiply the strain per seed
        instead by ``n/n_now`` to reach it with the same seeds.

    Raises
    ------
    ValueError
        If ``target_err`` is not above the spacing part: only a finer phi grid helps.
    """
    if target_err <= result.err_spacing:
        raise ValueError(f"target {target_err:g} <= spacing-limited error "
                         f"{result.err_spacing:.2g}: sample phi more finely")
    need = result.err_stat ** 2 / (target_err ** 2 - result.err_spacing ** 2)
    return max(result.n_samples, math.ceil(result.n_samples * need))
