"""The verdict engine: one function per rule id of ``study/rules.md`` (rule set R1).

Each ``r1_*`` function takes a :class:`stribeck_study.data.Study` (one scene) and a
volume-fraction convention and returns the :class:`Row` s of ``study/tables/claims.tsv`` it
judges. The rules are implemented as written there; the docstring of each function quotes
what it implements. Verdicts: ``agrees``, ``disagrees``, ``identity`` (holds by
construction, counted apart), ``inconclusive``, ``not-reached`` (the rows the rule needs do
not exist yet; the row says which are missing).
"""

import math
import os
from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from stribeck_analysis.collapse import rescale

from . import paper as P
from .data import (GAMMAN_DEFAULT, KN_DEFAULT, dedupe, definition, gammadot_of, identity_key,
                   phi_of, seed_points)

AGREES, DISAGREES, IDENTITY, INCONCLUSIVE, NOT_REACHED = (
    "agrees", "disagrees", "identity", "inconclusive", "not-reached")
VERDICTS = (AGREES, DISAGREES, IDENTITY, INCONCLUSIVE, NOT_REACHED)
Z_MAX = 2.0
SPEEDS = (0.01, 0.1, 1.0, 10.0, 100.0)
LOW_SPEEDS = (0.01, 0.1, 1.0)
EQUIV_TOL_DEC = 0.1      # R1.4d-e: a tenth of a decade
BIN_DEC = 0.5            # R1.6a: half-decade bins of I

COLUMNS = ("rule", "fig", "claim", "source", "paper", "ours", "err", "verdict", "models",
           "phi", "U", "N", "convention", "role", "old_verdict", "note")


@dataclass
class Row:
    """One row of ``claims.tsv``."""

    rule: str
    fig: str
    claim: str
    source: str
    paper: str
    ours: str
    err: str
    verdict: str
    models: str
    phi: str
    U: str
    N: int = 500
    convention: str = "inner"
    role: str = "primary"
    old_verdict: str = "-"
    note: str = ""

    def cells(self):
        return [str(getattr(self, c)) for c in COLUMNS]


# ---- statistics of R1.0 ----------------------------------------------------------------------

def f(x, fmt=".4g"):
    """A number for a table; '-' for None / nan."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return format(x, fmt)


def pull(ours, se, paper, se_paper=0.0):
    """R1.0: ``(ours - paper) / sqrt(se^2 + se_paper^2)``."""
    s = math.hypot(se, se_paper)
    return (ours - paper) / s if s > 0 else (0.0 if ours == paper else math.copysign(math.inf, ours - paper))


def by_pull(z):
    return AGREES if abs(z) <= Z_MAX else DISAGREES


def about(ours, se, lo, hi):
    """R1.0 "about": agrees when ``ours +- 2 se`` overlaps ``[lo, hi]``."""
    return AGREES if ours + Z_MAX * se >= lo and ours - Z_MAX * se <= hi else DISAGREES


def equivalence(d, se, tol):
    """R1.0 equivalence: ``same`` when ``|d| + 2 se <= tol``, ``differ`` when
    ``|d| - 2 se > tol``, else ``between``."""
    if abs(d) + Z_MAX * se <= tol:
        return "same"
    if abs(d) - Z_MAX * se > tol:
        return "differ"
    return "between"


def wls(x, y, se):
    """R1.0 fit: weighted least squares of y on x, weights 1/se^2, the slope's error
    scaled by sqrt(chi^2/dof) when that exceeds 1. Returns ``(slope, se, intercept, n)``
    or None with fewer than 3 points or one distinct x."""
    x, y, se = (np.asarray(v, float) for v in (x, y, se))
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(se) & (se > 0)
    x, y, se = x[ok], y[ok], se[ok]
    if len(x) < 3 or np.ptp(x) == 0:
        return None
    w = 1.0 / se ** 2
    A = np.vstack([np.ones_like(x), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    c = cov @ (A.T @ (w * y))
    chi2 = float(np.sum(w * (y - A @ c) ** 2)) / (len(x) - 2)
    return float(c[1]), float(math.sqrt(cov[1, 1] * max(chi2, 1.0))), float(c[0]), len(x)


def log_fit(pts, x="gdot_star", y="sigma_star", yse="sigma_se"):
    """R1.0 fit of log10 y on log10 x over seed points (dicts)."""
    pts = [p for p in pts if p[y] > 0 and p[x] > 0]
    return wls([math.log10(p[x]) for p in pts], [math.log10(p[y]) for p in pts],
               [p[yse] / (p[y] * math.log(10)) for p in pts])


def speeds_text(us):
    return ", ".join(f"{u:g}" for u in sorted(us)) or "-"


def mat(model, v):
    return f"CH mu0 {v:g}" if model == "CH" else f"SH Vc {v:g}"


def _mk(S, conv, **kw):
    kw.setdefault("N", S.N)
    kw.setdefault("convention", conv)
    if S.N != 500:
        kw["role"] = f"N = {S.N}" if kw.get("role", "primary") == "primary" else \
            f"N = {S.N}; {kw['role']}"
    return Row(**kw)


def phic_state(S, model, v, U, conv, contact=None, row=None):
    """``("found", phi_c, err)``, ``("no-peak", why)`` or ``("missing", why)``; ``contact``
    ``(Kn, gamman)`` when not the default; ``row``: the phic.tsv row when the caller has
    looked it up already."""
    r = row if row is not None else S.phic_row(model, v, U, conv, *(contact or ()))
    if r is None:
        return ("missing", f"no phi_c scan of {mat(model, v)} at U = {U:g}"
                + (f", Kn {contact[0]:g}, gamman {contact[1]:g}" if contact else "") + " (phic.tsv)")
    if r["phi_c"] != "-":
        return ("found", float(r["phi_c"]), float(r["err"]))
    why = r.get("status", "")
    if why.startswith("NoPeakError"):
        return ("no-peak", why.split(":", 2)[-1].strip()[:120])
    return ("missing", why[:120])


def runs_identical(S, U, vc=6000.0, mu0=1.0):
    """``(n_matched, all_identical)``: SH Vc ``vc`` runs against CH ``mu0`` runs at U by
    (phi, seed, strain window, samples), compared in phi, U, seed, szz, sxz, Z and xi_Z (R1.0)."""
    def key(r):     # the same packing and window: the same run but for the material
        return (round(r["phi"], 6), r.get("seed"), r.get("strain_window"), r.get("n"))
    ch = {key(r): r for r in S.material("CH", mu0, U)}
    n, same = 0, True
    for r in S.material("SH", vc, U):
        q = ch.get(key(r))
        if q is not None:
            n += 1
            same &= identity_key(q) == identity_key(r)
    return n, n > 0 and same


# ---- Figs. 1-2: phi_c ------------------------------------------------------------------------------

def r1_1a(S, conv):
    """R1.1a: Fig. 1's nine panels, each with a significant peak of xi_Z."""
    out = []
    for model, v, u in P.FIG1_PANELS:
        st = phic_state(S, model, v, u, conv)
        if st[0] == "found":
            verdict, ours, err, note = AGREES, f(st[1]), f(st[2], ".2g"), "significant peak"
        elif st[0] == "no-peak":
            verdict, ours, err, note = DISAGREES, "no significant peak", "-", st[1]
        else:
            verdict, ours, err, note = NOT_REACHED, "-", "-", st[1]
        out.append(_mk(S, conv, rule="R1.1a", fig="1", claim=f"xi_Z has a phi_c: {mat(model, v)}, "
                       f"U = {u:g}", source="122", paper="a phi_c (no value)", ours=ours,
                       err=err, verdict=verdict, models=mat(model, v), phi="scan", U=f"{u:g}",
                       note=note))
    return out


def _pull_row(S, conv, rule, fig, claim, model, v, u, pv, old="-", role="primary", contact=None):
    st = phic_state(S, model, v, u, conv, contact)
    kw = dict(rule=rule, fig=fig, claim=claim, source=pv.line, paper=pv.text(),
              models=mat(model, v), phi="scan", U=f"{u:g}", old_verdict=old, role=role)
    if st[0] == "found":
        z = pull(st[1], st[2], pv.value, pv.se)
        return _mk(S, conv, ours=f(st[1]), err=f(st[2], ".2g"), verdict=by_pull(z),
                   note=f"pull {z:+.2f}", **kw)
    if st[0] == "no-peak":
        return _mk(S, conv, ours="no significant peak", err="-", verdict=DISAGREES,
                   note="no significant peak where the paper reports a phi_c (R1.0): " + st[1],
                   **kw)
    return _mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note=st[1], **kw)


