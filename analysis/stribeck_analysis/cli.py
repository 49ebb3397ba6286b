"""Command line: ``stribeck-analysis COMMAND RUNS... [options]`` (the console script of
the installed package) or ``python3 -m stribeck_analysis COMMAND RUNS... [options]``.

RUNS are run prefixes (``PREFIX`` of ``PREFIX.params`` + ``PREFIX.series``) or the paths of
their ``.params`` files. Results are printed to stdout as tab-separated tables whose first
line starts with ``#`` and names the columns; progress and warnings go to stderr.

``until-precise --tol T [options] -- LMP -in in.shear -var ...`` takes no RUNS: it runs the
shear deck for longer windows until its means are precise (:mod:`stribeck_analysis.stopping`).
"""

import argparse
import math
import sys

import numpy as np

from . import quake as qk
from .collapse import collapse
from .curves import CURVE_KEYS, curves
from .phic import PhiCError, phic_samples_needed
from .readers import FormatError, load_run
from .rheology import mu_of_I, plateau
from .statediagram import phic_points, state_grid
from .stopping import StopError, until_precise
from .summary import phi_inner, summarize
from .tables import read_table


def _fmt(v):
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        return f"{v:.6g}"
    return str(v)


def _table(header, rows, out=None):
    out = out or sys.stdout
    print("# " + "\t".join(header), file=out)
    for r in rows:
        print("\t".join(_fmt(v) for v in r), file=out)


def _load(paths, quiet=False, tables=False):
    runs, n = [], len(paths)
    step = max(1, math.ceil(n / 10))
    for i, p in enumerate(paths, 1):
        if str(p).endswith(".tsv"):
            if not tables:
                raise ValueError(f"{p}: only the phic command reads campaign tables; give "
                                 "the runs' PREFIX.params for this one")
            runs.extend(read_table(p))
            continue
        runs.append(load_run(p))
        if n > 10 and not quiet and (i % step == 0 or i == n):
            print(f"read {i}/{n} runs", file=sys.stderr)
    return runs


def _quake_kw(a):
    return dict(k=a.k, frac=a.frac, min_events=a.min_events, asym=a.asym,
                min_rate=a.min_rate)


def cmd_summary(a, runs):
    hdr = ("run model phi U Vc mu0 seed n strain_window Z Z_se xi_Z szz szz_se sxz sxz_se "
           "szz_bot szz_top sxz_bot sxz_top mu_eff mu_eff_se I sigma_star gdot_star "
           "slipperiness lambda_SH se_converged Kn gamman Z0 phi_inner").split()
    rows = []
    for s in map(summarize, runs):
        p = s.params
        conv = all(e.converged for e in (s.Z, s.szz, s.sxz, s.mu_eff))
        rows.append((s.prefix, p["model"], p["phi"], p["U"], p["Vc"], p["mu0"],
                     p.get("seed", "-"), s.n_samples, s.strain_window, s.Z.value, s.Z.se,
                     s.xi_Z, s.szz.value, s.szz.se, s.sxz.value, s.sxz.se, s.szz_bot.value,
                     s.szz_top.value, s.sxz_bot.value, s.sxz_top.value, s.mu_eff.value,
                     s.mu_eff.se, s.I.value, s.sigma_star.value, s.gdot_star, s.slip,
                     s.lambda_sh, conv, p["Kn"], p["gamman"], p.get("Z0", math.nan),
                     phi_inner(p)))
    _table(hdr, rows)


def _curve_title(k):
    mat = f"µ0 = {k['mu0']:g}" if k["model"] == "CH" else f"Vc = {k['Vc']:g} cm/s"
    return f"{k['model']}, {mat}, U = {k['U']:g} cm/s"


def cmd_phic(a, runs):
    from . import plots
    cs = curves([r if hasattr(r, "xi_Z_pieces") else summarize(r, a.pieces) for r in runs],
                a.convention)
    hdr = list(CURVE_KEYS) + "lambda_SH n_phi runs phi_c err err_stat err_spacing significance " \
                             "threshold samples_needed status".split()
    rows = []
    for c in cs:
        res, need = c.phic, "-"
        if res is not None and a.target:
            try:
                need = phic_samples_needed(res, a.target)
            except ValueError as e:
                print(f"warning: {e}", file=sys.stderr)
        vals = ((res.value, res.err, res.err_stat, res.err_spacing, res.significance,
                 res.threshold) if res else ("-",) * 6)
        rows.append(tuple(c.key.values()) + (c.lambda_sh, len(c.table.phi), int(c.table.n.sum()))
                    + vals + (need, c.why))
    _table(hdr, rows)
    if a.verbose:
        for c in cs:
            tab = c.table
            print(f"# xi_Z table for {c.key}")
            _table("phi xi_Z_mean xi_Z_se n".split(), zip(tab.phi, tab.mean, tab.se, tab.n))
    if a.output:
        groups = [(_curve_title(c.key), c.key["model"], c.table, c.phic) for c in cs]
        plots.plot_xi_phic(groups, a.output)
    if a.trend:
        trend = [dict(model=c.key["model"], mu0=c.key["mu0"], lambda_sh=c.lambda_sh,
                      U=c.key["U"], phic=c.phic.value, err=c.phic.err) for c in cs if c.phic]
        plots.plot_phic_trend(trend, a.trend)


