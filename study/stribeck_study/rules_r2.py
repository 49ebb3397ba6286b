"""Rule set R2 of ``study/rules.md``: one function per finding F1..F38 and diagnostic D1..D3.

Each ``f*`` / ``d*`` function takes the quick :class:`stribeck_study.data.Study` (D3 also the
``mid`` and ``paper`` studies through :class:`Ctx`) and returns one :class:`Finding` per
volume-fraction convention (inner, centre): both are primary (R2.0 "conventions with equal
standing"). Statistics reuse R1's helpers (``rules.design``, ``rules.log_fit``,
``rules.mu_bins``, ``data.seed_points``); what R2 changes is the verdict arithmetic:

- equivalence is two one-sided tests at 1.645 se with the margins of R2.0, so more noise
  moves a verdict towards ``inconclusive``, never towards ``agrees``;
- phi_c of a material is the R1.0 estimator (``stribeck_analysis.curves``) on the pooled
  rows of every scan campaign of that material and condition;
- quaking reads the detector Q2 only (``stribeck_analysis.quake.Q2``); while it does not
  exist every finding that reads quaking is ``not-reached``.

Verdicts: agrees, disagrees, inconclusive, identity, not-reached, reported.
"""

import math
import os
from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np

from stribeck_analysis import quake as qk
from stribeck_analysis.collapse import rescale
from stribeck_analysis.curves import curves
from stribeck_analysis.tables import TableRun

from . import paper as P
from . import rules as R
from .data import CONVENTIONS, dedupe, definition, gammadot_of, phi_of, seed_points

AGREES, DISAGREES, INCONCLUSIVE, IDENTITY, NOT_REACHED, REPORTED = (
    "agrees", "disagrees", "inconclusive", "identity", "not-reached", "reported")
VERDICTS = (AGREES, DISAGREES, INCONCLUSIVE, IDENTITY, NOT_REACHED, REPORTED)
Z90 = 1.645                 # two one-sided tests, 5 % each (R2.0)
M_PHIC = 0.0105             # half of 0.607 - 0.586 (lines 199, 210)
M_SLOPE = 0.245             # half of 2.27 - 1.78 (line 189)
M_DEC = 0.1                 # R1.4d's tenth of a decade
M_MU = 0.10                 # 10 % of the reference mu_eff
SCAN_MIN_PHI = 5            # a scan: at least 5 grid phi of the material (R2.0)
HELD_OUT_SEED = 21          # seeds 21 and above calibrate Q2; no verdict reads them
Q2_MISSING = "detector Q2 not calibrated (R2.Q): no Q2 in stribeck_analysis.quake"

COLUMNS = ("finding", "fig", "claim", "source", "paper", "ours", "err", "verdict",
           "convention", "role", "r1", "note")

CAMPAIGNS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "campaigns")
CH1FINE = "phic-quick-U0.1-ch1fine"
SEED3 = "phic-quick-U0.01-seed3"
FIG7 = "fig7-quick-U0.01"
MID, PAPER_U01 = "phic-mid-U0.1", "phic-paper-U0.1"


@dataclass
class Finding:
    """One row of ``study/tables/findings.tsv``."""

    finding: str
    fig: str
    claim: str
    source: str
    paper: str
    ours: str
    err: str
    verdict: str
    convention: str
    role: str = "primary"
    r1: str = "-"
    note: str = ""

    def cells(self):
        return [str(getattr(self, c)).replace("\t", " ") for c in COLUMNS]


@dataclass
class Ctx:
    """What a finding may read beyond the quick study: the other scenes (D3) and the number
    of runs each campaign defines and holds (``progress``: name -> (rows, defined); read
    from ``study/campaigns`` when not given)."""

    mid: object = None
    paper: object = None
    progress: dict = field(default_factory=dict)


# ---- R2.0 statistics -------------------------------------------------------------------------

def equiv(d, s, m):
    """R2.0 equivalence: agrees when ``|d| + 1.645 s <= m``, disagrees when
    ``|d| - 1.645 s > m``, else inconclusive."""
    if abs(d) + Z90 * s <= m:
        return AGREES
    if abs(d) - Z90 * s > m:
        return DISAGREES
    return INCONCLUSIVE


def differs(d, s, m):
    """A claim that two things differ: equivalence with its first two outcomes swapped."""
    return {AGREES: DISAGREES, DISAGREES: AGREES}.get(equiv(d, s, m), INCONCLUSIVE)


def about(x, s, lo, hi):
    """R2.0 "about"/"almost": agrees when ``x +- 1.645 s`` lies inside ``[lo, hi]``,
    disagrees when the two are disjoint, else inconclusive."""
    a, b = x - Z90 * s, x + Z90 * s
    if a >= lo and b <= hi:
        return AGREES
    if b < lo or a > hi:
        return DISAGREES
    return INCONCLUSIVE


def combine_runs(verdicts):
    """R2.0 every seed: agrees when every run agrees, disagrees when more than half
    contradict, inconclusive otherwise."""
    n = len(verdicts)
    if n and all(v == AGREES for v in verdicts):
        return AGREES
    if sum(v == DISAGREES for v in verdicts) > n / 2:
        return DISAGREES
    return INCONCLUSIVE


def seed_log_mean(values, errs):
    """R2.0 run-level number: mean over seeds of log10 per seed; s the larger of (sample
    sd)/sqrt(n) and the propagated window error; None with fewer than 3 seeds."""
    if len(values) < 3:
        return None
    x = np.log10(np.asarray(values, float))
    e = np.asarray(errs, float)
    prop = float(math.sqrt(np.sum(e ** 2)) / len(e))
    return float(x.mean()), max(float(x.std(ddof=1) / math.sqrt(len(x))), prop)


def _fmt(x, fmt=".4f"):
    return R.f(x, fmt)


def _eq_text(d, s, m):
    return f"d = {d:+.4g}, s = {s:.2g}, |d| + 1.645 s = {abs(d) + Z90 * s:.3g}, " \
           f"|d| - 1.645 s = {abs(d) - Z90 * s:.3g}, m = {m:g}"


# ---- the rows a verdict may read -----------------------------------------------------------------

def usable(r):
    """Not a calibration run (R2.0 held-out seeds; campaigns quake-calib-*)."""
    seed = r.get("seed")
    try:
        if seed is not None and int(seed) >= HELD_OUT_SEED:
            return False
    except (TypeError, ValueError):
        pass
    return not str(r.get("campaign", "")).startswith("quake-calib")


def rows_of(S, model, v, U=None):
    return [r for r in S.material(model, v, U) if usable(r)]


def progress(ctx, name):
    """``(rows, defined)`` of a campaign: its runs.tsv's rows and its definition's runs."""
    if name in ctx.progress:
        return ctx.progress[name]
    d = os.path.join(CAMPAIGNS_DIR, name)
    want = len(definition(d)["runs"]) if os.path.isfile(os.path.join(d, "campaign.yaml")) else 0
    have = 0
    t = os.path.join(d, "runs.tsv")
    if os.path.isfile(t):
        with open(t) as fh:
            have = sum(1 for ln in fh if ln.strip() and not ln.startswith("#"))
    ctx.progress[name] = (have, want)
    return have, want


def complete(ctx, name):
    have, want = progress(ctx, name)
    return want > 0 and have >= want


def waiting(ctx, name):
    have, want = progress(ctx, name)
    return f"{name}: {have} of {want} runs"


# ---- phi_c of a material (R2.0): the estimator on pooled scan rows ---------------------------------

def scan_campaigns(rows):
    """The campaigns among ``rows`` that are scans of them: >= 5 grid phi."""
    by = defaultdict(set)
    for r in rows:
        by[r["campaign"]].add(round(r["phi"], 4))
    return {c for c, phis in by.items() if len(phis) >= SCAN_MIN_PHI}


def pooled_rows(S, model, v, U, extra=()):
    """Rows of every scan campaign of the material at U (and of the campaigns ``extra``,
    which R2 names as pooled with a scan), of the strain window the most of them share."""
    rs = rows_of(S, model, v, U)
    keep = scan_campaigns(rs) | set(extra)
    rs = [r for r in rs if r["campaign"] in keep]
    if not rs:
        return []
    by_w = defaultdict(list)
    for r in rs:
        # a run's measured window is its design's to the sampling step (0.499 for 0.5)
        sw = r.get("strain_window")
        by_w[round(sw, 2) if isinstance(sw, float) else sw].append(r)
    return max(by_w.values(), key=len)


