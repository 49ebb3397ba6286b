#!/bin/bash
# bench/granular_stribeck.sh [BUILD] [REPEATS] [STEPS]          (a line of make bench)
#
# Cost of pair granular/stribeck against stock pair granular on the same scene: the paper
# scene (N = 2000) at phi = 0.64, sheared with hertz + viscoelastic damping + mindlin
# (bench/in.bench, pair granular and granular_stribeck), from one pre-sheared restart file
# of pair granular, 1 rank.  Variants: stock pair granular, granular/stribeck at vc inf
# (stock's tangential model kept), at vc 1e30 (the capped model, mu = mu0 on every contact:
# stock's trajectory, so the cost of the cap alone) and at vc 0.06 (another trajectory).  REPEATS interleaved rounds (each runs every variant once, in turn); reported:
# the median wall time, Pair time and CPU time of each and the ratio of the medians to
# stock, with the load average of the machine; and the instructions of the pair compute
# (valgrind callgrind, 200 steps; CALLGRIND=no skips them), which do not depend on the load.
# Nothing else is paused: on a shared machine the timed ratios are what interleaving gives,
# see the load.  Packing and restart are kept in BUILD/bench.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-${REPEATS:-5}}
steps=${3:-4000}
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$(bash "$top/scripts/lmp-path" "$build")
plugin=$build/granularstribeckplugin.so
deck=$top/bench/in.bench
work=$build/bench
mkdir -p "$work/packings" "$work/runs"
cd "$work"
run() { "$lmp" -nocite -screen none -var plugin "$plugin" "$@" > /dev/null; }

if [ ! -f packings/paper_phi0.64.data ]; then
  echo "granular_stribeck bench: preparing packings/paper_phi0.64 (once)" >&2
  (cd packings && run -log log.prepare.paper_0.64 -in "$top/examples/prepare/in.prepare" \
    -var scene paper -var phi 0.64 -var out paper_phi0.64)
fi
if [ ! -f packings/paper0.64_granular.restart ]; then
  echo "granular_stribeck bench: shearing with pair granular for 40000 steps (once)" >&2
  run -log packings/log.preshear.paper0.64_granular -in "$deck" \
    -var file packings/paper_phi0.64.data -var pair granular -var preshear 40000 \
    -var nsteps 0 -var out packings/paper0.64_granular
fi

out=$work/granular_stribeck.txt
# variant_args V: the deck's -var arguments of variant V, in the array a
variant_args() {
  case $1 in
    granular) a=(-var pair granular) ;;
    gs_inf) a=(-var pair granular_stribeck -var vc inf) ;;
    gs_1e30) a=(-var pair granular_stribeck -var vc 1e30) ;;
    gs_0.06) a=(-var pair granular_stribeck -var vc 0.06) ;;
  esac
}
: > "$out.runs"
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq "$reps"); do
  for v in granular gs_inf gs_1e30 gs_0.06; do
    variant_args "$v"
    log=runs/log.gs.$v.$r
    # CPU time (user + sys) of the run as well as its wall time: on a loaded machine the
    # wall time mostly measures the share of a core the run got
    TIMEFORMAT="%U %S"
    cpu=$( { time run -log "$log" -in "$deck" -var from restart \
      -var file packings/paper0.64_granular.restart -var nsteps "$steps" "${a[@]}" ; } 2>&1 )
    awk -v v="$v" -v cpu="$cpu" '/^Loop time of/ {wall=$4} /^Pair +\|/ {pair=$5}
      END {split(cpu, c, " "); print v, wall, pair, c[1] + c[2]}' "$log" >> "$out.runs"
  done
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)

# instructions executed in the pair compute (valgrind callgrind, PairGranular::compute
# inclusive, 200 steps): independent of the load
: > "$out.ir"
if command -v valgrind > /dev/null && [ "${CALLGRIND:-yes}" = yes ]; then
  for v in granular gs_inf gs_1e30 gs_0.06; do
    variant_args "$v"
    valgrind --tool=callgrind --callgrind-out-file="runs/cg.gs.$v" "$lmp" -nocite -screen none \
      -log none -var plugin "$plugin" -in "$deck" -var from restart \
      -var file packings/paper0.64_granular.restart -var nsteps 200 -var nevery 100 \
      "${a[@]}" > /dev/null 2>&1
    ir=$(callgrind_annotate --inclusive=yes "runs/cg.gs.$v" 2>/dev/null |
      awk '/PairGranular::compute\(int, int\)/ && !ir {ir = $1; gsub(",", "", ir)} END {print ir}')
    echo "$v $ir" >> "$out.ir"
  done
fi

/usr/bin/python3 - "$out.runs" "$reps" "$steps" "$load0" "$load1" "$out.ir" <<'PY' | tee "$out"
import statistics, sys
runs, reps, steps, load0, load1, irfile = sys.argv[1:]
t = {}
for line in open(runs):
    v, wall, pair, cpu = line.split()
    t.setdefault(v, []).append((float(wall), float(pair), float(cpu)))
ir = dict(line.split() for line in open(irfile) if len(line.split()) == 2)
names = {"granular": "stock pair granular", "gs_inf": "granular/stribeck, vc inf",
         "gs_1e30": "granular/stribeck, vc 1e30", "gs_0.06": "granular/stribeck, vc 0.06"}
med = lambda v, k: statistics.median(x[k] for x in t[v])
print(f"pair granular/stribeck against stock pair granular: paper scene (N 2000) at "
      f"phi 0.64, hertz + mindlin, 1 rank, {steps} steps, median of {reps} interleaved "
      f"rounds; load average {load0} before, {load1} after")
print(f"{'variant':28s} {'wall s':>7s} {'min-max':>13s} {'ratio':>6s} {'Pair s':>7s} "
      f"{'ratio':>6s} {'CPU s':>7s} {'min-max':>13s} {'ratio':>6s} {'Ir pair':>12s} {'ratio':>6s}")
for v in ["granular", "gs_inf", "gs_1e30", "gs_0.06"]:
    w = [x[0] for x in t[v]]
    c = [x[2] for x in t[v]]
    irs = (f"{int(ir[v]):12d} {int(ir[v]) / int(ir['granular']):6.4f}"
           if v in ir and "granular" in ir else f"{'-':>12s} {'-':>6s}")
    print(f"{names[v]:28s} {med(v, 0):7.3f} {min(w):6.2f}-{max(w):<6.2f} "
          f"{med(v, 0) / med('granular', 0):6.3f} {med(v, 1):7.3f} "
          f"{med(v, 1) / med('granular', 1):6.3f} {med(v, 2):7.3f} {min(c):6.2f}-{max(c):<6.2f} "
          f"{med(v, 2) / med('granular', 2):6.3f} {irs}")
PY
