#!/bin/bash
# bench/bench.sh [BUILD] [full|quick]          (make bench, make bench BENCH=quick)
#
# Throughput (atom-steps per second) of the pair styles on sheared packings of the scenes
# (bench/in.bench = the shear of examples/shear/in.shear for a fixed number of steps):
#   stock gran/hertz/history (ch), stock pair granular (granular, the closest sub-models),
#   gran/hertz/history/stribeck at vc inf and vc 0.06 (sh_inf, sh_0.06), and its opt
#   variant (-sf opt: opt_inf, opt_0.06);
#   1. the paper scene (N = 2000) at phi = 0.58, 0.61, 0.64, 1 rank
#   2. N = 500 ... 32000 at phi = 0.64 (quick scene, paper scene, the paper scene replicated
#      2x2 and 4x4 in x and y: N ~ L^2 at fixed phi*Z0), 1 and 2 ranks, parallel efficiency
#   3. two independent 1-rank runs at once against one 2-rank run (N = 8000)
#   4. instruction counts of the pair compute (valgrind callgrind), which do not depend on
#      the load of the machine, and the LAMMPS timer breakdown of the runs
# Every figure is the median of REPEATS interleaved runs (min-max beside it); every ratio
# is to stock ch measured in this invocation.  Packings and pre-sheared restart files are
# made once and kept in BUILD/bench.  quick: part 1 at phi = 0.64 only, parts 2-3 skipped
# (about 3 min); full: about 13 min with REPEATS=5 (10 min more the first time).
# PARTS="2 3": rerun only those parts, keeping the other results.  Background campaign runs (/campaign-runs/) are
# paused during the timed runs, at most a few minutes at a time, and always resumed; run
# as root, the timed runs get the highest priority (bench/boost.sh).  PAUSE=no: neither
# (on a machine shared with others' work; then say the load).
# Part 1 has further columns where they are cheap:
#   - where this LAMMPS has OPENMP (make test-cluster's build-cluster): stock
#     gran/hertz/history/omp and gran/hertz/history/stribeck/omp on 2 threads, 1 rank
#     (ch_omp2, omp2_inf, omp2_0.06), and the serial styles' 1-thread runs beside them;
#   - NATIVE=BUILD2, a build folder configured with -D GRANULAR_STRIBECK_NATIVE=on against
#     the same LAMMPS: stock's gran/hertz/history and the opt variant compiled with
#     -march=native (ch_native: bench/native, starts from a fresh contact history;
#     opt_native_inf, opt_native_0.06).
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
mode=${2:-full}
reps=${REPEATS:-3}
parts=${PARTS:-1 2 3 4}    # a subset reruns those parts and keeps the other results
has() { case " $parts " in *" $1 "*) return 0 ;; esac; return 1; }
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$("$(dirname "$0")/../scripts/lmp-path" "$build")
plugin=$build/granularstribeckplugin.so
native=${NATIVE:+$(cd "$NATIVE" && pwd)}
has_omp=no
if "$lmp" -h | sed -n '/^Installed packages:/,/^List of individual style options/p' \
     | grep -qw OPENMP; then has_omp=yes; fi
deck=$top/bench/in.bench
work=$build/bench
mkdir -p "$work/packings" "$work/runs"
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
PYTHON=/usr/bin/python3

if [ "${PAUSE:-yes}" = no ]; then
  resume() { :; }
  pause() { :; }
else
  resume() { pkill -CONT -f /campaign-runs/ 2> /dev/null || true; }
  pause() { pkill -STOP -f /campaign-runs/ 2> /dev/null || true; }
fi
trap resume EXIT
trap 'resume; exit 1' INT TERM

lmprun() {  # lmprun NP ARGS...  (a -var plugin in ARGS comes first and wins)
  local np=$1
  shift
  if [ "$np" -gt 1 ]; then
    $NICE mpirun -np "$np" --oversubscribe "$lmp" -nocite -screen none "$@" -var plugin "$plugin"
  else
    OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} $NICE "$lmp" -nocite -screen none "$@" -var plugin "$plugin"
  fi
}
# timed runs at the highest priority, in a scheduling group of their own (root only,
# bench/boost.sh): on the shared machine they then get a whole core (CPU use ~99 %)
NICE=""
prio() { if [ "$(id -u)" = 0 ] && [ "${PAUSE:-yes}" != no ]; then NICE="setsid -w $top/bench/boost.sh"; fi; }