def r1_2a(S, conv):
    """R1.2a: Fig. 2a at U = 0.1: CH mu0 0.001 -> 0.632, mu0 1 -> 0.585 (no +-)."""
    return [_pull_row(S, conv, "R1.2a", "2a", f"phi_c of CH mu0 {m:g} at U = 0.1", "CH", m,
                      0.1, pv) for m, pv in sorted(P.CH_FIG2A.items())]


def r1_2b(S, conv):
    """R1.2b: the pair values, each material of a pair at every U of {0.01, 0.1, 1} where it
    has a phi_c (a scan without a significant peak: disagrees, R1.0)."""
    out = []
    for p in P.PAIRS:
        for model, v in (("CH", p.mu0), ("SH", p.vc)):
            for u in LOW_SPEEDS:
                st = phic_state(S, model, v, u, conv)
                if st[0] == "missing":
                    continue
                row = _pull_row(S, conv, "R1.2b", "2", f"phi_c of {mat(model, v)} = pair "
                                f"{p.name}", model, v, u, p.phic)
                if model == "SH" and v == 6000.0:
                    n, same = runs_identical(S, u)
                    if same:
                        row.verdict = IDENTITY
                        row.note = (f"{n} of {n} runs digit-identical to CH mu0 1 (R1.0): "
                                    f"its pull ({row.note}) is CH's row's")
                out.append(row)
    if not out:
        out.append(_mk(S, conv, rule="R1.2b", fig="2", claim="pair phi_c values", source="180",
                       paper="pair values", ours="-", err="-", verdict=NOT_REACHED,
                       models="pairs", phi="scan", U="0.01, 0.1, 1",
                       note="no phi_c scan of a pair material at U <= 1"))
    return out


def _monotone(S, conv, rule, fig, claim, source, items, u):
    """R1.2c/e: no step rises by > 2 combined se, and the first-to-last drop > 3 se."""
    vals = [(lab, phic_state(S, m, v, u, conv)) for lab, m, v in items]
    have = [(lab, st[1], st[2]) for lab, st in vals if st[0] == "found"]
    kw = dict(rule=rule, fig=fig, claim=claim, source=source, paper="monotonic drop",
              models="; ".join(lab for lab, _, _ in have) or "-", phi="scan", U=f"{u:g}")
    if len(have) < len(items) and rule == "R1.2c" or len(have) < 2:
        miss = [lab for lab, st in vals if st[0] != "found"]
        return _mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                   note=f"no phi_c at U = {u:g} for {', '.join(miss)}", **kw)
    rises = [(a[0], b[0], (b[1] - a[1]) / math.hypot(a[2], b[2]))
             for a, b in zip(have, have[1:])]
    bad = [r for r in rises if r[2] > Z_MAX]
    drop = have[0][1] - have[-1][1]
    zd = drop / math.hypot(have[0][2], have[-1][2])
    ok = not bad and zd > 3.0
    return _mk(S, conv, ours=" > ".join(f(v, ".4f") for _, v, _ in have),
               err=f"drop {drop:.4f} ({zd:.1f} se)", verdict=AGREES if ok else DISAGREES,
               note="steps in se: " + ", ".join(f"{z:+.1f}" for _, _, z in rises), **kw)


def r1_2c(S, conv):
    """R1.2c: CH phi_c drops monotonically with mu0 (0.001, 0.2, 0.5, 1), at one U: Fig.
    2a's U = 0.1 where all four exist, else the lowest U of {0.01, 0.1, 1} that has them."""
    items = [(f"mu0 {m:g}", "CH", m) for m in (0.001, 0.2, 0.5, 1.0)]
    rows = [_monotone(S, conv, "R1.2c", "2a", "CH phi_c drops with mu0", "141", items, u)
            for u in (0.1, 0.01, 1.0)]
    done = [r for r in rows if r.verdict != NOT_REACHED]
    row = done[0] if done else rows[0]
    if row is not rows[0]:
        row.note += f"; U = 0.1 (Fig. 2a): {rows[0].note}"
    return [row]


def r1_2d(S, conv):
    """R1.2d: every CH phi_c +- 2 se overlaps [0.545, 0.645]."""
    lo, hi, line = P.PHIC_LIMITS
    vals = []
    for r in S.phic_rows(conv):
        if r["model"] == "CH" and r["phi_c"] != "-":
            vals.append((float(r["mu0"]), float(r["U"]), float(r["phi_c"]), float(r["err"])))
    kw = dict(rule="R1.2d", fig="2a", claim="CH phi_c within the limits 0.55 and 0.64",
              source=line, paper=f"[{lo}, {hi}]", models="CH, every mu0", phi="scan",
              U=speeds_text({v[1] for v in vals}))
    if not vals:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note="no CH phi_c", **kw)]
    out = [v for v in vals if about(v[2], v[3], lo, hi) == DISAGREES]
    return [_mk(S, conv, ours=f"{min(v[2] for v in vals):.4f}..{max(v[2] for v in vals):.4f}",
                err="-", verdict=AGREES if not out else DISAGREES,
                note=f"{len(vals) - len(out)} of {len(vals)} CH phi_c within", **kw)]


def r1_2e(S, conv):
    """R1.2e: SH phi_c at U = 1 drops as Vc rises, over every Vc with a phi_c."""
    vcs = sorted({float(r["Vc"]) for r in S.phic_rows(conv) if r["model"] == "SH" and
                  r["phi_c"] != "-" and math.isclose(float(r["U"]), 1.0)})
    items = [(f"Vc {v:g}", "SH", v) for v in vcs]
    if not items:
        items = [("Vc 6e-5", "SH", 6e-5), ("Vc 6000", "SH", 6000.0)]
    return [_monotone(S, conv, "R1.2e", "2b", "SH phi_c drops with Vc", "143", items, 1.0)]


def r1_2f(S, conv):
    """R1.2f: Vc -> infinity gives CH mu0 = 1's phi_c: identity where the runs are
    digit-identical, else the pull of the difference against 0."""
    out = []
    for vc in (6000.0, 6e4):
        us = [u for u in LOW_SPEEDS if S.material("SH", vc, u)]
        kw = dict(rule="R1.2f", fig="2b", claim=f"SH Vc {vc:g} phi_c = CH mu0 1's", source="143",
                  paper="same as CH mu0 1 (0.585)", models=f"SH Vc {vc:g}; CH mu0 1", phi="scan")
        if not us:
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, U="0.01, 0.1, 1",
                           note=f"no SH Vc {vc:g} runs at U <= 1", **kw))
        for u in us:
            n, same = runs_identical(S, u, vc)
            a, b = phic_state(S, "SH", vc, u, conv), phic_state(S, "CH", 1.0, u, conv)
            if same:
                out.append(_mk(S, conv, ours=f(a[1]) if a[0] == "found" else "-", err="-",
                               verdict=IDENTITY, U=f"{u:g}",
                               note=f"{n} of {n} matched runs digit-identical", **kw))
            elif a[0] == "found" and b[0] == "found":
                d, e = a[1] - b[1], math.hypot(a[2], b[2])
                out.append(_mk(S, conv, ours=f"{d:+.4f}", err=f(e, ".2g"),
                               verdict=by_pull(d / e), U=f"{u:g}", note="difference", **kw))
            else:
                out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, U=f"{u:g}",
                               note="a phi_c is missing", **kw))
    return out


def r1_2g(S, conv):
    """R1.2g: Vc -> 0: SH at the smallest Vc with a phi_c (6e-6, else 6e-5) against CH mu0
    0.001, same U."""
    out = []
    for u in LOW_SPEEDS:
        ch = phic_state(S, "CH", 0.001, u, conv)
        sh = [(vc, phic_state(S, "SH", vc, u, conv)) for vc in (6e-6, 6e-5)]
        sh = [(vc, st) for vc, st in sh if st[0] == "found"]
        if ch[0] != "found" or not sh:
            continue
        vc, st = sh[0]
        d, e = st[1] - ch[1], math.hypot(st[2], ch[2])
        out.append(_mk(S, conv, rule="R1.2g", fig="2b", claim="Vc -> 0: SH phi_c = CH mu0 0.001's",
                       source="143", paper="0 (difference)", ours=f"{d:+.4f}", err=f(e, ".2g"),
                       verdict=by_pull(d / e), models=f"SH Vc {vc:g}; CH mu0 0.001", phi="scan",
                       U=f"{u:g}", note=f"pull {d / e:+.2f}"
                       + ("" if vc == 6e-6 else "; Vc 6e-6 not run")))
    if not out:
        out.append(_mk(S, conv, rule="R1.2g", fig="2b", claim="Vc -> 0: SH phi_c = CH mu0 0.001's",
                       source="143", paper="0 (difference)", ours="-", err="-",
                       verdict=NOT_REACHED, models="SH Vc 6e-6 / 6e-5; CH mu0 0.001", phi="scan",
                       U="0.01, 0.1, 1", note="no speed with both phi_c"))
    return out