def phic_of_rows(rows, conv):
    """The R1.0 estimator (``stribeck_analysis.curves``, as ``stribeck_analysis phic`` runs
    it on a campaign table) on ``rows``: ``("found", phi_c, err, curve)``, ``("no-peak", why,
    curve)`` or ``("missing", why)``."""
    if not rows:
        return ("missing", "no rows")
    cs = curves([TableRun(r) for r in rows], conv)
    if len(cs) != 1:
        return ("missing", f"{len(cs)} curves in the pooled rows")
    c = cs[0]
    if c.phic is not None:
        return ("found", float(c.phic.value), float(c.phic.err), c)
    if c.why.startswith("NoPeakError"):
        return ("no-peak", c.why.split(":", 1)[-1].strip()[:120], c)
    return ("missing", c.why[:120])


def pooled_phic(S, model, v, U, conv, extra=(), contact=None):
    """phi_c of a material (R2.0): the estimator on its pooled scan rows; a contact other
    than the default (the rows data.load keeps) falls back to phic.tsv's scan."""
    if contact is not None:
        st = R.phic_state(S, model, v, U, conv, contact)
        return st + ((None,) if st[0] != "missing" else ())
    # cached on the study itself: the estimator's null trials are slow, and a cache keyed
    # by id() could hand one study's phi_c to a later study at the same address
    cache = S.__dict__.setdefault("_r2_phic", {})
    key = (model, float(v), float(U), conv, tuple(sorted(extra)))
    if key not in cache:
        rs = pooled_rows(S, model, v, U, extra)
        if not rs:
            cache[key] = ("missing", f"no scan of {R.mat(model, v)} at U = {U:g}")
        else:
            cache[key] = phic_of_rows(rs, conv)
    return cache[key]


def _pc(st):
    return (st[1], st[2]) if st[0] == "found" else None


# ---- building rows --------------------------------------------------------------------------------

def _row(fid, conv, verdict, ours="-", err="-", note="", **kw):
    return Finding(finding=fid, ours=ours, err=err, verdict=verdict, convention=conv,
                   note=note, **kw)


def _each(fn):
    """A finding judged once per convention."""
    def run(S, ctx=None):
        return [fn(S, conv, ctx or Ctx()) for conv in CONVENTIONS]
    run.__name__, run.__doc__ = fn.__name__, fn.__doc__
    return run


# ---- F1-F7: phi_c values ---------------------------------------------------------------------------

#: finding -> (model, value, U, paper value, claim, line, fig, extra campaigns)
PHIC_VALUES = {
    "F1": ("CH", 0.001, 0.1, P.Value(0.630, 0.001, "180, 189"),
           '"phi_c=0.630+-0.001" for mu0 = 0.001; Fig. 2a 0.632', "180, 189, 143", "2a"),
    "F2": ("CH", 0.2, 0.1, P.Value(0.607, 0.003, "199, 210"),
           '"phi_c=0.607+-0.003", mu0 = 0.2', "199, 210", "2a"),
    "F3": ("CH", 0.5, 0.1, P.Value(0.586, 0.003, "199"),
           '"phi_c=0.586+-0.003", mu0 = 0.5', "199", "2a"),
    "F4": ("CH", 1.0, 0.1, P.Value(0.585, 0.002, "180, 189"),
           '"phi_c=0.585+-0.002", mu0 = 1.0; "the rightmost point ... phi_c=0.585"',
           "180, 189, 143", "2a"),
    "F5": ("SH", 6e-5, 1.0, P.Value(0.630, 0.001, "189"),
           "0.630+-0.001 for V_c = 6e-5", "189", "2b"),
    "F6": ("SH", 0.06, 1.0, P.Value(0.607, 0.003, "199"),
           "0.607+-0.003 for V_c = 0.06; Table 1 case 3 (0.604)", "199, 147", "2b"),
    "F7": ("SH", 0.6, 1.0, P.Value(0.586, 0.003, "199"),
           "0.586+-0.003 for V_c = 0.6", "199", "2b"),
}


def _phic_value(fid, S, conv, ctx):
    model, v, u, pv, claim, line, fig = PHIC_VALUES[fid]
    extra = (CH1FINE,) if fid == "F4" else ()
    kw = dict(fig=fig, claim=claim, source=line, paper=pv.text(),
              r1="R1.1a, R1.2a, R1.2b" if model == "CH" else "R1.1a, R1.2b"
              + (", R1.3a case 3" if fid == "F6" else ""))
    st = pooled_phic(S, model, v, u, conv, extra)
    where = f"{R.mat(model, v)}, U = {u:g}, pooled scans"
    if st[0] == "found":
        d, s = st[1] - pv.value, math.hypot(st[2], pv.se)
        verdict, ours, err, note = equiv(d, s, M_PHIC), _fmt(st[1]), R.f(st[2], ".2g"), \
            f"{where}; {_eq_text(d, s, M_PHIC)}"
    elif st[0] == "no-peak":
        verdict, ours, err, note = DISAGREES, "no significant peak", "-", f"{where}: {st[1]}"
    else:
        verdict, ours, err, note = NOT_REACHED, "-", "-", f"{where}: {st[1]}"
    if fid == "F4" and not complete(ctx, CH1FINE):
        # F4 is judged on the grid pooled with the fine campaign (R2 F4, D1)
        note = f"needs {waiting(ctx, CH1FINE)}; on the rows so far: {verdict}, {ours}; {note}"
        verdict = NOT_REACHED
    return _row(fid, conv, verdict, ours, err, note, **kw)


def _mk_phic(fid):
    fn = _each(lambda S, conv, ctx: _phic_value(fid, S, conv, ctx))
    fn.__name__ = fid.lower()
    fn.__doc__ = f"{fid}: {PHIC_VALUES[fid][4]} (equiv 0.0105; no significant peak: disagrees)."
    return fn


f1, f2, f3, f4, f5, f6, f7 = (_mk_phic(f"F{i}") for i in range(1, 8))


@_each
def f8(S, conv, ctx):
    """F8: V_c -> infinity gives CH mu0 1's phi_c: digit identity of the runs."""
    kw = dict(fig="2b, 4b", claim='V_c -> infinity: "phi_c should be the same as mu0=1 in the '
              'CH model"; the 0.585 pair', source="143, 189", paper="same as CH mu0 1",
              r1="R1.2f, R1.4d (0.585 pair)")
    parts, ident, judged = [], True, 0
    for vc in (6000.0, 6e4):
        for u in R.SPEEDS:
            if not rows_of(S, "SH", vc, u):
                continue
            n, same = R.runs_identical(S, u, vc)
            if n == 0:
                continue
            judged += 1
            ident &= same
            parts.append(f"Vc {vc:g} U {u:g}: {n} matched runs {'identical' if same else 'DIFFER'}")
    if not judged:
        return _row("F8", conv, NOT_REACHED, note="no SH Vc 6000 / 6e4 runs matched to CH mu0 1",
                    **kw)
    if ident:
        return _row("F8", conv, IDENTITY, ours="digit-identical", note="; ".join(parts), **kw)
    # runs exist and are not identical: the phi_c difference at U = 1 (R1.2f)
    a, b = pooled_phic(S, "SH", 6000.0, 1.0, conv), pooled_phic(S, "CH", 1.0, 1.0, conv)
    if a[0] == "found" and b[0] == "found":
        d, s = a[1] - b[1], math.hypot(a[2], b[2])
        return _row("F8", conv, equiv(d, s, M_PHIC), ours=f"{d:+.4f}", err=R.f(s, ".2g"),
                    note="; ".join(parts) + "; " + _eq_text(d, s, M_PHIC), **kw)
    return _row("F8", conv, INCONCLUSIVE, note="; ".join(parts) + "; a phi_c is missing", **kw)


#: Fig. 1's panels not covered by F1-F8
F9_PANELS = (("SH", 6e-6, 0.01), ("SH", 0.06, 0.01), ("SH", 600.0, 0.01),
             ("SH", 6e-4, 1.0), ("SH", 6e4, 1.0))


