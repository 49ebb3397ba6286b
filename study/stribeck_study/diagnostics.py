"""Tables that study/results.md quotes and that judge nothing, and what campaigns cost:
``snakemake cause|window_xi|fig7_u001|cpu|sessions`` (or ``python3 -m stribeck_study NAME``).
Each prints a tab-separated table on stdout."""

import glob
import math
import os
import re
import statistics as st
import subprocess
from collections import defaultdict

from .campaign import read_tsv

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.abspath(os.path.join(HERE, "..", ".."))
CAMPS = os.path.join(TOP, "study", "campaigns")


def _ms(rows, key):
    v = [float(r[key]) for r in rows]
    return st.mean(v), st.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else float("nan")


def cause():
    """Table 1 cases 1 and 2 side by side at U = 1 (R1.3a, R1.3d): per centre phi, phi_inner,
    the mean Z and xi_Z over the seeds (+- their standard error) of each case and the ratio
    of their Z (table1-quick-U1, phic-quick-U1-vcsweep's V_c 6), then case 1 at U = 0.316
    (table1-case1-quick-U0.316)."""
    sets = (("case 1, U 1", "table1-quick-U1", "sh-case1_U1_"),
            ("case 2, U 1", "phic-quick-U1-vcsweep", "sh-vc6_U1_"),
            ("case 1, U 0.316", "table1-case1-quick-U0.316", "sh-case1_U0.316_"))
    grids = []
    for _, c, prefix in sets:
        g = defaultdict(list)
        for r in read_tsv(os.path.join(CAMPS, c, "runs.tsv")):
            if r["run"].startswith(prefix):
                g[round(float(r["phi"]), 4)].append(r)
        grids.append(g)
    print("# phi\tphi_inner\t" + "\t".join(f"Z {lab}\txi_Z {lab}\tn" for lab, _, _ in sets)
          + "\tZ ratio case 1 / case 2 (U 1)")
    for phi in sorted(set().union(*grids)):
        cells, inner = [], None
        for g in grids:
            rows = g.get(phi)
            if not rows:
                cells.append("-\t-\t0")
                continue
            inner = inner or st.mean(float(r["phi_inner"]) for r in rows)
            (z, zse), (x, xse) = _ms(rows, "Z"), _ms(rows, "xi_Z")
            pm = (lambda se: f" +- {se:.3f}") if len(rows) > 1 else (lambda se: "")
            cells.append(f"{z:.3f}{pm(zse)}\t{x:.3f}{pm(xse)}\t{len(rows)}")
        a, b = grids[0].get(phi), grids[1].get(phi)
        ratio = f"{_ms(a, 'Z')[0] / _ms(b, 'Z')[0]:.3f}" if a and b else "-"
        print(f"{phi:g}\t{inner:.4f}\t" + "\t".join(cells) + f"\t{ratio}")
    print(f"# Hertz: contact time ~ K_N^(-2/5), so 10 times softer grains touch 10^(2/5) = "
          f"{10 ** 0.4:.3f} times longer per collision")


def window_xi(sdir=None):
    """N = 2000, the 0.607 pair at U = 1: xi_Z (the standard deviation of Z(t), as the
    summary computes it) over the first 0.8, 1.6 and 3.2 of strain of each run's window in
    phic-paper-U1-window (its kept series), beside phic-paper-U1's row of the same run (window
    0.8: its first 0.8 must give that row's xi_Z and Z to the digits printed); then the seed
    means per material and phi."""
    import numpy as np
    from stribeck_analysis.readers import load_run
    sdir = sdir or os.path.join(CAMPS, "phic-paper-U1-window", "series")
    lengths = (0.8, 1.6, 3.2)
    ref = {r["run"]: r for r in read_tsv(os.path.join(CAMPS, "phic-paper-U1", "runs.tsv"))}
    print("# run\tphi_inner\t" + "\t".join(f"xi_Z first {x:g}" for x in lengths)
          + "\txi_Z phic-paper-U1 (0.8)\tZ first 0.8\tZ phic-paper-U1")
    means = {}
    for params in sorted(glob.glob(os.path.join(sdir, "*.params"))):
        run = load_run(params)
        name = os.path.basename(params)[:-7]
        s0 = float(run.params["strain_transient"])
        strain, z = run.series["v_strain"], run.series["v_Z"]
        xs = []
        for length in lengths:
            # the first `length` of strain of the window, its end sample included, as a run of
            # that window samples it (n = 1000 * length + 1 samples)
            sel = (strain >= s0) & (strain <= s0 + length + 1e-9)
            xs.append(float(np.std(z[sel], ddof=1)) if sel.sum() > 1 else math.nan)
        z08 = float(np.mean(z[(strain >= s0) & (strain <= s0 + 0.8 + 1e-9)]))
        r = ref.get(name)
        inner = float(r["phi_inner"]) if r else math.nan
        print(f"{name}\t{inner:.4f}\t" + "\t".join(f"{x:.4f}" for x in xs)
              + (f"\t{float(r['xi_Z']):.4f}\t{z08:.6g}\t{r['Z']}" if r else "\t-\t-\t-"))
        means.setdefault((name.split("_U")[0], inner), []).append(xs)
    print("# material\tphi_inner\tseeds\t" + "\t".join(f"mean xi_Z first {x:g}" for x in lengths))
    for (mat, inner), xs in sorted(means.items()):
        cols = []
        for i in range(len(lengths)):
            v = [x[i] for x in xs]
            se = st.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else math.nan
            cols.append(f"{st.mean(v):.3f} +- {se:.3f}" if len(v) > 1 else f"{v[0]:.3f}")
        print(f"{mat}\t{inner:.4f}\t{len(xs)}\t" + "\t".join(cols))