def _speed_indep(S, conv, rule, model, values, source, old=None):
    out = []
    for v in values:
        have = [(u, st) for u in LOW_SPEEDS for st in [phic_state(S, model, v, u, conv)]
                if st[0] == "found"]
        kw = dict(rule=rule, fig="2", claim=f"phi_c of {mat(model, v)} independent of U",
                  source=source, paper="independent of U", models=mat(model, v), phi="scan",
                  U=speeds_text([u for u, _ in have]))
        if len(have) < 2:
            out.append(_mk(S, conv, ours=f"{len(have)} speed(s) with a phi_c", err="-",
                           verdict=NOT_REACHED, note="needs two of U = 0.01, 0.1, 1", **kw))
            continue
        zs = []
        for i, (ua, a) in enumerate(have):
            for ub, b in have[i + 1:]:
                zs.append((ua, ub, b[1] - a[1], math.hypot(a[2], b[2])))
        worst = max(zs, key=lambda t: abs(t[2] / t[3]))
        span = math.log10(max(u for u, _ in have) / min(u for u, _ in have))
        ok = all(abs(d / e) <= Z_MAX for _, _, d, e in zs) and span >= 1
        out.append(_mk(S, conv, ours=f"largest difference {worst[2]:+.4f} (U {worst[0]:g} vs "
                       f"{worst[1]:g})", err=f(worst[3], ".2g"),
                       verdict=AGREES if ok else DISAGREES,
                       note=f"pull {worst[2] / worst[3]:+.2f}; spans {span:.0f} decade(s)"
                       + ("" if span >= 2 else "; 0.01 to 1 (two decades) not covered"), **kw))
    return out


def r1_2h(S, conv):
    """R1.2h: each SH material's phi_c independent of U over {0.01, 0.1, 1}."""
    return _speed_indep(S, conv, "R1.2h", "SH", (6e-5, 0.06, 0.6, 6000.0), "143, 39")


def r1_2i(S, conv):
    """R1.2i: each CH material's phi_c independent of U."""
    return _speed_indep(S, conv, "R1.2i", "CH", (0.001, 0.2, 0.5, 1.0), "141")


def r1_2j(S, conv):
    """R1.2j: phi_c at U = 10, 100: reported, not judged (the paper states none)."""
    rows = [r for r in S.phic_rows(conv) if float(r["U"]) >= 10]
    found = [r for r in rows if r["phi_c"] != "-"]
    return [_mk(S, conv, rule="R1.2j", fig="8", claim="phi_c at U = 10 and 100", source="248, 253",
                paper="none stated", ours=f"{len(found)} of {len(rows)} scans with a phi_c",
                err="-", verdict="-", models="every material scanned", phi="scan",
                U=speeds_text({float(r['U']) for r in rows}),
                note="reported, not judged (no paper value)")]


# ---- Fig. 3 and Table 1 ----------------------------------------------------------------------------

def _case_contact(kn, gn):
    """The ``contact`` argument of :func:`phic_state` for a Table 1 case: None for the
    default contact (phic.tsv's rows of the default Kn and gamman), else ``(Kn, gamman)``."""
    return None if (kn, gn) == (KN_DEFAULT, GAMMAN_DEFAULT) else (kn, gn)


def r1_3a(S, conv):
    """R1.3a: Table 1 cases: SH at the case's Vc, Kn, gamman, U = 1 against 0.583 / 0.604.
    Only case 3 has the default contact of the rows read here (Kn 1.5 MPa, gamman 1.5e5);
    the other cases need their own campaigns (issue 19)."""
    out = []
    for case, (vc, kn, gn, pv) in sorted(P.TABLE1.items()):
        claim = f"Table 1 case {case}: phi_c of SH Vc {vc:g}, Kn {kn / 1e7:g} MPa"
        out.append(_pull_row(S, conv, "R1.3a", "3", claim, "SH", vc, 1.0, pv,
                             contact=_case_contact(kn, gn)))
    return out


def r1_3b(S, conv):
    """R1.3b: cases 1 and 2, and 3 and 4, share their phi_c: the pull of the difference;
    not-reached until both cases have one."""
    out = []
    for a, b in ((1, 2), (3, 4)):
        sts = []
        for case in (a, b):
            vc, kn, gn, _ = P.TABLE1[case]
            sts.append(phic_state(S, "SH", vc, 1.0, conv, _case_contact(kn, gn)))
        kw = dict(rule="R1.3b", fig="3", claim=f"Table 1 cases {a} and {b}: same phi_c",
                  source="173", paper="same phi_c", models=f"cases {a}, {b}", phi="scan", U="1")
        if all(st[0] == "found" for st in sts):
            d, e = sts[1][1] - sts[0][1], math.hypot(sts[0][2], sts[1][2])
            out.append(_mk(S, conv, ours=f"{d:+.4f}", err=f(e, ".2g"), verdict=by_pull(d / e),
                           note=f"pull {d / e:+.2f}", **kw))
        else:
            miss = [f"case {c}: {st[-1] if st[0] != 'found' else 'ok'}" for c, st in
                    zip((a, b), sts) if st[0] != "found"]
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                           note="; ".join(miss), **kw))
    return out


def r1_3c(S, conv):
    """R1.3c: the smallest lambda_SH whose phi_c is within 2 se of Vc = 6000's lies in
    [1e-3, 1e-1]; not-reached with fewer than 6 Vc with a phi_c at U = 1."""
    rows = [r for r in S.phic_rows(conv) if r["model"] == "SH" and r["phi_c"] != "-" and
            float(r["U"]) == 1.0]
    kw = dict(rule="R1.3c", fig="3", claim="phi_c(lambda_SH) reaches the mu0 = 1 value near "
              "lambda 1e-2", source="175, 258", paper="order 1e-2", models="SH, every Vc",
              phi="scan", U="1")
    if len(rows) < 6:
        return [_mk(S, conv, ours=f"{len(rows)} Vc with a phi_c", err="-", verdict=NOT_REACHED,
                    note="needs >= 6 Vc with a phi_c at U = 1 (the Vc sweep of issue 19)", **kw)]
    top = [r for r in rows if float(r["Vc"]) == 6000.0]
    if not top:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note="no Vc 6000", **kw)]
    t = top[0]
    near = sorted(float(r["lambda_SH"]) for r in rows if abs(float(r["phi_c"]) - float(t["phi_c"]))
                  <= Z_MAX * math.hypot(float(r["err"]), float(t["err"])))
    lam = near[0]
    return [_mk(S, conv, ours=f"{lam:.2g}", err="-",
                verdict=AGREES if 1e-3 <= lam <= 1e-1 else DISAGREES, note="", **kw)]


#: R1.3d's campaign (its runs are counted from its campaign.yaml: judged when complete)
R13D_CAMPAIGN = "table1-case1-quick-U0.316"
R13D_U = 0.316


def r1_3d(S, conv, cdir=None):
    """R1.3d (diagnostic, 18 Dec 2026): case 1 at U = 0.316, where its Hertz stiffness
    number is case 2's at U = 1, against case 2's phi_c: agrees if it has a phi_c within
    |z| <= 2 of case 2's, disagrees if it has no significant peak or |z| > 2; not-reached
    until every run of its campaign has a row. Role ``diagnostic``: counted apart."""
    vc1, kn1, gn1, _ = P.TABLE1[1]
    vc2, kn2, gn2, _ = P.TABLE1[2]
    cdir = cdir or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "campaigns",
                                R13D_CAMPAIGN)
    want = len(definition(cdir)["runs"]) if os.path.isfile(os.path.join(cdir, "campaign.yaml")) \
        else None
    kw = dict(rule="R1.3d", fig="3", claim="Table 1 case 1 at U = 0.316 (case 2's stiffness "
              "number): phi_c = case 2's at U = 1", source="173", paper="same phi_c (diagnostic)",
              models="case 1 at U 0.316; case 2 at U 1", phi="scan", U="0.316, 1",
              role="diagnostic")
    r = S.phic_row("SH", vc1, R13D_U, conv, kn1, gn1)
    have = int(r["runs"]) if r is not None and str(r.get("runs", "")).isdigit() else 0
    if want is None or have < want:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                    note=f"{have} of {want if want is not None else '?'} runs of {R13D_CAMPAIGN}"
                    " (judged when complete)", **kw)]
    a = phic_state(S, "SH", vc1, R13D_U, conv, (kn1, gn1), row=r)
    b = phic_state(S, "SH", vc2, 1.0, conv, _case_contact(kn2, gn2))
    if b[0] != "found":
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note="case 2: " + b[-1], **kw)]
    if a[0] == "no-peak":
        return [_mk(S, conv, ours="no significant peak", err="-", verdict=DISAGREES,
                    note="case 1 at U 0.316: " + a[1], **kw)]
    if a[0] != "found":
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note=a[-1], **kw)]
    d, e = a[1] - b[1], math.hypot(a[2], b[2])
    return [_mk(S, conv, ours=f"{a[1]:.4f} - {b[1]:.4f} = {d:+.4f}", err=f(e, ".2g"),
                verdict=by_pull(d / e), note=f"pull {d / e:+.2f}", **kw)]


