"""The paper's rheology and quaking claims (its Figs. 4-8) from committed campaign tables.

Input: campaign tables (``study/campaigns/NAME/runs.tsv``, :mod:`stribeck_analysis.tables`), the
quake table next to each (``quakes.tsv``: the detector's verdict per run, written by
``study/scripts/campaign``), the runs a campaign keeps whole (``series/``: ``keep = series``) and
``study/tables/phic.tsv`` (our phi_c). Output: one :class:`Claim` per claim of the paper
(``study/tables/claims.tsv``) and the figures.

The rules, each stated where it is computed:

- Points. Runs of the same material, U and phi (seeds) are averaged; the error is the
  seeds' standard error, or the block error of the run where there is one seed. Only
  packings compressed frictionless (``prep = frictionless`` in the campaign definition),
  the quick or paper scene as asked, and the default contact (Kn = 1.5e7, gamman = 1.5e5).
- phi_c of a pair: the mean of its two materials' phi_c at the lowest U that has any
  (from ``phic.tsv``, same convention and scene); where we have none, the paper's, and
  the claim says so (``source``).
- A verdict ``agrees`` where ours is within 3 combined standard errors of the paper's
  value (the paper's own error where it gives one), ``disagrees`` otherwise, and
  ``not-reached`` where the data for the claim do not exist yet.
"""

import math
import os
from collections import defaultdict
from dataclasses import dataclass

import numpy as np
from scipy.stats import binomtest

from .collapse import collapse
from .rheology import plateau
from .tables import read_table

KN_DEFAULT, GAMMAN_DEFAULT = 1.5e7, 1.5e5
Z_AGREE = 3.0


@dataclass(frozen=True)
class Pair:
    """A CH/SH pair of the paper sharing phi_c, with the paper's regime-A slope."""

    name: str
    fig: int
    mu0: float
    vc: float
    phic: float
    slope: float
    slope_err: float
    collapses: bool     # the paper: SH on CH's curve (Fig. 4) or departing from it (Fig. 5)


PAIRS = (Pair("0.630", 4, 0.001, 6e-5, 0.630, 1.78, 0.08, True),
         Pair("0.585", 4, 1.0, 6000.0, 0.585, 2.27, 0.15, True),
         Pair("0.607", 5, 0.2, 0.06, 0.607, 1.90, 0.07, False),
         Pair("0.586", 5, 0.5, 0.6, 0.586, 2.04, 0.05, False))
PLATEAU_0630 = 0.125
I_SPLIT_0607 = 2e-2
STRESS_RATIO_FIG7 = 5.0


@dataclass
class Claim:
    """One row of ``claims.tsv``."""

    claim: str
    paper: str
    ours: str
    err: str
    verdict: str
    note: str = ""


def _verdict(ours, err, paper, paper_err=0.0):
    if ours is None or not math.isfinite(ours):
        return "not-reached"
    tol = Z_AGREE * math.hypot(err if math.isfinite(err) else 0.0, paper_err)
    return "agrees" if abs(ours - paper) <= tol else "disagrees"


def _f(x, fmt=".3g"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, fmt)


# ---- input ---------------------------------------------------------------------------

def _def_keys(path):
    keys = {}
    if os.path.exists(path):
        with open(path) as fh:
            for ln in fh:
                ln = ln.split("#", 1)[0]
                if "=" in ln and not ln.lstrip().startswith("material"):
                    k, v = ln.split("=", 1)
                    keys[k.strip()] = v.strip()
    return keys


def _read_quakes(path):
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as fh:
        cols = fh.readline().lstrip("#").split()
        for ln in fh:
            f = ln.rstrip("\n").split("\t")
            if len(f) == len(cols):
                r = dict(zip(cols, f))
                out[r["run"]] = r
    return out


def load_rows(tables, scene="quick"):
    """Rows of the campaign ``tables`` usable for the claims, as dicts.

    Each row gets ``campaign``, ``prep`` and, where the campaign's ``quakes.tsv`` has the
    run, ``quaking`` (bool) and ``quake_events`` (int). Rows of campaigns with ``prep =
    own``, of another scene, or of a non-default contact are left out. A run that two
    campaigns hold (the same material, U, phi, seed and strain window: the same packing,
    e.g. SH Vc = 0.6 at U = 1 in phic-quick-U1 and state-quick-U1) is kept once, from the
    first of ``tables`` that has it: it is one sample, not two.
    """
    rows, seen = [], set()
    for t in tables:
        d = os.path.dirname(os.path.abspath(t))
        keys = _def_keys(os.path.join(d, "campaign.def"))
        if keys.get("prep", "frictionless") != "frictionless" or \
                keys.get("scene", scene) != scene:
            continue
        quakes = _read_quakes(os.path.join(d, "quakes.tsv"))
        for r in read_table(t):
            p = dict(r.params)
            if p.get("Kn", KN_DEFAULT) != KN_DEFAULT or \
                    p.get("gamman", GAMMAN_DEFAULT) != GAMMAN_DEFAULT:
                continue
            p["campaign"] = os.path.basename(d)
            key = tuple(p.get(k) for k in ("model", "mu0", "Vc", "U", "phi", "seed",
                                           "strain_window"))
            if key in seen:
                continue
            seen.add(key)
            q = quakes.get(p["run"])
            if q is not None:
                p["quaking"] = q["quaking"] == "yes"
                p["quake_events"] = int(q["events"])
                p["quake_span"] = float(q["strain_span"])
            rows.append(p)
    return rows


