"""Tables of bench/bench.sh: python3 table.py WORKDIR [full|quick] (stdlib only)."""

import os
import statistics
import subprocess
import sys

work = sys.argv[1]
mode = sys.argv[2] if len(sys.argv) > 2 else "full"
ORDER = ["ch", "granular", "sh_inf", "sh_0.06", "opt_inf", "opt_0.06",
         "ch_omp2", "omp2_inf", "omp2_0.06", "ch_native", "opt_native_inf", "opt_native_0.06"]
NAMES = {"ch": "stock gran/hertz/history", "granular": "stock pair granular",
         "sh_inf": "stribeck, vc inf", "sh_0.06": "stribeck, vc 0.06",
         "opt_inf": "stribeck/opt, vc inf", "opt_0.06": "stribeck/opt, vc 0.06",
         "ch_omp2": "stock gran/hertz/history/omp, 2 threads",
         "omp2_inf": "stribeck/omp, 2 threads, vc inf",
         "omp2_0.06": "stribeck/omp, 2 threads, vc 0.06",
         "ch_native": "stock gran/hertz/history, -march=native",
         "opt_native_inf": "stribeck/opt, -march=native, vc inf",
         "opt_native_0.06": "stribeck/opt, -march=native, vc 0.06"}
# the further columns of part 1, each against its own reference (same repeat round)
PAIRS = [("ch_omp2", "ch"), ("omp2_inf", "sh_inf"), ("omp2_0.06", "sh_0.06"),
         ("ch_native", "ch"), ("opt_native_inf", "opt_inf"), ("opt_native_0.06", "opt_0.06"),
         ("opt_native_inf", "ch_native"), ("opt_native_0.06", "ch_native")]


def clock_ghz():
    """Core clock from a chain of dependent integer adds (1 per cycle), in CPU time."""
    src = os.path.join(work, "clock.c")
    exe = os.path.join(work, "clock")
    with open(src, "w") as f:
        f.write("""#include <stdio.h>
#include <time.h>
int main(void) { struct timespec a, b; long n = 1000000000, x = 0;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
  __asm__ volatile("mov %1, %%rcx\\n1: add $1, %0\\n add $1, %0\\n add $1, %0\\n"
                   " add $1, %0\\n dec %%rcx\\n jnz 1b" : "+r"(x) : "r"(n / 4) : "rcx");
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  printf("%.3f\\n", n / ((b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec)) / 1e9); }
""")
    try:
        subprocess.run(["cc", "-O1", src, "-o", exe], check=True, capture_output=True)
        return float(subprocess.run([exe], check=True, capture_output=True,
                                    text=True).stdout)
    except (OSError, subprocess.CalledProcessError, ValueError):
        return float("nan")


rows = []
with open(os.path.join(work, "results.txt")) as f:
    for line in f:
        p = line.split()
        if len(p) < 13:
            continue
        rows.append(dict(case=p[0], v=p[1], np=int(p[2]), atoms=int(p[3]), steps=int(p[4]),
                         wall=float(p[5]), cpu=float(p[6]) / 100.0, pair=float(p[7]),
                         neigh_pct=float(p[8]), comm=float(p[9]), modify=float(p[10]),
                         output=float(p[11]), neigh=int(float(p[12]))))


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def spread(xs):
    return f"{min(xs):.3g}-{max(xs):.3g}" if xs else "-"


def pick(case, v, np):
    return [r for r in rows if r["case"] == case and r["v"] == v and r["np"] == np]


def thr(r):  # atom-steps per wall second
    return r["atoms"] * r["steps"] / r["wall"]


def ratios(case, v, np, base="ch", cpu=False):
    """Per-repeat ratio of throughput to the base variant of the same repeat round."""
    a, b = pick(case, v, np), pick(case, base, np)
    out = []
    for x, y in zip(a, b):
        tx = thr(x) * (1.0 / x["cpu"] if cpu else 1.0)
        ty = thr(y) * (1.0 / y["cpu"] if cpu else 1.0)
        out.append(tx / ty)
    return out


ghz = clock_ghz()
with open(os.path.join(work, "clock.ghz"), "w") as f:
    f.write(f"{ghz}\n")
print(f"# core clock (dependent-add chain, CPU time): {ghz:.2f} GHz; repeats per figure: "
      f"{len(pick(rows[0]['case'], 'ch', 1)) if rows else 0}")