# ---- Figs. 4-5: collapse ------------------------------------------------------------------------------

@dataclass
class Design:
    """The two-phi design of a pair (R1.0)."""

    phic: float
    phi_A: float         # in the convention
    phi_B: float
    key_A: float         # centre phi (the grid point's name)
    key_B: float
    speeds_A: list
    speeds_B: list


def design(S, p, conv):
    """phi_A and phi_B of a pair: the grid phi (of its CH runs) common to every speed of the
    pair nearest phi_c - 0.02 and phi_c + 0.01, phi_c = our CH phi_c at U = 1; None for a
    side without such a phi."""
    st = phic_state(S, "CH", p.mu0, 1.0, conv)
    if st[0] != "found":
        return None
    pc = st[1]
    ch = S.material("CH", p.mu0)
    grid = defaultdict(set)     # centre phi -> speeds
    phis = {}
    for r in ch:
        if r["U"] in SPEEDS:
            k = round(r["phi"], 4)
            grid[k].add(r["U"])
            phis[k] = round(phi_of(r, conv), 4)
    if not grid:
        return None

    speeds = set().union(*grid.values())
    # R1.0.1: the grid is the definitions' (what was designed before the runs), where they
    # can be read; the rows' otherwise (R1.0 as the engine first read it)
    dgrid = None
    for (model, value), g in (getattr(S, "designed", None) or {}).items():
        if model == "CH" and math.isclose(value, p.mu0, rel_tol=1e-6):
            dgrid = {k: {u for u in us if u in SPEEDS} for k, us in g.items()}
    if dgrid:
        dspeeds = set().union(*dgrid.values())
        avail = {k for k in dgrid if dgrid[k] == dspeeds and k in phis}
    else:
        avail = {k for k in grid if grid[k] == speeds}

    def pick(target, side):
        cand = [k for k in avail if
                (phis[k] < pc if side == "A" else phis[k] > pc)]
        if not cand:
            return None
        return min(cand, key=lambda k: abs(phis[k] - target))
    a, b = pick(pc - 0.02, "A"), pick(pc + 0.01, "B")
    return Design(pc, phis.get(a, math.nan), phis.get(b, math.nan), a, b,
                  sorted(grid.get(a, ())), sorted(grid.get(b, ())))


def speeds_ok(us):
    us = [u for u in us if u in SPEEDS]
    return len(us) >= 3 and math.log10(max(us) / min(us)) >= 2 if us else False


def _at(S, model, v, key, conv):
    rows = [r for r in S.material(model, v) if round(r["phi"], 4) == key and r["U"] in SPEEDS]
    return seed_points(rows, conv)


def _no01(us):
    return "" if 0.01 in us else "; U = 0.01 missing (the paper's design starts there)"


def r1_4a(S, conv, old=None):
    """R1.4a: regime-A slope, CH only, at phi_A, every speed; pull against the caption's."""
    out = []
    for p in P.PAIRS:
        d = design(S, p, conv)
        kw = dict(rule="R1.4a", fig=p.fig, claim=f"regime-A slope, pair {p.name} (two-phi)",
                  source=p.slope.line, paper=p.slope.text(), models=f"CH mu0 {p.mu0:g}",
                  old_verdict=(old or {}).get(f"collapse slope A, pair {p.name}", "-"))
        if d is None or d.key_A is None or not speeds_ok(d.speeds_A):
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                           phi=f(d.phi_A) if d else "-", U=speeds_text(d.speeds_A) if d else "-",
                           note="needs CH runs at phi_A at >= 3 speeds over >= 2 decades", **kw))
            continue
        pts = _at(S, "CH", p.mu0, d.key_A, conv)
        fit = log_fit(pts)
        us = sorted({q["U"] for q in pts})
        z = pull(fit[0], fit[1], p.slope.value, p.slope.se)
        out.append(_mk(S, conv, ours=f(fit[0], ".3f"), err=f(fit[1], ".2g"), verdict=by_pull(z),
                       phi=f"phi_A {d.phi_A:.4f}", U=speeds_text(us),
                       note=f"pull {z:+.2f}; phi_c {d.phic:.4f} (CH, U = 1); {fit[3]} points"
                       + _no01(us), **kw))
    return out


def r1_4b(S, conv, old=None):
    """R1.4b (secondary, all-phi): CH only, every phi below phi_c, rescaled."""
    out = []
    for p in P.PAIRS:
        st = phic_state(S, "CH", p.mu0, 1.0, conv)
        kw = dict(rule="R1.4b", fig=p.fig, claim=f"regime-A slope, pair {p.name} (all-phi)",
                  source=p.slope.line, paper=p.slope.text(), models=f"CH mu0 {p.mu0:g}",
                  role="secondary: all-phi",
                  old_verdict=(old or {}).get(f"collapse slope A, pair {p.name}", "-"))
        if st[0] != "found":
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi="-", U="-",
                           note="no CH phi_c at U = 1", **kw))
            continue
        pc = st[1]
        pts = [q for q in seed_points([r for r in S.material("CH", p.mu0) if r["U"] in SPEEDS],
                                      conv) if q["phi"] < pc]
        Sx, Gx = rescale([q["sigma_star"] for q in pts], [q["gdot_star"] for q in pts],
                         [q["phi"] for q in pts], pc)
        resc = [dict(q, S=s, G=g, S_se=q["sigma_se"] * s / q["sigma_star"])
                for q, s, g in zip(pts, Sx, Gx)]
        fit = log_fit(resc, "G", "S", "S_se")
        us = sorted({q["U"] for q in pts})
        if fit is None or not speeds_ok(us):
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi=f"< {pc:.4f}",
                           U=speeds_text(us), note="too few points or speeds", **kw))
            continue
        z = pull(fit[0], fit[1], p.slope.value, p.slope.se)
        out.append(_mk(S, conv, ours=f(fit[0], ".3f"), err=f(fit[1], ".2g"), verdict=by_pull(z),
                       phi=f"{min(q['phi'] for q in pts):.4f}..{max(q['phi'] for q in pts):.4f}"
                       f" (< phi_c {pc:.4f})", U=speeds_text(us),
                       note=f"pull {z:+.2f}; {fit[3]} points" + _no01(us), **kw))
    return out


def _flat(fit):
    lo, hi = fit[0] - Z_MAX * fit[1], fit[0] + Z_MAX * fit[1]
    if lo >= -0.2 and hi <= 0.2:
        return AGREES
    if hi < -0.2 or lo > 0.2:
        return DISAGREES
    return INCONCLUSIVE


def local_exponents(pts):
    """The log-log slope of sigma* between successive speeds and I at each: where a
    regime-B fit bends (the measured cause of a slope that is not flat)."""
    pts = sorted(pts, key=lambda q: q["U"])
    ex = [f"{a['U']:g}->{b['U']:g}: {math.log(b['sigma_star'] / a['sigma_star']) / math.log(b['U'] / a['U']):.2f}"
          for a, b in zip(pts, pts[1:])]
    return "exponents " + ", ".join(ex) + "; I " + ", ".join(f"{q['I']:.2g}" for q in pts)


def r1_4c(S, conv, old=None):
    """R1.4c: regime B "almost independent": slope +- 2 se within [-0.2, 0.2]; CH at
    phi_B for every pair, SH at phi_B too for the Fig. 4 pairs."""
    out = []
    for p in P.PAIRS:
        d = design(S, p, conv)
        for model, v in (("CH", p.mu0),) + ((("SH", p.vc),) if p.fig.startswith("4") else ()):
            kw = dict(rule="R1.4c", fig=p.fig, claim=f"regime B flat, pair {p.name}, {model}",
                      source="189, 180", paper="almost independent: |slope| <= 0.2",
                      models=mat(model, v),
                      old_verdict=(old or {}).get(f"collapse regime B flat, pair {p.name}", "-")
                      if model == "CH" else "-")
            if d is None or d.key_B is None:
                out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi="-", U="-",
                               note="no phi_B", **kw))
                continue
            pts = _at(S, model, v, d.key_B, conv)
            us = sorted({q["U"] for q in pts})
            fit = log_fit(pts)
            if fit is None or not speeds_ok(us):
                out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                               phi=f"phi_B {d.phi_B:.4f}", U=speeds_text(us),
                               note="needs >= 3 speeds over >= 2 decades", **kw))
                continue
            verdict = _flat(fit)
            note = f"slope +- 2 se = [{fit[0] - 2 * fit[1]:.3f}, {fit[0] + 2 * fit[1]:.3f}]" \
                + _no01(us) + "; " + local_exponents(pts)
            if model == "SH" and p.vc == 6000.0:
                ids = [runs_identical(S, u) for u in us]
                if all(s for _, s in ids):
                    note = f"runs digit-identical to CH mu0 1 at every speed; CH's verdict: " \
                           f"{verdict}"
                    verdict = IDENTITY
            out.append(_mk(S, conv, ours=f(fit[0], ".3f"), err=f(fit[1], ".2g"), verdict=verdict,
                           phi=f"phi_B {d.phi_B:.4f}", U=speeds_text(us), note=note, **kw))
    return out


