"""``study/tables/claims.tsv`` (every rule row, both conventions) and the verdict columns of
``study/tables/phic.tsv`` (``rule paper source verdict``)."""

import math

from . import paper as P
from . import rules as R
from .data import CONVENTIONS, contact_of, read_tsv


def old_verdicts(path):
    """``{claim: verdict}`` of the former claims.tsv (commit 56a7c85)."""
    return {r["claim"]: r["verdict"] for r in read_tsv(path)}


def claim_rows(studies, old):
    """Every row: the quick scene in both conventions, then N = 2000 (its rules)."""
    out = []
    for conv in CONVENTIONS:
        for S in studies:
            rules = R.RULES if S.scene == "quick" else R.RULES_N2000
            out += R.judge(S, conv, old if conv == "inner" and S.scene == "quick" else None,
                           rules)
    return out


def write_claims(rows, path):
    from .rules_r2 import finding_of     # the R2 finding each row restates (rules.md R2.0)
    with open(path, "w") as fh:
        fh.write("# " + "\t".join(R.COLUMNS + ("finding",)) + "\n")
        for r in rows:
            fh.write("\t".join(c.replace("\t", " ") for c in r.cells() + [finding_of(r)]) + "\n")


def _phic_paper(model, v, U, contact=(1.5e7, 1.5e5)):
    """``(rule, Value)`` of a phic.tsv row: the pair value (R1.2b) at U <= 1 for the default
    contact, Table 1's case (R1.3a) for its Vc and contact; None otherwise."""
    if U > 1:
        return None
    if model == "SH" and contact != (1.5e7, 1.5e5):
        for case, (vc, kn, gn, pv) in P.TABLE1.items():
            if math.isclose(v, vc) and (kn, gn) == contact:
                return "R1.3a", pv
        return None
    for p in P.PAIRS:
        if (model == "CH" and math.isclose(v, p.mu0)) or (model == "SH" and math.isclose(v, p.vc)):
            return "R1.2b", p.phic
    if model == "SH":
        for case, (vc, kn, gn, pv) in P.TABLE1.items():
            if math.isclose(v, vc) and kn == 1.5e7:
                return "R1.3a", pv
    return None


def phic_verdict_columns(raw, studies):
    """``raw``: the lines of ``phic-results``' table (header first). Returns the lines with
    ``rule paper source verdict`` inserted before ``status``."""
    hdr = raw[0].lstrip("#").strip().split("\t")
    i = hdr.index("status")
    out = ["# " + "\t".join(hdr[:i] + ["rule", "paper", "source", "verdict"] + hdr[i:])]
    by_scene = {S.scene: S for S in studies}
    for ln in raw[1:]:
        if not ln.strip():
            continue
        f = ln.split("\t")
        r = dict(zip(hdr, f))
        model, U = r["model"], float(r["U"])
        v = float(r["mu0"] if model == "CH" else r["Vc"])
        got = _phic_paper(model, v, U, contact_of(r))
        if U >= 10:
            cols = ["R1.2j", "none stated", "248, 253", "- (reported, not judged)"]
        elif r.get("prep", "frictionless") != "frictionless":
            cols = ["-", got[1].text() if got else "-", got[1].line if got else "-",
                    "- (prep = own: no rule)"]
        elif got is None:
            cols = ["-", "-", "-", "-"]
        else:
            rule, pv = got
            if r["phi_c"] == "-":
                verdict = R.DISAGREES if r["status"].startswith("NoPeakError") else R.NOT_REACHED
            else:
                verdict = R.by_pull(R.pull(float(r["phi_c"]), float(r["err"]), pv.value, pv.se))
                S = by_scene.get(r["scene"])
                if model == "SH" and v == 6000.0 and S is not None and R.runs_identical(S, U)[1]:
                    verdict = R.IDENTITY
            cols = [rule, pv.text(), pv.line, verdict]
        out.append("\t".join(f[:i] + cols + f[i:]))
    return out
