"""State diagrams (the paper's Fig. 8): runs of one driving speed binned by phi and
log10 slipperiness, with the mean log10 I and the quaking verdict per cell, and the phi_c
of each Vc placed at its slipperiness.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.stats import binned_statistic_2d

from .curves import curves


@dataclass
class StateGrid:
    """Cells of a state diagram for one driving speed.

    Attributes
    ----------
    phi_edges : numpy.ndarray
        ``n_bins + 1`` bin edges in phi.
    x : numpy.ndarray
        Column centres, log10 slipperiness.
    log_I : numpy.ndarray
        ``(n_bins, len(x))`` mean log10 I per cell, nan where empty.
    quaking : numpy.ndarray
        Boolean, at least half the runs of the cell quake.
    count : numpy.ndarray
        Runs per cell.
    """

    phi_edges: np.ndarray
    x: np.ndarray
    log_I: np.ndarray
    quaking: np.ndarray
    count: np.ndarray


def columns(x, col_gap=0.3):
    """Column index of each value: sorted values further apart than ``col_gap`` start a
    new column.

    Parameters
    ----------
    x : array_like
        log10 slipperiness per run.
    col_gap : float
        Decades.

    Returns
    -------
    numpy.ndarray of int
    """
    x = np.asarray(x, float)
    order = np.argsort(x)
    col = np.empty(len(x), int)
    col[order] = np.concatenate([[0], np.cumsum(np.diff(x[order]) > col_gap)])[:len(x)]
    return col


def state_grid(phi, slip, I, quaking, n_bins=5, phi_range=None, col_gap=0.3):
    """Bin runs of one driving speed into phi bins x log10-slipperiness columns.

    Parameters
    ----------
    phi, slip, I : array_like
        Per run (slipperiness > 0: SH runs only).
    quaking : array_like of bool
        Verdict per run.
    n_bins : int
        Equal-width phi bins between ``phi_range`` (default: min and max phi); runs
        outside ``phi_range`` are left out.
    phi_range : tuple, optional
    col_gap : float
        Sorted log10 slipperiness values further apart than this (decades) start a new
        column; within a column phi-dependent shear rates differ by < 0.1 decade.

    Returns
    -------
    StateGrid
    """
    phi, I = np.asarray(phi, float), np.asarray(I, float)
    x, q = np.log10(np.asarray(slip, float)), np.asarray(quaking, bool)
    lo, hi = phi_range or (phi.min(), phi.max())
    edges = np.linspace(lo, hi + 1e-12 * max(1.0, abs(hi)), n_bins + 1)
    col = columns(x, col_gap)
    ncol = col.max() + 1 if len(x) else 0
    bins = [edges, np.arange(ncol + 1) - 0.5]
    count = binned_statistic_2d(phi, col, None, "count", bins=bins).statistic.astype(int)
    with np.errstate(invalid="ignore"):
        log_i, frac_q = binned_statistic_2d(phi, col, [np.log10(I), q.astype(float)],
                                            "mean", bins=bins).statistic
    centres = np.array([x[col == c].mean() for c in range(ncol)])
    return StateGrid(edges, centres, log_i, (count > 0) & (frac_q >= 0.5), count)


def phic_points(summaries):
    """phi_c of each Vc of one driving speed at its mean log10 slipperiness.

    Parameters
    ----------
    summaries : list of stribeck_analysis.summary.Summary
        SH runs of one U.

    Returns
    -------
    list of tuple
        ``(log10 slipperiness, phi_c)`` of every curve with a phi_c, sorted.
    """
    pts = []
    for c in curves(summaries):
        if c.phic is not None:
            slip = [s.slip for s in summaries if s["Vc"] == c.key["Vc"]]
            pts.append((math.log10(np.mean(slip)), c.phic.value))
    return sorted(pts)