def read_phic(path, convention="inner", scene="quick"):
    """``{(model, mu0 or Vc, U): (phi_c, err)}`` from ``study/tables/phic.tsv``."""
    out = {}
    if not path or not os.path.exists(path):
        return out
    with open(path) as fh:
        cols = fh.readline().lstrip("#").split()
        for ln in fh:
            r = dict(zip(cols, ln.rstrip("\n").split("\t")))
            if r.get("convention") != convention or r.get("scene") != scene or \
                    r.get("prep", "frictionless") != "frictionless" or r["phi_c"] == "-":
                continue
            key = (r["model"], float(r["mu0"] if r["model"] == "CH" else r["Vc"]),
                   float(r["U"]))
            out[key] = (float(r["phi_c"]), float(r["err"]))
    return out


def is_material(row, model, value):
    """CH rows by mu0, SH rows by Vc (mu0 = 1)."""
    if row["model"] != model:
        return False
    v = row["mu0"] if model == "CH" else row["Vc"]
    return math.isclose(float(v), value, rel_tol=1e-6)


def pair_phic(pair, phic, convention):
    """``(phi_c, err, source)`` of a pair: ours at the lowest U that has one, else the
    paper's (``source = "paper"``)."""
    for u in sorted({k[2] for k in phic}):
        vals = [phic[k] for k in (("CH", pair.mu0, u), ("SH", pair.vc, u)) if k in phic]
        if vals:
            v = np.array(vals)
            return (float(v[:, 0].mean()), float(np.sqrt(np.sum(v[:, 1] ** 2)) / len(v)),
                    f"ours at U = {u:g}")
    return pair.phic, math.nan, "paper"


@dataclass
class Point:
    """Seed-averaged time averages of one material at one U and phi."""

    model: str
    U: float
    phi: float
    n: int
    sigma_star: float
    sigma_se: float
    gdot_star: float
    I: float
    mu: float
    mu_se: float


def points(rows, convention="inner"):
    """Seed averages per (model, U, phi) of the given rows."""
    groups = defaultdict(list)
    for r in rows:
        phi = r["phi"] if convention == "centre" else r["phi_inner"]
        groups[(r["model"], r["U"], round(phi, 6))].append(r)
    out = []
    for (model, u, phi), rs in sorted(groups.items()):
        s = np.array([r["sigma_star"] for r in rs], float)
        mu = np.array([r["mu_eff"] for r in rs], float)
        if len(rs) > 1:
            s_se, mu_se = s.std(ddof=1) / math.sqrt(len(s)), mu.std(ddof=1) / math.sqrt(len(mu))
        else:
            s_se, mu_se = rs[0]["szz_se"] / rs[0]["Kn"], rs[0]["mu_eff_se"]
        I = np.array([r["I"] for r in rs], float)
        out.append(Point(model, u, phi, len(rs), float(s.mean()), float(s_se),
                         float(rs[0]["gdot_star"]), float(np.exp(np.mean(np.log(I))))
                         if np.all(I > 0) and np.all(np.isfinite(I)) else math.inf,
                         float(mu.mean()), float(mu_se)))
    return out


# ---- Figs. 4-5: the collapse ---------------------------------------------------------------

@dataclass
class PairCollapse:
    """Collapse of one pair: fits of CH and SH together, and SH against CH above phi_c."""

    pair: Pair
    phic: float
    phic_err: float
    phic_source: str
    pts: list
    col: object          # stribeck_analysis.collapse.Collapse or None
    models: np.ndarray
    U: np.ndarray
    depart: float        # mean log10(S_SH/S_CH) over matched points above phi_c
    depart_se: float
    n_matched: int