@_each
def f9(S, conv, ctx):
    """F9: each remaining Fig. 1 panel has a significant xi_Z peak."""
    kw = dict(fig="1", claim="Fig. 1: each panel has a phi_c (SH V_c 6e-6, 0.06, 600 at "
              "U = 0.01; V_c 6e-4, 6e4 at U = 1)", source="122", paper="a phi_c per panel",
              r1="R1.1a")
    found, nopeak, unscanned, pending = [], [], [], []
    for model, v, u in F9_PANELS:
        lab = f"{R.mat(model, v)} U {u:g}"
        st = pooled_phic(S, model, v, u, conv, (SEED3,) if u == 0.01 else ())
        if model == "SH" and v == 0.06 and u == 0.01 and not complete(ctx, SEED3):
            pending.append(f"{lab} ({waiting(ctx, SEED3)}; so far: {st[0]})")
            continue
        if st[0] == "found":
            found.append(f"{lab} {st[1]:.4f}")
        elif st[0] == "no-peak":
            nopeak.append(lab)
        else:
            unscanned.append(lab)
    note = "; ".join(x for x in (
        "peak: " + ", ".join(found) if found else "",
        "no significant peak: " + ", ".join(nopeak) if nopeak else "",
        "unscanned: " + ", ".join(unscanned) if unscanned else "",
        "waiting: " + ", ".join(pending) if pending else "") if x)
    ours = f"{len(found)} of {len(found) + len(nopeak)} scanned panels with a peak"
    if nopeak:
        v = DISAGREES
    elif pending or not found:
        v = NOT_REACHED
    else:
        v = AGREES
    return _row("F9", conv, v, ours=ours, note=note, **kw)


def _monotone(conv, fid, items, kw):
    """F10/F12: steps d_k (rise positive) and the total drop D, margin 0.0105."""
    have = [(lab, st[1], st[2]) for lab, st in items if st[0] == "found"]
    if len(have) < 3:
        return _row(fid, conv, NOT_REACHED, ours=f"{len(have)} with a phi_c",
                    note="needs >= 3 materials with a phi_c; missing: " + ", ".join(
                        lab for lab, st in items if st[0] != "found"), **kw)
    steps = [(b[1] - a[1], math.hypot(a[2], b[2])) for a, b in zip(have, have[1:])]
    D, s = have[0][1] - have[-1][1], math.hypot(have[0][2], have[-1][2])
    if any(d - Z90 * e > M_PHIC for d, e in steps) or D + Z90 * s <= M_PHIC:
        v = DISAGREES
    elif all(d + Z90 * e <= M_PHIC for d, e in steps) and D - Z90 * s > M_PHIC:
        v = AGREES
    else:
        v = INCONCLUSIVE
    return _row(fid, conv, v, ours=" > ".join(f"{x:.4f}" for _, x, _ in have),
                err=f"D = {D:.4f} +- {s:.2g}",
                note=", ".join(lab for lab, _, _ in have) + "; steps (rise +): " + ", ".join(
                    f"{d:+.4f} +- {e:.2g}" for d, e in steps)
                + "; missing: " + (", ".join(lab for lab, st in items if st[0] != "found") or "none"),
                **kw)


@_each
def f10(S, conv, ctx):
    """F10: CH phi_c drops monotonically with mu0 at U = 0.1."""
    items = [(f"mu0 {m:g}", pooled_phic(S, "CH", m, 0.1, conv, (CH1FINE,) if m == 1 else ()))
             for m in (0.001, 0.2, 0.5, 1.0)]
    return _monotone(conv, "F10", items, dict(
        fig="2a", claim='CH phi_c "drops monotonically with the increasing value of mu0"',
        source="141", paper="monotonic drop", r1="R1.2c"))


@_each
def f11(S, conv, ctx):
    """F11: phi_c -> about 0.64 as mu0 -> 0: CH mu0 0.001 at U = 0.1 against [0.635, 0.645];
    the limit 0.55 (mu0 -> infinity) reported, not judged."""
    kw = dict(fig="2a", claim='"phi_c ~ 0.64 while mu0 -> 0"', source="141",
              paper="about 0.64: [0.635, 0.645]", r1="R1.2d")
    st = pooled_phic(S, "CH", 0.001, 0.1, conv)
    lim = "the limit 0.55 (mu0 -> infinity): reported, not judged (no mu0 above 1 is run)"
    if st[0] != "found":
        return _row("F11", conv, DISAGREES if st[0] == "no-peak" else NOT_REACHED,
                    note=f"CH mu0 0.001 U 0.1: {st[1]}; {lim}", **kw)
    return _row("F11", conv, about(st[1], st[2], 0.635, 0.645), ours=_fmt(st[1]),
                err=R.f(st[2], ".2g"), note=f"90 % interval [{st[1] - Z90 * st[2]:.4f}, "
                f"{st[1] + Z90 * st[2]:.4f}]; {lim}", **kw)


def sh_vcs(S, U):
    return sorted({r["Vc"] for r in S.rows if r["model"] == "SH" and math.isclose(r["U"], U)
                   and usable(r)})


def ch_mu0s(S, U):
    return sorted({r["mu0"] for r in S.rows if r["model"] == "CH" and math.isclose(r["U"], U)
                   and usable(r)})


@_each
def f12(S, conv, ctx):
    """F12: SH phi_c monotonic in V_c at U = 1 (as F10, ordered by V_c)."""
    items = [(f"Vc {v:g}", pooled_phic(S, "SH", v, 1.0, conv)) for v in sh_vcs(S, 1.0)]
    items = [it for it in items if it[1][0] != "missing"]
    return _monotone(conv, "F12", items, dict(
        fig="2b", claim='SH phi_c "monotonically dependent on ... V_c"', source="143",
        paper="monotonic drop", r1="R1.2e"))


@_each
def f13(S, conv, ctx):
    """F13: V_c -> 0: SH at the smallest V_c with a phi_c against CH mu0 0.001, U = 1."""
    kw = dict(fig="2b", claim='V_c -> 0: phi_c "close to that corresponding to mu0=0.001 in '
              'the CH model"', source="143", paper="0 (difference)", r1="R1.2g")
    ch = pooled_phic(S, "CH", 0.001, 1.0, conv)
    sh = [(v, st) for v in sh_vcs(S, 1.0) for st in [pooled_phic(S, "SH", v, 1.0, conv)]
          if st[0] == "found"]
    if ch[0] != "found" or not sh:
        return _row("F13", conv, NOT_REACHED, note="needs CH mu0 0.001 and an SH phi_c at U = 1",
                    **kw)
    vc, st = sh[0]
    d, s = st[1] - ch[1], math.hypot(st[2], ch[2])
    return _row("F13", conv, equiv(d, s, M_PHIC), ours=f"{d:+.4f}", err=R.f(s, ".2g"),
                note=f"SH Vc {vc:g} {st[1]:.4f} - CH mu0 0.001 {ch[1]:.4f}; "
                + _eq_text(d, s, M_PHIC), **kw)


@_each
def f14(S, conv, ctx):
    """F14: as R1.3c (the smallest lambda_SH at V_c = 6000's phi_c lies in [1e-3, 1e-1])."""
    r = R.r1_3c(S, conv)[0]
    return _row("F14", conv, r.verdict, ours=r.ours, err=r.err,
                note="R1.3c's statistic (phic.tsv at U = 1)" + (f"; {r.note}" if r.note else ""),
                fig="3", claim='weakening acts "down to the order of 1e-2"; phi_c(lambda) '
                'resembles phi_c(mu0)', source="258, 175", paper="order 1e-2: [1e-3, 1e-1]",
                r1="R1.3c")


def _speed(S, conv, ctx, fid, model, values, kw):
    """F15/F16: per material equiv(0.0105) of phi_c(0.01) - phi_c(1) and phi_c(0.1) -
    phi_c(1)."""
    per, notes, pending = [], [], []
    for v in values:
        lab = R.mat(model, v)
        extra = (SEED3,)
        s01 = pooled_phic(S, model, v, 0.01, conv, extra)
        s1 = pooled_phic(S, model, v, 1.0, conv)
        if s01[0] == "missing" or s1[0] != "found":
            continue
        if (model, v) in (("CH", 0.2), ("SH", 0.06)) and not complete(ctx, SEED3):
            pending.append(lab)
            notes.append(f"{lab}: waits for {waiting(ctx, SEED3)} (so far at U = 0.01: {s01[0]})")
            continue
        if s01[0] == "no-peak":
            per.append(INCONCLUSIVE)
            notes.append(f"{lab}: scanned at U = 0.01 without a phi_c (F9's)")
            continue
        ds = [(0.01, s01[1] - s1[1], math.hypot(s01[2], s1[2]))]
        s10 = pooled_phic(S, model, v, 0.1, conv)
        if s10[0] == "found":
            ds.append((0.1, s10[1] - s1[1], math.hypot(s10[2], s1[2])))
        vs = [equiv(d, s, M_PHIC) for _, d, s in ds]
        mv = DISAGREES if DISAGREES in vs else AGREES if all(x == AGREES for x in vs) \
            else INCONCLUSIVE
        per.append(mv)
        notes.append(f"{lab} {mv}: " + ", ".join(f"U {u:g} - 1: {d:+.4f} +- {s:.2g}"
                                                  for u, d, s in ds))
    if DISAGREES in per:
        v = DISAGREES
    elif pending:
        v = NOT_REACHED
    elif not per:
        v = NOT_REACHED
        notes.append("no material with phi_c scans at U = 0.01 and 1 (two decades)")
    elif all(x == AGREES for x in per):
        v = AGREES
    else:
        v = INCONCLUSIVE
    return _row(fid, conv, v, ours=f"{sum(x == AGREES for x in per)} of {len(per)} materials "
                "independent", note="; ".join(notes), **kw)


