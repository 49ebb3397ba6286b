#!/usr/bin/python3
"""Check a shear run (examples/shear/in.shear) against doc/output-format.md.

    check_contract.py DOC PREFIX LOG [PREFIX LOG ...]

For each run: PREFIX.params holds exactly the keys of the contract's params table and
PREFIX.series the columns of its series table, in that order, under the fix ave/time
header; the numbers are consistent (phi = N*V_mean/(Lx*Ly*Z0), gammadot = U/Z0,
m = rho*V_mean, time = step*dt, strain = U*time/Z0, the window ends at strain_transient +
strain_sample); the summary line of LOG equals the time averages of the window samples of
the series (strain >= strain_transient); and the wall stresses are those of a compressed,
sheared packing (szz > 0 on both walls, <sxz> > 0, the two walls' <szz> within 10 %).
The files are read with the analysis package's readers (PYTHONPATH=analysis, as ctest
sets it), which also check the fix ave/time header and every line.
"""

import math
import re
import sys

import numpy as np

from stribeck_analysis.readers import read_fix_ave_time, read_params

V_MEAN = math.pi / 6 * (0.9**3 + 1.1**3) / 2      # d_w = 1 cm


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def contract(doc):
    """Backticked names in the first column of the params and of the series table."""
    text = open(doc).read()
    parts = re.split(r"^## ", text, flags=re.M)
    tables = {}
    for p in parts:
        kind = "params" if p.startswith("`PREFIX.params`") else \
            "series" if p.startswith("`PREFIX.series`") else None
        if kind:
            names = []
            for ln in p.splitlines():
                if ln.startswith("| `"):
                    names += re.findall(r"`([^`]+)`", ln.split("|")[1])
            tables[kind] = names
    if set(tables) != {"params", "series"}:
        fail(f"{doc}: params and series tables not found")
    return tables["params"], tables["series"]


def close(a, b, rel, what):
    if not abs(a - b) <= rel * max(abs(a), abs(b), 1e-300):
        fail(f"{what}: {a!r} != {b!r} (rel. tol. {rel})")


def check(doc, prefix, log):
    keys, cols = contract(doc)
    p = read_params(prefix + ".params")    # keys in file order, a repeated key is an error
    if list(p) != keys:
        fail(f"{prefix}.params keys {list(p)} != contract {keys}")
    if p["model"] not in ("CH", "SH") or p["scene"] not in ("paper", "quick"):
        fail(f"model {p['model']} / scene {p['scene']}")
    if p["model"] == "CH" and p["Vc"] != math.inf:
        fail("CH run with Vc != inf")
    f = {k: float(v) for k, v in p.items() if k not in ("model", "pair_style", "scene", "prep", "ended")}
    close(f["phi"] * f["Lx"] * f["Ly"] * f["Z0"], f["N"] * V_MEAN * f["d"]**3, 1e-12,
          "phi*Lx*Ly*Z0 vs N*V_mean")
    close(f["gammadot"], f["U"] / f["Z0"], 1e-12, "gammadot vs U/Z0")
    close(f["m"], f["rho"] * V_MEAN * f["d"]**3, 1e-12, "m vs rho*V_mean")

    c = read_fix_ave_time(prefix + ".series")    # header checked, columns in file order
    if list(c) != cols:
        fail(f"{prefix}.series columns {list(c)} != contract {cols}")
    s = np.column_stack([c[name] for name in cols])
    for i in range(len(s)):
        close(c["v_time"][i], c["TimeStep"][i] * f["dt"], 1e-12, f"time of sample {i}")
        close(c["v_strain"][i], f["U"] * c["v_time"][i] / f["Z0"], 1e-12,
              f"strain of sample {i}")
    if c["v_strain"][0] != 0.0 or len(set(np.diff(c["TimeStep"]))) != 1:
        fail("samples do not start at strain 0 or are not evenly spaced")
    close(c["v_strain"][-1], f["strain_transient"] + f["strain_run"], 1e-9,
          "last strain vs strain_transient + strain_run")
    # the deck has no stopping rule (until-precise of the analysis is): every window ends
    # at its strain
    if p["ended"] != "strain":
        fail(f"ended = {p['ended']}: must be strain")
    close(f["strain_run"], f["strain_sample"], 1e-9, "strain_run vs strain_sample")

    w = c["v_strain"] >= f["strain_transient"]
    mine = {"samples": w.sum(),
            "szz": (0.5 * (c["v_szz_bot"] + c["v_szz_top"]))[w].mean(),
            "sxz": (0.5 * (c["v_sxz_bot"] + c["v_sxz_top"]))[w].mean(),
            "Z": c["v_Z"][w].mean(), "xi_Z": c["v_Z"][w].std(ddof=1),
            "eel": c["v_eel"][w].mean(), "ke": c["v_ke"][w].mean(),
            "szz_bot": c["v_szz_bot"][w].mean(), "szz_top": c["v_szz_top"][w].mean()}
    summ = [ln for ln in open(log) if ln.startswith("summary:")]
    if len(summ) != 1:
        fail(f"{log}: {len(summ)} summary lines")
    toks = summ[0].split()[1:]
    their = dict(zip(toks[0::2], toks[1::2]))
    for k, v in mine.items():
        close(float(their[k]), float(v), 1e-8 if k != "xi_Z" else 1e-6, f"summary {k}")
    print(f"{prefix}: {len(p)} keys, {len(cols)} columns, {len(s)} samples "
          f"({mine['samples']} in the window); szz {mine['szz']:.6g} sxz {mine['sxz']:.6g} "
          f"(bottom {mine['szz_bot']:.6g}, top {mine['szz_top']:.6g}) Z {mine['Z']:.4f}")
    if not (c["v_szz_bot"][w].min() > 0 and c["v_szz_top"][w].min() > 0 and mine["sxz"] > 0):
        fail("wall stresses are not those of a compressed packing sheared in +-x")
    close(mine["szz_bot"], mine["szz_top"], 0.1, "<szz> bottom vs top")


def main():
    doc, runs = sys.argv[1], sys.argv[2:]
    for prefix, log in zip(runs[0::2], runs[1::2]):
        check(doc, prefix, log)
    print("ok")


if __name__ == "__main__":
    main()