def sh_vs_ch(S, p, key, conv):
    """``(d, se, n, speeds)``: mean over speeds both have of log10(sigma_SH / sigma_CH) at the
    grid phi ``key``, se from the points' se."""
    ch = {q["U"]: q for q in _at(S, "CH", p.mu0, key, conv)}
    sh = {q["U"]: q for q in _at(S, "SH", p.vc, key, conv)}
    us = sorted(set(ch) & set(sh))
    if not us:
        return None
    d = [math.log10(sh[u]["sigma_star"] / ch[u]["sigma_star"]) for u in us]
    e = [math.hypot(sh[u]["sigma_se"] / sh[u]["sigma_star"],
                    ch[u]["sigma_se"] / ch[u]["sigma_star"]) / math.log(10) for u in us]
    return float(np.mean(d)), float(math.sqrt(np.sum(np.square(e))) / len(e)), len(us), us


def r1_4d(S, conv, old=None):
    """R1.4d: Fig. 4: SH indistinguishable from CH (equivalence, tol 0.1 decade) for the
    0.630 pair at phi_A and phi_B; the 0.585 pair is an identity."""
    out = []
    for p in P.PAIRS[:2]:
        d = design(S, p, conv)
        kw = dict(rule="R1.4d", fig=p.fig, claim=f"SH indistinguishable from CH, pair {p.name}",
                  source="202", paper="indistinguishable (|d| + 2 se <= 0.1 decade)",
                  models=f"CH mu0 {p.mu0:g}; SH Vc {p.vc:g}",
                  old_verdict=(old or {}).get(f"collapse SH vs CH, pair {p.name}", "-"))
        if d is None:
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi="-", U="-",
                           note="no design", **kw))
            continue
        res = [(lab, key, sh_vs_ch(S, p, key, conv)) for lab, key in (("A", d.key_A),
                                                                       ("B", d.key_B))]
        res = [(lab, key, r) for lab, key, r in res if r is not None]
        phitxt = f"phi_A {d.phi_A:.4f}, phi_B {d.phi_B:.4f}"
        if not res:
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi=phitxt, U="-",
                           note="no speed with both models at phi_A or phi_B", **kw))
            continue
        us = sorted({u for _, _, r in res for u in r[3]})
        if p.vc == 6000.0:
            ids = [runs_identical(S, u) for u in us]
            if all(s for _, s in ids):
                out.append(_mk(S, conv, ours=", ".join(f"{lab}: {r[0]:+.3f}" for lab, _, r in res),
                               err="-", verdict=IDENTITY, phi=phitxt, U=speeds_text(us),
                               note=f"{sum(n for n, _ in ids)} matched runs digit-identical", **kw))
                continue
        # one d over every point of both phi (R1.4d): the mean of the per-phi means weighted
        # by their numbers of points, its se from the points' se
        n = sum(r[2] for _, _, r in res)
        d = sum(r[0] * r[2] for _, _, r in res) / n
        se = math.sqrt(sum((r[1] * r[2]) ** 2 for _, _, r in res)) / n
        e = equivalence(d, se, EQUIV_TOL_DEC)
        v = {"same": AGREES, "differ": DISAGREES, "between": INCONCLUSIVE}[e]
        out.append(_mk(S, conv, ours=f"{d:+.3f}", err=f(se, ".2g"), verdict=v, phi=phitxt,
                       U=speeds_text(us), note=f"d = mean log10(sigma_SH/sigma_CH) over {n} "
                       "points; " + ", ".join(f"phi_{lab}: {r[0]:+.3f} +- {r[1]:.2g} at U = "
                                              f"{speeds_text(r[3])}" for lab, _, r in res), **kw))
    return out


def r1_4e(S, conv, old=None):
    """R1.4e: Fig. 5: SH deviates from CH (either sign) at phi_B: deviates = agrees, on the
    curve = disagrees; phi_A as a secondary row."""
    out = []
    for p in P.PAIRS[2:]:
        d = design(S, p, conv)
        for lab, role in (("B", "primary"), ("A", "secondary: phi_A")):
            kw = dict(rule="R1.4e", fig=p.fig, claim=f"SH deviates from CH, pair {p.name}, "
                      f"phi_{lab}", source="202", paper="clear deviation (|d| - 2 se > 0.1 "
                      "decade)", models=f"CH mu0 {p.mu0:g}; SH Vc {p.vc:g}", role=role,
                      old_verdict=(old or {}).get(f"collapse SH vs CH, pair {p.name}", "-")
                      if lab == "B" else "-")
            key = None if d is None else (d.key_B if lab == "B" else d.key_A)
            r = sh_vs_ch(S, p, key, conv) if key is not None else None
            if r is None:
                out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi="-", U="-",
                               note="no speed with both models", **kw))
                continue
            e = equivalence(r[0], r[1], EQUIV_TOL_DEC)
            v = {"differ": AGREES, "same": DISAGREES, "between": INCONCLUSIVE}[e]
            out.append(_mk(S, conv, ours=f"{r[0]:+.3f}", err=f(r[1], ".2g"), verdict=v,
                           phi=f"phi_{lab} {d.phi_B if lab == 'B' else d.phi_A:.4f}",
                           U=speeds_text(r[3]), note=f"SH {'below' if r[0] < 0 else 'above'} "
                           f"CH; {r[2]} speeds" + _no01(r[3]), **kw))
    return out


# ---- Figs. 6-7: mu_eff(I) -----------------------------------------------------------------------------

def window_rows(S, p, window, conv):
    """Runs of a pair's two materials inside a phi and gammadot window (convention)."""
    lo, hi = window["phi"]
    glo, ghi = window["gdot"]
    rows = [r for r in S.material("CH", p.mu0) + S.material("SH", p.vc)
            if lo <= phi_of(r, conv) <= hi and glo <= gammadot_of(r, conv) <= ghi
            and math.isfinite(r["I"]) and r["I"] > 0]
    return dedupe(rows)


def _mean_se(v):
    x, e = np.array(v, float).T
    if len(x) == 1:
        return float(x[0]), float(e[0])
    return float(x.mean()), float(math.sqrt(max(x.var(ddof=1), np.mean(e ** 2)) / len(x)))


def mu_bins(rows):
    """Half-decade bins of I with >= 1 run of each model: dicts ``centre n_CH mu_CH se_CH
    n_SH mu_SH se_SH d se split`` (R1.6a), lowest first."""
    bins = defaultdict(lambda: {"CH": [], "SH": []})
    for r in rows:
        bins[math.floor(math.log10(r["I"]) / BIN_DEC)][r["model"]].append(
            (r["mu_eff"], r["mu_eff_se"]))
    out = []
    for b in sorted(bins):
        ch, sh = bins[b]["CH"], bins[b]["SH"]
        if not ch or not sh:
            continue
        (mc, ec), (ms, es) = _mean_se(ch), _mean_se(sh)
        d, se = ms - mc, math.hypot(es, ec)
        out.append(dict(centre=10 ** ((b + 0.5) * BIN_DEC), lo=10 ** (b * BIN_DEC),
                        hi=10 ** ((b + 1) * BIN_DEC), n_CH=len(ch), mu_CH=mc, se_CH=ec,
                        n_SH=len(sh), mu_SH=ms, se_SH=es, d=d, se=se,
                        split=abs(d) - Z_MAX * se > 0.1 * mc))
    return out


def _wtxt(w, conv):
    return f"{w['phi'][0]} <= phi <= {w['phi'][1]} ({conv}); gammadot {w['gdot'][0]:g}-{w['gdot'][1]:g}"


