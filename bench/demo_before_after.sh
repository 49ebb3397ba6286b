#!/bin/bash
# bench/demo_before_after.sh [BUILD] [REF]: the demo's shear runs (quick scene, phi 0.63,
# U = 1 cm/s, strain 0.2 + 0.8, CH mu0 0.2 and SH Vc 0.06 side by side on the two cores)
# with the decks of commit REF (default 088de8d: the former timestep rule, the exact pair
# style) and with today's (the advised timestep, -sf opt), one after the other in one
# invocation, from one packing. Prints the wall time of each pair of runs, their ratio,
# and the window averages of both with their block errors (stribeck_analysis summary).
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
ref=${2:-088de8d}
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$build/_deps/lammps-build/lmp plugin=$build/granularstribeckplugin.so
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$build/bench/demo-before-after
mkdir -p "$out/ref"
cd "$out"
git -C "$top" show "$ref:examples/shear/in.shear" > ref/in.shear
"$lmp" -nocite -screen none -log log.prepare -in "$top/examples/prepare/in.prepare" \
  -var scene quick -var phi 0.63 -var seed 1 -var out packing
pair() {   # pair TAG DECK [lmp options]: CH and SH side by side; prints the wall time
  local tag=$1 deck=$2; shift 2
  local t0=$SECONDS
  for m in ch sh; do
    local mv="-var model ch -var mu0 0.2"
    [ $m = sh ] && mv="-var model sh -var mu0 1.0 -var vc 0.06"
    # shellcheck disable=SC2086
    "$lmp" -nocite -screen none "$@" -log log.$tag.$m -in "$deck" -var plugin "$plugin" \
      -var scene quick -var packing packing -var U 1.0 -var strain_transient 0.2 \
      -var strain_sample 0.8 -var dthermo 0.05 -var out $tag.$m $mv &
  done
  wait
  echo $((SECONDS - t0))
}
tb=$(pair before ref/in.shear)
ta=$(pair after "$top/examples/shear/in.shear" -sf opt)
echo "demo shear runs (CH and SH side by side): before ($ref, exact pair) $tb s, after (advised dt, -sf opt) $ta s: $(awk -v a=$tb -v b=$ta 'BEGIN{printf "%.2f", a/b}')x faster"
grep -h "^shear: dt" log.before.ch log.after.ch | cut -c1-60
cd "$top/analysis"
/usr/bin/python3 -m stribeck_analysis summary -q "$out"/before.ch "$out"/after.ch "$out"/before.sh "$out"/after.sh \
  | cut -f1,10,11,13,14,21,22