@_each
def f15(S, conv, ctx):
    """F15: SH phi_c independent of U over two decades."""
    return _speed(S, conv, ctx, "F15", "SH", sh_vcs(S, 0.01), dict(
        fig="2b", claim='SH phi_c "not sensitive to the change of driving speed U by two '
        'orders of magnitude"', source="143, 39, 268", paper="independent of U (equiv 0.0105)",
        r1="R1.2h"))


@_each
def f16(S, conv, ctx):
    """F16: CH phi_c independent of U over two decades."""
    return _speed(S, conv, ctx, "F16", "CH", ch_mu0s(S, 0.01), dict(
        fig="2a", claim='CH phi_c depends "on mu0 but not on the shear rate"; "independent of '
        'the driving speed"', source="141, 268", paper="independent of U (equiv 0.0105)",
        r1="R1.2i"))


def _case(S, conv, case):
    vc, kn, gn, pv = P.TABLE1[case]
    contact = R._case_contact(kn, gn)
    return pooled_phic(S, "SH", vc, 1.0, conv, contact=contact), pv


@_each
def f17(S, conv, ctx):
    """F17: Table 1: lambda_SH 6e-2 (cases 1, 2) -> 0.583, 6e-4 (cases 3, 4) -> 0.604."""
    kw = dict(fig="3", claim='"lambda_SH = 6e-2 (Case 1 and 2) and lambda_SH = 6e-4 (Case 3 '
              'and 4) are characterized by phi_c = 0.583 and phi_c = 0.604"', source="147",
              paper="0.583 (1, 2), 0.604 (3, 4)", r1="R1.3a")
    vs, notes, unscanned = [], [], []
    for case in (1, 2, 3, 4):
        st, pv = _case(S, conv, case)
        if st[0] == "found":
            d, s = st[1] - pv.value, math.hypot(st[2], pv.se)
            x = equiv(d, s, M_PHIC)
            vs.append(x)
            notes.append(f"case {case} {st[1]:.4f} +- {st[2]:.2g}: {x}")
        elif st[0] == "no-peak":
            vs.append(DISAGREES)
            notes.append(f"case {case}: no significant peak")
        else:
            unscanned.append(f"case {case}")
    if unscanned:
        notes.append("unscanned: " + ", ".join(unscanned))
    v = NOT_REACHED if not vs else DISAGREES if DISAGREES in vs else \
        AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("F17", conv, v, ours=f"{vs.count(AGREES)} of {len(vs)} cases", note="; ".join(notes),
                **kw)


@_each
def f18(S, conv, ctx):
    """F18: the same lambda_SH gives the same phi_c: cases 1-2 and 3-4."""
    kw = dict(fig="3", claim='"the same value of lambda_SH will result in the same value of '
              'phi_c"', source="173", paper="same phi_c (equiv 0.0105)", r1="R1.3b")
    vs, notes = [], []
    for a, b in ((1, 2), (3, 4)):
        (sa, _), (sb, _) = _case(S, conv, a), _case(S, conv, b)
        if sa[0] == "found" and sb[0] == "found":
            d, s = sb[1] - sa[1], math.hypot(sa[2], sb[2])
            vs.append(equiv(d, s, M_PHIC))
            notes.append(f"cases {a}-{b}: {d:+.4f} +- {s:.2g} {vs[-1]}")
        else:
            notes.append(f"cases {a}-{b}: not judged ({sa[0]}, {sb[0]})")
    v = NOT_REACHED if not vs else DISAGREES if DISAGREES in vs else \
        AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("F18", conv, v, ours=f"{vs.count(AGREES)} of {len(vs)} pairs", note="; ".join(notes),
                **kw)


# ---- F19-F25: collapse ---------------------------------------------------------------------------

def _slope(fid, pair):
    p = P.PAIR[pair]

    @_each
    def fn(S, conv, ctx):
        kw = dict(fig=p.fig, claim=f"slope {p.slope.text()}, pair {p.name}", source=p.slope.line,
                  paper=p.slope.text(), r1="R1.4a, R1.4b")
        d = R.design(S, p, conv)
        if d is None or d.key_A is None or not R.speeds_ok(d.speeds_A):
            return _row(fid, conv, NOT_REACHED, note="needs CH runs at phi_A at >= 3 speeds "
                        "over >= 2 decades", **kw)
        pts = seed_points([r for r in rows_of(S, "CH", p.mu0) if round(r["phi"], 4) == d.key_A
                           and r["U"] in R.SPEEDS], conv)
        fit = R.log_fit(pts)
        if fit is None:
            return _row(fid, conv, NOT_REACHED, note="fewer than 3 points", **kw)
        dd, s = fit[0] - p.slope.value, math.hypot(fit[1], p.slope.se)
        us = sorted({q["U"] for q in pts})
        return _row(fid, conv, equiv(dd, s, M_SLOPE), ours=_fmt(fit[0], ".3f"),
                    err=R.f(fit[1], ".2g"), note=f"CH at phi_A {d.phi_A:.4f} (phi_c {d.phic:.4f}, "
                    f"U = 1), U = {R.speeds_text(us)}; " + _eq_text(dd, s, M_SLOPE), **kw)
    fn.__name__ = fid.lower()
    fn.__doc__ = f"{fid}: regime-A slope of pair {pair} (equiv 0.245, s with the paper's +-)."
    return fn


f19, f20, f21, f22 = (_slope(fid, pair) for fid, pair in
                      (("F19", "0.630"), ("F20", "0.585"), ("F21", "0.607"), ("F22", "0.586")))


@_each
def f23(S, conv, ctx):
    """F23: regime B almost independent of gammadot*: per pair equiv(0.2) of CH's slope at
    phi_B against 0."""
    kw = dict(fig="4-5", claim='regime B: "the time-averaged normal stress is almost independent '
              'of the dimensionless shear rate"', source="180, 189",
              paper="slope 0 (equiv 0.2)", r1="R1.4c")
    vs, notes = [], []
    for p in P.PAIRS:
        d = R.design(S, p, conv)
        if d is None or d.key_B is None:
            vs.append(NOT_REACHED)
            notes.append(f"{p.name}: no phi_B")
            continue
        pts = seed_points([r for r in rows_of(S, "CH", p.mu0) if round(r["phi"], 4) == d.key_B
                           and r["U"] in R.SPEEDS], conv)
        us = sorted({q["U"] for q in pts})
        fit = R.log_fit(pts)
        if fit is None or not R.speeds_ok(us):
            vs.append(NOT_REACHED)
            notes.append(f"{p.name}: needs >= 3 speeds over 2 decades at phi_B")
            continue
        vs.append(equiv(fit[0], fit[1], 0.2))
        notes.append(f"{p.name} phi_B {d.phi_B:.4f}: {fit[0]:+.3f} +- {fit[1]:.2g} {vs[-1]}")
    v = DISAGREES if DISAGREES in vs else NOT_REACHED if NOT_REACHED in vs else \
        AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("F23", conv, v, ours=f"{vs.count(AGREES)} of {len(vs)} pairs flat",
                note="; ".join(notes), **kw)


