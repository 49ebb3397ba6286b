#!/bin/bash
# bench/walls_stribeck.sh [BUILD] [REPEATS] [STEPS]
#
# Cost of fix wall/gran/stribeck and wall/gran/region/stribeck against stock's fix on the
# same deck (bench/in.walls: 2025 grains sliding on a floor, every grain in a wall contact
# every step, no grain-grain contacts), 1 rank, hertz/history and granular hertz/material +
# mindlin, a flat wall (zplane, sheared) and a region wall (a plane region moving).  For each
# of the four walls: stock's fix, the stribeck fix at vc inf (stock's tangential model
# kept), at vc 1e30 (the capped model, mu = mu0 on every contact: stock's trajectory, so the
# cost of the cap alone) and at vc 0.06 (another trajectory: most contacts on the weakening
# branch).  All variants in one invocation, REPEATS interleaved rounds; reported: the median
# Modify time (the fixes; nve/sphere and gravity are the same in every variant), loop time
# and CPU time (user + sys of the process, start-up included), their ratios to stock, and the instructions executed in the wall fix's post_force
# (valgrind callgrind, inclusive, 200 steps; CALLGRIND=no skips them), which do not depend
# on the load of the machine.  The thermo of vc inf and vc 1e30 is checked equal to stock's.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-${REPEATS:-5}}
steps=${3:-2000}
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$(bash "$top/scripts/lmp-path" "$build")
plugin=$build/granularstribeckplugin.so
deck=$top/bench/in.walls
work=$build/bench/walls
mkdir -p "$work"
cd "$work"
walls=(hertz:flat hertz:region mindlin:flat mindlin:region)
variants=(stock inf 1e30 0.06)
# args WALL VARIANT: the deck's -var arguments, in the array a
args() {
  local model=${1%%:*} wall=${1##*:} fix=wall/gran
  [ "$wall" = region ] && fix=$fix/region
  [ "$2" != stock ] && fix=$fix/stribeck
  a=(-var model "$model" -var wall "$wall" -var fix "$fix")
  case $2 in
    stock) a+=(-var vcarg "") ;;
    inf) a+=(-var vcarg "vc inf") ;;
    *) a+=(-var vcarg "vc $2") ;;
  esac
}
out=$work/walls_stribeck.txt
: > "$out.runs"
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq "$reps"); do
  for w in "${walls[@]}"; do
    for v in "${variants[@]}"; do
      args "$w" "$v"
      log=log.$w.$v.$r
      # CPU time (user + sys) as well: on a loaded machine the wall time mostly measures the
      # share of a core the run got
      TIMEFORMAT="%U %S"
      cpu=$( { time "$lmp" -nocite -screen none -log "$log" -var plugin "$plugin" -in "$deck" \
        -var nsteps "$steps" "${a[@]}" > /dev/null ; } 2>&1 )
      awk -v k="$w $v" -v cpu="$cpu" '/^Loop time of/ {loop=$4} /^Modify +\|/ {mod=$5}
        END {split(cpu, c, " "); print k, loop, mod, c[1] + c[2]}' "$log" >> "$out.runs"
      awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$log" > "thermo.$w.$v"
    done
    for v in inf 1e30; do
      cmp -s "thermo.$w.stock" "thermo.$w.$v" || { echo "$w vc $v: thermo differs from stock" >&2; exit 1; }
    done
  done
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)

: > "$out.ir"
if command -v valgrind > /dev/null && [ "${CALLGRIND:-yes}" = yes ]; then
  for w in "${walls[@]}"; do
    for v in "${variants[@]}"; do
      args "$w" "$v"
      valgrind --tool=callgrind --callgrind-out-file="cg.$w.$v" "$lmp" -nocite -screen none \
        -log none -var plugin "$plugin" -in "$deck" -var nsteps 200 "${a[@]}" > /dev/null 2>&1
      # FixWallGranRegion::post_force or FixWallGran::post_force, whichever the wall runs
      ir=$(callgrind_annotate --inclusive=yes "cg.$w.$v" 2>/dev/null |
        awk '/FixWallGran(Region)?::post_force\(int\)/ && !ir {ir = $1; gsub(",", "", ir)} END {print ir}')
      echo "$w $v $ir" >> "$out.ir"
    done
  done
fi

/usr/bin/python3 - "$out.runs" "$reps" "$steps" "$load0" "$load1" "$out.ir" <<'PY' | tee "$out"
import statistics, sys
runs, reps, steps, load0, load1, irfile = sys.argv[1:]
t = {}
for line in open(runs):
    w, v, loop, mod, cpu = line.split()
    t.setdefault((w, v), []).append((float(loop), float(mod), float(cpu)))
ir = {}
for line in open(irfile):
    f = line.split()
    if len(f) == 3:
        ir[(f[0], f[1])] = int(f[2])
med = lambda k, i: statistics.median(x[i] for x in t[k])
print(f"stribeck wall fixes against stock's: bench/in.walls (2025 grains, each in a wall "
      f"contact every step), 1 rank, {steps} steps, median of {reps} interleaved rounds; "
      f"load average {load0} before, {load1} after")
print(f"{'wall':15s} {'variant':8s} {'loop s':>7s} {'ratio':>6s} {'Modify s':>8s} "
      f"{'min-max':>13s} {'ratio':>6s} {'CPU s':>6s} {'ratio':>6s} {'Ir post_force':>14s} "
      f"{'ratio':>7s}")
for w in sorted({k[0] for k in t}, key=lambda s: (s.split(':')[0], s)):
    for v in ["stock", "inf", "1e30", "0.06"]:
        k, s = (w, v), (w, "stock")
        m = [x[1] for x in t[k]]
        irs = (f"{ir[k]:14d} {ir[k] / ir[s]:7.4f}" if k in ir and s in ir
               else f"{'-':>14s} {'-':>7s}")
        print(f"{w:15s} {v:8s} {med(k, 0):7.3f} {med(k, 0) / med(s, 0):6.3f} "
              f"{med(k, 1):8.3f} {min(m):6.3f}-{max(m):<6.3f} {med(k, 1) / med(s, 1):6.3f} "
              f"{med(k, 2):6.3f} {med(k, 2) / med(s, 2):6.3f} {irs}")
PY