def r1_6a(S, conv):
    """R1.6a: Fig. 6 "same curve": no half-decade bin of I split, >= 3 bins compared."""
    p, w = P.PAIR["0.630"], P.WINDOW_0630
    rows = window_rows(S, p, w, conv)
    bins = mu_bins(rows)
    kw = dict(rule="R1.6a", fig="6", claim="mu_eff(I): CH and SH on the same curve, pair 0.630",
              source="208, 214", paper="same curve (no bin split by > 10 %)",
              models="CH mu0 0.001; SH Vc 6e-5", phi=_wtxt(w, conv),
              U=speeds_text({r["U"] for r in rows}))
    if len(bins) < 3:
        return [_mk(S, conv, ours=f"{len(bins)} bins", err="-", verdict=NOT_REACHED,
                    note=f"{len(rows)} runs in the window; needs >= 3 bins with both models", **kw)]
    split = [b for b in bins if b["split"]]
    return [_mk(S, conv, ours=f"{len(split)} of {len(bins)} bins split", err="-",
                verdict=DISAGREES if split else AGREES,
                note=f"{len(rows)} runs; largest |d|/mu_CH "
                f"{max(abs(b['d']) / b['mu_CH'] for b in bins):.3f}"
                + ("; split at I ~ " + ", ".join(f"{b['centre']:.2g}" for b in split) if split else ""),
                **kw)]


def r1_6b(S, conv, old=None):
    """R1.6b: the stable stress ratio 0.125: weighted mean over the lowest decade of I in the
    window, reached when its trend in log10 I is within 2 se of 0."""
    p, w = P.PAIR["0.630"], P.WINDOW_0630
    rows = window_rows(S, p, w, conv)
    kw = dict(rule="R1.6b", fig="6", claim="stable stress ratio at low I, pair 0.630",
              source=P.PLATEAU_0630.line, paper=P.PLATEAU_0630.text(),
              models="CH mu0 0.001; SH Vc 6e-5", phi=_wtxt(w, conv),
              old_verdict=(old or {}).get("mu_eff plateau, pair 0.630", "-"))
    if len(rows) < 3:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, U="-",
                    note=f"{len(rows)} runs in the window", **kw)]
    imin = min(r["I"] for r in rows)
    low = [r for r in rows if r["I"] <= 10 * imin]
    x = [math.log10(r["I"]) for r in low]
    y = [r["mu_eff"] for r in low]
    e = [r["mu_eff_se"] for r in low]
    fit = wls(x, y, e)
    wt = 1 / np.square(e)
    mean = float(np.sum(wt * np.array(y)) / np.sum(wt))
    chi2 = float(np.sum(wt * (np.array(y) - mean) ** 2)) / max(len(y) - 1, 1)
    se = float(math.sqrt(max(chi2, 1.0) / np.sum(wt)))
    kw["U"] = speeds_text({r["U"] for r in low})
    txt = f"{len(low)} runs with I in [{imin:.2g}, {10 * imin:.2g}]"
    if fit is None:
        return [_mk(S, conv, ours=f(mean), err=f(se, ".2g"), verdict=NOT_REACHED,
                    note=txt + "; no trend fit (< 3 runs)", **kw)]
    b, bse = fit[0], fit[1]
    txt += f"; trend d mu/d log10 I = {b:.3f} +- {bse:.2g}"
    if abs(b) > Z_MAX * bse:
        return [_mk(S, conv, ours=f(mean), err=f(se, ".2g"), verdict=NOT_REACHED,
                    note=txt + " (> 2 se: mu_eff still moving, the plateau is below our "
                    "lowest I)", **kw)]
    z = pull(mean, se, P.PLATEAU_0630.value)
    return [_mk(S, conv, ours=f(mean), err=f(se, ".2g"), verdict=by_pull(z),
                note=txt + f"; pull {z:+.2f}", **kw)]


def _bins_0607(S, conv):
    p, w = P.PAIR["0.607"], P.WINDOW_0607
    rows = window_rows(S, p, w, conv)
    return rows, mu_bins(rows), dict(models="CH mu0 0.2; SH Vc 0.06", phi=_wtxt(w, conv),
                                     U=speeds_text({r["U"] for r in rows}))


def _bins_txt(bins):
    return "; ".join(f"I~{b['centre']:.2g}: {b['mu_SH']:.3f} vs {b['mu_CH']:.3f}"
                     f"{' split' if b['split'] else ''}" for b in bins)


def r1_7a(S, conv):
    """R1.7a: same curve for I > 2e-2: no bin with centre above 2e-2 split, >= 2 compared."""
    rows, bins, kw = _bins_0607(S, conv)
    hi = [b for b in bins if b["centre"] > P.I_SPLIT.value]
    kw.update(rule="R1.7a", fig="7a", claim="mu_eff(I): same curve for I > 2e-2, pair 0.607",
              source="230", paper="same curve above I = 2e-2")
    if len(hi) < 2:
        return [_mk(S, conv, ours=f"{len(hi)} bins above 2e-2", err="-", verdict=NOT_REACHED,
                    note=f"{len(rows)} runs in the window; needs >= 2 bins above I = 2e-2 "
                    "with both models", **kw)]
    split = [b for b in hi if b["split"]]
    return [_mk(S, conv, ours=f"{len(split)} of {len(hi)} bins above 2e-2 split", err="-",
                verdict=DISAGREES if split else AGREES, note=_bins_txt(hi), **kw)]


def r1_7b(S, conv, old=None):
    """R1.7b: the split below I = 2e-2: >= 1 bin split, every split centre below
    2e-2 x 10^0.25, the highest above 2e-2 / 10^0.5."""
    rows, bins, kw = _bins_0607(S, conv)
    kw.update(rule="R1.7b", fig="7a", claim="mu_eff(I): SH leaves CH below I = 2e-2, pair 0.607",
              source="210", paper="split below I = 2e-2 (within half a decade)",
              old_verdict=(old or {}).get("mu_eff SH/CH split, pair 0.607", "-"))
    if not bins:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                    note=f"{len(rows)} runs in the window, no bin with both models", **kw)]
    split = [b for b in bins if b["split"]]
    if not split:
        return [_mk(S, conv, ours="no split bin", err="-", verdict=DISAGREES,
                    note=_bins_txt(bins), **kw)]
    top = max(b["centre"] for b in split)
    ok = all(b["centre"] < P.I_SPLIT.value * 10 ** 0.25 for b in split) and \
        top > P.I_SPLIT.value / 10 ** 0.5
    return [_mk(S, conv, ours=f"highest split bin I ~ {top:.2g}", err="half-decade bins",
                verdict=AGREES if ok else DISAGREES,
                note=f"{len(split)} of {len(bins)} bins split; " + _bins_txt(bins), **kw)]


def fig7_runs(S, conv, U=0.01):
    """R1.7c's selection: ``(ch, sh, phi_c, why)``: one CH mu0 0.2 and one SH Vc 0.06 run of the
    same packing at U and the grid phi in (phi_c, 0.613] nearest 0.613 (phi_c of the pair at
    U = 0.01, else at 0.1: the mean of its two materials' that exist)."""
    pc = None
    for u in (0.01, 0.1):
        vals = [phic_state(S, m, v, u, conv) for m, v in (("CH", 0.2), ("SH", 0.06))]
        vals = [v[1] for v in vals if v[0] == "found"]
        if vals:
            pc = (float(np.mean(vals)), u)
            break
    if pc is None:
        return None, None, None, "no phi_c of the 0.607 pair at U = 0.01 or 0.1"
    ch = {(round(r["phi"], 4), r.get("seed")): r for r in S.material("CH", 0.2, U)}
    sh = {(round(r["phi"], 4), r.get("seed")): r for r in S.material("SH", 0.06, U)}
    both = [k for k in ch if k in sh and pc[0] < phi_of(ch[k], conv) <= P.WINDOW_0607["phi"][1]]
    if not both:
        return None, None, pc, f"no CH/SH runs of one packing at U = {U:g} in (phi_c, 0.613]"
    k = min(both, key=lambda k: (abs(phi_of(ch[k], conv) - P.WINDOW_0607["phi"][1]), k[1]))
    return ch[k], sh[k], pc, ""


def _onpoint(ch, sh):
    ok = abs(math.log10(sh["I"] / P.I_ALPHA_SH.value)) <= 0.5 and \
        abs(math.log10(ch["I"] / P.I_BETA_CH.value)) <= 0.5
    return ok, f"I = {ch['I']:.3g} (CH), {sh['I']:.3g} (SH); paper 1.35e-5, 3.05e-5"