def cmd_collapse(a, runs):
    from . import plots
    ss = [summarize(r) for r in runs]
    col = collapse([s.sigma_star.value for s in ss], [s.gdot_star for s in ss],
                   [s["phi"] for s in ss], a.phic, [s.sigma_star.se for s in ss])
    rows = []
    for name, fit in (("A", col.fit_A), ("B", col.fit_B)):
        n = int(np.sum(col.regime == name))
        vals = (fit.slope, fit.slope_se, fit.rms) if fit else ("-",) * 3
        spread = col.spread_B if name == "B" else "-"
        rows.append((name, n) + vals + (spread,))
    _table("regime n slope slope_se rms_decades spread_log10_S".split(), rows)
    if a.output:
        keep = [s for s in ss if abs(s["phi"] - a.phic) > 1e-9]
        plots.plot_collapse(col, [s["model"] for s in keep], a.output)


def cmd_rheology(a, runs):
    from . import plots
    ss = [summarize(r) for r in runs]
    I, mu, se, models = mu_of_I(ss)
    order = sorted(ss, key=lambda s: s.I.value)
    _table("run model phi U I mu_eff mu_eff_se".split(),
           [(s.prefix, s["model"], s["phi"], s["U"], s.I.value, s.mu_eff.value, s.mu_eff.se)
            for s in order])
    plat = plateau(I, mu, se, a.imax)
    _table("plateau mu_eff se n I_max chi2_dof".split(),
           [("plateau", plat.value, plat.se, plat.n, plat.I_max, plat.chi2_dof)])
    if a.output:
        plots.plot_mu_I(I, mu, se, models, plat, a.output)


def cmd_quake(a, runs):
    from . import plots
    res = [qk.run_quakes(r, a.signal, **_quake_kw(a)) for r in runs]
    rows = []
    for r, q in zip(runs, res):
        rel = q.rel_sizes
        med = float(np.median(rel)) if len(rel) else "-"
        mx = float(rel.max()) if len(rel) else "-"
        rows.append((r.prefix, r["model"], r["phi"], r["U"], r["Vc"], q.n_events,
                     q.strain_span, q.rate, med, mx, q.noise, q.quaking, q.n_rises))
    _table("run model phi U Vc events strain_span rate_per_strain median_rel_drop "
           "max_rel_drop noise quaking rises".split(), rows)
    if a.output:
        plots.plot_drop_sizes(res, [r.prefix for r in runs], a.output)


def cmd_statediagram(a, runs):
    from . import plots
    sh = [r for r in runs if r["model"] == "SH"]
    if len(sh) < len(runs):
        print(f"statediagram: skipping {len(runs) - len(sh)} CH run(s) "
              "(slipperiness 0)", file=sys.stderr)
    if not sh:
        raise SystemExit("statediagram: no SH runs")
    ss = [summarize(r) for r in sh]
    quaking = [qk.run_quakes(r, a.signal, **_quake_kw(a)).quaking for r in sh]
    phis = [s["phi"] for s in ss]
    prange = (min(phis), max(phis))
    panels, rows = [], []
    for u in sorted({s["U"] for s in ss}):
        idx = [i for i, s in enumerate(ss) if s["U"] == u]
        g = state_grid([phis[i] for i in idx], [ss[i].slip for i in idx],
                       [ss[i].I.value for i in idx], [quaking[i] for i in idx],
                       a.bins, prange)
        pts = phic_points([ss[i] for i in idx])
        panels.append((u, g, pts))
        for i, j in zip(*np.nonzero(g.count)):
            rows.append((u, g.phi_edges[i], g.phi_edges[i + 1], g.x[j], g.count[i, j],
                         g.log_I[i, j], g.quaking[i, j]))
        for x, pc in pts:
            print(f"# U = {u:g}: phi_c = {pc:.4f} at log10 slipperiness {x:.2f}")
    _table("U phi_lo phi_hi log10_slip runs log10_I quaking".split(), rows)
    if a.output:
        plots.plot_state_diagram(panels, a.output)