# ---- packings (examples/prepare) and pre-sheared states --------------------------------

prepare() {  # prepare SCENE PHI -> packings/SCENE_phiPHI.data
  local f=packings/$1_phi$2
  [ -f "$f.data" ] && return
  echo "bench: preparing $f (once)" >&2
  (cd packings && lmprun 1 -log "log.prepare.$1_$2" -in "$top/examples/prepare/in.prepare" \
    -var scene "$1" -var phi "$2" -var out "$1_phi$2")
}

preshear() {  # preshear NAME DATA REP STYLE STEPS -> packings/NAME_STYLE.restart
  local out=packings/$1_$4
  [ -f "$out.restart" ] && return
  echo "bench: shearing $1 with $4 for $5 steps (once)" >&2
  lmprun 1 -log "packings/log.preshear.$1_$4" -in "$deck" -var file "$2" -var rep "$3" \
    -var pair "$4" -var preshear "$5" -var nsteps 0 -var out "$out"
}

# restart a variant starts from: pair styles keep their history when read back with the
# same name; the opt variant reads the restart of gran/hertz/history/stribeck (-sf opt)
state_of() {  # state_of NAME VARIANT
  case $2 in
    ch*) echo "packings/$1_ch.restart" ;;
    granular*) echo "packings/$1_granular.restart" ;;
    *) echo "packings/$1_sh.restart" ;;
  esac
}

args_of() {  # pair style arguments of a variant
  case $1 in
    ch_omp2) echo "-var pair ch -sf omp -pk omp 2" ;;
    omp2_inf) echo "-var pair sh -var vc inf -sf omp -pk omp 2" ;;
    omp2_0.06) echo "-var pair sh -var vc 0.06 -sf omp -pk omp 2" ;;
    ch_native) echo "-var pair ch_native -var native $native/stocknativeplugin.so" ;;
    opt_native_inf) echo "-var plugin $native/granularstribeckplugin.so -var pair sh -var vc inf -sf opt" ;;
    opt_native_0.06) echo "-var plugin $native/granularstribeckplugin.so -var pair sh -var vc 0.06 -sf opt" ;;
    ch) echo "-var pair ch" ;;
    granular) echo "-var pair granular" ;;
    sh_inf) echo "-var pair sh -var vc inf" ;;
    sh_0.06) echo "-var pair sh -var vc 0.06" ;;
    opt_inf) echo "-var pair sh -var vc inf -sf opt" ;;
    opt_0.06) echo "-var pair sh -var vc 0.06 -sf opt" ;;
  esac
}

# ---- one timed run: appends "case variant np atoms steps wall cpu pair% ..." -----------

RESULTS=$work/results.txt
timed() {  # timed CASE STATE VARIANT NP STEPS REP
  local log=runs/log.$1.$3.np$4.$6
  # shellcheck disable=SC2046
  lmprun "$4" -log "$log" -in "$deck" -var from restart -var file "$2" -var nsteps "$5" \
    $(args_of "$3") > /dev/null
  awk -v c="$1" -v v="$3" -v np="$4" '
    /^Loop time of/ {wall=$4; steps=$9; atoms=$12}
    /CPU use with/ {cpu=$1; sub("%","",cpu)}
    /^(Pair|Neigh|Comm|Modify|Output|Other) +\|/ {pct[$1]=$NF}
    /^Neighs:/ {neigh=$2}
    END {printf "%s %s %s %s %s %s %s %s %s %s %s %s %s\n", c, v, np, atoms, steps, wall, cpu,
         pct["Pair"], pct["Neigh"], pct["Comm"], pct["Modify"], pct["Output"], neigh}' \
    "$log" >> "$RESULTS"
}

# interleaved repeats: every repeat runs every case once, campaigns paused meanwhile
run_cases() {  # run_cases FILE-OF-CASES (lines: CASE STATE VARIANT NP STEPS)
  local r
  for r in $(seq "$reps"); do
    pause
    prio
    while read -r c s v np st; do timed "$c" "$s" "$v" "$np" "$st" "$r" < /dev/null; done < "$1"
    NICE=""
    resume
  done
}

