#!/bin/bash
# bench/lanes.sh [BUILD]: the opt variant at each width of its kernel (1, 2, 4, 8 lanes,
# GRANULAR_STRIBECK_LANES) against stock gran/hertz/history, side by side in one run
# (doc/benchmarks-lanes.md).
#
# The timed runs are bench/in.bench (the shear of examples/shear/in.shear) from a sheared
# state, as in bench/bench.sh: the paper scene at phi = 0.64 (N = 2000) and, with
# SIZES="2000 32000", that packing replicated 4 x 4 (N = 32000).  Each repeat runs every
# case once, in turn (interleaved); every ratio is stock's time over the variant's in the
# same repeat, the median over the repeats (min-max beside it).  Nothing is paused and no
# priority changed: on a shared machine say the load.  Packings and sheared states are
# made once and kept in BUILD/bench (as bench.sh keeps them; PRESHEAR steps, default 10000).
#   REPEATS (5), SIZES (2000), WIDTHS (those this CPU runs), STEPS (1e7 atom-steps / N),
#   BASE (the other variants: "ch sh_inf sh_0.06"; stock ch is the reference, always run).
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$("$top/scripts/lmp-path" "$build")
plugin=$build/granularstribeckplugin.so
deck=$top/bench/in.bench
reps=${REPEATS:-5}
sizes=${SIZES:-2000}
preshear_steps=${PRESHEAR:-10000}
flags=" $(grep -m1 '^flags' /proc/cpuinfo) "
if [ -z "${WIDTHS:-}" ]; then
  WIDTHS="1 2"
  [[ $flags == *" avx2 "* ]] && WIDTHS="$WIDTHS 4 8"
fi
work=$build/bench
mkdir -p "$work/packings" "$work/lanes"
cd "$work"

lmprun() { "$lmp" -nocite -screen none "$@" -var plugin "$plugin"; }

prepare() {  # packings/paper_phi0.64.data (bench.sh makes the same)
  local f=packings/paper_phi0.64
  [ -f "$f.data" ] && return
  echo "lanes: preparing $f (once)" >&2
  (cd packings && lmprun -log log.prepare.paper_0.64 -in "$top/examples/prepare/in.prepare" \
    -var scene paper -var phi 0.64 -var out paper_phi0.64)
}

preshear() {  # preshear N STYLE -> packings/lanesN_STYLE.restart
  local out=packings/lanes$1_$2 rep=1
  [ "$1" = 32000 ] && rep=4
  [ -f "$out.restart" ] && return
  echo "lanes: shearing N = $1 with $2 for $preshear_steps steps (once)" >&2
  lmprun -log "packings/log.preshear.lanes$1_$2" -in "$deck" -var file \
    packings/paper_phi0.64.data -var rep $rep -var pair "$2" -var preshear "$preshear_steps" \
    -var nsteps 0 -var out "$out"
}

results=$work/lanes/results.N${sizes// /_}.txt
: > "$results"
timed() {  # timed N VARIANT REPEAT: one run; appends N variant wall cpu% pair% neigh% ...
  local n=$1 v=$2 r=$3 log=lanes/log.$1.$2.$3 st=$((10000000 / $1))
  [ -n "${STEPS:-}" ] && st=$STEPS
  local args=(-var pair sh -sf opt) state=packings/lanes${n}_sh.restart w=
  case $v in
    ch) args=(-var pair ch) state=packings/lanes${n}_ch.restart ;;
    sh_inf) args=(-var pair sh -var vc inf) ;;
    sh_0.06) args=(-var pair sh -var vc 0.06) ;;
    opt_inf_w*) args+=(-var vc inf) w=${v#opt_inf_w} ;;
    opt_0.06_w*) args+=(-var vc 0.06) w=${v#opt_0.06_w} ;;
  esac
  if [ -n "$w" ]; then
    GRANULAR_STRIBECK_LANES=$w lmprun -log "$log" -in "$deck" -var from restart \
      -var file "$state" -var nsteps "$st" "${args[@]}" > /dev/null
    grep -q "opt: contacts $w at a time" "$log" ||
      { echo "lanes: $log is not $w lanes" >&2; exit 1; }
  else
    lmprun -log "$log" -in "$deck" -var from restart -var file "$state" -var nsteps "$st" \
      "${args[@]}" > /dev/null
  fi
  awk -v n="$n" -v v="$v" -v r="$r" '
    /^Loop time of/ {wall=$4}
    /CPU use with/ {cpu=$1; sub("%","",cpu)}
    /^(Pair|Neigh|Comm|Modify|Output|Other) +\|/ {pct[$1]=$NF}
    END {printf "%s %s %s %s %s %s %s %s %s %s %s\n", n, v, r, wall, cpu, pct["Pair"],
         pct["Neigh"], pct["Comm"], pct["Modify"], pct["Output"], pct["Other"]}' \
    "$log" >> "$results"
}

prepare
variants="ch ${BASE-sh_inf sh_0.06}"
variants=${variants/ch ch/ch}
for w in $WIDTHS; do variants="$variants opt_inf_w$w opt_0.06_w$w"; done
for n in $sizes; do
  preshear "$n" ch
  preshear "$n" sh
done
echo "lanes: $(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg), $reps repeats" >&2
for r in $(seq "$reps"); do
  for n in $sizes; do
    for v in $variants; do timed "$n" "$v" "$r"; done
  done
done
echo "lanes: $(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
/usr/bin/python3 "$top/bench/lanes_table.py" "$results"