def _fit_cov(x, y, e):
    """Weighted least squares ``y = a + b x`` with weights 1/e^2: ``(coef, cov)``, the
    covariance scaled by chi^2/dof when that exceeds 1 (R1.0); None with < 3 points."""
    x, y, e = (np.asarray(v, float) for v in (x, y, e))
    if len(x) < 3 or np.ptp(x) == 0:
        return None
    w = 1 / e ** 2
    A = np.vstack([np.ones_like(x), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    c = cov @ (A.T @ (w * y))
    chi2 = float(np.sum(w * (y - A @ c) ** 2)) / (len(x) - 2)
    return c, cov * max(chi2, 1.0)


def collapse_d(S, p, conv):
    """F24/F25: per regime (A below, B above each model's own phi_c at U = 1), d = mean over
    SH points of log10(SH / CH's fit at that rescaled rate) and its s (points and fit)."""
    pcs = {}
    for model, v in (("CH", p.mu0), ("SH", p.vc)):
        st = pooled_phic(S, model, v, 1.0, conv)
        if st[0] != "found":
            return None, f"no phi_c of {R.mat(model, v)} at U = 1"
        pcs[model] = st[1]
    pts = {}
    for model, v in (("CH", p.mu0), ("SH", p.vc)):
        sp = [q for q in seed_points([r for r in rows_of(S, model, v) if r["U"] in R.SPEEDS],
                                     conv) if abs(q["phi"] - pcs[model]) > 1e-9
              and q["sigma_star"] > 0 and q["sigma_se"] > 0]
        Sx, Gx = rescale([q["sigma_star"] for q in sp], [q["gdot_star"] for q in sp],
                         [q["phi"] for q in sp], pcs[model])
        pts[model] = [dict(q, S=s, G=g, reg="A" if q["phi"] < pcs[model] else "B",
                           e=q["sigma_se"] / q["sigma_star"] / math.log(10))
                      for q, s, g in zip(sp, Sx, Gx)]
    out = {}
    for reg in ("A", "B"):
        ch = [q for q in pts["CH"] if q["reg"] == reg]
        sh = [q for q in pts["SH"] if q["reg"] == reg]
        fit = _fit_cov([math.log10(q["G"]) for q in ch], [math.log10(q["S"]) for q in ch],
                       [q["e"] for q in ch])
        if fit is None or not sh:
            out[reg] = None
            continue
        c, cov = fit
        xs = np.array([math.log10(q["G"]) for q in sh])
        res = np.array([math.log10(q["S"]) for q in sh]) - (c[0] + c[1] * xs)
        g = np.array([1.0, xs.mean()])
        s = math.sqrt(sum(q["e"] ** 2 for q in sh) / len(sh) ** 2 + float(g @ cov @ g))
        out[reg] = (float(res.mean()), s, len(sh), len(ch))
    return out, f"phi_c CH {pcs['CH']:.4f}, SH {pcs['SH']:.4f}"


def _dtxt(res):
    return ", ".join(f"{k}: " + (f"{v[0]:+.3f} +- {v[1]:.2g} ({v[2]} SH, {v[3]} CH points)"
                                 if v else "-") for k, v in res.items())


@_each
def f24(S, conv, ctx):
    """F24: Fig. 4: the 0.630 pair collapses into two regimes, SH indistinguishable from CH:
    both regimes pass equiv(0.1 decade)."""
    kw = dict(fig="4a", claim='"these data points are all collapsed into the two regimes after '
              'the rescaling by the distance to the shared value of phi_c"; SH "indistinguishable"'
              ' from CH', source="202", paper="equiv 0.1 decade in A and B", r1="R1.4d")
    res, txt = collapse_d(S, P.PAIR["0.630"], conv)
    if res is None or any(v is None for v in res.values()):
        return _row("F24", conv, NOT_REACHED, note=txt + ("; " + _dtxt(res) if res else ""), **kw)
    vs = [equiv(v[0], v[1], M_DEC) for v in res.values()]
    v = AGREES if all(x == AGREES for x in vs) else DISAGREES if DISAGREES in vs else INCONCLUSIVE
    return _row("F24", conv, v, ours=", ".join(f"{k} {r[0]:+.3f}" for k, r in res.items()),
                err=", ".join(f"{r[1]:.2g}" for r in res.values()),
                note=f"{txt}; {_dtxt(res)}", **kw)


@_each
def f25(S, conv, ctx):
    """F25: Fig. 5: SH deviates from CH in regime B for the 0.607 and 0.586 pairs (differs
    test, 0.1 decade); A reported."""
    kw = dict(fig="5", claim='SH "exhibit a clear deviation from those of the CH model, even '
              'with the similar values of phi_c and the same distance to these phi_c"',
              source="202", paper="differs by > 0.1 decade (regime B)", r1="R1.4e")
    vs, notes = [], []
    for name in ("0.607", "0.586"):
        res, txt = collapse_d(S, P.PAIR[name], conv)
        if res is None or res.get("B") is None:
            vs.append(NOT_REACHED)
            notes.append(f"{name}: {txt}")
            continue
        vs.append(differs(res["B"][0], res["B"][1], M_DEC))
        notes.append(f"{name} {vs[-1]}: {txt}; {_dtxt(res)}")
    v = DISAGREES if DISAGREES in vs else NOT_REACHED if NOT_REACHED in vs else \
        AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("F25", conv, v, ours=f"{vs.count(AGREES)} of {len(vs)} pairs deviate",
                note="; ".join(notes), **kw)


# ---- F26-F29: mu_eff(I) ----------------------------------------------------------------------------

def window(S, name, conv):
    """The pair's runs in its figure's window, the phi window placed from this convention's
    CH phi_c at U = 1 (R2.0: the window's offsets from the paper's pair value), the
    gammadot window as printed. Returns ``(rows, text)``."""
    p = P.PAIR[name]
    w = P.WINDOW_0630 if name == "0.630" else P.WINDOW_0607
    st = pooled_phic(S, "CH", p.mu0, 1.0, conv)
    if st[0] != "found":
        return None, f"no phi_c of CH mu0 {p.mu0:g} at U = 1"
    lo, hi = st[1] + w["phi"][0] - p.phic.value, st[1] + w["phi"][1] - p.phic.value
    glo, ghi = w["gdot"]
    rows = [r for r in rows_of(S, "CH", p.mu0) + rows_of(S, "SH", p.vc)
            if lo <= phi_of(r, conv) <= hi and glo <= gammadot_of(r, conv) <= ghi
            and math.isfinite(r["I"]) and r["I"] > 0]
    return dedupe(rows), f"{lo:.4f} <= phi <= {hi:.4f} (phi_c {st[1]:.4f} {conv}), " \
                         f"gammadot {glo:g}-{ghi:g}"


def bin_verdicts(bins):
    """Each bin ``same`` (equiv 10 % of mean mu_CH), ``split`` (differs) or ``between``."""
    out = []
    for b in bins:
        v = equiv(b["d"], b["se"], M_MU * b["mu_CH"])
        out.append(dict(b, state={AGREES: "same", DISAGREES: "split"}.get(v, "between")))
    return out


def _btxt(bins):
    return "; ".join(f"I~{b['centre']:.2g}: {b['mu_SH']:.3f} vs {b['mu_CH']:.3f} {b['state']}"
                     for b in bins)


def _same_curve(fid, conv, bins, nmin, kw, wtxt, nrows):
    if any(b["state"] == "split" for b in bins):
        v = DISAGREES
    elif len(bins) < nmin:
        return _row(fid, conv, NOT_REACHED, ours=f"{len(bins)} bins",
                    note=f"{nrows} runs in {wtxt}; needs >= {nmin} bins with both models; "
                    + _btxt(bins), **kw)
    elif all(b["state"] == "same" for b in bins):
        v = AGREES
    else:
        v = INCONCLUSIVE
    n = {s: sum(b["state"] == s for b in bins) for s in ("same", "split", "between")}
    return _row(fid, conv, v, ours=f"{n['same']} same, {n['split']} split, {n['between']} "
                f"between of {len(bins)} bins", note=f"{nrows} runs in {wtxt}; " + _btxt(bins), **kw)


@_each
def f26(S, conv, ctx):
    """F26: Fig. 6: both models on the same curve (every bin proven same, >= 3 bins)."""
    kw = dict(fig="6", claim='"Data from both models collapse on the same curve"',
              source="208, 214", paper="same curve (equiv 10 % per bin)", r1="R1.6a")
    rows, wtxt = window(S, "0.630", conv)
    if rows is None:
        return _row("F26", conv, NOT_REACHED, note=wtxt, **kw)
    return _same_curve("F26", conv, bin_verdicts(R.mu_bins(rows)), 3, kw, wtxt, len(rows))


@_each
def f27(S, conv, ctx):
    """F27: the stable stress ratio 0.125 in 1e-6 <= I <= 1e-4 (pair 0.630, both models)."""
    kw = dict(fig="6", claim='"a stable stress ratio (0.125) in the low inertial number limit"',
              source="208", paper="0.125 (equiv 0.0125)", r1="R1.6b")
    p = P.PAIR["0.630"]
    allr = [r for r in rows_of(S, "CH", p.mu0) + rows_of(S, "SH", p.vc)
            if math.isfinite(r["I"]) and r["I"] > 0]
    rows, wtxt = window(S, "0.630", conv)
    rows = rows or []
    low = [r for r in rows if 1e-6 <= r["I"] <= 1e-4]
    if not low:
        imin = min((r["I"] for r in rows), default=math.nan)
        iall = min((r["I"] for r in allr), default=math.nan)
        return _row("F27", conv, NOT_REACHED, note=f"no run with 1e-6 <= I <= 1e-4 in {wtxt}; "
                    f"lowest I there {imin:.3g} (any phi: {iall:.3g})", **kw)
    y = np.array([r["mu_eff"] for r in low])
    e = np.array([r["mu_eff_se"] for r in low])
    wt = 1 / e ** 2
    mean = float(np.sum(wt * y) / np.sum(wt))
    chi2 = float(np.sum(wt * (y - mean) ** 2)) / max(len(y) - 1, 1)
    se = float(math.sqrt(max(chi2, 1.0) / np.sum(wt)))
    fit = R.wls([math.log10(r["I"]) for r in low], y, e)
    if fit is None or abs(fit[0]) > Z90 * fit[1]:
        return _row("F27", conv, INCONCLUSIVE, ours=_fmt(mean), err=R.f(se, ".2g"),
                    note=f"{len(low)} runs; trend " + (f"{fit[0]:.3f} +- {fit[1]:.2g} not flat"
                                                       if fit else "not fitted (< 3 runs)"), **kw)
    d = mean - 0.125
    return _row("F27", conv, equiv(d, se, 0.0125), ours=_fmt(mean), err=R.f(se, ".2g"),
                note=f"{len(low)} runs; trend {fit[0]:.3f} +- {fit[1]:.2g}; "
                + _eq_text(d, se, 0.0125), **kw)


@_each
def f28(S, conv, ctx):
    """F28: both models on the same curve for I > 2e-2 (pair 0.607, >= 2 bins)."""
    kw = dict(fig="7a", claim='"both models follow the same curve for I > 2e-2"', source="230",
              paper="same curve above 2e-2", r1="R1.7a")
    rows, wtxt = window(S, "0.607", conv)
    if rows is None:
        return _row("F28", conv, NOT_REACHED, note=wtxt, **kw)
    bins = [b for b in bin_verdicts(R.mu_bins(rows)) if b["centre"] > P.I_SPLIT.value]
    return _same_curve("F28", conv, bins, 2, kw, wtxt, len(rows))


@_each
def f29(S, conv, ctx):
    """F29: below I = 2e-2 SH no longer overlaps CH (pair 0.607)."""
    kw = dict(fig="7a", claim='"for inertial numbers I < 2e-2, the data from the SH model no '
              'longer overlap with those from the CH model"', source="210",
              paper="a split below 2e-2, none above 2e-2 x 10^0.25", r1="R1.7b")
    rows, wtxt = window(S, "0.607", conv)
    if rows is None:
        return _row("F29", conv, NOT_REACHED, note=wtxt, **kw)
    bins = bin_verdicts(R.mu_bins(rows))
    below = [b for b in bins if b["centre"] < P.I_SPLIT.value]
    above = [b for b in bins if b["centre"] > P.I_SPLIT.value * 10 ** 0.25]
    if not below:
        return _row("F29", conv, NOT_REACHED, note=f"no bin below 2e-2 in {wtxt}", **kw)
    if any(b["state"] == "split" for b in above) or all(b["state"] == "same" for b in below):
        v = DISAGREES
    elif any(b["state"] == "split" for b in below):
        v = AGREES
    else:
        v = INCONCLUSIVE
    return _row("F29", conv, v, ours=f"{sum(b['state'] == 'split' for b in below)} of "
                f"{len(below)} bins below 2e-2 split", note=f"{len(rows)} runs; " + _btxt(bins),
                **kw)


# ---- F30-F38: time series and quaking --------------------------------------------------------------

def q2():
    """The calibrated constants of the detector Q2, or None (R2.Q)."""
    return getattr(qk, "Q2", None)


def quakes_q2(S, r):
    """Q2's two-of-three verdict of a run (None: a series is missing or no Q2)."""
    c = q2()
    run = S.series.get(r["run"])
    if c is None or run is None:
        return None
    return qk.vote(run, **c)


#: F30-F31: Fig. 7's point at U = 0.01, phi 0.61 centre, seeds 3-5
FIG7_PHI, FIG7_SEEDS = 0.61, (3, 4, 5)


def fig7_point(S, model, v):
    return {int(r["seed"]): r for r in rows_of(S, model, v, 0.01)
            if math.isclose(r["phi"], FIG7_PHI, abs_tol=1e-6) and int(r["seed"]) in FIG7_SEEDS}


def _point(fid, S, conv, ctx, model, v, want, I_paper, kw):
    if q2() is None:
        return _row(fid, conv, NOT_REACHED, note=Q2_MISSING, **kw)
    runs = fig7_point(S, model, v)
    miss = [s for s in FIG7_SEEDS if s not in runs]
    if miss:
        return _row(fid, conv, NOT_REACHED, note=f"seeds {miss} missing at phi 0.61 centre, "
                    f"U = 0.01 ({waiting(ctx, SEED3)}; {waiting(ctx, FIG7)})", **kw)
    off = [s for s, r in runs.items() if abs(math.log10(r["I"] / I_paper)) > 0.5]
    if off:
        return _row(fid, conv, NOT_REACHED, note=f"off-point: seeds {off} have I "
                    + ", ".join(f"{runs[s]['I']:.3g}" for s in off) + f" (paper {I_paper:g})", **kw)
    vs, txt = [], []
    for s, r in sorted(runs.items()):
        q = quakes_q2(S, r)
        if q is None:
            vs.append(INCONCLUSIVE)
            txt.append(f"seed {s}: no three series")
            continue
        vs.append(AGREES if bool(q) == want else DISAGREES)
        txt.append(f"seed {s}: {'quaking' if q else 'not quaking'}")
    return _row(fid, conv, combine_runs(vs), ours=", ".join(txt), note="Q2 two of three", **kw)


@_each
def f30(S, conv, ctx):
    """F30: alpha (SH V_c 0.06, U = 0.01, phi 0.61 centre, seeds 3-5) quakes (Q2)."""
    return _point("F30", S, conv, ctx, "SH", 0.06, True, P.I_ALPHA_SH.value, dict(
        fig="7b", claim='alpha: "quasi-periodic growths and sudden drops of stresses, to which we '
        'refer as quaking"', source="233, 224", paper="quaking at I = 3.05e-5", r1="R1.7c, R1.7d"))


@_each
def f31(S, conv, ctx):
    """F31: beta (CH mu0 0.2 as the plugin at vc inf, as F30) does not quake (Q2)."""
    return _point("F31", S, conv, ctx, "CH", 0.2, False, P.I_BETA_CH.value, dict(
        fig="7c", claim='beta: "relatively smooth curves and occasional small drops"',
        source="233, 226", paper="not quaking at I = 1.35e-5", r1="R1.7c, R1.7e"))


@_each
def f32(S, conv, ctx):
    """F32: CH's stress almost five times SH's at the same packing: the mean over seeds of
    log10(sigma_zz CH / SH) against [log10 4.5, log10 5.5]."""
    kw = dict(fig="7b-c", claim='"the typical magnitude of stresses in Fig. 7c is almost five '
              'times that of Fig. 7b, even if their volume fractions are exactly the same"',
              source="235", paper="almost five: [4.5, 5.5]", r1="R1.7f")
    ch, sh = fig7_point(S, "CH", 0.2), fig7_point(S, "SH", 0.06)
    seeds = sorted(set(ch) & set(sh))
    got = seed_log_mean([ch[s]["szz"] / sh[s]["szz"] for s in seeds],
                        [math.hypot(ch[s]["szz_se"] / ch[s]["szz"], sh[s]["szz_se"] / sh[s]["szz"])
                         / math.log(10) for s in seeds])
    if got is None:
        return _row("F32", conv, NOT_REACHED, note=f"{len(seeds)} of seeds 3-5 with both models at "
                    f"phi 0.61 centre, U = 0.01 ({waiting(ctx, SEED3)}; {waiting(ctx, FIG7)})",
                    **kw)
    m, s = got
    off = [x for x in seeds if abs(math.log10(sh[x]["I"] / P.I_ALPHA_SH.value)) > 0.5 or
           abs(math.log10(ch[x]["I"] / P.I_BETA_CH.value)) > 0.5]
    return _row("F32", conv, about(m, s, math.log10(4.5), math.log10(5.5)), ours=f"{10 ** m:.3f}",
                err=f"{s:.2g} decade", note=f"log10 ratio {m:+.4f} +- {s:.2g} over seeds {seeds}"
                + (f"; off-point seeds {off}" if off else ""), **kw)


def _q2_finding(fid, fig, claim, source, paper, r1):
    @_each
    def fn(S, conv, ctx):
        kw = dict(fig=fig, claim=claim, source=source, paper=paper, r1=r1)
        if q2() is None:
            return _row(fid, conv, NOT_REACHED, note=Q2_MISSING, **kw)
        return QUAKE_RULES[fid](S, conv, ctx, kw)
    fn.__name__ = fid.lower()
    fn.__doc__ = f"{fid}: {claim} ({source}); reads Q2, not-reached without it."
    return fn


def _sh_q2(S, U):
    """SH runs at U with a Q2 verdict (all three series)."""
    out = []
    for r in S.rows:
        if r["model"] == "SH" and math.isclose(r["U"], U) and usable(r):
            q = quakes_q2(S, r)
            if q is not None:
                out.append((r, bool(q)))
    return out


def _f33(S, conv, ctx, kw):
    nq, below, left = 0, [], 0
    for u in (0.01, 1.0, 100.0):
        for r, q in _sh_q2(S, u):
            pc = _pc(pooled_phic(S, "SH", r["Vc"], 1.0 if u == 100 else u, conv))
            if pc is None:
                left += 1
                continue
            if q:
                nq += 1
                if phi_of(r, conv) < pc[0] - Z90 * pc[1]:
                    below.append(r["run"])
    v = DISAGREES if below else AGREES if nq else INCONCLUSIVE
    return _row("F33", conv, v, ours=f"{len(below)} of {nq} quaking runs below phi_c",
                note=f"{left} runs without a phi_c left out" + (f"; below: {below[:4]}" if below
                                                                else ""), **kw)


def _f36(S, conv, ctx, kw):
    rs = _sh_q2(S, 100.0)
    k, n = sum(q for _, q in rs), len(rs)
    v = AGREES if k == 0 and n >= 10 else DISAGREES if k >= 3 else INCONCLUSIVE
    return _row("F36", conv, v, ours=f"{k} of {n} quake", **kw)


def clopper_pearson(k, n, conf=0.95):
    """One-sided ``(lower, upper)`` bounds of k/n at ``conf``."""
    from scipy.stats import beta
    lo = 0.0 if k == 0 else float(beta.ppf(1 - conf, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(conf, k + 1, n - k))
    return lo, hi


def _f38(S, conv, ctx, kw):
    k = n = 0
    for r in S.rows:
        if r["model"] != "CH" or r["U"] > 1 or not usable(r) or r["I"] > 1e-3:
            continue
        pc = _pc(pooled_phic(S, "CH", r["mu0"], r["U"], conv))
        q = quakes_q2(S, r)
        if pc is None or q is None or phi_of(r, conv) <= pc[0]:
            continue
        n += 1
        k += bool(q)
    if not n:
        return _row("F38", conv, NOT_REACHED, note="no CH run with three series above phi_c at "
                    "U <= 1, I <= 1e-3", **kw)
    lo, hi = clopper_pearson(k, n)
    v = AGREES if hi <= 0.2 else DISAGREES if lo > 0.2 else INCONCLUSIVE
    return _row("F38", conv, v, ours=f"{k} of {n} quake", err=f"95 % bounds [{lo:.3f}, {hi:.3f}]",
                **kw)


def _f34(S, conv, ctx, kw):
    """As R1.8b per U (0.01 and 1) on Q2's verdicts; agrees when both speeds agree."""
    r1 = [r for r in R.r1_8b(_with_q2(S), conv) if r.role == "primary"]
    vs = [r.verdict for r in r1]
    v = DISAGREES if DISAGREES in vs else NOT_REACHED if NOT_REACHED in vs or not vs else \
        AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("F34", conv, v, ours="; ".join(f"U {r.U}: {r.ours} ({r.verdict})" for r in r1),
                note="Q2 verdicts in R1.8a.1's bins; " + "; ".join(r.note for r in r1), **kw)


def _f35(S, conv, ctx, kw):
    """R1.8c's cell fractions on Q2's verdicts, the differs test with m = 0 at 1.645 se."""
    T = _with_q2(S)
    per = {}
    for u in (0.01, 1.0):
        allr = R.sh_quake_rows(T, u)
        per[u] = (allr, [r for r in allr for pc in [R._vc_phic(T, r["Vc"], u, conv)]
                         if pc is not None and phi_of(r, conv) > pc[0]])
    common = sorted({r["Vc"] for r in per[0.01][1]} & {r["Vc"] for r in per[1.0][1]})
    if len(common) < 3:
        return _row("F35", conv, NOT_REACHED, ours=f"{len(common)} common Vc",
                    note="needs >= 3 Vc above phi_c at both U = 0.01 and 1", **kw)
    fr = {}
    for u, (allr, rs) in per.items():
        rs = [r for r in rs if r["Vc"] in common]
        bmap = {id(r): b for r, b in zip(allr, R.phi_bins(allr, conv))}
        c = R.cells(rs, conv, [bmap[id(r)] for r in rs])
        fq = sum(c.values()) / len(c)
        fr[u] = (fq, math.sqrt(fq * (1 - fq) / len(c)), len(c))
    d, se = fr[0.01][0] - fr[1.0][0], math.hypot(fr[0.01][1], fr[1.0][1])
    v = AGREES if d > Z90 * se else DISAGREES if -d > Z90 * se else INCONCLUSIVE
    return _row("F35", conv, v, ours=f"f(0.01) = {fr[0.01][0]:.2f} of {fr[0.01][2]}, f(1) = "
                f"{fr[1.0][0]:.2f} of {fr[1.0][2]}", err=R.f(se, ".2g"),
                note=f"Vc {', '.join(f'{x:g}' for x in common)}; Q2 verdicts", **kw)


def _with_q2(S):
    """A copy of the study whose runs carry Q2's verdicts (runs without three series, none)."""
    from .data import Quake, Study
    rows = []
    for r in S.rows:
        if not usable(r):
            continue
        r = {k: v for k, v in r.items() if k != "quake"}
        q = quakes_q2(S, r)
        if q is not None:
            r["quake"] = Quake(bool(q), "szz, Z, eel", "Q2", 0)
        rows.append(r)
    return Study(S.scene, rows, S.phic, S.series, S.campaigns, S.designed)


QUAKE_RULES = {"F33": _f33, "F34": _f34, "F35": _f35, "F36": _f36,
               "F38": _f38}

f33 = _q2_finding("F33", "8", 'phi > phi_c "is a necessary condition for the quaking to occur"',
                  "271, 253", "no quaking below phi_c", "R1.8a")
f34 = _q2_finding("F34", "8", '"quaking occurs only in the intermediate range of slipperiness"',
                  "269", "intermediate only", "R1.8b")
f35 = _q2_finding("F35", "8", '"a progressive narrowing of the quaking regime as the driving '
                  'speed increases"', "39, 253", "f(0.01) > f(1)", "R1.8c")
f36 = _q2_finding("F36", "8c", '"the disappearance of quaking at an extremely high shear rate"',
                  "39, 253", "none of >= 10 runs quakes", "R1.8d")
f38 = _q2_finding("F38", "7-8", '"quaking is a distinct feature of the SH model"; CH "relatively '
                  'smooth"', "269, 233", "CH quaking fraction <= 0.2 (95 % bound)", "R1.8f")


@_each
def f37(S, conv, ctx):
    """F37: collisional everywhere at U = 100: as R1.8e."""
    r = R.r1_8e(S, conv)[0]
    return _row("F37", conv, r.verdict, ours=r.ours, note="R1.8e's statistic" +
                (f"; {r.note}" if r.note else ""), fig="8c",
                claim='"The entire parameter space eventually becomes collisional everywhere"',
                source="253", paper="I > 2e-2 everywhere at U = 100", r1="R1.8e")


# ---- D1-D3: diagnostics ----------------------------------------------------------------------------

def _sig(st):
    if st[0] == "found":
        c = st[3]
        return f"phi_c {st[1]:.4f} +- {st[2]:.2g}, significance {c.phic.significance:.3g}"
    if st[0] == "no-peak":
        return f"no significant peak ({st[1]})"
    return st[1]


@_each
def d1(S, conv, ctx):
    """D1: CH mu0 1 at U = 0.1 with the fine grid pooled: did the candidate move, and its
    significance (reported)."""
    kw = dict(fig="2a", claim="CH mu0 1 at U = 0.1: a phi_c once the jump is resolved?",
              source="143", paper="0.585", role="diagnostic", r1="R1.2a, R1.2b (F4)")
    if not complete(ctx, CH1FINE):
        return _row("D1", conv, NOT_REACHED, note=f"needs {waiting(ctx, CH1FINE)}", **kw)
    a = pooled_phic(S, "CH", 1.0, 0.1, conv)
    b = pooled_phic(S, "CH", 1.0, 0.1, conv, (CH1FINE,))
    return _row("D1", conv, REPORTED, ours=_sig(b), note=f"without the fine grid: {_sig(a)}", **kw)


@_each
def d2(S, conv, ctx):
    """D2: the 0.607 pair at U = 0.01 with 2 and with 3 seeds (reported)."""
    kw = dict(fig="1-2", claim="the 0.607 pair's missing peak at U = 0.01: two seeds?",
              source="199", paper="0.607", role="diagnostic", r1="R1.1a, R1.2h-i (F9, F15, F16)")
    if not complete(ctx, SEED3):
        return _row("D2", conv, NOT_REACHED, note=f"needs {waiting(ctx, SEED3)}", **kw)
    parts = []
    for model, v in (("CH", 0.2), ("SH", 0.06)):
        a = pooled_phic(S, model, v, 0.01, conv)
        b = pooled_phic(S, model, v, 0.01, conv, (SEED3,))
        parts.append(f"{R.mat(model, v)}: 2 seeds {_sig(a)}; 3 seeds {_sig(b)}")
    return _row("D2", conv, REPORTED, ours="see note", note="; ".join(parts), **kw)


@_each
def d3(S, conv, ctx):
    """D3: phi_c(N) - phi_c(500) of the 0.607 pair at U = 0.1 (equiv 0.0105)."""
    kw = dict(fig="2", claim="finite size: does the 0.607 pair's phi_c at U = 0.1 depend on N?",
              source="199", paper="independent of N (equiv 0.0105)", role="diagnostic",
              r1="R1.2b (F2, F6)")
    miss = [waiting(ctx, c) for c in (MID, PAPER_U01) if not complete(ctx, c)]
    if miss or ctx.mid is None or ctx.paper is None:
        return _row("D3", conv, NOT_REACHED, note="needs " + "; ".join(miss or ["the mid and paper studies"]),
                    **kw)
    vs, parts = [], []
    for model, v in (("CH", 0.2), ("SH", 0.06)):
        base = pooled_phic(S, model, v, 0.1, conv)
        for T in (ctx.mid, ctx.paper):
            st = pooled_phic(T, model, v, 0.1, conv)
            if base[0] != "found" or st[0] != "found":
                vs.append(INCONCLUSIVE)
                parts.append(f"{R.mat(model, v)} N {T.N}: {st[0]} (N 500: {base[0]})")
                continue
            d, s = st[1] - base[1], math.hypot(st[2], base[2])
            vs.append(equiv(d, s, M_PHIC))
            pv = equiv(st[1] - 0.607, math.hypot(st[2], 0.003), M_PHIC)
            parts.append(f"{R.mat(model, v)} N {T.N}: {st[1]:.4f}, d {d:+.4f} +- {s:.2g} "
                         f"{vs[-1]}; against 0.607: {pv}")
    v = DISAGREES if DISAGREES in vs else AGREES if all(x == AGREES for x in vs) else INCONCLUSIVE
    return _row("D3", conv, v, ours=f"{vs.count(AGREES)} of {len(vs)} size-independent",
                note="; ".join(parts), **kw)


FINDINGS = (f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15, f16, f17, f18,
            f19, f20, f21, f22, f23, f24, f25, f26, f27, f28, f29, f30, f31, f32, f33, f34,
            f35, f36, f37, f38, d1, d2, d3)


def without_held_out(S):
    """The study without calibration runs (seeds >= 21, campaigns quake-calib-*), so that
    the R1 helpers R2 reuses (design, identity, R1.3c, R1.8e) never read them either."""
    if S is None or all(usable(r) for r in S.rows):
        return S
    from .data import Study
    return Study(S.scene, [r for r in S.rows if usable(r)], S.phic, S.series, S.campaigns,
                 S.designed)


def judge(S, ctx=None):
    """Every finding and diagnostic, both conventions, in the order of rules.md."""
    ctx = ctx or Ctx()
    ctx.mid, ctx.paper = without_held_out(ctx.mid), without_held_out(ctx.paper)
    S = without_held_out(S)
    return [row for fn in FINDINGS for row in fn(S, ctx)]


def write(rows, path):
    with open(path, "w") as fh:
        fh.write("# " + "\t".join(COLUMNS) + "\n")
        for r in rows:
            fh.write("\t".join(r.cells()) + "\n")


def summary(rows):
    """Counts of findings per verdict and convention (primary and diagnostic apart), and of
    findings whose verdict is the same in both conventions."""
    lines = []
    for role in ("primary", "diagnostic"):
        rs = [r for r in rows if r.role == role]
        for conv in CONVENTIONS:
            c = {v: 0 for v in VERDICTS}
            for r in rs:
                if r.convention == conv:
                    c[r.verdict] += 1
            lines.append(f"{role} {conv}: " + ", ".join(f"{n} {v}" for v, n in c.items() if n))
        by = defaultdict(dict)
        for r in rs:
            by[r.finding][r.convention] = r.verdict
        same = [f for f, d in by.items() if len(set(d.values())) == 1]
        both = defaultdict(int)
        for fid in same:
            both[by[fid]["inner"]] += 1
        lines.append(f"{role} same verdict in both conventions: {len(same)} of {len(by)} ("
                     + ", ".join(f"{n} {v}" for v, n in sorted(both.items())) + ")")
    return lines


# ---- the finding column of claims.tsv ---------------------------------------------------------------

#: R1 rule -> finding; rules whose rows split by material or pair are resolved in
#: :func:`finding_of`
R1_FINDING = {"R1.2c": "F10", "R1.2d": "F11", "R1.2e": "F12", "R1.2f": "F8", "R1.2g": "F13",
              "R1.2h": "F15", "R1.2i": "F16", "R1.3a": "F17", "R1.3b": "F18", "R1.3c": "F14",
              "R1.4c": "F23", "R1.4e": "F25", "R1.6a": "F26", "R1.6b": "F27", "R1.7a": "F28",
              "R1.7b": "F29", "R1.7c": "F30", "R1.7d": "F30", "R1.7e": "F31", "R1.7f": "F32",
              "R1.8a": "F33", "R1.8b": "F34", "R1.8c": "F35", "R1.8d": "F36", "R1.8e": "F37",
              "R1.8f": "F38"}
#: a material (claims.tsv's models column) -> its phi_c finding
MATERIAL_FINDING = {"CH mu0 0.001": "F1", "CH mu0 0.2": "F2", "CH mu0 0.5": "F3",
                    "CH mu0 1": "F4", "SH Vc 6e-05": "F5", "SH Vc 0.06": "F6", "SH Vc 0.6": "F7",
                    "SH Vc 6000": "F8", "SH Vc 6e+04": "F8", "SH Vc 60000": "F8"}
PAIR_SLOPE = {"0.630": "F19", "0.585": "F20", "0.607": "F21", "0.586": "F22"}


def finding_of(row):
    """The R2 finding an R1 row of claims.tsv restates, or '-'."""
    rule = row.rule
    if row.N != 500:
        # the findings are judged on the quick scene; N = 2000 is D3's (at U = 0.1)
        return "-"
    if rule in ("R1.1a", "R1.2a", "R1.2b"):
        fid = MATERIAL_FINDING.get(row.models, "F9" if rule == "R1.1a" else "-")
        model = row.models.split()[0]
        # a phi_c value is judged at its primary speed (R2.0 Speeds); the other speeds are
        # the speed-independence findings', Fig. 1's other panels F9's
        primary = {"CH": "0.1", "SH": "1"}.get(model)
        if rule == "R1.1a" and fid == "F8":
            return "F9"     # Fig. 1's V_c 6e4 panel
        if fid in ("-", "F8") or row.U == primary:
            return fid
        if rule == "R1.1a":
            return "F9"
        return "F16" if model == "CH" else "F15"
    if rule in ("R1.4a", "R1.4b"):
        return next((fid for name, fid in PAIR_SLOPE.items() if f"pair {name}" in row.claim), "-")
    if rule == "R1.4d":
        return "F8" if "0.585" in row.claim else "F24"
    return R1_FINDING.get(rule, "-")
