#!/bin/bash
# bench/profile.sh [BUILD] [REPEATS]
# Where the time of the pair compute goes, on the sheared paper scene at phi = 0.64 (the
# state bench/bench.sh leaves in BUILD/bench/packings): each variant is run with the
# neighbour skin of the decks (0.2 cm) and with 0.6 cm, which adds non-touching neighbours
# and keeps the contacts; the difference of the Pair CPU times over the difference of the
# neighbour counts is the cost of a non-touching neighbour, the rest over the contacts the
# cost of a contact.  CPU time = LAMMPS' Pair time x its "CPU use"; cycles at the core clock
# bench/table.py measures.  Median of REPEATS interleaved runs, campaigns paused and the
# runs at the highest priority as in bench.sh.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-3}
top=$(cd "$(dirname "$0")/.." && pwd)
lmp=$build/_deps/lammps-build/lmp
work=$build/bench
cd "$work"
resume() { pkill -CONT -f /campaign-runs/ 2> /dev/null || true; }
trap resume EXIT INT TERM
boost=""
if [ "$(id -u)" = 0 ]; then boost="setsid -w $top/bench/boost.sh"; fi    # see bench.sh
out=$work/profile.txt
: > "$out"
for r in $(seq "$reps"); do
  pkill -STOP -f /campaign-runs/ 2> /dev/null || true
  for v in ch sh_inf opt_inf; do
    case $v in
      ch) a="-var pair ch"; st=ch ;;
      sh_inf) a="-var pair sh"; st=sh ;;
      opt_inf) a="-var pair sh -sf opt"; st=sh ;;
    esac
    for skin in 0.2 0.6; do
      log=runs/log.profile.$v.$skin.$r
      # shellcheck disable=SC2086
      $boost "$lmp" -nocite -screen none -log "$log" -var plugin "$build/granularstribeckplugin.so" \
        -in "$top/bench/in.bench" -var from restart -var file "packings/paper0.64_$st.restart" \
        -var nsteps 3000 -var skin $skin $a > /dev/null
      awk -v v=$v -v s=$skin '
        /^Loop time of/ {steps=$9}
        /CPU use with/ {cpu=$1; sub("%","",cpu)}
        /^Pair +\|/ {pair=$3}
        /^Neighs:/ {neigh=$2}
        /^ +[0-9]+ +[0-9]+ / {nc=$NF}
        END {print v, s, steps, pair*cpu/100, neigh, nc}' "$log" >> "$out"
    done
  done
  resume
done
/usr/bin/python3 - "$out" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
by = {}
for v, s, steps, t, neigh, nc in rows:
    by.setdefault((v, s), []).append((int(steps), float(t), float(neigh), float(nc)))
try:
    ghz = float(open(sys.argv[1].replace("profile.txt", "clock.ghz")).read())
except OSError:
    ghz = float("nan")
print(f"| variant | neighbour pairs (skin 0.2 / 0.6) | contacts | Pair CPU ns per step |"
      f" per non-touching neighbour: ns / cycles | per contact: ns / cycles |")
print("|---|---:|---:|---:|---:|---:|")
for v in ["ch", "sh_inf", "opt_inf"]:
    a, b = by.get((v, "0.2"), []), by.get((v, "0.6"), [])
    if not a or not b:
        continue
    steps = a[0][0]
    ta = statistics.median(x[1] for x in a) / steps * 1e9
    tb = statistics.median(x[1] for x in b) / steps * 1e9
    na, nb, nc = a[0][2], b[0][2], a[0][3]
    cnt = (tb - ta) / (nb - na)
    cc = (ta - cnt * (na - nc)) / nc
    print(f"| {v} | {na:.0f} / {nb:.0f} | {nc:.0f} | {ta:.0f} | {cnt:.1f} / {cnt * ghz:.0f} |"
          f" {cc:.1f} / {cc * ghz:.0f} |")
PY
