"""mu_eff(I) for sets of runs and its low-I plateau (the paper's Fig. 6)."""

import math
from dataclasses import dataclass

import numpy as np
from scipy.stats import sem


@dataclass
class Plateau:
    """Low-I plateau of mu_eff(I).

    Attributes
    ----------
    value, se : float
        Weighted mean and its standard error (Birge-inflated, see :func:`plateau`).
    n : int
        Points used.
    I_max : float
        Points with ``I <= I_max`` were used.
    chi2_dof : float
        Reduced chi^2 of the points about the mean (nan for n = 1).
    """

    value: float
    se: float
    n: int
    I_max: float
    chi2_dof: float


def plateau(I, mu, mu_se=None, I_max=None):
    """Low-inertial-number plateau of the stress ratio.

    Parameters
    ----------
    I, mu : array_like
        Inertial numbers and stress ratios, one per run.
    mu_se : array_like, optional
        Standard errors of ``mu``. Without them (or if any is not positive) the points
        are weighted equally and the error is the scatter's standard error.
    I_max : float, optional
        Use the points with ``I <= I_max``. Default: the lowest decade,
        ``I <= 10 * min(I)``.

    Returns
    -------
    Plateau
        ``value = sum(w mu)/sum(w)`` with ``w = 1/se^2``; ``se = 1/sqrt(sum w)``, multiplied
        by ``sqrt(chi2_dof)`` when the points scatter more than their errors allow
        (``chi2_dof > 1``, the Birge ratio), so that a spread of the plateau (e.g. SH runs
        that quake and fall off it) widens the error instead of hiding.

    Raises
    ------
    ValueError
        If no point has ``I <= I_max``.
    """
    I, mu = np.asarray(I, float), np.asarray(mu, float)
    ok = np.isfinite(I) & np.isfinite(mu) & (I > 0)
    if I_max is None:
        I_max = 10.0 * I[ok].min() if ok.any() else math.nan
    m = ok & (I <= I_max)
    if not m.any():
        raise ValueError(f"no run with I <= {I_max:g}")
    x = mu[m]
    se = None if mu_se is None else np.asarray(mu_se, float)[m]
    if se is None or not np.all(np.isfinite(se) & (se > 0)):
        n = len(x)
        err = float(sem(x)) if n > 1 else math.nan
        return Plateau(float(x.mean()), err, n, float(I_max), math.nan)
    w = 1.0 / se ** 2
    value, wsum = np.average(x, weights=w, returned=True)
    value, err = float(value), 1.0 / math.sqrt(wsum)
    chi2 = float(np.sum(w * (x - value) ** 2) / (len(x) - 1)) if len(x) > 1 else math.nan
    if chi2 > 1:
        err *= math.sqrt(chi2)
    return Plateau(value, err, len(x), float(I_max), chi2)


def mu_of_I(summaries):
    """Arrays ``(I, mu_eff, mu_se, model)`` from run summaries, sorted by I."""
    rows = sorted(summaries, key=lambda s: s.I.value)
    return (np.array([s.I.value for s in rows]), np.array([s.mu_eff.value for s in rows]),
            np.array([s.mu_eff.se for s in rows]), np.array([s["model"] for s in rows]))