def fig7_u001():
    """The 0.607 pair at U = 1e-2 cm/s (phic-quick-U0.01, its kept series): per run
    phi_inner, seed, Z, sigma_zz, I and the quake detector of rules.md R1.0 on sigma_zz, Z
    and the elastic energy (two of three), the verdict the R1.7 rows read: where in phi this
    scene reaches the I of the paper's alpha (SH, 3.05e-5) and beta (CH, 1.35e-5; lines
    224-235)."""
    from stribeck_analysis.readers import load_run
    from .data import quake_of_series
    cdir = os.path.join(CAMPS, "phic-quick-U0.01")
    rows = [r for r in read_tsv(os.path.join(cdir, "runs.tsv")) if r["run"].startswith(("ch-mu0.2_", "sh-vc0.06_"))]
    print("# run\tphi_inner\tseed\tZ\tszz\tI\tquaking (two of three)\tszz, Z, eel: events")
    for r in sorted(rows, key=lambda r: (r["model"], float(r["phi_inner"]), r["seed"])):
        path = os.path.join(cdir, "series", r["run"] + ".series")
        q = quake_of_series(load_run(path)) if os.path.exists(path) else None
        print(f"{r['run']}\t{float(r['phi_inner']):.4f}\t{r['seed']}\t{float(r['Z']):.2f}\t"
              f"{float(r['szz']):.1f}\t{float(r['I']):.2g}\t"
              + (f"{'yes' if q.quaking else 'no'}\t{q.detail}" if q else "-\tno kept series"))


LOOP = re.compile(r"Loop time of ([0-9.e+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms"
                  r"\s*\n\s*([0-9.]+)% CPU use")


def cpu(top=None):
    """CPU time (core-hours) of each campaign's LAMMPS runs on this machine, from the logs of
    its work folder (default build/campaign-runs): the sum over every log of Loop time x MPI
    tasks x CPU use (capped at 100 %), the wall time, the atom-steps and the CPU time per
    atom-step. A resumed run's log holds its last segment only, unless the killed segments
    were kept (log.RUN.killedN, counted too): a lower bound for runs resumed across machines.
    The packings are listed apart. The logs are not committed."""
    top = top or os.path.join(TOP, "build", "campaign-runs")
    print("# campaign\tlogs\tcpu_h\twall_h\tG_atom_steps\tus_per_atom_step")
    for d in sorted(glob.glob(os.path.join(top, "*", ""))):
        name = os.path.basename(d.rstrip("/"))
        files = glob.glob(os.path.join(d, "*.log" if name == "packings" else "log.*"))
        cpu_s = wall = ast = 0.0
        for f in files:
            with open(f, errors="replace") as fh:
                for m in LOOP.finditer(fh.read()):
                    t, procs, n, a, c = float(m[1]), int(m[2]), int(m[3]), int(m[4]), float(m[5])
                    wall += t
                    cpu_s += t * procs * min(c, 100.0) / 100.0
                    ast += n * a
        us = f"{cpu_s / ast * 1e6:.3f}" if ast else "-"
        print(f"{name}\t{len(files)}\t{cpu_s / 3600:.2f}\t{wall / 3600:.2f}\t{ast / 1e9:.2f}\t{us}")


def sessions(dirs=None):
    """Wall time of each campaign from the commits of its rows: rows, the first and last
    row's commit time and the span between them in hours, per session (a gap of more than
    2 h between row commits starts a new one)."""
    import time
    dirs = dirs or sorted(glob.glob(os.path.join(CAMPS, "*", "")))
    print("# campaign\tsession\trows\tfirst\tlast\thours")
    fmt = lambda t: time.strftime("%Y-%m-%d %H:%M", time.gmtime(t))  # noqa: E731
    for d in dirs:
        d = d.rstrip("/")
        if not read_tsv(os.path.join(d, "runs.tsv")):
            continue
        log = subprocess.run(["git", "-C", TOP, "log", "--reverse", "--format=%ct %s", "--",
                              os.path.join(d, "runs.tsv")], capture_output=True, text=True).stdout
        times = [int(ln.split()[0]) for ln in log.splitlines() if ln.split()[1:2] == ["campaign"]]
        groups = []
        for t in times:
            if groups and t - groups[-1][-1] <= 7200:
                groups[-1].append(t)
            else:
                groups.append([t])
        for s, g in enumerate(groups, 1):
            print(f"{os.path.basename(d)}\t{s}\t{len(g)}\t{fmt(g[0])}\t{fmt(g[-1])}\t{(g[-1] - g[0]) / 3600:.2f}")
