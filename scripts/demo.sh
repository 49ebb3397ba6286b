#!/bin/bash
# make demo (scripts/demo.sh BUILD_DIR): the quick scene of doc/scenes.md above phi_c.
# Prepares one packing (N = 500, phi = 0.63), shears it at U = 1 cm/s over a strain of 1
# with CH (mu0 = 0.2: gran/hertz/history/stribeck at vc inf, stock gran/hertz/history digit
# for digit, which tallies the elastic energy) and SH (mu0 = 1, Vc = 0.06 cm/s) side by side
# on two cores, draws the two stress time series side by side (as Fig. 7 b-c of Lo & Tsai)
# with the analysis package, and says what each run shows (events per unit strain, drop
# sizes over the mean stress, the two-of-three quake verdict on sigma_zz, Z and the elastic
# energy) beside what the paper says.
# Environment: DEMO_STRAIN (default 1.0: transient 0.2 + window), DEMO_OUT (folder),
# DEMO_SF (default "-sf opt"; empty: the exact pair style).
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$("$top/scripts/lmp-path" "$build") || { echo "demo: build first (make build)" >&2; exit 1; }
plugin=$build/granularstribeckplugin.so
python=/usr/bin/python3
[ -e "$plugin" ] || { echo "demo: $plugin not found: build first (make build)" >&2; exit 1; }
out=${DEMO_OUT:-$build/demo}
strain=${DEMO_STRAIN:-1.0}
window=$(awk -v s="$strain" 'BEGIN { printf "%g", s - 0.2 }')
mkdir -p "$out"
cd "$out"
SECONDS=0

echo "demo: preparing the quick packing, phi = 0.63 (log $out/log.prepare)"
"$lmp" -nocite -screen none -log log.prepare -in "$top/examples/prepare/in.prepare" \
  -var scene quick -var phi 0.63 -var seed 1 -var out packing
grep '^prepare: measured' log.prepare

# -sf opt: both run gran/hertz/history/stribeck/opt, the same numbers digit for digit in less
# time (doc/benchmarks.md)
common=(-nocite -screen none ${DEMO_SF--sf opt} -in "$top/examples/shear/in.shear" -var plugin "$plugin"
        -var scene quick -var packing packing -var U 1.0
        -var strain_transient 0.2 -var strain_sample "$window" -var dthermo 0.05)
echo "demo: shearing with CH and SH side by side, strain $strain (logs $out/log.ch, log.sh)"
"$lmp" "${common[@]}" -log log.ch -var model ch -var mu0 0.2 -var out ch &
ch=$!
"$lmp" "${common[@]}" -log log.sh -var model sh -var mu0 1.0 -var vc 0.06 -var out sh &
sh=$!
status=0
wait $ch || status=$?
wait $sh || status=$?
if [ $status -ne 0 ]; then
  echo "demo: a shear run failed, see $out/log.ch and $out/log.sh" >&2
  exit $status
fi
grep -h '^summary:' log.ch log.sh

echo "demo: drawing the time series"
(cd "$top/analysis" && $python -m stribeck_analysis timeseries -q --compare-paper \
   "$out/ch" "$out/sh" -o "$out/demo-timeseries.png")
echo "demo: figure $out/demo-timeseries.png (wall time ${SECONDS} s)"
