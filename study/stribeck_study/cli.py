"""``cd study && /usr/bin/python3 -m stribeck_study COMMAND``: the study's tables, figures
and report from the committed tables (nothing is run).

Commands (paths relative to the repository; ``--top`` is the repository, default ``..``):

- ``phic-verdicts < raw > study/tables/phic.tsv``: add ``rule paper source verdict`` to the
  phi_c table that ``study/scripts/phic-results`` computes;
- ``claims``: ``study/tables/claims.tsv`` (every rule of rules.md, both conventions);
- ``figures``: ``study/figures/fig{1,2,4,5,6,7,8}_*.png``;
- ``findings``: ``study/tables/findings.tsv`` (rule set R2: one row per finding and
  convention) and the counts of its verdicts;
- ``report``: the generated parts of ``study/results.md``, between its
  ``<!-- generated: NAME -->`` and ``<!-- end -->`` lines;
- ``calibrate``: the quake detector Q2's calibration (rules.md R2.Q) on the held-out runs,
  ``study/tables/quake-calibration.tsv``.
"""

import argparse
import os
import sys

from . import data, tables


def _studies(top, phic=None):
    return [data.load(top, "quick", phic), data.load(top, "paper", phic)]


def main(argv=None):
    ap = argparse.ArgumentParser(prog="stribeck_study", description=__doc__.split("\n")[0])
    ap.add_argument("command", choices=("phic-verdicts", "claims", "figures", "report",
                                        "findings", "calibrate"))
    ap.add_argument("--which", choices=("all", "phic", "rheology"), default="all",
                    help="figures: Figs. 1-2 (phic), 4-8 (rheology) or all")
    ap.add_argument("--top", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                  "..", ".."),
                    help="the repository (default: the one holding this package)")
    a = ap.parse_args(argv)
    top = os.path.abspath(a.top)
    st = os.path.join(top, "study")
    if a.command == "phic-verdicts":
        raw = sys.stdin.read().splitlines()
        # the phi_c values come from stdin: the studies need only the rows (identities)
        studies = _studies(top, os.devnull)
        for ln in tables.phic_verdict_columns(raw, studies):
            print(ln)
        return 0
    if a.command == "calibrate":
        from . import quake_calibration as qc
        text, chosen = qc.report(top, os.path.join(st, "tables", "quake-calibration.tsv"))
        print(text, end="")
        print("chosen: " + (" ".join(f"{k}={v:g}" for k, v in chosen.items()) if chosen
                            else "none within the bounds"), file=sys.stderr)
        return 0
    studies = _studies(top)
    if a.command == "claims":
        old = tables.old_verdicts(os.path.join(st, "tables", "claims-56a7c85.tsv"))
        rows = tables.claim_rows(studies, old)
        tables.write_claims(rows, os.path.join(st, "tables", "claims.tsv"))
        from .rules import counts
        c = counts(rows)
        print("claims.tsv: " + ", ".join(f"{v} {k}" for k, v in c.items()) + " (primary rows)",
              file=sys.stderr)
        return 0
    if a.command == "figures":
        from . import figures
        fn = {"all": figures.all_figures, "phic": figures.phic_figures,
              "rheology": figures.rheology_figures}[a.which]
        fn(studies[0], os.path.join(st, "figures"))
        return 0
    if a.command == "findings":
        from . import rules_r2
        rows = rules_r2.judge(studies[0], rules_r2.Ctx(
            mid=data.load(top, "mid"), paper=studies[1]))
        rules_r2.write(rows, os.path.join(st, "tables", "findings.tsv"))
        print("\n".join(rules_r2.summary(rows)))
        return 0
    if a.command == "report":
        from . import report
        for f in ("results.md", "results-r1.md"):
            report.rewrite(os.path.join(st, f), os.path.join(st, "tables"))
        return 0
    return 2
