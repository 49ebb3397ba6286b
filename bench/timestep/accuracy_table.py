#!/usr/bin/python3
"""Accuracy table of doc/timestep.md from the runs of bench/timestep/accuracy_table.sh.

    /usr/bin/python3 bench/timestep/accuracy_table.py BUILD

dt:      error of the window means of szz, mu_eff, Z and xi_Z at dt = 0.25 ... 2 x the
         limit at rest against the run at 0.125 x (same packing, same strain path), with the CPU
         time of each run, next to the block error of the reference window
window:  the relative standard error of the same means over windows of 0.1 ... 1 strain:
         the Flyvbjerg-Petersen block error of one run (analysis/stribeck_analysis) and
         the scatter of 3 seeds
N:       the paper scene (N 2000) against the quick scene (N 500), same phi and window
Prints markdown tables and draws doc/timestep-accuracy.png.
"""
import math
import os
import re
import sys

import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the repository
sys.path.insert(0, os.path.join(TOP, "analysis"))
from stribeck_analysis.summary import block_average, ratio_estimate  # noqa: E402

OBS = ["szz", "mu_eff", "Z", "xi_Z"]


def summary(log):
    for line in open(log):
        if line.startswith("summary:"):
            t = line.split()[1:]
            d = dict(zip(t[0::2], t[1::2]))
            return {k: float(d[k]) for k in OBS}
    return None


def cpu(path):
    try:
        e, u = open(path).read().split()[:2]
        return float(e), float(u)
    except (OSError, ValueError):
        return float("nan"), float("nan")


def params(path):
    p = {}
    for line in open(path):
        if " = " in line and not line.startswith("#"):
            k, v = line.strip().split(" = ")
            p[k] = v
    return p


