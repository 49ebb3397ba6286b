#!/bin/bash
# study/timestep/stop_precision.sh [BUILD]
# What stopping by precision saves on three points of the phi_c campaign: CH mu0 0.2 on the
# quick packings of study/timestep/stability_map.sh (phi 0.58, 0.61, 0.64, seed 1; run that first),
# strain 0.2 + at most 0.8, each with a fixed window and with
# -var tol 0.03 -var tolZ 0.003 -var dblock 0.05; CPU times from /usr/bin/time, the
# summaries in the logs (doc/timestep.md, section 5).  Runs in BUILD/bench-stop.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-build}" && pwd)
lmp=$build/_deps/lammps-build/lmp
mkdir -p "$build/bench-stop"
cd "$build/bench-stop"
for phi in 061 064 058; do
  for t in full tol; do
    extra=()
    [ $t = tol ] && extra=(-var tol 0.03 -var tolZ 0.003 -var dblock 0.05)
    /usr/bin/time -f "%e %U" -o ${t}_$phi.time nice -n 5 "$lmp" -nocite -screen none \
      -log ${t}_$phi.log -in "$top/examples/shear/in.shear" \
      -var plugin "$build/granularstribeckplugin.so" -var scene quick \
      -var packing "$build/bench-timestep/p$phi" -var model ch -var mu0 0.2 -var safety 0.4 \
      -var strain_transient 0.2 -var strain_sample 0.8 "${extra[@]}" -var out ${t}_$phi
  done
done
for f in full_*.log tol_*.log; do
  echo "${f%.log}: CPU $(cut -d' ' -f2 "${f%.log}.time") s; $(grep '^summary' "$f" | sed 's/.* strain /strain /')"
done
