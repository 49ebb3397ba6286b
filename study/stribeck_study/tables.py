"""``study/tables/claims.tsv`` (every rule row, both conventions) and ``study/tables/phic.tsv``
(phi_c per campaign, material, speed and convention, by the package's ``phic``, with the
verdict columns ``rule paper source verdict``)."""

import glob
import math
import os

from . import paper as P
from . import rules as R
from .campaign import SCENE_N
from .data import CONVENTIONS, analysis_table, contact_of, definition, read_tsv

#: the columns of phic.tsv before the verdict columns (status stays last)
PHIC_COLUMNS = ("model mu0 Vc lambda_SH U scene N convention phi_c err significance runs prep "
                "campaign Kn gamman status").split()


def phic_campaigns(top):
    """The campaign folders phic.tsv reads: ``phic-*`` and ``table1-*`` with a definition and
    rows (in the order of their paths, each ending in '/')."""
    dirs = [d for pat in ("phic-*", "table1-*")
            for d in sorted(glob.glob(os.path.join(top, "study", "campaigns", pat, "")))]
    return [d.rstrip("/") for d in dirs if os.path.isfile(os.path.join(d, "campaign.yaml"))
            and os.path.isfile(os.path.join(d, "runs.tsv")) and os.path.getsize(os.path.join(d, "runs.tsv"))]


def phic_raw(dirs):
    """phi_c of each campaign of ``dirs`` in both conventions (the package's ``phic`` on its
    runs.tsv), one line per curve, the columns PHIC_COLUMNS (header first)."""
    out = ["# " + "\t".join(PHIC_COLUMNS)]
    for d in dirs:
        camp = definition(d)
        for conv in ("centre", "inner"):
            lines = analysis_table("phic", "-q", os.path.join(d, "runs.tsv"), "--convention", conv)
            if not lines:
                raise SystemExit(f"phic: {d}: the analysis' phic failed (above)")
            hdr = [h.strip() for h in lines[0].lstrip("#").split("\t")]
            extra = dict(scene=camp["scene"], N=str(SCENE_N[camp["scene"]]), convention=conv,
                         prep=camp["prep"], campaign=os.path.basename(d))
            for ln in lines[1:]:
                if ln.startswith("#"):
                    continue
                r = dict(zip(hdr, ln.split("\t")), **extra)
                out.append("\t".join(r[c] for c in PHIC_COLUMNS))
    return out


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
    with open(path, "w") as fh:
        fh.write("# " + "\t".join(R.COLUMNS) + "\n")
        for r in rows:
            fh.write("\t".join(c.replace("\t", " ") for c in r.cells()) + "\n")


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
