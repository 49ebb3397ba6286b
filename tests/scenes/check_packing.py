#!/usr/bin/python3
"""Checks of a packing written by examples/prepare/in.prepare, from its data file alone.

    check_packing.py WHAT PREFIX PHI [N L]

WHAT is one of
  phi      volume fraction phi = N*V_mean/(Lx*Ly*Z0), Z0 = (wall centre distance) - (wall
           grain volume per unit area of one layer), within 1e-3 of PHI; walls are flat
           square layers of touching grains of diameter d_w at z = 0 and z = Zc
  overlap  largest overlap of two touching spheres (walls included, x and y periodic)
           below MAX_OVERLAP (units of d_w) and below the bound printed by the deck
           (PREFIX.log, from the largest normal force: the deck's timestep rule uses it)
  atoms    N grains (half 0.9, half 1.1 d_w), L*L grains per wall, all grains between
           the walls and inside the box: none lost
Prints the measured numbers; exit status 1 on a failed check.  Needs the analysis package
(its data file reader) on the path: PYTHONPATH=analysis, as ctest sets it.
"""

import math
import re
import sys

import numpy as np

from stribeck_analysis.readers import read_data

# d_w: Hertz theory is one of small overlaps, delta/d of a few percent; the physics check is
# the bound the deck derives from its largest normal force (measured 0.0233 d_w, bound
# 0.0249 d_w for the quick scene at phi = 0.63, seed 1)
MAX_OVERLAP = 0.03
D_W = 1.0


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def walls(a):
    w = a[a[:, 1] == 3]
    zmid = 0.5 * (w[:, 6].min() + w[:, 6].max())
    return w[w[:, 6] < zmid], w[w[:, 6] > zmid]


def check_phi(box, a, phi):
    lx = box["x"][1] - box["x"][0]
    ly = box["y"][1] - box["y"][0]
    bot, top = walls(a)
    for name, w in (("bottom", bot), ("top", top)):
        if np.ptp(w[:, 6]) > 1e-12:
            fail(f"{name} wall not flat: z spread {np.ptp(w[:, 6]):g}")
        if np.any(np.abs(w[:, 2] - D_W) > 1e-12):
            fail(f"{name} wall grains not of diameter d_w")
        frac = np.stack([w[:, 4] - 0.5 * D_W, w[:, 5] - 0.5 * D_W]) / D_W
        if np.abs(frac - np.round(frac)).max() > 1e-9 or len(w) != round(lx * ly / D_W**2):
            fail(f"{name} wall is not a square layer of touching grains")
    g = a[a[:, 1] != 3]
    zc = top[:, 6].mean() - bot[:, 6].mean()
    vw = math.pi / 6 * D_W**3
    z0 = zc - len(bot) * vw / (lx * ly)
    vgrains = (math.pi / 6 * g[:, 2] ** 3).sum()
    phim = vgrains / (lx * ly * z0)
    vmean = math.pi / 6 * (0.9**3 + 1.1**3) / 2 * D_W**3
    print(f"phi = {phim:.12f} (target {phi}), Z0 = {z0:.12f} cm, wall centre distance "
          f"{zc:.12f} cm, N*V_mean/(Lx*Ly*Z0) = {len(g) * vmean / (lx * ly * z0):.12f}")
    if abs(phim - phi) > 1e-3:
        fail(f"phi {phim} differs from {phi} by more than 1e-3")
    if abs(bot[:, 6].mean()) > 1e-12:
        fail("bottom wall not at z = 0")


def max_overlap(box, a):
    lx = box["x"][1] - box["x"][0]
    ly = box["y"][1] - box["y"][0]
    x = a[:, 4:7]
    r = a[:, 2] / 2
    best, npairs = 0.0, 0
    for i in range(len(a) - 1):
        d = x[i + 1:] - x[i]
        d[:, 0] -= lx * np.round(d[:, 0] / lx)
        d[:, 1] -= ly * np.round(d[:, 1] / ly)
        ov = r[i] + r[i + 1:] - np.sqrt((d**2).sum(axis=1))
        both_walls = (a[i, 1] == 3) & (a[i + 1:, 1] == 3)
        ov = ov[~both_walls]
        npairs += int((ov > 0).sum())
        if ov.size:
            best = max(best, ov.max())
    return best, npairs


def check_overlap(box, a, prefix):
    dmax, ncontacts = max_overlap(box, a)
    with open(prefix + ".log") as f:
        m = re.findall(r"largest overlap <= (\S+) cm", f.read())
    bound = float(m[-1])
    print(f"largest overlap {dmax:.6g} d_w over {ncontacts} contacts; deck's bound "
          f"{bound:.6g}; allowed {MAX_OVERLAP}")
    if dmax > MAX_OVERLAP * D_W:
        fail(f"largest overlap {dmax} > {MAX_OVERLAP} d_w")
    if dmax > bound:
        fail(f"largest overlap {dmax} above the bound {bound} the deck derived")
    if ncontacts == 0:
        fail("no contacts at all: not a compressed packing")


def check_atoms(box, a, n, L):
    bot, top = walls(a)
    g = a[a[:, 1] != 3]
    small = int((np.abs(g[:, 2] - 0.9 * D_W) < 1e-12).sum())
    large = int((np.abs(g[:, 2] - 1.1 * D_W) < 1e-12).sum())
    print(f"{len(a)} atoms: {small} small + {large} large grains, {len(bot)} + {len(top)} "
          "wall grains")
    if small != n // 2 or large != n - n // 2 or len(g) != n:
        fail(f"expected {n // 2} + {n - n // 2} grains")
    if len(bot) != L * L or len(top) != L * L:
        fail(f"expected {L * L} grains per wall")
    z = g[:, 6]
    if z.min() <= bot[:, 6].max() or z.max() >= top[:, 6].min():
        fail("a grain is outside the gap between the walls")
    for k, dim in ((4, "x"), (5, "y"), (6, "z")):
        lo, hi = box[dim]
        if a[:, k].min() < lo or a[:, k].max() > hi:
            fail(f"an atom is outside the box in {dim}")


def main():
    what, prefix, phi = sys.argv[1], sys.argv[2], float(sys.argv[3])
    data = read_data(prefix + ".data")
    if data.style != "sphere":
        fail(f"{prefix}.data: atom style {data.style!r}, expected sphere")
    box, a = data.box, data.atoms
    if what == "phi":
        check_phi(box, a, phi)
    elif what == "overlap":
        check_overlap(box, a, prefix)
    elif what == "atoms":
        check_atoms(box, a, int(sys.argv[4]), int(sys.argv[5]))
    else:
        fail(f"unknown check {what}")
    print("ok")


if __name__ == "__main__":
    main()
