#!/usr/bin/python3
"""Stability map of the timestep: the largest stable dt of the quick scene, by bisection.

    /usr/bin/python3 bench/timestep/stability_map.py BUILD [POINT ...]     (bench/timestep/stability_map.sh)

For each point of the map (material, packing, driving, friction) it shears the quick
packing (500 grains, examples/prepare, seed 1) with examples/shear/in.shear for a fixed
physical time T (0.9 s: strain 0.05 at U = 1 cm/s; 0.09 s where gamma_N = 1.5e7), with fix
dt/check off (-var dtcheck 1e30; it still stops on lost atoms), from strain 0.

A run at dt is STABLE iff
  1. it reaches its end: no lost atom, no non-finite position or velocity (fix dt/check),
     a summary line, every thermo sample (every T/50) finite;
  2. its overlaps are bounded and unchanged: the largest overlap of any contact never
     exceeds 1.5 x the largest of the reference run, and its mean over the samples is
     within 5 % of the reference's;
  3. its energies and stress are unchanged: the mean kinetic energy of the grains over the
     second half of the run (and, for SH, the mean elastic energy of the contacts) within
     25 % of the reference's, the mean wall stress szz within 10 %
  (each tolerance widened to 3 x the departure of the run at dt = 0.5 x dt_lim from the
  reference where that is larger: the spread of stable runs, large in stiff packings),
where the reference run is the same run at a quarter of the advised limit (dt = 0.25 x
dt_lim of compute dt/granular on the packing at rest).  Past the limit the unstable modes
of velocity Verlet (growth |1 - c dt| > 1 per step) do not blow up at once: the contacts
rattle, the packing dilates, overlaps, stresses and kinetic energy FALL by 10-30 %
(doc/timestep.md); much further the run loses atoms.  Criteria 2-3 catch the first, 1 the
second; the spread between stable runs is below 1 % on these short runs.

Bisection in f = dt/dt_lim: from [0.5, 2] (widened by 2 until the ends are stable and
unstable), geometric, until hi/lo < 1.05.  The measured limit is the largest stable dt.
Writes BUILD/bench-timestep/stability_map.json (one record per point, with every trial),
prints a table, and draws doc/timestep-stability.png.
"""
import json
import math
import os
import re
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the repository
PHIZ0 = 500 * math.pi / 6 * (0.9**3 + 1.1**3) / 2 / 25    # phi * Z0 of the quick scene (cm)

# packings: name -> in.prepare variables
PACKINGS = {
    "p058": {"phi": "0.58"}, "p061": {"phi": "0.61"}, "p064": {"phi": "0.64"},
    "p061_kn1.5e6": {"phi": "0.61", "kn": "1.5e6", "kt": "1.5e6"},
    "p061_kn1.5e8": {"phi": "0.61", "kn": "1.5e8", "kt": "1.5e8"},
}
DEFAULT = {"model": "ch", "mu0": "0.2", "U": "1.0"}
# points: name, packing, in.shear variables (over DEFAULT), T (s)
POINTS = [
    ("default", "p061", {}, 0.9),
    ("K_N 0.15 MPa", "p061_kn1.5e6", {"kn": "1.5e6", "kt": "1.5e6"}, 0.9),
    ("K_N 15 MPa", "p061_kn1.5e8", {"kn": "1.5e8", "kt": "1.5e8"}, 0.9),
    ("gamma_N 1.5e7", "p061", {"gamman": "1.5e7"}, 0.09),
    ("phi 0.58", "p058", {}, 0.9),
    ("phi 0.64", "p064", {}, 0.9),
    ("U 0.01", "p061", {"U": "0.01"}, 0.9),
    ("U 100", "p061", {"U": "100"}, 0.9),
    ("CH mu0 0.001", "p061", {"mu0": "0.001"}, 0.9),
    ("CH mu0 1", "p061", {"mu0": "1.0"}, 0.9),
    ("CH mu0 10", "p061", {"mu0": "10"}, 0.9),
    ("SH Vc 0", "p061", {"model": "sh", "mu0": "1.0", "vc": "0"}, 0.9),
    ("SH Vc 6e-6", "p061", {"model": "sh", "mu0": "1.0", "vc": "6e-6"}, 0.9),
    ("SH Vc 0.06", "p061", {"model": "sh", "mu0": "1.0", "vc": "0.06"}, 0.9),
    ("SH Vc 6e4", "p061", {"model": "sh", "mu0": "1.0", "vc": "6e4"}, 0.9),
    ("SH Vc inf", "p061", {"model": "sh", "mu0": "1.0", "vc": "inf"}, 0.9),
    ("corner: K_N 15 MPa, gamma_N 1.5e7", "p061_kn1.5e8",
     {"kn": "1.5e8", "kt": "1.5e8", "gamman": "1.5e7"}, 0.09),
    ("corner: K_N 0.15 MPa, U 100, phi 0.61", "p061_kn1.5e6",
     {"kn": "1.5e6", "kt": "1.5e6", "U": "100"}, 0.9),
    ("corner: phi 0.64, SH Vc 0.06, U 100", "p064",
     {"model": "sh", "mu0": "1.0", "vc": "0.06", "U": "100"}, 0.9),
]
OVERLAP_MAX, OVERLAP_MEAN, ENERGY, STRESS = 1.5, 0.05, 0.25, 0.10