def _word(v):
    return "-" if v is None else ("yes" if v else "no")


def cmd_timeseries(a, runs):
    from . import plots
    kw = _quake_kw(a)
    res = [qk.run_quakes(r, a.signal, **kw) for r in runs]
    votes = [qk.vote(r, **kw) for r in runs]
    rows, means = [], []
    for r, q, v in zip(runs, res, votes):
        w = r.window
        mszz = float(r.wall_mean("szz")[w].mean())
        means.append(mszz)
        drops = q.sizes / abs(mszz) if q.n_events and mszz else []
        rows.append((r.prefix, r["model"], r["phi"], r["U"], summarize(r).I.value, mszz,
                     float(r.wall_mean("sxz")[w].mean()), q.n_events, q.quaking, q.rate,
                     float(np.median(drops)) if len(drops) else "-",
                     *(_word(v.by[s].quaking) if s in v.by else "-" for s in qk.VOTE_SIGNALS),
                     _word(v.quaking)))
    _table("run model phi U I mean_szz mean_sxz quake_events quaking events_per_strain "
           "median_drop_over_mean szz Z eel two_of_three".split(), rows)
    if a.compare_paper:
        _compare_paper(runs, votes, means)
    if a.output:
        plots.plot_timeseries(runs, res, a.output)


def _compare_paper(runs, votes, means):
    """What Fig. 7 of Lo & Tsai shows (its lines 233-235) beside what these runs show."""
    by = {r["model"]: (r, v, m) for r, v, m in zip(runs, votes, means)}
    print("# the paper (Lo & Tsai, lines 233-235, Fig. 7 at U = 0.01 cm/s, I ~ 1e-5): SH "
          "quakes (quasi-periodic growths and sudden drops of stress), CH is relatively smooth "
          "(occasional small drops), and CH's stress is almost five times SH's")
    if "CH" not in by or "SH" not in by:
        return
    (rc, vc, mc), (rs, vs, ms) = by["CH"], by["SH"]
    say = {True: "quakes", False: "does not quake", None: "has no verdict (a series missing)"}
    agree = vs.quaking is True and vc.quaking is False
    print(f"# these runs (U = {rs['U']:g} cm/s, phi = {rs['phi']:g}, I = "
          f"{summarize(rs).I.value:.2g} SH, {summarize(rc).I.value:.2g} CH): SH "
          f"{say[vs.quaking]}, CH {say[vc.quaking]} (two of sigma_zz, Z, elastic energy); "
          f"CH's mean sigma_zz is {mc / ms:.2f} times SH's")
    print("# so the runs " + ("agree with the paper on quaking" if agree else
                             "do not show the paper's contrast (SH quaking, CH smooth)") +
          ("" if 4.5 <= mc / ms <= 5.5 else "; the stress ratio is not 'almost five'"))


def cmd_until_precise(a):
    """Run the deck until precise; the table of its windows; 0 precise, 1 not at the max."""
    cmd = a.lmp[1:] if a.lmp[:1] == ["--"] else a.lmp
    ws = until_precise(cmd, a.tol, a.tolZ, a.strain_min, a.strain_max, a.strain_step, a.grow,
                       log=None if a.quiet else sys.stderr)
    _table("strain_sample start samples strain_window szz szz_se rse_szz szz_converged "
           "Z Z_se rse_Z Z_converged precise".split(),
           [(w.strain_sample, "resume" if w.resumed else "new", w.precision.n_samples,
             w.precision.strain_window, w.precision.szz.value, w.precision.szz.se,
             w.precision.rse_szz, w.precision.szz.converged, w.precision.Z.value,
             w.precision.Z.se, w.precision.rse_Z, w.precision.Z.converged,
             w.precision.precise) for w in ws])
    return 0 if ws[-1].precision.precise else 1


COMMANDS = {
    "summary": (cmd_summary, "per-run time averages with block-averaged errors"),
    "phic": (cmd_phic, "phi_c from the peak of xi_Z(phi), one curve per material/speed"),
    "collapse": (cmd_collapse, "rescale sigma*(gammadot*) by |phi-phi_c|; fit regimes A, B"),
    "rheology": (cmd_rheology, "mu_eff(I) and its low-I plateau"),
    "quake": (cmd_quake, "quake events, rate, drop sizes and verdict per run"),
    "statediagram": (cmd_statediagram, "phi x slipperiness state diagram per U (SH runs)"),
    "timeseries": (cmd_timeseries, "stress series of runs side by side + mean stresses"),
}