def _series_rows(S, conv, ch, sh, role, old, where):
    """R1.7d-f on one CH/SH pair of runs."""
    on, itxt = _onpoint(ch, sh)
    lab = "" if on else "off-point: "
    phitxt = f"{phi_of(ch, conv):.4f}"
    out = []
    for rule, run, want, claim, src in (("R1.7d", sh, True, "alpha (SH) quakes", "233"),
                                        ("R1.7e", ch, False, "beta (CH) is smooth", "233")):
        q = run.get("quake")
        kw = dict(rule=rule, fig="7b" if rule == "R1.7d" else "7c", claim=claim, source=src,
                  paper="quaking" if want else "no quaking", models=mat(run["model"],
                  run["mu0"] if run["model"] == "CH" else run["Vc"]), phi=phitxt,
                  U=f"{run['U']:g}", role=role,
                  old_verdict=old.get("time series: SH quakes, CH smooth", "-"))
        if q is None:
            out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED,
                           note=f"no quake verdict of {run['run']}", **kw))
            continue
        out.append(_mk(S, conv, ours="quaking" if q.quaking else "not quaking", err="-",
                       verdict=AGREES if q.quaking == want else DISAGREES,
                       note=f"{lab}{q.label}: {q.detail}; {itxt}; {where}", **kw))
    ratio = ch["szz"] / sh["szz"]
    err = ratio * math.hypot(ch["szz_se"] / ch["szz"], sh["szz_se"] / sh["szz"])
    lo, hi, line = P.STRESS_RATIO
    out.append(_mk(S, conv, rule="R1.7f", fig="7b-c", claim="CH stress almost five times SH's",
                   source=line, paper="almost five: [4.5, 5.5]", ours=f(ratio, ".3f"),
                   err=f(err, ".2g"), verdict=about(ratio, err, lo, hi),
                   models="CH mu0 0.2; SH Vc 0.06", phi=phitxt, U=f"{ch['U']:g}", role=role,
                   old_verdict=old.get("time series stress ratio CH/SH", "-"),
                   note=f"{lab}ratio +- 2 se = [{ratio - 2 * err:.2f}, {ratio + 2 * err:.2f}]; "
                   f"{itxt}; {where}"))
    return out


def r1_7c(S, conv, old=None):
    """R1.7c-f: points alpha and beta at U = 0.01 (R1.7c), their quaking (R1.7d-e) and the
    stress ratio (R1.7f); the former point (U = 0.1, phi 0.62 centre, quake-quick-U0.1) as
    secondary rows."""
    old = old or {}
    ch, sh, pc, why = fig7_runs(S, conv)
    kw = dict(rule="R1.7c", fig="7", claim="alpha and beta at the paper's point", source="224, 226, 233",
              paper="I = 3.05e-5 (SH), 1.35e-5 (CH)", models="CH mu0 0.2; SH Vc 0.06")
    out = []
    if ch is None:
        out.append(_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, phi="(phi_c, 0.613]",
                       U="0.01", note=why + (f" (phi_c {pc[0]:.4f} at U = {pc[1]:g})" if pc else ""),
                       **kw))
        for rule, fig, claim, paper, oldk in (
                ("R1.7d", "7b", "alpha (SH) quakes", "quaking", "time series: SH quakes, CH smooth"),
                ("R1.7e", "7c", "beta (CH) is smooth", "no quaking", "time series: SH quakes, CH smooth"),
                ("R1.7f", "7b-c", "CH stress almost five times SH's", "almost five: [4.5, 5.5]",
                 "time series stress ratio CH/SH")):
            out.append(_mk(S, conv, rule=rule, fig=fig, claim=claim,
                           source="235" if rule == "R1.7f" else "233", paper=paper, ours="-",
                           err="-", verdict=NOT_REACHED, models="CH mu0 0.2; SH Vc 0.06",
                           phi="(phi_c, 0.613]", U="0.01", note="R1.7c: " + why,
                           old_verdict=old.get(oldk, "-")))
    else:
        on, itxt = _onpoint(ch, sh)
        out.append(_mk(S, conv, ours="at the point" if on else "off-point", err="-",
                       verdict=AGREES if on else DISAGREES, phi=f"{phi_of(ch, conv):.4f}",
                       U="0.01", note=f"{itxt}; seed {ch.get('seed')}; phi_c {pc[0]:.4f} "
                       f"(U = {pc[1]:g})", **kw))
        out += _series_rows(S, conv, ch, sh, "primary", old, f"{ch['run']}, {sh['run']}")
    # the former point: U = 0.1, the quake-quick-U0.1 pair
    prev = [r for r in S.rows if r["campaign"] == "quake-quick-U0.1"]
    pch = [r for r in prev if r["model"] == "CH"]
    psh = [r for r in prev if r["model"] == "SH"]
    if pch and psh:
        out += _series_rows(S, conv, pch[0], psh[0], "secondary: U = 0.1 (former point)", old,
                            "quake-quick-U0.1")
    return out


# ---- Fig. 8: state diagrams ---------------------------------------------------------------------------

def _vc_phic(S, vc, u, conv):
    st = phic_state(S, "SH", vc, 1.0 if u == 100 else u, conv)
    return (st[1], st[2]) if st[0] == "found" else None


def sh_quake_rows(S, U):
    return [r for r in S.rows if r["model"] == "SH" and math.isclose(r["U"], U) and "quake" in r]


def _szz_label(rs):
    n = sum(r["quake"].label == "szz only" for r in rs)
    return f"szz only: {n} of {len(rs)} runs" if n else "szz, Z, eel: every run"


def r1_8a(S, conv, old=None):
    """R1.8a: no quaking SH run at phi <= phi_c (within 2 se counts as above), >= 1 quaking
    run in all, at U = 0.01, 1, 100."""
    above = below = 0
    nrun, nophic, bad = 0, 0, []
    for u in (0.01, 1.0, 100.0):
        for r in sh_quake_rows(S, u):
            pc = _vc_phic(S, r["Vc"], u, conv)
            if pc is None:
                nophic += 1
                continue
            nrun += 1
            if r["quake"].quaking:
                if phi_of(r, conv) <= pc[0] - Z_MAX * pc[1]:
                    below += 1
                    bad.append(r["run"])
                else:
                    above += 1
    rs = [r for u in (0.01, 1.0, 100.0) for r in sh_quake_rows(S, u)]
    kw = dict(rule="R1.8a", fig="8", claim="quaking only above phi_c", source="271, 253",
              paper="none below phi_c", models="SH, Vc with a phi_c", phi="all",
              U=speeds_text({r["U"] for r in rs}),
              old_verdict=(old or {}).get("state diagram: quaking only above phi_c", "-"))
    if above + below == 0:
        return [_mk(S, conv, ours=f"0 quaking of {nrun}", err="-", verdict=DISAGREES if nrun
                    else NOT_REACHED, note="no quaking run" + f"; {_szz_label(rs)}", **kw)]
    return [_mk(S, conv, ours=f"{below} of {above + below} quaking runs below phi_c", err="-",
                verdict=AGREES if below == 0 else DISAGREES,
                note=f"{nrun} SH runs with a phi_c of their Vc ({nophic} without, left out); "
                f"{_szz_label(rs)}" + (f"; below: {', '.join(bad[:4])}" if bad else ""), **kw)]


def phi_bins(rs, conv, n=5):
    ph = [phi_of(r, conv) for r in rs]
    lo, hi = min(ph), max(ph)
    edges = np.linspace(lo, hi + 1e-12, n + 1)
    return [min(int(np.searchsorted(edges, x, side="right")) - 1, n - 1) for x in ph]


def r1_8b(S, conv, old=None):
    """R1.8b: quaking only at intermediate slipperiness: per U with >= 3 Vc, in every phi bin
    (R1.8a.1: the five of Fig. 8) that has a quaking run above phi_c, the smallest and the
    largest slipperiness tested do not quake. R1.8b.1: judged at U = 0.01 and 1; the U = 100
    row as written is kept, superseded."""
    out = []
    for u in (0.01, 1.0, 100.0):
        allr = sh_quake_rows(S, u)
        rs = [r for r in allr for pc in [_vc_phic(S, r["Vc"], u, conv)]
              if pc is not None and phi_of(r, conv) > pc[0]]
        vcs = sorted({r["Vc"] for r in rs})
        kw = dict(rule="R1.8b", fig="8", claim="quaking only at intermediate slipperiness",
                  source="269", paper="intermediate only", models="SH, Vc " + ", ".join(
                      f"{v:g}" for v in vcs), phi="above phi_c", U=f"{u:g}",
                  old_verdict=(old or {}).get(
                      "state diagram: quaking only at intermediate slipperiness", "-")
                  if u == 1.0 else "-")
        if u == 100.0:
            # R1.8b.1 (rules.md, Changes): as written R1.8b also selects U = 100, where the
            # paper has no quaking regime; that row is kept, superseded, counted apart
            kw["role"] = "superseded by R1.8b.1"
        if len(vcs) < 3:
            out.append(_mk(S, conv, ours=f"{len(vcs)} Vc", err="-", verdict=NOT_REACHED,
                           note=f"needs >= 3 Vc with a phi_c and runs above it at U = {u:g}",
                           **kw))
            continue
        bins = phi_bins(allr, conv)
        bin_of = {id(r): b for r, b in zip(allr, bins)}
        quaking = [r for r in rs if r["quake"].quaking]
        if not quaking:
            out.append(_mk(S, conv, ours="no quaking run", err="-", verdict=DISAGREES,
                           note=f"{len(rs)} runs above phi_c; {_szz_label(rs)}", **kw))
            continue
        fails, txt = [], []
        for b in sorted({bin_of[id(r)] for r in quaking}):
            inb = [r for r in rs if bin_of[id(r)] == b]
            smin = min(r["slipperiness"] for r in inb)
            smax = max(r["slipperiness"] for r in inb)
            ends = [r for r in inb if r["slipperiness"] in (smin, smax) and r["quake"].quaking]
            qs = sorted({r["Vc"] for r in inb if r["quake"].quaking})
            txt.append(f"bin {b}: quaking Vc {', '.join(f'{v:g}' for v in qs)} of "
                       f"{', '.join(f'{v:g}' for v in sorted({r['Vc'] for r in inb}))}")
            if ends:
                fails.append(b)
        out.append(_mk(S, conv, ours=f"{len(fails)} phi bins with quaking at an end", err="-",
                       verdict=AGREES if not fails else DISAGREES,
                       note="; ".join(txt) + f"; {_szz_label(rs)}", **kw))
    return out