def lmp_run(build, work, log, deck, variables):
    lmp = subprocess.run([os.path.join(TOP, "scripts", "lmp-path"), build], capture_output=True,
                         text=True, check=True).stdout.strip()   # the build's lmp (scripts/lmp-path)
    cmd = [lmp, "-nocite", "-screen", "none",
           "-log", log, "-in", deck]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    t0 = time.time()
    rc = subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL).returncode
    return rc, time.time() - t0


def prepare(build, work, name):
    if os.path.exists(os.path.join(work, name + ".restart")):
        return
    v = {"scene": "quick", "seed": 1, "out": name}
    v.update(PACKINGS[name])
    rc, _ = lmp_run(build, work, name + ".prepare.log",
                    os.path.join(TOP, "examples/prepare/in.prepare"), v)
    if rc != 0:
        sys.exit(f"prepare {name} failed")


def parse(log):
    """limit, Gershgorin bound, thermo rows (keg, eel, overlap), summary, error"""
    text = open(log, errors="replace").read()
    m = re.search(r"^shear: dt = (\S+) s \(rule: \S+ x the stable limit (\S+) s .*"
                  r"Gershgorin bound (\S+) s", text, re.M)
    lim = (float(m.group(2)), float(m.group(3))) if m else (None, None)
    rows, on = [], False
    for line in text.splitlines():
        if re.match(r"^\s*Step\s+v_strain", line):
            on = True
            continue
        if on and line.startswith("Loop time"):
            on = False
        if on:
            w = line.split()
            if len(w) == 10:
                try:
                    rows.append([float(x) for x in w])
                except ValueError:
                    pass
    err = re.search(r"^ERROR.*$", text, re.M)
    summ = re.search(r"^summary:.*$", text, re.M)
    return lim, rows, (summ.group(0) if summ else None), (err.group(0) if err else None)