print("\n## 1. paper scene (N = 2000 + 200 wall grains), sheared, 1 rank\n")
print("| phi | variant | katom-steps/s (wall) | min-max | vs stock | min-max |"
      " vs stock (CPU time) | Pair % |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
cases = [c for c in dict.fromkeys(r["case"] for r in rows) if c.startswith("paper")]
for case in cases:
    for v in ORDER:
        rs = pick(case, v, 1)
        if not rs:
            continue
        t = [thr(r) / 1e3 for r in rs]
        q = ratios(case, v, 1)
        qc = ratios(case, v, 1, cpu=True)
        print(f"| {case[5:]} | {NAMES[v]} | {med(t):.0f} | {spread(t)} | {med(q):.3f} |"
              f" {spread(q)} | {med(qc):.3f} | {med([r['pair'] for r in rs]):.1f} |")

if any(pick(c, v, 1) for c in cases for v, _ in PAIRS):
    print("\n## 1b. /omp on 2 threads and -march=native, against their references\n")
    print("| phi | variant | reference | speed-up (wall) | min-max |")
    print("|---|---|---|---:|---:|")
    for case in cases:
        for v, base in PAIRS:
            q = ratios(case, v, 1, base=base)
            if q:
                print(f"| {case[5:]} | {NAMES[v]} | {NAMES[base]} | {med(q):.3f} |"
                      f" {spread(q)} |")

print("\n## LAMMPS timer breakdown, phi = 0.64, 1 rank (median % of the loop time)\n")
print("| variant | Pair | Neigh | Comm | Modify | Output | neighbour pairs |"
      " ns per pair and step | cycles per pair |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for v in ORDER:
    rs = pick("paper0.64", v, 1)
    if not rs:
        continue
    # CPU time of Pair per neighbour pair and step
    ns = med([r["wall"] * r["cpu"] * r["pair"] / 100 / (r["steps"] * r["neigh"]) * 1e9
              for r in rs])
    print(f"| {NAMES[v]} | {med([r['pair'] for r in rs]):.1f} |"
          f" {med([r['neigh_pct'] for r in rs]):.1f} | {med([r['comm'] for r in rs]):.1f} |"
          f" {med([r['modify'] for r in rs]):.1f} | {med([r['output'] for r in rs]):.1f} |"
          f" {rs[0]['neigh']} | {ns:.1f} | {ns * ghz:.0f} |")

if mode != "quick":
    print("\n## 2. scaling with N at phi = 0.64, 1 and 2 ranks\n")
    print("| N grains | atoms | variant | katom-steps/s 1 rank | 2 ranks | parallel efficiency |"
          " min-max | opt vs stock, 1 / 2 ranks |")
    print("|---:|---:|---|---:|---:|---:|---:|---:|")
    for case, n in [("N500", 500), ("paper0.64", 2000), ("N8000", 8000), ("N32000", 32000)]:
        for v in ["ch", "opt_inf"]:
            r1, r2 = pick(case, v, 1), pick(case, v, 2)
            if not r1 or not r2:
                continue
            t1 = [thr(r) / 1e3 for r in r1]
            t2 = [thr(r) / 1e3 for r in r2]
            eff = [b / (2 * a) for a, b in zip(t1, t2)]
            q1 = ratios(case, "opt_inf", 1) if v == "opt_inf" else []
            q2 = ratios(case, "opt_inf", 2) if v == "opt_inf" else []
            qs = f"{med(q1):.2f} / {med(q2):.2f}" if q1 else ""
            print(f"| {n} | {r1[0]['atoms']} | {NAMES[v]} | {med(t1):.0f} | {med(t2):.0f} |"
                  f" {100 * med(eff):.0f} % | {100 * min(eff):.0f}-{100 * max(eff):.0f} % |"
                  f" {qs} |")

    p1, p2 = {}, {}
    for v in ["ch", "opt_inf"]:
        a1, a2, one = pick("pair1", v, 1), pick("pair2", v, 1), pick("single", v, 2)
        if not (a1 and a2 and one):
            continue
        if v == "ch":
            print("\n## 3. N = 8000: two independent 1-rank runs at once against one 2-rank run\n")
            print("| variant | two 1-rank runs at once: katom-steps/s (sum) | one 2-rank run |"
                  " ratio (min-max) |")
            print("|---|---:|---:|---:|")
        two = [(thr(x) + thr(y)) / 1e3 for x, y in zip(a1, a2)]
        sgl = [thr(z) / 1e3 for z in one]
        rat = [x / y for x, y in zip(two, sgl)]
        print(f"| {NAMES[v]} | {med(two):.0f} | {med(sgl):.0f} | {med(rat):.2f}"
              f" ({spread(rat)}) |")

print("\n## 4. instructions of the pair compute (valgrind callgrind), 200 steps, phi = 0.64\n")
print("| variant | instructions | vs stock | per neighbour pair and step |")
print("|---|---:|---:|---:|")
neigh = pick("paper0.64", "ch", 1)[0]["neigh"] if pick("paper0.64", "ch", 1) else 0
base = None
with open(os.path.join(work, "callgrind.txt")) as f:
    for line in f:
        p = line.split()
        if len(p) < 2:
            continue
        ir = int(p[1])
        base = base or ir
        per = ir / (201 * neigh) if neigh else float("nan")
        print(f"| {NAMES[p[0]]} | {ir:,} | {ir / base:.3f} | {per:.0f} |")

print("\n## contacts of the timed state, phi = 0.64 (compute pair/local)\n")
for v, mu0 in [("ch", 1.0), ("sh_0.06", None)]:
    path = os.path.join(work, "runs", f"state.{v}.contacts")
    if not os.path.exists(path):
        continue
    npair = ntouch = ncap = 0
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p or line.startswith("ITEM") or len(p) < 3:
                continue
            try:
                vals = [float(x) for x in p]
            except ValueError:
                continue
            npair += 1
            dist, fn, fs = vals[0], vals[1], vals[2]
            mu = vals[3] if mu0 is None else mu0
            if fn != 0.0 or fs != 0.0:
                ntouch += 1
                if fs >= (1 - 1e-9) * mu * abs(fn) * dist:
                    ncap += 1
    print(f"- {NAMES[v]}: {ntouch} contacts (of {neigh} neighbour pairs:"
          f" {100 * ntouch / max(neigh, 1):.0f} %), {ncap} of them at the Coulomb cap"
          f" ({100 * ncap / max(ntouch, 1):.1f} %)")
