"""xi_Z(phi) curves of a set of runs, and phi_c of each.

A curve is the set of runs that differ only in phi (and seed, Z0, rates): same model,
mu0, Vc, Kn, gamman and U (:data:`CURVE_KEYS`). Its xi_Z samples are the pieces of the
sampling window of each run (``Summary.xi_Z_pieces``), pooled per phi by
:func:`stribeck_analysis.phic.xi_table`; phi_c is :func:`stribeck_analysis.phic.find_phic`
of that table.
"""

from collections import defaultdict
from dataclasses import dataclass

from .phic import PhiCError, find_phic, xi_table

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


def curves(summaries):
    """Group run summaries into xi_Z(phi) curves and find phi_c of each.

    Parameters
    ----------
    summaries : iterable of stribeck_analysis.summary.Summary

    Returns
    -------
    list of Curve
        Sorted by key (as strings).
    """
    groups = defaultdict(list)
    for s in summaries:
        groups[tuple(s.params[k] for k in CURVE_KEYS)].append(s)
    out = []
    for key, ss in sorted(groups.items(), key=lambda kv: tuple(map(str, kv[0]))):
        phi = [s["phi"] for s in ss for _ in s.xi_Z_pieces]
        xi = [x for s in ss for x in s.xi_Z_pieces]
        tab = xi_table(phi, xi)
        try:
            res, why = find_phic(tab), "ok"
        except PhiCError as e:
            res, why = None, f"{type(e).__name__}: {e}"
        out.append(Curve(dict(zip(CURVE_KEYS, key)), ss, ss[0].lambda_sh, tab, res, why))
    return out