def cells(rs, conv, bins):
    """(phi bin, Vc) -> quaking (at least half its runs)."""
    c = defaultdict(list)
    for r, b in zip(rs, bins):
        c[(b, r["Vc"])].append(r["quake"].quaking)
    return {k: sum(v) >= len(v) / 2 for k, v in c.items()}


def r1_8c(S, conv, old=None):
    """R1.8c: the quaking fraction of (phi bin, Vc) cells above phi_c falls from U = 0.01
    to 1, on the Vc present at both (>= 3)."""
    per = {}
    for u in (0.01, 1.0):
        allr = sh_quake_rows(S, u)
        per[u] = (allr, [r for r in allr for pc in [_vc_phic(S, r["Vc"], u, conv)]
                         if pc is not None and phi_of(r, conv) > pc[0]])
    common = sorted({r["Vc"] for r in per[0.01][1]} & {r["Vc"] for r in per[1.0][1]})
    kw = dict(rule="R1.8c", fig="8", claim="the quaking regime narrows from U = 0.01 to 1",
              source="39, 253", paper="f(0.01) > f(1)",
              models="SH, Vc " + (", ".join(f"{v:g}" for v in common) or "-"),
              phi="above phi_c", U="0.01, 1",
              old_verdict=(old or {}).get(
                  "state diagram: quaking region narrows with U, gone at U = 100", "-"))
    if len(common) < 3:
        return [_mk(S, conv, ours=f"{len(common)} common Vc", err="-", verdict=NOT_REACHED,
                    note="needs >= 3 Vc above phi_c at both U = 0.01 and 1 (U = 0.01 has "
                    f"{len({r['Vc'] for r in per[0.01][1]})})", **kw)]
    fr = {}
    for u, (allr, rs) in per.items():
        rs = [r for r in rs if r["Vc"] in common]
        bins = phi_bins(allr, conv)
        bmap = {id(r): b for r, b in zip(allr, bins)}
        c = cells(rs, conv, [bmap[id(r)] for r in rs])
        n = len(c)
        fq = sum(c.values()) / n
        fr[u] = (fq, math.sqrt(fq * (1 - fq) / n) if n else math.inf, n)
    d = fr[0.01][0] - fr[1.0][0]
    se = math.hypot(fr[0.01][1], fr[1.0][1])
    v = AGREES if d > Z_MAX * se else DISAGREES if -d > Z_MAX * se else INCONCLUSIVE
    return [_mk(S, conv, ours=f"f(0.01) = {fr[0.01][0]:.2f} of {fr[0.01][2]}, f(1) = "
                f"{fr[1.0][0]:.2f} of {fr[1.0][2]}", err=f(se, ".2g"), verdict=v, note="", **kw)]


def r1_8d(S, conv, old=None):
    """R1.8d: no quaking at U = 100 (>= 10 SH runs)."""
    rs = sh_quake_rows(S, 100.0)
    nq = sum(r["quake"].quaking for r in rs)
    kw = dict(rule="R1.8d", fig="8c", claim="no quaking at U = 100", source="39, 253",
              paper="none quake", models="SH, every Vc", phi="all", U="100",
              old_verdict=(old or {}).get(
                  "state diagram: quaking region narrows with U, gone at U = 100", "-"))
    if len(rs) < 10:
        return [_mk(S, conv, ours=f"{len(rs)} runs", err="-", verdict=NOT_REACHED,
                    note="needs >= 10 SH runs with a quake verdict at U = 100", **kw)]
    return [_mk(S, conv, ours=f"{nq} of {len(rs)} quake", err="-",
                verdict=AGREES if nq == 0 else DISAGREES, note=_szz_label(rs), **kw)]


def r1_8e(S, conv):
    """R1.8e: every SH run at U = 100 has I > 2e-2."""
    rs = [r for r in S.rows if r["model"] == "SH" and r["U"] == 100.0]
    kw = dict(rule="R1.8e", fig="8c", claim="collisional everywhere at U = 100", source="253",
              paper="I > 2e-2 everywhere", models="SH, every Vc", phi="all", U="100")
    if not rs:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note="no SH run at U = 100",
                    **kw)]
    low = [r for r in rs if not r["I"] > P.I_SPLIT.value]
    return [_mk(S, conv, ours=f"I >= {min(r['I'] for r in rs):.3g}; {len(low)} of {len(rs)} "
                "at I <= 2e-2", err="-", verdict=AGREES if not low else DISAGREES,
                note=(f"lowest: {min(rs, key=lambda r: r['I'])['run']}" if low else ""), **kw)]


def r1_8f(S, conv):
    """R1.8f: CH runs at U <= 1 above their phi_c: at most 5 % quake."""
    rs = []
    nophic = 0
    for r in S.rows:
        if r["model"] != "CH" or r["U"] > 1 or "quake" not in r:
            continue
        st = phic_state(S, "CH", r["mu0"], r["U"], conv)
        if st[0] != "found":
            nophic += 1
            continue
        if phi_of(r, conv) > st[1]:
            rs.append(r)
    kw = dict(rule="R1.8f", fig="7-8", claim="quaking is a feature of SH: CH smooth", source="269, 233",
              paper="<= 5 % of CH runs quake", models="CH, every mu0", phi="above phi_c",
              U=speeds_text({r["U"] for r in rs}))
    if not rs:
        return [_mk(S, conv, ours="-", err="-", verdict=NOT_REACHED, note="no CH run", **kw)]
    nq = [r for r in rs if r["quake"].quaking]
    by = defaultdict(lambda: [0, 0])
    for r in rs:
        by[r["mu0"]][0] += r["quake"].quaking
        by[r["mu0"]][1] += 1
    return [_mk(S, conv, ours=f"{len(nq)} of {len(rs)} quake ({100 * len(nq) / len(rs):.0f} %)",
                err="-", verdict=AGREES if len(nq) <= 0.05 * len(rs) else DISAGREES,
                note="by mu0: " + ", ".join(f"{m:g}: {a}/{b}" for m, (a, b) in sorted(by.items()))
                + f"; {nophic} CH runs without a phi_c at their U left out; {_szz_label(rs)}",
                **kw)]


#: every rule function, in the order of rules.md; those taking ``old`` get the former
#: claims.tsv's verdicts by its claim names
RULES = (r1_1a, r1_2a, r1_2b, r1_2c, r1_2d, r1_2e, r1_2f, r1_2g, r1_2h, r1_2i, r1_2j,
         r1_3a, r1_3b, r1_3c, r1_3d, r1_4a, r1_4b, r1_4c, r1_4d, r1_4e, r1_6a, r1_6b, r1_7a, r1_7b,
         r1_7c, r1_8a, r1_8b, r1_8c, r1_8d, r1_8e, r1_8f)
#: the rules judged on the N = 2000 scene too (R1.0 Scene): those its campaign selects
RULES_N2000 = (r1_1a, r1_2b, r1_3a, r1_7a, r1_7b)


def judge(S, conv, old=None, rules=RULES):
    """Every row of the ``rules`` on one scene and convention."""
    import inspect
    out = []
    for fn in rules:
        if "old" in inspect.signature(fn).parameters:
            out += fn(S, conv, old=old)
        else:
            out += fn(S, conv)
    return out


def counts(rows):
    """Verdict counts of the primary rows (inner, N = 500, role primary)."""
    c = {v: 0 for v in VERDICTS}
    for r in rows:
        if r.role == "primary" and r.convention == "inner" and r.verdict in c:
            c[r.verdict] += 1
    return c
