#!/bin/bash
# bench/timestep/accuracy_table.sh [BUILD] [DECK]
# Runs of the accuracy table of doc/timestep.md (about 20 core-minutes): the quick scene
# (N 500) and the paper scene (N 2000) at phi = 0.63, U = 1 cm/s, then
# bench/timestep/accuracy_table.py BUILD draws the table and the figure.
#   dt:     CH mu0 0.2 and SH Vc 0.06, seed 1, strain 0.05 + 0.1,
#           dt = 0.125 (reference), 0.25, 0.5, 1, 2 x the stable limit at rest (-var safety,
#           fix dt/check off)
#   window: CH, quick, seeds 1-3, strain 0.2 + 1.0 at 0.5 x the limit (sub-windows 0.1 ... 1)
#   N:      CH, paper scene, seeds 1-2, strain 0.2 + 0.5 at 0.5 x the limit
# Resumable: a run whose log has a summary line is not run again.  Two runs at a time.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
deck=${2:-$top/examples/shear/in.shear}
lmp=$("$top/scripts/lmp-path" "$build")
plugin=$build/granularstribeckplugin.so
work=$build/bench-accuracy
mkdir -p "$work"
cd "$work"
prep() {  # prep NAME SCENE SEED
  [ -f "$1.restart" ] || nice -n 5 "$lmp" -nocite -screen none -log "$1.prepare.log" \
    -in "$top/examples/prepare/in.prepare" -var scene "$2" -var phi 0.63 -var seed "$3" -var out "$1"
}
for s in 1 2 3; do prep quick_s$s quick $s; done
for s in 1 2; do prep paper_s$s paper $s; done
jobs=()
for m in "ch -var mu0 0.2" "sh -var mu0 1.0 -var vc 0.06"; do
  mm=${m%% *}
  for f in 0.25 0.5 1 2 4; do
    jobs+=("dt_${mm}_f$f quick_s1 quick -var model $m -var safety $(awk "BEGIN{print 0.5*$f}") -var dtcheck 1e30 -var strain_transient 0.05 -var strain_sample 0.1")
    # (f: dt in units of 0.5 x the limit at rest, the safety of the deck when these ran)
  done
done
m="ch -var mu0 0.2"
for s in 1 2 3; do
  jobs+=("win_ch_s$s quick_s$s quick -var model $m -var safety 0.5 -var strain_transient 0.2 -var strain_sample 1.0")
done
for s in 1 2; do
  jobs+=("n2000_ch_s$s paper_s$s paper -var model $m -var safety 0.5 -var strain_transient 0.2 -var strain_sample 0.5")
done
run() {  # run NAME PACKING SCENE ARGS...
  local name=$1 pack=$2 scene=$3; shift 3
  grep -q '^summary:' "$name.log" 2>/dev/null && return 0
  /usr/bin/time -f "%e %U" -o "$name.time" nice -n 5 "$lmp" -nocite -screen none -log "$name.log" \
    -in "$deck" -var plugin "$plugin" -var scene "$scene" -var packing "$pack" "$@" -var out "$name" || true
}
n=0
for j in "${jobs[@]}"; do
  # shellcheck disable=SC2086
  run $j &
  n=$((n + 1))
  if [ $((n % 2)) -eq 0 ]; then wait; fi
done
wait
echo "runs in $work"
