"""xi_Z(phi) curves of a set of runs, and phi_c of each.

A curve is the set of runs that differ only in phi (and seed, Z0, rates): same model,
mu0, Vc, Kn, gamman and U (:data:`CURVE_KEYS`). A run (its own packing) is one xi_Z
sample: the mean of its window pieces (``Summary.xi_Z_pieces``; the pieces share the
packing and are not independent), pooled per phi with the runs' seeds by
:func:`stribeck_analysis.phic.xi_table`; phi_c is :func:`stribeck_analysis.phic.find_phic`
of that table. Rows of a campaign table (:mod:`stribeck_analysis.tables`) serve as
summaries.
"""

from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from .phic import PhiCError, find_phic, xi_table
from .summary import phi_inner

#: parameters that define one xi_Z(phi) curve (everything but phi, Z0, seed, rates)
CURVE_KEYS = ("model", "mu0", "Vc", "Kn", "gamman", "U")


@dataclass
class Curve:
    """One xi_Z(phi) curve.

    Attributes
    ----------
    key : dict
        The values of :data:`CURVE_KEYS` shared by its runs.
    summaries : list of stribeck_analysis.summary.Summary
        Its runs.
    lambda_sh : float
        lambda_SH of its first run (the same for all: it depends on the key and d, m only).
    table : stribeck_analysis.phic.XiTable
    phic : stribeck_analysis.phic.PhiC or None
        None when no phi_c can be reported; ``why`` says why.
    why : str
        ``"ok"`` or the name and message of the :class:`~stribeck_analysis.phic.PhiCError`.
    """

    key: dict
    summaries: list
    lambda_sh: float
    table: object
    phic: object
    why: str


def curves(summaries, convention="centre"):
    """Group run summaries into xi_Z(phi) curves and find phi_c of each.

    Parameters
    ----------
    summaries : iterable of stribeck_analysis.summary.Summary or tables.TableRun
    convention : {"centre", "inner"}
        phi of Z0 between the wall centre planes less the wall grains (``phi``) or between
        the walls' inner surfaces (``phi_inner``; doc/scenes.md).

    Returns
    -------
    list of Curve
        Sorted by key (as strings).
    """
    groups = defaultdict(list)
    for s in summaries:
        groups[tuple(s.params.get(k, "-") for k in CURVE_KEYS)].append(s)
    out = []
    for key, ss in sorted(groups.items(), key=lambda kv: tuple(map(str, kv[0]))):
        phi = [s["phi"] if convention == "centre" else phi_inner(s.params) for s in ss]
        xi = [float(np.mean(s.xi_Z_pieces)) for s in ss]
        seeds = [s.params.get("seed", i) for i, s in enumerate(ss)]
        tab = xi_table(phi, xi, seeds=seeds)
        try:
            res, why = find_phic(tab), "ok"
        except PhiCError as e:
            res, why = None, f"{type(e).__name__}: {e}"
        out.append(Curve(dict(zip(CURVE_KEYS, key)), ss, ss[0].lambda_sh, tab, res, why))
    return out