def trial(build, work, point, tag, extra):
    name, packing, over, T = point
    v = dict(DEFAULT)
    v.update(over)
    phi = float(PACKINGS[packing]["phi"])
    strain = float(v["U"]) * T * phi / PHIZ0
    v.update({"plugin": os.path.join(build, "granularstribeckplugin.so"), "scene": "quick",
              "packing": packing, "strain_transient": 0, "strain_sample": f"{strain:.6g}",
              "dstrain": f"{strain / 50:.6g}", "dthermo": f"{strain / 50:.6g}",
              "dtcheck": "1e30", "out": "run_" + tag})
    # the first -var of a name wins: extra (dt or safety) goes first
    allv = dict(extra)
    allv.update(v)
    log = f"run_{tag}.log"
    rc, wall = lmp_run(build, work, log, os.path.join(TOP, "examples/shear/in.shear"), allv)
    lim, rows, summ, err = parse(os.path.join(work, log))
    finite = bool(rows) and all(math.isfinite(x) for r in rows for x in r)
    half = rows[len(rows) // 2:]

    def mean(col, rr):
        return sum(r[col] for r in rr) / len(rr) if rr else float("nan")

    return {"rc": rc, "wall": wall, "limit": lim[0], "gershgorin": lim[1],
            "ke": mean(5, half), "eel": mean(6, half), "szz": mean(3, rows),
            "overlap": max((r[8] for r in rows), default=float("nan")),
            "overlap_mean": mean(8, rows),
            "ratio": max((r[7] for r in rows), default=float("nan")),
            "ends": rc == 0 and summ is not None, "finite": finite, "error": err,
            "steps": int(rows[-1][0]) if rows else 0}


def rel(a, b):
    return abs(a / b - 1.0) if b else abs(a)


def stable(t, ref, probe=None):
    """criteria 1-3; the tolerances widen to 3 x the departure of the probe run at
    dt = 0.5 x dt_lim from the reference where that is larger (stiff packings, whose
    stresses hang on overlaps of a few 1e-4 d_w, spread by up to 10 % between stable runs)"""
    if not (t["ends"] and t["finite"]):
        return False
    probe = probe or t

    def tol(key, base):
        return max(base, 3.0 * rel(probe[key], ref[key]))

    ok = (t["overlap"] <= max(OVERLAP_MAX, 1 + tol("overlap", 0.0)) * ref["overlap"]
          and rel(t["overlap_mean"], ref["overlap_mean"]) <= tol("overlap_mean", OVERLAP_MEAN)
          and rel(t["ke"], ref["ke"]) <= tol("ke", ENERGY)
          and rel(t["szz"], ref["szz"]) <= tol("szz", STRESS))
    if ref["eel"] > 0:
        ok = ok and rel(t["eel"], ref["eel"]) <= tol("eel", ENERGY)
    return ok


def measure(build, work, point, slug):
    prepare(build, work, point[1])
    ref = trial(build, work, point, slug + "_ref", {"safety": 0.25})
    if not stable(ref, ref):
        return {"point": point[0], "error": "reference unstable", "ref": ref}
    L0 = ref["limit"]
    trials = {}

    def run(f):
        t = trial(build, work, point, f"{slug}_{f:.4f}", {"dt": f"{f * L0:.6g}"})
        t["f"] = f
        t["stable"] = stable(t, ref, trials.get(0.5))
        trials[f] = t
        print(f"  {point[0]:40s} f {f:7.4f} dt {f * L0:.4g} stable {t['stable']} "
              f"ke {t['ke']:.4g} (ref {ref['ke']:.4g}) overlap {t['overlap_mean']:.4g} "
              f"(ref {ref['overlap_mean']:.4g}) szz {t['szz']:.4g} (ref {ref['szz']:.4g}) ratio {t['ratio']:.3g} {t['error'] or ''}"[:250],
              flush=True)
        return t["stable"]

    lo, hi = 0.5, 2.0
    while not run(lo) and lo > 1 / 64:
        hi, lo = lo, lo / 2
    while hi not in trials and run(hi) or (hi in trials and trials[hi]["stable"]):
        lo, hi = hi, hi * 2
        if hi > 64:
            break
    while hi / lo >= 1.05:
        mid = math.sqrt(lo * hi)
        if run(mid):
            lo = mid
        else:
            hi = mid
    dies = [f for f, t in trials.items() if not (t["ends"] and t["finite"])]
    return {"point": point[0], "limit": L0, "gershgorin": ref["gershgorin"],
            "measured": lo * L0, "unstable_at": hi * L0, "ref": ref,
            "dies_at": min(dies) * L0 if dies else None,
            "trials": [trials[f] for f in sorted(trials)]}


def reclassify(r):
    """stability of every trial by the current criteria; the measured limit is the largest
    dt below which every trial is stable, unstable_at the smallest unstable dt"""
    if "trials" not in r:
        return r
    ts = sorted(r["trials"], key=lambda t: t["f"])
    probe = next((t for t in ts if t["f"] == 0.5), None)
    for t in ts:
        t["stable"] = stable(t, r["ref"], probe)
    lo = None
    for t in ts:
        if not t["stable"]:
            break
        lo = t["f"]
    bad = [t["f"] for t in ts if not t["stable"]]
    dies = [t["f"] for t in ts if not (t["ends"] and t["finite"])]
    L0 = r["limit"]
    r["measured"] = lo * L0 if lo else float("nan")
    r["unstable_at"] = min(bad) * L0 if bad else float("nan")
    r["dies_at"] = min(dies) * L0 if dies else None
    return r


def table(results):
    lines = ["| point | limit at rest (power) | Gershgorin at rest | measured limit | "
             "at rest / measured | Gershgorin / measured | smallest limit during the run "
             "/ measured | run lost atoms at |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        if "measured" not in r:
            lines.append(f"| {r['point']} | {r.get('error')} | | | | | |")
            continue
        dies = f"{r['dies_at']:.3g} s" if r.get("dies_at") else "-"
        st = [t for t in r["trials"] if t["stable"] and t["f"] * r["limit"] <= r["measured"]]
        best = max(st, key=lambda t: t["f"]) if st else None
        r["during"] = best["f"] * r["limit"] / best["ratio"] if best else float("nan")
        lines.append(f"| {r['point']} | {r['limit']:.3g} s | {r['gershgorin']:.3g} s | "
                     f"{r['measured']:.3g} s (unstable at {r['unstable_at']:.3g}) | "
                     f"{r['limit'] / r['measured']:.2f} | {r['gershgorin'] / r['measured']:.2f}"
                     f" | {r['during'] / r['measured']:.2f} | {dies} |")
    return "\n".join(lines)


def figure(results, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rs = [r for r in results if "measured" in r]
    y = range(len(rs))
    fig, ax = plt.subplots(figsize=(7.5, 0.32 * len(rs) + 1.4))
    ax.axvspan(0.7, 1.3, color="0.9", label="within 30 %")
    ax.axvline(1.0, color="0.5", lw=0.8)
    ax.plot([r["limit"] / r["measured"] for r in rs], y, "o", label="power at rest (default)")
    ax.plot([r["gershgorin"] / r["measured"] for r in rs], y, "s", mfc="none",
            label="gershgorin at rest (bound)")
    ax.plot([r.get("during", float("nan")) / r["measured"] for r in rs], y, "^",
            label="power, smallest during the run")
    ax.set_yticks(list(y))
    ax.set_yticklabels([r["point"] for r in rs], fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("predicted limit / measured stable limit")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title("compute dt/granular against bisection, quick scene", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
    want = sys.argv[2:]
    table_only = "--table-only" in want        # the stored runs only (timestep_doc.py)
    want = [a for a in want if a != "--table-only"]
    work = os.path.join(build, "bench-timestep")
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "stability_map.json")
    results = json.load(open(out)) if os.path.exists(out) else []
    redo = [a[5:] for a in want if a.startswith("redo:")]
    want = [a for a in want if not a.startswith("redo:")] + redo
    results = [r for r in results if r["point"] not in redo]
    done = {r["point"] for r in results}
    for i, p in enumerate(POINTS):
        if table_only or (want and p[0] not in want) or p[0] in done:
            continue
        r = measure(build, work, p, f"p{i:02d}")
        results.append(r)
        json.dump(results, open(out, "w"), indent=1)
    order = [p[0] for p in POINTS]
    results.sort(key=lambda r: order.index(r["point"]) if r["point"] in order else 99)
    results = [reclassify(r) for r in results]
    json.dump(results, open(out, "w"), indent=1)
    if not results:
        sys.exit(f"stability_map.py: ERROR: no points in {out}: run bench/timestep/stability_map.sh {build} first")
    tab = table(results)
    json.dump(results, open(out, "w"), indent=1)
    print(tab)
    figure(results, os.path.join(TOP, "doc/timestep-stability.png"))


if __name__ == "__main__":
    main()