def pair_collapse(pair, rows, phic, convention="inner", shift=0.0, speeds=None):
    """The collapse of a pair from its rows (both models, every U, or the U that
    ``speeds(U)`` accepts), with its phi_c moved by ``shift`` (:func:`slope_scan`)."""
    pc, pc_err, src = pair_phic(pair, phic, convention)
    pc += shift
    mine = [r for r in rows if (is_material(r, "CH", pair.mu0) or is_material(r, "SH", pair.vc))
            and (speeds is None or speeds(r["U"]))]
    pts = [p for p in points(mine, convention) if p.sigma_star > 0 and p.sigma_se >= 0]
    col, models, us = None, np.array([]), np.array([])
    keep = [p for p in pts if abs(p.phi - pc) > 1e-9]
    if len(keep) >= 3:
        col = collapse([p.sigma_star for p in keep], [p.gdot_star for p in keep],
                       [p.phi for p in keep], pc,
                       [p.sigma_se if p.sigma_se > 0 else math.nan for p in keep])
        models = np.array([p.model for p in keep])
        us = np.array([p.U for p in keep])
    # SH against CH at the same U and phi above phi_c: log10 of the stress ratio
    by = {(p.model, p.U, p.phi): p for p in pts}
    d, e = [], []
    for (m, u, phi), p in by.items():
        q = by.get(("CH", u, phi))
        if m == "SH" and phi > pc and q is not None:
            d.append(math.log10(p.sigma_star / q.sigma_star))
            e.append(math.hypot(p.sigma_se / p.sigma_star, q.sigma_se / q.sigma_star)
                     / math.log(10))
    depart = float(np.mean(d)) if d else math.nan
    depart_se = float(math.sqrt(np.sum(np.square(e))) / len(e)) if e else math.nan
    if len(d) > 1:
        depart_se = max(depart_se, float(np.std(d, ddof=1) / math.sqrt(len(d))))
    return PairCollapse(pair, pc, pc_err, src, pts, col, models, us, depart, depart_se, len(d))


# Which points set the slopes: the collapse again with a subset of the speeds and with
# phi_c moved by about its error (claims --scan; study/results.md, Figs. 4-5)
SCAN_SPEEDS = (("all", None), ("U <= 10", lambda u: u <= 10), ("U >= 10", lambda u: u >= 10))
SCAN_SHIFTS = (-0.005, 0.0, 0.005)


def slope_scan(rows, phic, convention="inner", speeds=SCAN_SPEEDS, shifts=SCAN_SHIFTS):
    """Rows ``(pair, speeds, shift, phi_c, U list, slope_A, se, n_A, paper, paper_err,
    pull, slope_B, se_B, n_B)``: the regime-A and B fits of each pair for every speed set
    and phi_c shift; ``pull`` = (ours - paper) / combined error."""
    out = []
    nan = math.nan
    for pair in PAIRS:
        for sname, sel in speeds:
            for sh in shifts:
                pc = pair_collapse(pair, rows, phic, convention, sh, sel)
                fa = pc.col.fit_A if pc.col is not None else None
                fb = pc.col.fit_B if pc.col is not None else None
                us = ",".join(f"{u:g}" for u in sorted(set(pc.U)))
                a = (fa.slope, fa.slope_se, fa.n) if fa is not None else (nan, nan, 0)
                b = (fb.slope, fb.slope_se, fb.n) if fb is not None else (nan, nan, 0)
                pull = (a[0] - pair.slope) / math.hypot(a[1], pair.slope_err)
                out.append((pair.name, sname, sh, round(pc.phic, 4), us) + a +
                           (pair.slope, pair.slope_err, pull) + b)
    return out


def speed_exponents(rows, phic, convention="inner", speeds=(1.0, 10.0, 100.0)):
    """Rows ``(pair, phi, phi - phi_c, e1, e2, I)``: at each phi of a pair's CH material that
    has all three ``speeds``, the log-log slopes of sigma* against U between the first two
    (e1) and the last two (e2), and I at the last (claims --scan)."""
    out = []
    for pair in PAIRS:
        pc = pair_phic(pair, phic, convention)[0]
        pts = {(p.U, round(p.phi, 6)): p for p in
               points([r for r in rows if is_material(r, "CH", pair.mu0)], convention)
               if p.sigma_star > 0}
        for phi in sorted({k[1] for k in pts}):
            s = [pts.get((u, phi)) for u in speeds]
            if all(s):
                e = [math.log(b.sigma_star / a.sigma_star) / math.log(v / u)
                     for a, b, u, v in zip(s, s[1:], speeds, speeds[1:])]
                out.append((pair.name, phi, round(phi - pc, 4), e[0], e[1], s[-1].I))
    return out


