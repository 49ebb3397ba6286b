#!/bin/bash
# bench/timestep/stop_precision.sh [BUILD]
# What stopping by precision saves on three points of the phi_c campaign: CH mu0 0.2 on the
# quick packings of bench/timestep/stability_map.sh (phi 0.58, 0.61, 0.64, seed 1; run that first),
# strain 0.2 + at most 0.8, each with a fixed window and through the analysis' driver
# (python3 -m stribeck_analysis until-precise --tol 0.03 --tolZ 0.003, windows from 0.4 to
# 0.8); CPU times from /usr/bin/time (the driver and its runs), the summaries in the logs
# and the driver's table of windows (doc/timestep.md, section 5).  Runs in BUILD/bench-stop.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
lmp=$("$top/scripts/lmp-path" "$build")
mkdir -p "$build/bench-stop"
cd "$build/bench-stop"
for phi in 061 064 058; do
  for t in full tol; do
    run=("$lmp" -nocite -screen none -log ${t}_$phi.log -in "$top/examples/shear/in.shear"
         -var plugin "$build/granularstribeckplugin.so" -var scene quick
         -var packing "$build/bench-timestep/p$phi" -var model ch -var mu0 0.2 -var safety 0.4
         -var strain_transient 0.2 -var out ${t}_$phi)
    if [ $t = tol ]; then
      # exit status 1: the window 0.8 was not precise (its row says so)
      /usr/bin/time -f "%e %U" -o ${t}_$phi.time nice -n 5 env PYTHONPATH="$top/analysis" \
        /usr/bin/python3 -m stribeck_analysis until-precise --tol 0.03 --tolZ 0.003 \
        --strain-min 0.4 --strain-max 0.8 -- "${run[@]}" > ${t}_$phi.windows || [ $? -eq 1 ]
    else
      /usr/bin/time -f "%e %U" -o ${t}_$phi.time nice -n 5 "${run[@]}" -var strain_sample 0.8
    fi
  done
done
for f in full_*.log tol_*.log; do
  echo "${f%.log}: CPU $(cut -d' ' -f2 "${f%.log}.time") s; $(grep '^summary' "$f" | sed 's/.* strain /strain /')"
  [ -f "${f%.log}.windows" ] && sed 's/^/  /' "${f%.log}.windows"
done
