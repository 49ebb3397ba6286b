"""The calibration of the quake detector Q2 (study/rules.md, R2.Q), on data no verdict reads.

False alarms: the held-out CH runs of the campaigns ``quake-calib-*`` (seeds 21 and up, three
series each), quasistatic ones (I <= 1e-3). Misses: the same CH series with a synthetic quake
added, a sawtooth of slow build-ups and sudden drops (relative drop 0.2 of the series' mean, 20
events per unit strain, spacing jittered by +-50 %, seeded), at the same times in all three
series (line 251: stick-slip is "consistent in time" across them). No SH run chooses a
constant; the held-out SH runs' quaking fraction is reported beside.

    cd study && /usr/bin/python3 -m stribeck_study calibrate     # table + tables/quake-calibration.tsv
"""

import itertools
import math
import os

import numpy as np

from stribeck_analysis import quake as qk
from stribeck_analysis.readers import load_run

from .data import read_tsv

#: campaigns whose runs are held out of every verdict (rules.md R2.0: seeds 21 and up)
HELD_OUT_PREFIX = "quake-calib"
HELD_OUT_SEED = 21
I_QUASISTATIC = 1e-3
GRID = dict(k=(10.0, 20.0), frac=(0.05, 0.1, 0.2, 0.3), min_rate=(6.0, 12.0, 24.0),
            asym=(3.0, 6.0))
R1 = dict(k=qk.K_NOISE, frac=qk.FRAC, min_rate=0.0, asym=qk.ASYM)
FP_VOTE, FP_SERIES, MISS_MAX = 0.05, 0.10, 0.50
SYN_REL, SYN_RATE, SYN_JITTER = 0.2, 20.0, 0.5


def held_out(top):
    """(row, Run) of every kept run of the calibration campaigns."""
    cdir = os.path.join(top, "study", "campaigns")
    out = []
    for name in sorted(os.listdir(cdir)):
        if not name.startswith(HELD_OUT_PREFIX):
            continue
        d = os.path.join(cdir, name)
        for r in read_tsv(os.path.join(d, "runs.tsv")):
            prefix = os.path.join(d, "series", r["run"])
            if int(r["seed"]) >= HELD_OUT_SEED and os.path.exists(prefix + ".series"):
                out.append((r, load_run(prefix)))
    return out


class Synthetic:
    """A run's three series with the same sawtooth added to each (the part of readers.Run
    that :func:`stribeck_analysis.quake.vote` reads)."""

    def __init__(self, run, seed):
        w = run.window
        strain = np.asarray(run.series["v_strain"][w], float)
        rng = np.random.default_rng(seed)
        period = 1.0 / SYN_RATE
        t, times = strain[0] + rng.uniform(0, period), []
        while t < strain[-1]:
            times.append(t)
            t += period * (1 + rng.uniform(-SYN_JITTER, SYN_JITTER))
        edges = np.concatenate([[strain[0]], times, [strain[-1] + period]])
        k = np.searchsorted(edges, strain, side="right") - 1
        ramp = (strain - edges[k]) / (edges[k + 1] - edges[k])   # 0 after a drop, -> 1
        self.window = slice(0, len(strain))
        self.series = {"v_strain": strain}
        for s in qk.VOTE_SIGNALS:
            y = np.asarray(run.signal(s)[w], float)
            self.series[s] = y + SYN_REL * abs(y.mean()) * ramp
        self.events = len(times)

    def signal(self, name):
        return self.series[name]


def rates(items, consts):
    """Fractions called quaking: per series and by the vote, over ``items`` (Runs)."""
    n = len(items)
    if n == 0:
        return None
    votes = [qk.vote(r, **consts) for r in items]
    out = {s: sum(v.by[s].quaking for v in votes) / n for s in qk.VOTE_SIGNALS}
    out["vote"] = sum(bool(v.quaking) for v in votes) / n
    out["n"] = n
    return out


def evaluate(runs, consts):
    """False alarms (quasistatic CH), synthetic misses and the SH fraction, per U and in all."""
    groups = {}
    for r, run in runs:
        groups.setdefault(float(r["U"]), []).append((r, run))
    groups[None] = runs
    out = {}
    for u, rs in groups.items():
        ch = [(r, run) for r, run in rs if r["model"] == "CH" and float(r["I"]) <= I_QUASISTATIC]
        sh = [run for r, run in rs if r["model"] == "SH"]
        syn = [Synthetic(run, int(r["seed"]) * 1000 + i) for i, (r, run) in enumerate(ch)]
        fa, hit = rates([run for _, run in ch], consts), rates(syn, consts)
        out[u] = dict(false_alarm=fa, miss=None if hit is None else 1 - hit["vote"],
                      sh=rates(sh, consts))
    return out


def passes(ev):
    fa = ev["false_alarm"]
    return fa is not None and fa["vote"] <= FP_VOTE and \
        all(fa[s] <= FP_SERIES for s in qk.VOTE_SIGNALS)


def choose(runs):
    """R2.Q's choice: the grid point with the fewest synthetic misses among those within the
    false-alarm bounds (over all held-out quasistatic CH runs); ties by the smallest frac,
    then k, min_rate, asym. Returns (consts or None, its evaluation, every point's)."""
    keys = ("frac", "k", "min_rate", "asym")
    points = []
    for vals in itertools.product(*(GRID[k] for k in keys)):
        c = dict(zip(keys, vals))
        points.append((c, evaluate(runs, c)))
    ok = [(c, e) for c, e in points if passes(e[None]) and e[None]["miss"] is not None]
    if not ok:
        return None, None, points
    c, e = min(ok, key=lambda ce: (ce[1][None]["miss"],) + tuple(ce[0][k] for k in keys))
    return c, e, points


def verdict_per_U(ev):
    """`quaking` where Q2 is within both bounds at that U, `drops` where not (R2.Q)."""
    out = {}
    for u, e in ev.items():
        if u is None:
            continue
        good = passes(e) and e["miss"] is not None and e["miss"] <= MISS_MAX
        out[u] = "quaking" if good else "drops"
    return out


def _fmt(x):
    return "-" if x is None else (f"{x:.3f}" if isinstance(x, float) else str(x))


def report(top, path=None):
    runs = held_out(top)
    lines = ["# constants\tU\tn_ch_quasistatic\tfa_szz\tfa_Z\tfa_eel\tfa_vote\tmiss_synthetic"
             "\tn_sh\tsh_vote\tQ2_says"]
    chosen, ev_c, _ = choose(runs)
    for label, consts in (("R1", R1), ("Q2", chosen)):
        if consts is None:
            lines.append(f"{label}\t-\t0\t-\t-\t-\t-\t-\t-\t-\tno grid point within the bounds")
            continue
        ev = evaluate(runs, consts)
        says = verdict_per_U(ev)
        for u in sorted((k for k in ev if k is not None)) + [None]:
            e = ev[u]
            fa, sh = e["false_alarm"] or {}, e["sh"] or {}
            lines.append("\t".join([
                label + ("" if label == "R1" else
                         " " + " ".join(f"{k}={v:g}" for k, v in consts.items())),
                "all" if u is None else f"{u:g}", str(fa.get("n", 0)),
                *(_fmt(fa.get(s)) for s in (*qk.VOTE_SIGNALS, "vote")), _fmt(e["miss"]),
                str(sh.get("n", 0)), _fmt(sh.get("vote")),
                "-" if u is None else says[u]]))
    text = "\n".join(lines) + "\n"
    if path:
        with open(path, "w") as f:
            f.write(text)
    return text, chosen
