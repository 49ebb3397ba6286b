"""Per-run time averages with honest error bars.

Error bars come from block averaging in the manner of Flyvbjerg and Petersen
(J. Chem. Phys. 91, 461 (1989)): the series is halved repeatedly by averaging neighbouring
pairs; at each level the naive standard error of the block means is computed together with
its own uncertainty ``se/sqrt(2(n-1))``. For correlated samples the estimate grows with the
block size until the blocks are longer than the correlation time, then stays flat. The
reported error is the first level whose successor does not exceed it by more than its own
uncertainty (the plateau), looking only at levels with at least ``MIN_BLOCKS`` blocks. If no
plateau is reached, the largest estimate is returned and ``converged`` is False: the window
is too short for its correlation time and the error is a lower bound.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.stats import sem

#: fewest blocks a level may have to be used (the error on the error is then 25 %)
MIN_BLOCKS = 8


@dataclass(frozen=True)
class Estimate:
    """A mean with its standard error; ``converged`` says whether blocking plateaued."""

    value: float
    se: float
    converged: bool = True


def naive_se(x):
    """Standard error of the mean assuming independent samples, ``std(x, ddof=1)/sqrt(n)``
    (:func:`scipy.stats.sem`); nan for fewer than 2 samples."""
    x = np.asarray(x, float)
    return float(sem(x)) if len(x) > 1 else math.nan


def blocking_levels(x, min_blocks=MIN_BLOCKS):
    """Flyvbjerg-Petersen blocking table.

    Parameters
    ----------
    x : array_like
        Samples in time order.
    min_blocks : int
        Stop when a level would have fewer blocks than this.

    Returns
    -------
    list of tuple
        ``(block_size, n_blocks, se, se_of_se)`` per level, level 0 first. An odd
        last sample is dropped when a level is halved.
    """
    x = np.asarray(x, float)
    levels, size = [], 1
    while len(x) >= max(min_blocks, 2):
        se = naive_se(x)
        levels.append((size, len(x), se, se / math.sqrt(2 * (len(x) - 1))))
        n = len(x) // 2
        x = 0.5 * (x[0:2 * n:2] + x[1:2 * n:2])
        size *= 2
    return levels


def block_average(x, min_blocks=MIN_BLOCKS):
    """Mean of ``x`` with its Flyvbjerg-Petersen standard error (see module doc).

    Parameters
    ----------
    x : array_like
        Correlated samples in time order.
    min_blocks : int
        Fewest blocks of a usable level.

    Returns
    -------
    Estimate
        ``converged`` is False when the estimate kept growing up to the last level (or the
        series is too short to block), in which case ``se`` is a lower bound.
    """
    x = np.asarray(x, float)
    levels = blocking_levels(x, min_blocks)
    if len(levels) < 2:
        return Estimate(float(np.mean(x)), naive_se(x), False)
    for (_, _, se, dse), (_, _, se_next, _) in zip(levels, levels[1:]):
        if se_next <= se + dse:
            return Estimate(float(np.mean(x)), se, True)
    return Estimate(float(np.mean(x)), max(lv[2] for lv in levels), False)


def ratio_estimate(num, den, min_blocks=MIN_BLOCKS):
    """``mean(num)/mean(den)`` with a block-averaged error (delta method).

    The error of ``r = <a>/<b>`` is the block error of the mean of the linearised series
    ``(a_t - r*b_t)/<b>``, which keeps the correlation of ``a`` and ``b`` and in time.
    """
    num, den = np.asarray(num, float), np.asarray(den, float)
    r = np.mean(num) / np.mean(den)
    e = block_average((num - r * den) / np.mean(den), min_blocks)
    return Estimate(float(r), e.se, e.converged)


#: N*V_mean/(Lx*Ly) of both scenes (doc/scenes.md): phi*Z0 in cm, for tables without Z0
PHI_Z0 = 20 * math.pi / 6 * (0.9 ** 3 + 1.1 ** 3) / 2


def phi_inner(params):
    """phi of the inner-surface convention: ``phi*Z0/(Z0 - (1 - pi/6)*d)``.

    Z0 (the centre-plane convention of doc/scenes.md) is the wall centre distance minus
    the wall grains' volume per area, ``(pi/6)*d`` for the square layers of the scenes; the
    distance of the walls' inner surfaces is the centre distance minus ``d``. Taken from
    ``params["phi_inner"]`` where the deck wrote it; otherwise derived from ``Z0`` and
    ``d`` (or, for older tables without them, ``Z0 = PHI_Z0/phi`` and ``d = 1``, true of
    both scenes).
    """
    if "phi_inner" in params:
        return params["phi_inner"]
    phi = params["phi"]
    z0 = params.get("Z0", PHI_Z0 / phi)
    d = params.get("d", 1.0)
    return phi * z0 / (z0 - (1 - math.pi / 6) * d)


def lambda_sh(params):
    """``lambda_SH = m*gamman*Vc/(Kn*d)``; inf for CH (``Vc = inf``)."""
    return params["m"] * params["gamman"] * params["Vc"] / (params["Kn"] * params["d"])


def slipperiness(params):
    """``gammadot*d/Vc``; 0 for CH (``Vc = inf``)."""
    vc = params["Vc"]
    return 0.0 if math.isinf(vc) else params["gammadot"] * params["d"] / vc


def inertial_number(gammadot, d, szz, rho):
    """``I = gammadot*d/sqrt(szz/rho)``."""
    return gammadot * d / math.sqrt(szz / rho) if szz > 0 else math.inf


@dataclass
class Summary:
    """Time averages of one run over its sampling window (cgs units).

    Attributes
    ----------
    prefix, params : str, dict
        The run.
    n_samples, strain_window : int, float
        Samples in the window and the strain they span.
    Z, sxz, szz, sxz_bot, szz_bot, sxz_top, szz_top : Estimate
        Means (wall-averaged for ``sxz``/``szz``) with block errors.
    xi_Z : float
        Sample standard deviation (n-1) of Z(t) over the window.
    xi_Z_pieces : tuple of float
        xi_Z of each of ``n_pieces`` consecutive equal parts of the window: the
        independent-ish samples that ``phic`` combines.
    mu_eff, I, sigma_star : Estimate
        ``sxz/szz``, ``gammadot*d/sqrt(szz/rho)``, ``szz/Kn``.
    gdot_star, slip, lambda_sh : float
        ``gammadot*d/sqrt(Kn/rho)``, ``gammadot*d/Vc`` (0 for CH), ``m*gamman*Vc/(Kn*d)``.
    """

    prefix: str
    params: dict
    n_samples: int
    strain_window: float
    Z: Estimate
    xi_Z: float
    xi_Z_pieces: tuple
    sxz_bot: Estimate
    szz_bot: Estimate
    sxz_top: Estimate
    szz_top: Estimate
    sxz: Estimate
    szz: Estimate
    mu_eff: Estimate
    I: Estimate
    sigma_star: Estimate
    gdot_star: float
    slip: float
    lambda_sh: float

    def __getitem__(self, key):
        return self.params[key]


def summarize(run, n_pieces=2):
    """Summarise one run over its sampling window (``strain >= strain_transient``).

    Parameters
    ----------
    run : stribeck_analysis.readers.Run
        The run.
    n_pieces : int
        Number of consecutive pieces the window is cut into for ``xi_Z_pieces``.

    Returns
    -------
    Summary
    """
    p, w = run.params, run.window
    s = {k: v[w] for k, v in run.series.items()}
    if len(s["v_Z"]) < 2 * n_pieces:
        raise ValueError(f"{run.prefix}: {len(s['v_Z'])} samples in the window, need at "
                         f"least {2 * n_pieces}")
    sxz = 0.5 * (s["v_sxz_bot"] + s["v_sxz_top"])
    szz = 0.5 * (s["v_szz_bot"] + s["v_szz_top"])
    szz_m = block_average(szz)
    gd, d, rho, kn = p["gammadot"], p["d"], p["rho"], p["Kn"]
    i_val = inertial_number(gd, d, szz_m.value, rho)
    rel = szz_m.se / szz_m.value if szz_m.value > 0 else math.nan
    pieces = np.array_split(s["v_Z"], n_pieces)
    return Summary(
        prefix=run.prefix, params=p, n_samples=len(szz),
        strain_window=float(s["v_strain"][-1] - s["v_strain"][0]),
        Z=block_average(s["v_Z"]), xi_Z=float(np.std(s["v_Z"], ddof=1)),
        xi_Z_pieces=tuple(float(np.std(z, ddof=1)) for z in pieces),
        sxz_bot=block_average(s["v_sxz_bot"]), szz_bot=block_average(s["v_szz_bot"]),
        sxz_top=block_average(s["v_sxz_top"]), szz_top=block_average(s["v_szz_top"]),
        sxz=block_average(sxz), szz=szz_m, mu_eff=ratio_estimate(sxz, szz),
        I=Estimate(i_val, 0.5 * i_val * rel, szz_m.converged),
        sigma_star=Estimate(szz_m.value / kn, szz_m.se / kn, szz_m.converged),
        gdot_star=gd * d / math.sqrt(kn / rho), slip=slipperiness(p), lambda_sh=lambda_sh(p))