def build_parser():
    """The argparse parser of all commands."""
    ap = argparse.ArgumentParser(
        prog="stribeck-analysis",
        description="Analysis of GRANULAR-STRIBECK shear runs (see doc/analysis.md).")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (_, help_) in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        p.add_argument("runs", nargs="+", metavar="RUN",
                       help="run PREFIX (of PREFIX.params/PREFIX.series) or PREFIX.params"
                            + ("; or a campaign table TABLE.tsv" if name == "phic" else ""))
        p.add_argument("-o", "--output", metavar="PNG", help="write the figure here")
        p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
        if name in ("quake", "statediagram", "timeseries"):
            p.add_argument("--signal", default="szz",
                           help="series for quake detection: szz, sxz (wall means) or a "
                                "column such as Z, eel (default szz)")
            p.add_argument("--k", type=float, default=qk.K_NOISE,
                           help=f"drop >= k * step noise (default {qk.K_NOISE:g})")
            p.add_argument("--frac", type=float, default=qk.FRAC,
                           help=f"drop >= frac * peak value (default {qk.FRAC:g})")
            p.add_argument("--min-events", type=int, default=qk.MIN_EVENTS,
                           help=f"events for a 'quaking' verdict (default {qk.MIN_EVENTS})")
            p.add_argument("--asym", type=float, default=qk.ASYM,
                           help="a 'quaking' verdict needs this many times as many sudden "
                                f"drops as sudden rises (default {qk.ASYM:g})")
            p.add_argument("--min-rate", type=float, default=qk.MIN_RATE,
                           help="a 'quaking' verdict needs this many events per unit strain "
                                f"too (default {qk.MIN_RATE:g})")
        if name == "timeseries":
            p.add_argument("--compare-paper", action="store_true",
                           help="say what Fig. 7 of the paper shows beside what a CH and an "
                                "SH run show")
    up = sub.add_parser(
        "until-precise", help="run in.shear for longer windows until its means are precise",
        description="Runs the command (one run of examples/shear/in.shear) for a window of "
                    "--strain-min; while the relative standard error of <szz> (and of <Z>), "
                    "block-averaged as in the summary table, is not below --tol (--tolZ), "
                    "continues the same run from its restart file with a longer window, up "
                    "to --strain-max. Prints a table of the windows; exit status 0 when "
                    "precise, 1 when the largest window is not (doc/timestep.md).")
    up.add_argument("--tol", type=float, required=True,
                    help="wanted relative standard error of <szz>")
    up.add_argument("--tolZ", type=float, help="wanted relative standard error of <Z> too")
    up.add_argument("--strain-min", type=float, default=1.0,
                    help="the first window (strain, default 1)")
    up.add_argument("--strain-max", type=float, default=10.0,
                    help="the largest window (strain, default 10)")
    up.add_argument("--strain-step", type=float, default=0.1,
                    help="every window is a multiple of it (default 0.1)")
    up.add_argument("--grow", type=float, default=2.0,
                    help="largest ratio of two successive windows (default 2)")
    up.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    up.add_argument("lmp", nargs=argparse.REMAINDER, metavar="-- LMP ...",
                    help="the LAMMPS command of the run, without -var strain_sample and "
                         "-var resume (the driver sets them)")
    sp = sub.choices
    sp["phic"].add_argument("--pieces", type=int, default=1,
                            help="xi_Z of a run: mean over its window cut in N pieces "
                                 "(default 1: the whole window); a run is one sample")
    sp["phic"].add_argument("--convention", choices=("centre", "inner"), default="centre",
                            help="phi of Z0 between the wall centre planes less the wall "
                                 "grains (centre, default) or between the walls' inner "
                                 "surfaces (inner); doc/scenes.md")
    sp["phic"].add_argument("--target", type=float,
                            help="wanted error of phi_c: print samples per phi needed")
    sp["phic"].add_argument("--trend", metavar="PNG",
                            help="also draw phi_c vs mu0 (CH) and lambda_SH (SH)")
    sp["phic"].add_argument("-v", "--verbose", action="store_true",
                            help="print the xi_Z(phi) table of each curve")
    sp["collapse"].add_argument("--phic", type=float, required=True,
                                help="critical volume fraction to rescale with")
    sp["rheology"].add_argument("--imax", type=float,
                                help="plateau from runs with I <= IMAX (default: lowest "
                                     "decade of I)")
    sp["statediagram"].add_argument("--bins", type=int, default=5,
                                    help="number of phi bins (default 5)")
    return ap


def main(argv=None):
    """Entry point; returns the exit status."""
    a = build_parser().parse_args(argv)
    try:
        if a.command == "until-precise":
            return cmd_until_precise(a)
        runs = _load(a.runs, a.quiet, tables=a.command == "phic")
        COMMANDS[a.command][0](a, runs)
    except (FormatError, FileNotFoundError, PhiCError, StopError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0