def collapse_claims(pc, low=None):
    """Claims of one pair: regime-A slope, regime-B flatness, SH on or off CH's curve.
    ``low``: the pair's collapse at U <= 10 only, whose slopes the notes give beside."""
    p, col = pc.pair, pc.col
    out = []
    where = f"pair phi_c {p.name} (Fig. {p.fig}); phi_c {pc.phic:.4f} ({pc.phic_source})"

    def at_low(fit):
        f = getattr(low.col, fit) if low is not None and low.col is not None else None
        return (f"; at U <= 10 only: {f.slope:.2f} +- {f.slope_se:.2f} ({f.n} points; claims "
                "--scan)") if f is not None else ""
    fa = col.fit_A if col is not None else None
    us = sorted(set(pc.U[pc.col.regime == "A"])) if col is not None else []
    if fa is not None and len(us) >= 2:
        out.append(Claim(f"collapse slope A, pair {p.name}", f"{p.slope} +- {p.slope_err}",
                         _f(fa.slope), _f(fa.slope_se, ".2g"),
                         _verdict(fa.slope, fa.slope_se, p.slope, p.slope_err),
                         f"{where}; {fa.n} points at U = {', '.join(f'{u:g}' for u in us)}"
                         + at_low("fit_A")))
    else:
        n = int(np.sum(col.regime == "A")) if col is not None else 0
        out.append(Claim(f"collapse slope A, pair {p.name}", f"{p.slope} +- {p.slope_err}",
                         "-", "-", "not-reached",
                         f"{where}; {n} regime-A points over {len(us)} speed(s): need >= 3 "
                         "points at >= 2 speeds"))
    fb = col.fit_B if col is not None else None
    usb = sorted(set(pc.U[pc.col.regime == "B"])) if col is not None else []
    # flat: the regime-B slope is nearer 0 than regime A's Bagnold 2 by the same 3-sigma rule
    if fb is not None and len(usb) >= 2:
        flat = abs(fb.slope) <= 0.5
        out.append(Claim(f"collapse regime B flat, pair {p.name}", "slope ~ 0 (flat)",
                         _f(fb.slope), _f(fb.slope_se, ".2g"),
                         "agrees" if flat else "disagrees",
                         f"{where}; log-log slope of regime B, flat = |slope| <= 0.5 (a "
                         f"quarter of Bagnold's 2); {fb.n} points" + at_low("fit_B")))
    else:
        out.append(Claim(f"collapse regime B flat, pair {p.name}", "slope ~ 0 (flat)", "-",
                         "-", "not-reached", f"{where}; regime-B points at < 2 speeds"))
    paper_txt = "SH on CH's curve" if p.collapses else "SH departs (below CH) above phi_c"
    if pc.n_matched:
        departs = pc.depart < -Z_AGREE * pc.depart_se and pc.depart < -0.1
        ok = departs != p.collapses
        out.append(Claim(f"collapse SH vs CH, pair {p.name}", paper_txt,
                         f"log10(S_SH/S_CH) = {pc.depart:.3f}", _f(pc.depart_se, ".2g"),
                         "agrees" if ok else "disagrees",
                         f"{where}; mean over {pc.n_matched} (U, phi) points above phi_c; "
                         "departs = below CH by > 3 se and > 0.1 decade"))
    else:
        out.append(Claim(f"collapse SH vs CH, pair {p.name}", paper_txt, "-", "-",
                         "not-reached", f"{where}; no (U, phi) with both models above phi_c"))
    return out


# ---- Fig. 6: mu_eff(I) -----------------------------------------------------------------------

def _pair_rows(pair, rows):
    return [r for r in rows if is_material(r, "CH", pair.mu0) or is_material(r, "SH", pair.vc)]


def pair_plateau(pair, rows):
    """``(plateau, models)``: the low-I plateau of the pair's CH and SH runs together
    (:func:`stribeck_analysis.rheology.plateau`), None unless both models have runs."""
    rs = [r for r in _pair_rows(pair, rows) if math.isfinite(r["I"]) and r["I"] > 0]
    models = {r["model"] for r in rs}
    if models != {"CH", "SH"}:
        return None, models
    return plateau(np.array([r["I"] for r in rs]), np.array([r["mu_eff"] for r in rs]),
                   np.array([r["mu_eff_se"] for r in rs])), models