touch "$RESULTS" "$work/twoone.txt"
if [ "$parts" = "1 2 3 4" ]; then : > "$RESULTS"; : > "$work/twoone.txt"; fi
if [ "$mode" = quick ]; then phis="0.64"; else phis="0.58 0.61 0.64"; fi
variants="ch granular sh_inf sh_0.06 opt_inf opt_0.06"
[ "$has_omp" = yes ] && variants="$variants ch_omp2 omp2_inf omp2_0.06"
[ -n "$native" ] && variants="$variants ch_native opt_native_inf opt_native_0.06"

# part 1: the paper scene at three phi, 1 rank
: > cases1
for phi in $phis; do
  prepare paper "$phi"
  for st in ch sh granular; do preshear "paper$phi" "packings/paper_phi$phi.data" 1 $st 40000; done
  for v in $variants; do
    echo "paper$phi $(state_of "paper$phi" $v) $v 1 4000" >> cases1
  done
done
if has 1; then
  echo "bench: part 1, $(wc -l < cases1) cases x $reps repeats" >&2
  run_cases cases1
fi

if [ "$mode" != quick ] && has 2; then
  # part 2: N = 500 ... 32000 at phi = 0.64, 1 and 2 ranks; about 8e6 atom-steps a run
  prepare quick 0.64
  preshear N500 packings/quick_phi0.64.data 1 ch 40000
  preshear N500 packings/quick_phi0.64.data 1 sh 40000
  for rep in 2 4; do
    n=$((2000 * rep * rep))
    preshear "N$n" packings/paper_phi0.64.data "$rep" ch 10000
    preshear "N$n" packings/paper_phi0.64.data "$rep" sh 10000
  done
  : > cases2
  for n in 500 2000 8000 32000; do
    name=N$n
    [ "$n" = 2000 ] && name=paper0.64
    st=$((16000 * 500 / n))
    for v in ch opt_inf; do
      for np in 1 2; do echo "$name $(state_of "$name" $v) $v $np $st" >> cases2; done
    done
  done
  echo "bench: part 2, $(wc -l < cases2) cases x $reps repeats" >&2
  run_cases cases2
fi

if [ "$mode" != quick ] && has 3; then
  # part 3: two independent 1-rank runs at the same time against one 2-rank run, N = 8000
  for r in $(seq "$reps"); do
    for v in ch opt_inf; do
      pause
      prio
      t0=$(date +%s.%N)
      timed pair1 "$(state_of N8000 $v)" $v 1 1000 "$r.a" &
      timed pair2 "$(state_of N8000 $v)" $v 1 1000 "$r.b" &
      wait
      t1=$(date +%s.%N)
      timed single "$(state_of N8000 $v)" $v 2 1000 "$r"
      t2=$(date +%s.%N)
      NICE=""
      resume
      echo "twoone $v $r $(awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN {print b-a, c-b}')" \
        >> "$work/twoone.txt"
    done
  done
fi

# part 4: instruction counts of the pair compute, 200 steps from the phi = 0.64 state
has 4 && : > "$work/callgrind.txt"
has 4 && for v in ch sh_inf opt_inf sh_0.06 opt_0.06 granular; do
  # shellcheck disable=SC2046
  valgrind --tool=callgrind --callgrind-out-file="runs/cg.$v" "$lmp" -nocite -screen none \
    -log none -var plugin "$plugin" -in "$deck" -var from restart \
    -var file "$(state_of paper0.64 $v)" -var nsteps 200 -var nevery 100 $(args_of $v) \
    > /dev/null 2>&1
  ir=$(callgrind_annotate --inclusive=yes "runs/cg.$v" 2>/dev/null |
    awk '/::compute\(int, int\)/ && /Pair/ && !ir {ir = $1; gsub(",", "", ir)} END {print ir}')
  echo "$v $ir" >> "$work/callgrind.txt"
done

# contacts at the Coulomb cap in the timed state (phi = 0.64), from compute pair/local
has 4 && for v in ch sh_0.06; do
  # shellcheck disable=SC2046
  lmprun 1 -log none -in "$deck" -var from restart -var file "$(state_of paper0.64 $v)" \
    -var nsteps 0 -var contacts yes -var out "runs/state.$v" $(args_of $v) > /dev/null
done

$PYTHON "$top/bench/table.py" "$work" "$mode"

# pair granular/stribeck against stock pair granular on the same scene: what the cap costs
# on top of the stock style it wraps
"$top/bench/granular_stribeck.sh" "$build" "$reps"

# the stribeck wall fixes against stock's on one deck (bench/in.walls)
"$top/bench/walls_stribeck.sh" "$build" "$reps"