def window_stats(prefix, t0, w):
    """means and relative block errors over strain [t0, t0 + w] of one run"""
    s = np.loadtxt(prefix + ".series")
    strain = s[:, 2]
    m = (strain >= t0 - 1e-12) & (strain <= t0 + w + 1e-9)
    szz = 0.5 * (s[m, 7] + s[m, 9])
    sxz = 0.5 * (s[m, 6] + s[m, 8])
    Z = s[m, 3]
    out = {}
    e = block_average(szz)
    out["szz"] = (e.value, e.se / abs(e.value), e.converged)
    r = ratio_estimate(sxz, szz)
    out["mu_eff"] = (r.value, r.se / abs(r.value), r.converged)
    e = block_average(Z)
    out["Z"] = (e.value, e.se / abs(e.value), e.converged)
    out["xi_Z"] = (float(np.std(Z, ddof=1)), float("nan"), True)
    return out


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
    work = os.path.join(build, "bench-accuracy")
    if not os.path.isdir(work):
        sys.exit(f"accuracy_table.py: ERROR: no runs in {work}: run bench/timestep/accuracy_table.sh {build} first")
    os.chdir(work)
    lines = []
    dtdata = {}
    # ---- dt
    lines.append("| model | dt / dt_lim (limit at rest) | dt (s) | szz | mu_eff | Z | xi_Z | CPU (s) | speed-up |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in ["ch", "sh"]:
        ref = summary(f"dt_{m}_f0.25.log") if os.path.exists(f"dt_{m}_f0.25.log") else None
        if not ref:
            continue
        _, uref = cpu(f"dt_{m}_f0.25.time")
        refstat = window_stats(f"dt_{m}_f0.25", float(params(f"dt_{m}_f0.25.params")["strain_transient"]), 1.0)
        dtdata[m] = []
        for f in ["0.25", "0.5", "1", "2", "4"]:
            log = f"dt_{m}_f{f}.log"
            if not os.path.exists(log):
                continue
            s = summary(log)
            p = params(f"dt_{m}_f{f}.params")
            _, u = cpu(f"dt_{m}_f{f}.time")
            if s is None:
                err = re.search(r"^ERROR.*", open(log).read(), re.M)
                lines.append(f"| {m.upper()} | {0.5 * float(f):g} | | run failed: {err.group(0)[7:35] if err else '?'} | | | | - | |")
                continue
            rel = {k: s[k] / ref[k] - 1 for k in OBS}
            dtdata[m].append((float(f), rel))
            cells = " | ".join(f"{100 * rel[k]:+.2f} %" if f != "0.25" else f"{s[k]:.5g}" for k in OBS)
            lines.append(f"| {m.upper()} | {0.5 * float(f):g}{' (reference)' if f == '0.25' else ''} | {float(p['dt']):.3g} | {cells} | {u:.0f} | "
                         f"{uref / u:.1f} |")
        lines.append(f"| {m.upper()} | block error of the reference window | | "
                     + " | ".join(f"{100 * refstat[k][1]:.2f} %" if k != "xi_Z" else "-" for k in OBS)
                     + " | | |")
    lines.append("")
    # ---- window
    wins = [0.1, 0.2, 0.5, 1.0]
    seeds = [s for s in (1, 2, 3) if os.path.exists(f"win_ch_s{s}.log") and summary(f"win_ch_s{s}.log")]
    windata = {}
    if seeds:
        _, u1 = cpu(f"win_ch_s{seeds[0]}.time")
        p = params(f"win_ch_s{seeds[0]}.params")
        t0 = float(p["strain_transient"])
        total = t0 + float(p["strain_sample"])
        lines.append("| window strain | szz: block error of one run, seed scatter | mu_eff | Z | xi_Z: seed scatter | CPU of one run (s) |")
        lines.append("|---:|---|---|---|---|---:|")
        for w in wins:
            st = [window_stats(f"win_ch_s{s}", t0, w) for s in seeds]
            cells = []
            windata[w] = {}
            for k in OBS:
                vals = np.array([x[k][0] for x in st])
                scat = np.std(vals, ddof=1) / abs(vals.mean()) if len(vals) > 1 else float("nan")
                blk = np.mean([x[k][1] for x in st])
                conv = all(x[k][2] for x in st)
                windata[w][k] = (blk, scat)
                if k == "xi_Z":
                    cells.append(f"{100 * scat:.1f} % (mean {vals.mean():.4g})")
                else:
                    cells.append(f"{100 * blk:.2f} %{'' if conv else ' (lower bound)'}, {100 * scat:.2f} %")
            lines.append(f"| {w:g} | " + " | ".join(cells) + f" | {u1 * (t0 + w) / total:.0f} |")
        lines.append(f"\n({len(seeds)} seeds; seed scatter = standard deviation of the seeds' means "
                     f"over their mean, i.e. the error of ONE run.)\n")
    # ---- N
    n2 = [s for s in (1, 2) if os.path.exists(f"n2000_ch_s{s}.log") and summary(f"n2000_ch_s{s}.log")]
    if n2 and seeds:
        p = params(f"n2000_ch_s{n2[0]}.params")
        t0 = float(p["strain_transient"])
        w = float(p["strain_sample"])
        big = [window_stats(f"n2000_ch_s{s}", t0, w) for s in n2]
        small = [window_stats(f"win_ch_s{s}", t0, w) for s in seeds]
        _, ub = cpu(f"n2000_ch_s{n2[0]}.time")
        lines.append(f"| N | szz | mu_eff | Z | xi_Z | CPU of one run (s), window {w:g} |")
        lines.append("|---:|---:|---:|---:|---:|---:|")
        for name, st, u in [("500", small, u1 * (t0 + w) / total), ("2000", big, ub)]:
            cells = []
            for k in OBS:
                vals = np.array([x[k][0] for x in st])
                if len(vals) > 1:
                    cells.append(f"{vals.mean():.5g} +- {np.std(vals, ddof=1) / math.sqrt(len(vals)):.2g}")
                elif k != "xi_Z":
                    cells.append(f"{vals[0]:.5g} +- {vals[0] * st[0][k][1]:.2g} (block)")
                else:
                    cells.append(f"{vals[0]:.5g}")
            lines.append(f"| {name} ({len(st)} seed{'s' if len(st) > 1 else ''}) | " + " | ".join(cells) + f" | {u:.0f} |")
    print("\n".join(lines))
    figure(dtdata, windata, os.path.join(TOP, "doc/timestep-accuracy.png"))


def figure(dtdata, windata, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for m, mk in [("ch", "o-"), ("sh", "s--")]:
        for k, c in zip(OBS, ["C0", "C1", "C2", "C3"]):
            d = [(0.5 * f, abs(r[k])) for f, r in dtdata.get(m, []) if f > 0.25]
            if d:
                ax[0].plot([x[0] for x in d], [max(x[1], 1e-6) for x in d], mk, color=c,
                           label=f"{m.upper()} {k}")
    ax[0].set_xscale("log")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("dt / stable limit at rest")
    ax[0].set_ylabel("|relative error| vs dt = 0.125 x limit")
    ax[0].axhline(0.01, color="0.7", lw=0.8)
    ax[0].legend(fontsize=6, ncol=2)
    ax[0].set_title("systematic: timestep (strain 0.05 + 0.1)", fontsize=9)
    ws = sorted(windata)
    for k, c in zip(OBS, ["C0", "C1", "C2", "C3"]):
        if k != "xi_Z":
            ax[1].plot(ws, [windata[w][k][0] for w in ws], "o-", color=c, label=f"{k}: block error")
        ax[1].plot(ws, [windata[w][k][1] for w in ws], "x:", color=c, label=f"{k}: seed scatter")
    if ws:
        ax[1].plot(ws, [0.02 * (w / ws[-1]) ** -0.5 for w in ws], "k-", lw=0.6, label="~ strain^-1/2")
    if ws:
        ax[1].set_xscale("log")
        ax[1].set_yscale("log")
    ax[1].set_xlabel("sampling strain")
    ax[1].set_ylabel("relative standard error of one run")
    ax[1].legend(fontsize=6)
    ax[1].set_title("statistical: window (CH, quick, phi 0.63)", fontsize=9)
    try:
        fig.tight_layout()
    except ValueError:    # a panel without data yet
        pass
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
