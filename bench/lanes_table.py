"""Table of bench/lanes.sh: python3 lanes_table.py RESULTS (stdlib only).

RESULTS lines: N variant repeat wall cpu% pair% neigh% comm% modify% output% other%.
Ratios are stock's (ch) time over the variant's in the same repeat: wall time, and CPU time
(wall x CPU use, which a shared machine's time slicing disturbs less); medians over the
repeats, min-max beside them.  The timer breakdown is the median share of each part.
"""

import statistics
import sys

NAMES = {"ch": "stock gran/hertz/history", "sh_inf": "stribeck, vc inf",
         "sh_0.06": "stribeck, vc 0.06"}


def name(v):
    if v in NAMES:
        return NAMES[v]
    vc, w = v[len("opt_"):].split("_w")
    return f"stribeck/opt, vc {vc}, {w} lane{'s' if w != '1' else ''}"


def main(path):
    rows = {}
    for line in open(path):
        f = line.split()
        if len(f) < 11 or not f[3].replace(".", "").isdigit():
            continue
        n, v, r = f[0], f[1], f[2]
        wall, cpu = float(f[3]), float(f[4])
        parts = [float(x) for x in f[5:11]]
        rows.setdefault(n, {}).setdefault(v, {})[r] = (wall, wall * cpu / 100.0, cpu, parts)
    for n, by_v in rows.items():
        ref = by_v["ch"]
        print(f"\nN = {n}, 1 rank; ratio = stock's time / the variant's, same repeat; "
              f"{len(ref)} repeats\n")
        print("| variant | wall ratio (min-max) | CPU-time ratio (min-max) | CPU use | "
              "Pair % | Neigh % | Comm % | Modify % | Output % | Other % |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for v, by_r in by_v.items():
            rw = [ref[r][0] / by_r[r][0] for r in by_r if r in ref]
            rc = [ref[r][1] / by_r[r][1] for r in by_r if r in ref]
            cpu = statistics.median(x[2] for x in by_r.values())
            parts = [statistics.median(x[3][i] for x in by_r.values()) for i in range(6)]
            print(f"| {name(v)} | {statistics.median(rw):.3f}x ({min(rw):.2f}-{max(rw):.2f}) "
                  f"| {statistics.median(rc):.3f}x ({min(rc):.2f}-{max(rc):.2f}) "
                  f"| {cpu:.0f} % | " + " | ".join(f"{p:.1f}" for p in parts) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
