"""``cd study && /usr/bin/python3 -m stribeck_study COMMAND ...``: what the Snakefile's jobs
and targets run (``snakemake phic|claims|figures|report|cpu|...``, study/README.md).

- campaigns: ``check|list|cost DIR`` (a definition checked; its runs, done or pending, in the
  order they run; the pending core-hours);
- ``rows [DIR...]``: the rows of runs.tsv without a row file (appended by a runner before
  row files), each into its row file ROWS/RUN.tsv; idempotent (default: every campaign);
- jobs of a campaign: ``code WORK BUILD``, ``pack DIR WORK PACKS PACKING``, ``run DIR WORK
  PACKS RUN``, ``checkpoint DIR WORK``, ``sync DIR WORK``, ``quakes DIR WORK`` (runs.py);
- from the committed tables (nothing is run): ``phic`` (study/tables/phic.tsv), ``claims``
  (claims.tsv), ``figures [--which phic|rheology]``, ``report`` (the generated parts of
  results.md, between its ``<!-- generated: NAME -->`` and ``<!-- end -->`` lines);
- tables results.md quotes, and costs (diagnostics.py): ``cause``, ``window-xi``,
  ``fig7-u001``, ``cpu [RUNS_DIR]``, ``sessions``.
"""

import argparse
import glob
import os
import signal
import sys

from . import campaign as C
from . import data, diagnostics, runs, tables

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
JOBS = {"code": 2, "pack": 4, "run": 4, "checkpoint": 2, "sync": 2, "quakes": 2}


def _studies(top, phic=None):
    return [data.load(top, "quick", phic), data.load(top, "paper", phic)]


def _campaign(path):
    try:
        return C.load(path)
    except C.CampaignError as e:
        print("\n".join(f"campaign: ERROR: {ln}" for ln in str(e).splitlines()), file=sys.stderr)
        sys.exit(2)


def _put(path, text):
    with open(path + ".tmp", "w") as fh:
        fh.write(text)
    os.replace(path + ".tmp", path)


def main(argv=None):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)   # `... list DIR | head`: no traceback
    ap = argparse.ArgumentParser(prog="stribeck_study", description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("command", choices=("check", "list", "cost", *JOBS, "rows", "phic", "claims", "figures",
                                        "report", "cause", "window-xi", "fig7-u001", "cpu", "sessions"))
    ap.add_argument("args", nargs="*")
    ap.add_argument("--which", choices=("all", "phic", "rheology"), default="all",
                    help="figures: Figs. 1-2 (phic), 4-8 (rheology) or all")
    ap.add_argument("--dt", type=float, default=3.6e-5, help="cost: the timestep (s)")
    ap.add_argument("--us", type=float, default=0.2, help="cost: microseconds per atom-step")
    ap.add_argument("-o", "--output", help="phic: the table (default study/tables/phic.tsv)")
    a = ap.parse_args(argv)
    st = os.path.join(TOP, "study")
    if a.command in ("check", "list", "cost"):
        if len(a.args) != 1:
            ap.error(f"{a.command} DIR|YAML")
        camp = _campaign(a.args[0])
        if a.command == "check":
            print(f"campaign {camp['name']}: {len(camp['definition']['materials'])} materials, "
                  f"{len(camp['runs'])} runs, {len(C.pending(camp))} pending (table {camp['table']})")
        elif a.command == "list":
            done = C.done(camp)
            for r in C.ordered(camp, camp["runs"]):
                print(r["name"], "done" if r["name"] in done else "pending")
        else:
            print(C.cost_line(camp, a.dt, a.us))
        return 0
    if a.command in JOBS:
        if len(a.args) != JOBS[a.command]:
            ap.error(f"{a.command}: {JOBS[a.command]} arguments")
        if a.command == "code":
            runs.code(*a.args)
        else:
            getattr(runs, {"quakes": "requake"}.get(a.command, a.command))(_campaign(a.args[0]), *a.args[1:])
        return 0
    if a.command == "rows":
        # rows appended to runs.tsv by a runner before row files: each into its row file
        for d in a.args or sorted(glob.glob(os.path.join(st, "campaigns", "*", "campaign.yaml"))):
            runs.convert(_campaign(d))
        return 0
    if a.command == "phic":
        raw = tables.phic_raw(a.args or tables.phic_campaigns(TOP))
        # the phi_c values are the raw table's: the studies need only the rows (identities)
        out = tables.phic_verdict_columns(raw, _studies(TOP, os.devnull))
        _put(a.output or os.path.join(st, "tables", "phic.tsv"), "".join(ln + "\n" for ln in out))
        return 0
    if a.command == "claims":
        old = tables.old_verdicts(os.path.join(st, "tables", "claims-56a7c85.tsv"))
        rows = tables.claim_rows(_studies(TOP), old)
        tables.write_claims(rows, os.path.join(st, "tables", "claims.tsv"))
        from .rules import counts
        print("claims.tsv: " + ", ".join(f"{v} {k}" for k, v in counts(rows).items()) + " (primary rows)",
              file=sys.stderr)
        return 0
    if a.command == "figures":
        from . import figures
        fn = {"all": figures.all_figures, "phic": figures.phic_figures,
              "rheology": figures.rheology_figures}[a.which]
        fn(_studies(TOP)[0], os.path.join(st, "figures"))
        return 0
    if a.command == "report":
        from . import report
        report.rewrite(os.path.join(st, "results.md"), os.path.join(st, "tables"))
        return 0
    getattr(diagnostics, a.command.replace("-", "_"))(*a.args)
    return 0
