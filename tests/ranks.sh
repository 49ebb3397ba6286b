#!/bin/bash
# ranks.sh MODE LMP PLUGIN EXAMPLES_DIR    (run in a working folder; doc/reliability.md)
# The packing of tests/ranks/in.ranks-prep (SH-sheared, 270 grains between two walls of 36
# wall grains, made once on 1 rank by MODE prep) sheared on 1, 2, 3 and 4 ranks, the 4 ranks
# on two processor grids (4 1 1 and 2 2 1); more ranks than cores: --oversubscribe.
#   prep      make the packing (ranks.data)
#   exact     at each count: SH at vc inf (exact path and -sf opt) and stock CH, 1000 steps:
#             the dumps (x v f omega torque of every atom, %.17g) and the series (Z, wall
#             stresses, every 20 steps) identical byte for byte
#   roundoff  SH at vc 0.06, 100 steps: every count within a relative 1e-9 of 1 rank (the
#             forces are summed in another order on other decompositions: round-off only)
#   stats     SH at vc 0.06, U 10 cm/s, 20000 steps: the time averages of Z and of the wall
#             stress szz of every count within 3.5 combined block errors of the 1-rank run
set -eu
mode=$1 lmp=$2 plugin=$3 examples=$4
here=$(cd "$(dirname "$0")" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
fail() { echo "FAIL: $*"; exit 1; }
# cases: NP:PX,PY,PZ (* = LAMMPS' own grid); RANKS_CASES="1:*,*,* 4:2,2,1" runs a subset
# (the first case is the reference of roundoff and stats)
cases=${RANKS_CASES:-"1:*,*,* 2:*,*,* 3:*,*,* 4:4,1,1 4:2,2,1"}
run() {   # run NP PX,PY,PZ TAG ARGS...: in.ranks-case on NP ranks
  local np=$1 grid=$2 tag=$3; shift 3
  local px py pz; IFS=, read -r px py pz <<< "$grid"
  mpirun --oversubscribe -np "$np" "$lmp" -nocite -screen none -log "$tag.log" -in "$here/ranks/in.ranks-case" \
    -var plugin "$plugin" -var packing ranks.data -var tag "$tag" -var px "$px" -var py "$py" -var pz "$pz" "$@" \
    || fail "$tag: lmp failed: $(grep -m1 ERROR "$tag.log" || tail -2 "$tag.log")"
  grep -q "^ranks: grid " "$tag.log" || fail "$tag: no closing line in $tag.log"
  local g; g=$(grep -m1 -o "[0-9]* by [0-9]* by [0-9]* MPI processor grid" "$tag.log" | awk '{print $1 * $3 * $5}')
  [ "$g" = "$np" ] || fail "$tag: the processor grid of $tag.log has ${g:-no} ranks, not $np"
  if grep -q "Lost atoms" "$tag.log"; then fail "$tag: atoms lost"; fi
}
grid_of() { grep -m1 -o "[0-9]* by [0-9]* by [0-9]* MPI processor grid" "$1.log"; }
case "$mode" in
  prep)
    "$lmp" -nocite -screen none -log ranks.prep.log -in "$here/ranks/in.ranks-prep" \
      -var deck "$examples/pair/in.stribeck-shear" -var plugin "$plugin" -var tag ranks \
      -var model sh -var vc 0.06 -var L 6 -var N 270 -var nshear 2000 -var seed 771 \
      || fail "packing: $(grep -m1 ERROR ranks.prep.log || tail -2 ranks.prep.log)"
    [ -s ranks.data ] || fail "no ranks.data"
    echo "ok: packing ranks.data: $(awk '/ atoms$/ {print $1; exit}' ranks.data) atoms" ;;
  exact)
    for c in $cases; do
      np=${c%%:*} grid=${c#*:} t=np${np}_$(tr -d ',*' <<< "$grid")
      run "$np" "$grid" "ex_sh_$t" -var model sh -var vc inf -var nrun 1000
      run "$np" "$grid" "ex_ch_$t" -var model ch -var nrun 1000
      run "$np" "$grid" "ex_opt_$t" -var model sh -var vc inf -var nrun 1000 -sf opt
      grep -q "pair gran/hertz/history/stribeck/opt" "ex_opt_$t.log" || fail "$np ranks: -sf opt did not select the opt variant"
      for v in sh opt; do
        cmp -s "ex_${v}_$t.dump" "ex_ch_$t.dump" || fail "$np ranks ($(grid_of "ex_sh_$t")): $v vc inf and CH dumps differ in $(diff "ex_${v}_$t.dump" "ex_ch_$t.dump" | grep -c '^<') lines"
        cmp -s "ex_${v}_$t.series" "ex_ch_$t.series" || fail "$np ranks: $v vc inf and CH series differ"
      done
      echo "ok: $np ranks, $(grid_of "ex_sh_$t"): SH vc inf (exact path and -sf opt) = CH after 1000 steps, $(grep -c . "ex_sh_$t.dump") dump lines and $(grep -vc '^#' "ex_sh_$t.series") samples identical"
    done ;;
  roundoff|stats)
    rm -f "$mode.list"
    if [ "$mode" = roundoff ]; then nrun=100 nev=10 U=1; else nrun=20000 nev=20 U=10; fi
    for c in $cases; do
      np=${c%%:*} grid=${c#*:} t=${mode}_np${np}_$(tr -d ',*' <<< "$grid")
      run "$np" "$grid" "$t" -var model sh -var vc 0.06 -var nrun $nrun -var nevery $nev -var U $U
      echo "$t $(grid_of "$t" | sed 's/ MPI processor grid//')" >> "$mode.list"
    done
    "$PYTHON" - "$mode" "$here/../analysis" <<'PY'
import sys, numpy as np
mode, ana = sys.argv[1], sys.argv[2]
sys.path.insert(0, ana)
cases = [l.split(None, 1) for l in open(mode + ".list")]
def dump(t):
    rows = open(t + ".dump").read().split("ITEM: ATOMS")[1].splitlines()[1:]
    return np.array([[float(v) for v in r.split()] for r in rows])
def series(t):
    return np.loadtxt(t + ".series", comments="#")
ref, refname = cases[0][0], cases[0][1].strip()
bad = 0
if mode == "roundoff":
    tol = 1e-9
    a = dump(ref)
    names = ["x", "v", "f", "omega", "torque"]
    for t, grid in cases[1:]:
        b = dump(t)
        assert a.shape == b.shape and (a[:, 0] == b[:, 0]).all(), t
        worst = []
        for k, nm in enumerate(names):
            cols = slice(1 + 3 * k, 4 + 3 * k)
            scale = np.abs(a[:, cols]).max()
            worst.append(np.abs(a[:, cols] - b[:, cols]).max() / scale)
        w = max(worst)
        ident = (a == b).all()
        print(f"{'ok' if w < tol else 'FAIL'}: {grid.strip()}: after 100 SH steps the largest difference to 1 rank "
              f"is {w:.2g} of the largest value ({', '.join(f'{n} {x:.1g}' for n, x in zip(names, worst))})"
              + (" (identical)" if ident else ""))
        bad += w >= tol
else:
    from stribeck_analysis.summary import block_average
    def est(t):
        s = series(t)
        s = s[len(s) // 5:]          # the first fifth: transient after the start
        return {"Z": block_average(s[:, 1]), "szz": block_average(0.5 * (s[:, 2] + s[:, 3]))}
    e0 = est(ref)
    for t, grid in cases:
        e = est(t)
        parts = []
        for q in ("Z", "szz"):
            d = e[q].value - e0[q].value
            s = np.hypot(e[q].se, e0[q].se)
            ok = t == ref or abs(d) < 3.5 * s
            bad += not ok
            parts.append(f"{q} {e[q].value:.5g} +- {e[q].se:.2g}" + ("" if t == ref else f" ({d / s:+.2f} sigma{'' if ok else ' FAIL'})"))
        print(f"{'ok' if all('FAIL' not in p for p in parts) else 'FAIL'}: {grid.strip()}: " + ", ".join(parts))
sys.exit(1 if bad else 0)
PY
    ;;
  *) fail "mode $mode: prep, exact, roundoff or stats" ;;
esac