def plateau_trend(pair, rows, I_max):
    """``(b, b_se, (mean, se, n))``: the weighted least-squares slope of mu_eff against
    log10 I over the pair's runs with I <= I_max (a plateau has none), and the weighted
    mean of the runs within a factor 2 of the lowest I."""
    rs = [r for r in _pair_rows(pair, rows) if math.isfinite(r["I"]) and 0 < r["I"] <= I_max]
    x = np.log10([r["I"] for r in rs])
    y = np.array([r["mu_eff"] for r in rs])
    w = 1.0 / np.array([r["mu_eff_se"] for r in rs]) ** 2
    if len(rs) < 3 or np.ptp(x) == 0:
        return 0.0, math.inf, (math.nan, math.nan, 0)
    A = np.vstack([np.ones_like(x), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    coef = cov @ (A.T @ (w * y))
    chi2 = float(np.sum(w * (y - A @ coef) ** 2)) / max(len(x) - 2, 1)
    b_se = math.sqrt(cov[1, 1] * max(chi2, 1.0))
    m = x <= x.min() + math.log10(2.0)
    lo = (float(np.sum(w[m] * y[m]) / np.sum(w[m])), float(1 / math.sqrt(np.sum(w[m]))),
          int(m.sum()))
    return float(coef[1]), b_se, lo


def mu_claims(rows):
    """The low-I plateau of the 0.630 pair and where SH leaves CH for the 0.607 pair."""
    out = []
    p630, p607 = PAIRS[0], PAIRS[2]
    pl, models = pair_plateau(p630, rows)
    if pl is not None:
        b, b_se, low = plateau_trend(p630, rows, pl.I_max)
        flat = not abs(b) > Z_AGREE * b_se
        out.append(Claim("mu_eff plateau, pair 0.630", f"{PLATEAU_0630}", _f(pl.value, ".4f"),
                         _f(pl.se, ".2g"),
                         _verdict(pl.value, pl.se, PLATEAU_0630) if flat else "not-reached",
                         f"weighted mean of {pl.n} runs (CH and SH) with I <= {pl.I_max:.2g}; "
                         f"its trend d mu_eff / d log10 I = {b:.3f} +- {b_se:.2g}"
                         + ("" if flat else
                            f" (> 3 se: mu_eff still falls toward low I, the plateau lies "
                            f"below our lowest I; the runs within a factor 2 of it: "
                            f"{low[0]:.4f} +- {low[1]:.2g}, {low[2]} runs)")))
    else:
        out.append(Claim("mu_eff plateau, pair 0.630", f"{PLATEAU_0630}", "-", "-",
                         "not-reached", f"runs of {sorted(models) or 'neither model'} only"))
    sp = mu_split(_pair_rows(p607, rows))
    if sp is None:
        out.append(Claim("mu_eff SH/CH split, pair 0.607", f"below I = {I_SPLIT_0607:g}", "-",
                         "-", "not-reached", "no I bin with >= 2 runs of each model"))
    else:
        i_split, nb, nsig = sp
        agree = i_split is not None and abs(math.log10(i_split / I_SPLIT_0607)) <= 0.5
        out.append(Claim("mu_eff SH/CH split, pair 0.607", f"below I = {I_SPLIT_0607:g}",
                         f"below I = {_f(i_split)}" if i_split else "no split",
                         "0.5 decade (bins)", "agrees" if agree else "disagrees",
                         f"half-decade bins of I with >= 2 runs of each model: {nb}, "
                         f"{nsig} with SH and CH mu_eff apart by > 3 se; agrees = within "
                         "half a decade of the paper's I"))
    return out


def mu_bins(rows, width=0.5):
    """Rows ``(I_lo, I_hi, n_CH, mu_CH, se_CH, n_SH, mu_SH, se_SH, apart)``, one per bin of
    log10 I (``width`` decades) with >= 2 runs of each model, lowest first: the mean mu_eff
    of each model with its error, and whether they are apart by more than 3 errors."""
    ok = [r for r in rows if math.isfinite(r["I"]) and r["I"] > 0]
    bins = defaultdict(lambda: {"CH": [], "SH": []})
    for r in ok:
        bins[math.floor(math.log10(r["I"]) / width)][r["model"]].append(
            (r["mu_eff"], r["mu_eff_se"]))

    def mean_se(v):
        # a bin's mean and its error: the scatter of its runs, never below what the runs'
        # own block errors give (two or three runs estimate a scatter poorly)
        x, e = np.array(v).T
        return x.mean(), math.sqrt(max(x.var(ddof=1), np.mean(e ** 2)) / len(x))
    out = []
    for b in sorted(bins):
        ch, sh = bins[b]["CH"], bins[b]["SH"]
        if len(ch) < 2 or len(sh) < 2:
            continue
        (m_sh, e_sh), (m_ch, e_ch) = mean_se(sh), mean_se(ch)
        out.append((10 ** (b * width), 10 ** ((b + 1) * width), len(ch), m_ch, e_ch, len(sh),
                    m_sh, e_sh, bool(abs(m_sh - m_ch) > Z_AGREE * math.hypot(e_sh, e_ch))))
    return out


def mu_split(rows, width=0.5):
    """``(I_split, bins, significant bins)``: the upper edge of the highest half-decade
    bin of I at and below which every bin (with >= 2 runs of each model) has SH and CH
    mu_eff apart by more than 3 standard errors; ``I_split = None`` if the lowest such bin
    is not apart; None without any such bin."""
    sig = mu_bins(rows, width)
    if not sig:
        return None
    top = None
    for b in sig:
        if not b[-1]:
            break
        top = b[1]
    return top, len(sig), sum(b[-1] for b in sig)


def mu_by_speed(rows, I_max=I_SPLIT_0607):
    """Rows ``(pair, model, U, runs, I_min, I_max, mu_min, mu_max, mu_mean, slipperiness)``
    of each pair's runs with I < ``I_max``, per model and speed (claims --scan): whether a
    model's mu_eff there is one curve of I, or depends on U at the same I (the median
    slipperiness gammadot d / Vc says how fast the contacts slide against SH's Vc)."""
    out = []
    for pair in PAIRS:
        rs = [r for r in _pair_rows(pair, rows) if math.isfinite(r["I"]) and 0 < r["I"] < I_max]
        for m in ("CH", "SH"):
            for u in sorted({r["U"] for r in rs if r["model"] == m}):
                v = [r for r in rs if r["model"] == m and r["U"] == u]
                mu, i = [r["mu_eff"] for r in v], [r["I"] for r in v]
                out.append((pair.name, m, u, len(v), min(i), max(i), min(mu), max(mu),
                            float(np.mean(mu)), float(np.median([r["slipperiness"] for r in v]))))
    return out


# ---- Fig. 7: the time series -------------------------------------------------------------------

def series_claims(runs, quakes):
    """Stress ratio CH/SH and the quake verdicts of a CH and an SH run at one phi."""
    from .summary import summarize
    by = {r["model"]: (r, q) for r, q in zip(runs, quakes)}
    if set(by) != {"CH", "SH"}:
        return [Claim("time series stress ratio CH/SH", f"about {STRESS_RATIO_FIG7:g}", "-", "-",
                      "not-reached", "needs a CH and an SH run kept whole (series/)"),
                Claim("time series: SH quakes, CH smooth", "SH quakes, CH smooth", "-", "-",
                      "not-reached", "needs a CH and an SH run kept whole (series/)")]
    (rc, qc), (rs, qs) = by["CH"], by["SH"]
    sc, ss = summarize(rc), summarize(rs)
    ratio = sc.szz.value / ss.szz.value
    err = ratio * math.hypot(sc.szz.se / sc.szz.value, ss.szz.se / ss.szz.value)
    where = (f"phi {rc['phi']:g}, U = {rc['U']:g} cm/s; I = {sc.I.value:.2g} (CH), "
             f"{ss.I.value:.2g} (SH); paper I = 1.35e-5 (CH), 3.05e-5 (SH)")
    # the paper's 'about 5x' carries no error: agreement within 3 se and a factor 1.5
    agree = abs(ratio - STRESS_RATIO_FIG7) <= max(Z_AGREE * err, 0) or \
        abs(math.log(ratio / STRESS_RATIO_FIG7)) <= math.log(1.5)
    out = [Claim("time series stress ratio CH/SH", f"about {STRESS_RATIO_FIG7:g}",
                 _f(ratio), _f(err, ".2g"), "agrees" if agree else "disagrees",
                 where + "; agrees = within 3 se or a factor 1.5 of 5")]
    ok = qs.quaking and not qc.quaking
    out.append(Claim("time series: SH quakes, CH smooth", "SH quakes, CH smooth",
                     f"SH {qs.n_events} events ({'quaking' if qs.quaking else 'not quaking'}), "
                     f"CH {qc.n_events} ({'quaking' if qc.quaking else 'not quaking'})", "-",
                     "agrees" if ok else "disagrees", where + "; quake detector on sigma_zz"))
    return out


# ---- Fig. 8: the state diagram -------------------------------------------------------------------

def state_rows(rows):
    """SH rows with a quake verdict, each with ``beyond_ch`` and ``beyond_ch_p``
    (:func:`beyond_ch`)."""
    return [dict(r, **dict(zip(("beyond_ch", "beyond_ch_p"), beyond_ch(r, rows))))
            for r in rows if r["model"] == "SH" and "quaking" in r]


def state_cells(sr):
    """The rows of :func:`state_rows` that have a CH limit, ``quaking`` set to the verdict
    beyond it: what the state diagram's claims and its figure count."""
    return [dict(r, quaking=r["beyond_ch"]) for r in sr if r["beyond_ch"] is not None]


# The quake detector's verdict is absolute: at N = 500 and U = 1 cm/s it finds repeated
# stick-slip in constant-friction runs too (CH mu0 = 1: 11-18 drops in 0.8 of strain, none
# rising), which the paper's N = 2000 CH series do not show. The state diagram's question
# is where *velocity weakening* makes quakes, so a cell of SH counts as quaking when the
# detector says so **and** it has more drops than the CH limit of its own mu0 (friction
# that never weakens) at the same U and phi: the exact conditional test of two Poisson
# counts (the cell's n1 drops over strain s1 against the baseline's n0 over s0: n1 given
# n1 + n0 is binomial with p = s1/(s1 + s0)), one-sided, at P_BEYOND_CH. The CH limit:
# the CH runs of that mu0, U and phi in any campaign; where there are none, the SH runs
# with V_c >= CH_LIMIT_VC * U (their tangential speeds never reach V_c: the same digits
# as CH, checked at U = 1 for V_c = 60, 600 and 6000).
P_BEYOND_CH = 0.01
CH_LIMIT_VC = 1000.0


def beyond_ch(r, rows):
    """(verdict, p) of SH row ``r`` against the CH limit (above); (None, nan) without one."""
    def same(x):
        return (x is not r and "quake_events" in x and x["U"] == r["U"]
                and abs(x["phi"] - r["phi"]) < 1e-9 and x["mu0"] == r["mu0"])
    base = [x for x in rows if x["model"] == "CH" and same(x)] or \
        [x for x in rows if x["model"] == "SH" and x["Vc"] >= CH_LIMIT_VC * x["U"] and same(x)]
    if not base:
        return None, math.nan
    n1, s1 = r["quake_events"], r["quake_span"]
    n0, s0 = sum(x["quake_events"] for x in base), sum(x["quake_span"] for x in base)
    p = binomtest(n1, n1 + n0, s1 / (s1 + s0), alternative="greater").pvalue if n1 else 1.0
    return bool(r["quaking"] and p < P_BEYOND_CH), float(p)


def _vc_phic(phic, vc, u):
    k = ("SH", vc, u)
    if k in phic:
        return phic[k][0]
    got = sorted((kk[2], v[0]) for kk, v in phic.items() if kk[0] == "SH" and kk[1] == vc)
    return got[0][1] if got else None


def state_claims(rows, phic, convention="inner"):
    """The three trends of the state diagram from SH runs with a quake verdict, a run
    counting as quaking when it quakes beyond the CH limit (:func:`beyond_ch`); runs
    without a CH limit at their U and phi are left out (the notes say how many)."""
    allsr = state_rows(rows)
    sr = state_cells(allsr)
    nabs = sum(r["quaking"] for r in allsr)
    rule = (f"; quaking = the detector's verdict and more drops than the CH limit "
            f"(p < {P_BEYOND_CH:g}); {len(allsr) - len(sr)} SH runs without a CH limit left "
            f"out; by the detector alone {nabs} of {len(allsr)} quake")
    byU = defaultdict(list)
    for r in sr:
        byU[r["U"]].append(r)
    if not sr:
        na = ("no SH run with a quake verdict (quakes.tsv) and a CH limit" if not allsr else
              f"none of the {len(allsr)} SH runs with a quake verdict has a CH limit" + rule)
        return [Claim(c, p, "-", "-", "not-reached", na) for c, p in (
            ("state diagram: quaking only above phi_c", "only above phi_c"),
            ("state diagram: quaking only at intermediate slipperiness", "intermediate only"),
            ("state diagram: quaking region narrows with U, gone at U = 100",
             "narrows 0.01 -> 1 cm/s, none at 100"))]
    key = "phi" if convention == "centre" else "phi_inner"
    above, below, known = 0, 0, 0
    for r in sr:
        pc = _vc_phic(phic, r["Vc"], r["U"])
        if pc is None or not r["quaking"]:
            continue
        known += 1
        above += r[key] > pc
        below += r[key] <= pc
    nq = sum(r["quaking"] for r in sr)
    c1 = Claim("state diagram: quaking only above phi_c", "only above phi_c",
               f"{above} of {known} quaking runs above phi_c" if known else f"{nq} quaking runs",
               "-", "not-reached" if not known else ("agrees" if below == 0 else "disagrees"),
               f"{len(sr)} SH runs at U = {', '.join(f'{u:g}' for u in sorted(byU))}; phi_c "
               "of the run's Vc (ours, phic.tsv)" + rule)
    inter = []
    for u, rs in sorted(byU.items()):
        slips = sorted({round(math.log10(r["slipperiness"]), 1) + 0.0 for r in rs})
        qs = sorted({round(math.log10(r["slipperiness"]), 1) + 0.0 for r in rs if r["quaking"]})
        # only speeds with >= 3 slipperiness columns can show quaking bounded on both sides
        if qs and len(slips) >= 3:
            inter.append((u, qs[0] > slips[0] and qs[-1] < slips[-1], qs, slips))
    if inter:
        ok = all(i[1] for i in inter)
        txt = "; ".join(f"U = {u:g}: quaking at log10 slip {q[0]:g}..{q[-1]:g} of "
                        f"{s[0]:g}..{s[-1]:g}" for u, _, q, s in inter)
        c2 = Claim("state diagram: quaking only at intermediate slipperiness",
                   "intermediate only", "yes" if ok else "no", "-",
                   "agrees" if ok else "disagrees", txt + rule)
    else:
        c2 = Claim("state diagram: quaking only at intermediate slipperiness",
                   "intermediate only", "-", "-", "not-reached",
                   "no speed with quaking runs and >= 3 slipperiness columns")
    # the quaking fraction of the runs above their phi_c (the region the paper's hatching
    # covers), per U with >= 3 slipperiness columns
    frac, nabove = {}, {}
    for u, rs in byU.items():
        if len({round(math.log10(r["slipperiness"]), 1) for r in rs}) < 3:
            continue
        up = [r for r in rs if (_vc_phic(phic, r["Vc"], r["U"]) or math.inf) < r[key]]
        if up:
            frac[u], nabove[u] = sum(r["quaking"] for r in up) / len(up), len(up)
    txt = ", ".join(f"U = {u:g}: {100 * f:.0f} % of {nabove[u]}" for u, f in sorted(frac.items()))
    us = sorted(frac)
    if len(us) >= 2 and 100 in frac:
        ok = frac[100] == 0 and all(frac[a] >= frac[b] for a, b in zip(us, us[1:]))
        c3 = Claim("state diagram: quaking region narrows with U, gone at U = 100",
                   "narrows 0.01 -> 1 cm/s, none at 100", txt, "-",
                   "agrees" if ok else "disagrees",
                   "fraction of the SH runs above their phi_c that quake, per U (speeds with "
                   ">= 3 Vc)" + rule)
    else:
        c3 = Claim("state diagram: quaking region narrows with U, gone at U = 100",
                   "narrows 0.01 -> 1 cm/s, none at 100", txt or "-", "-", "not-reached",
                   "needs SH runs above phi_c with quake verdicts at >= 3 Vc at U = 100 and "
                   "at a lower U")
    return [c1, c2, c3]


def write_claims(claims, path, command):
    """``claims.tsv``: ``claim paper ours err verdict command`` (+ ``note``)."""
    with open(path, "w") as fh:
        fh.write("# claim\tpaper\tours\terr\tverdict\tcommand\tnote\n")
        for c in claims:
            fh.write("\t".join((c.claim, c.paper, c.ours, c.err, c.verdict, command,
                                c.note)) + "\n")


# ---- the volume-fraction convention (issue 12, item 1) -------------------------------------

#: the paper's phi_c of its four CH materials (SCENE.md); mu0 = 0.001 has no error quoted:
#: the 0.001 of its collapse figure (0.630 +- 0.001) is taken
PAPER_CH_PHIC = {0.001: (0.632, 0.001), 0.2: (0.607, 0.003), 0.5: (0.586, 0.003),
                 1.0: (0.585, 0.002)}

#: the paper's phi_c of its SH materials by lambda_SH (SCENE.md; 6e-2: its table cases 1-2)
PAPER_SH_PHIC = {6e-7: (0.630, 0.001), 6e-4: (0.607, 0.003), 6e-3: (0.586, 0.003),
                 6e-2: (0.583, 0.0), 60.0: (0.585, 0.002)}


@dataclass
class ConventionTest:
    """chi^2 of our four CH phi_c against the paper's, in one convention at one U."""

    convention: str
    U: float
    rows: list           # (mu0, ours, err, paper, paper_err, pull)
    chi2: float
    dof: int
    p: float


def convention_test(path, U=1.0, scene="quick"):
    """One :class:`ConventionTest` per convention from ``study/tables/phic.tsv``: the CH
    materials of the paper that have a phi_c of ours at speed ``U``; ``chi2`` sums the
    squared pulls ``(ours - paper)/hypot(err, paper_err)``, ``p`` its upper tail."""
    from scipy.stats import chi2 as chi2_dist
    out = []
    for conv in ("centre", "inner"):
        ph = read_phic(path, conv, scene)
        rows = []
        for mu0, (pv, pe) in PAPER_CH_PHIC.items():
            k = ("CH", mu0, float(U))
            if k in ph:
                v, e = ph[k]
                rows.append((mu0, v, e, pv, pe, (v - pv) / math.hypot(e, pe)))
        c2 = float(sum(r[5] ** 2 for r in rows))
        out.append(ConventionTest(conv, U, rows, c2, len(rows),
                                  float(chi2_dist.sf(c2, len(rows))) if rows else math.nan))
    return out
