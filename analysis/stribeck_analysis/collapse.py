"""Collapse of sigma*(gammadot*) by the distance to phi_c (the paper's Figs. 4-5).

Following Chialvo et al. (2012) as the paper does, both axes are rescaled,
``S = sigma* |phi - phi_c|^-1`` and ``G = gammadot* |phi - phi_c|^-4/3``. Regime A
(``phi < phi_c``, collisional) should follow a power law ``S ~ G^slope`` with slope near 2
(Bagnold); regime B (``phi > phi_c``, quasistatic) should be nearly flat in G.
"""

import math
from dataclasses import dataclass

import numpy as np

NU_SIGMA = -1.0
NU_GDOT = -4.0 / 3.0


def rescale(sigma_star, gdot_star, phi, phi_c):
    """Rescaled ``(S, G) = (sigma* |dphi|^-1, gammadot* |dphi|^-4/3)``.

    Parameters
    ----------
    sigma_star, gdot_star, phi : array_like
        Per-run ``sigma_zz/Kn``, ``gammadot*d/sqrt(Kn/rho)`` and volume fraction.
    phi_c : float
        Critical volume fraction.

    Returns
    -------
    tuple of numpy.ndarray
    """
    dphi = np.abs(np.asarray(phi, float) - phi_c)
    return (np.asarray(sigma_star, float) * dphi ** NU_SIGMA,
            np.asarray(gdot_star, float) * dphi ** NU_GDOT)


@dataclass
class PowerLaw:
    """``y = 10**intercept * x**slope`` fitted in log10-log10.

    ``slope_se`` is the ordinary least-squares standard error scaled by the residuals
    (so it reflects the actual scatter about the line); ``rms`` is the rms residual in
    decades; ``n`` the number of points.
    """

    slope: float
    slope_se: float
    intercept: float
    rms: float
    n: int


def fit_power_law(x, y, y_se=None):
    """Fit ``log10 y = intercept + slope*log10 x`` by (weighted) least squares.

    Parameters
    ----------
    x, y : array_like
        Positive data.
    y_se : array_like, optional
        Standard errors of ``y``; weights ``1/(y_se/(y ln 10))**2``, ignored unless all
        are positive and finite. Relative weights only: the covariance
        (:func:`numpy.polyfit` with ``cov=True``) is scaled by the reduced chi^2 of the
        residuals.

    Returns
    -------
    PowerLaw

    Raises
    ------
    ValueError
        With fewer than 3 points or non-positive data.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3:
        raise ValueError(f"power-law fit needs >= 3 points, got {len(x)}")
    if np.any(x <= 0) or np.any(y <= 0):
        raise ValueError("power-law fit needs positive x and y")
    lx, ly = np.log10(x), np.log10(y)
    if np.ptp(lx) == 0:
        raise ValueError("power-law fit needs at least two distinct x")
    w = np.ones_like(lx)                 # np.polyfit weights: 1/sigma of log10 y
    if y_se is not None:
        sl = np.asarray(y_se, float) / (y * math.log(10))
        if np.all(np.isfinite(sl) & (sl > 0)):   # else: unweighted
            w = 1.0 / sl
    # the covariance scaled by chi^2/(n-2) of the weighted residuals
    (slope, intercept), cov = np.polyfit(lx, ly, 1, w=w, cov=True)
    res = ly - (intercept + slope * lx)
    return PowerLaw(float(slope), float(math.sqrt(cov[0, 0])), float(intercept),
                    float(np.sqrt(np.mean(res ** 2))), len(x))


@dataclass
class Collapse:
    """Result of :func:`collapse`.

    Attributes
    ----------
    phi_c : float
        The phi_c used.
    S, G, regime : numpy.ndarray
        Rescaled stress and rate per run, and ``"A"``/``"B"`` per run.
    fit_A : PowerLaw or None
        Power law of regime A (None with < 3 points).
    fit_B : PowerLaw or None
        Log-log slope of regime B (near 0 when flat).
    spread_B : float
        Standard deviation of ``log10 S`` in regime B (decades); nan with < 2 points.
    """

    phi_c: float
    S: np.ndarray
    G: np.ndarray
    regime: np.ndarray
    fit_A: object
    fit_B: object
    spread_B: float


def collapse(sigma_star, gdot_star, phi, phi_c, sigma_se=None, tol=1e-9):
    """Rescale and measure both regimes of the collapse.

    Parameters
    ----------
    sigma_star, gdot_star, phi : array_like
        Per run.
    phi_c : float
        Critical volume fraction.
    sigma_se : array_like, optional
        Standard errors of ``sigma_star`` (weights of the fits).
    tol : float
        Runs with ``|phi - phi_c| <= tol`` are dropped (the rescaling diverges).

    Returns
    -------
    Collapse
    """
    sigma_star, gdot_star = np.asarray(sigma_star, float), np.asarray(gdot_star, float)
    phi = np.asarray(phi, float)
    keep = np.abs(phi - phi_c) > tol
    se = None if sigma_se is None else np.asarray(sigma_se, float)[keep]
    S, G = rescale(sigma_star[keep], gdot_star[keep], phi[keep], phi_c)
    regime = np.where(phi[keep] < phi_c, "A", "B")
    fits = {}
    for r in "AB":
        m = regime == r
        fits[r] = (fit_power_law(G[m], S[m], None if se is None else se[m])
                   if m.sum() >= 3 else None)
    mB = regime == "B"
    spread = float(np.std(np.log10(S[mB]), ddof=1)) if mB.sum() >= 2 else math.nan
    return Collapse(phi_c, S, G, regime, fits["A"], fits["B"], spread)
