#!/bin/bash
# omp_suffix.sh LMP PLUGIN EXAMPLES: what `-sf omp -pk omp 2` does on a LAMMPS with the
# OPENMP package (the cluster-style build of `make test-cluster`).  A packing of
# examples/pair/in.stribeck-shear (152 atoms, compressed and relaxed with stock CH, no
# suffix) is sheared for 300 steps with and without the suffix:
#   - CH (stock gran/hertz/history): LAMMPS runs its /omp variant gran/hertz/history/omp on
#     2 threads ("Last active /omp style is pair_style gran/hertz/history/omp") and fix
#     nve/sphere/omp;
#   - SH (gran/hertz/history/stribeck): LAMMPS runs the plugin's
#     gran/hertz/history/stribeck/omp on 2 threads ("Last active /omp style is pair_style
#     gran/hertz/history/stribeck/omp") and fix nve/sphere/omp (before that variant existed
#     SH silently ran its serial style here; tests/omp_stribeck.sh tests the variant);
#   - both agree with their runs without suffix to round-off (1e-6 of each thermo column's
#     scale; measured below and in doc/reliability.md).
# Exit 77 (skipped) when this LAMMPS has no OPENMP package.
set -u
lmp=$1 plugin=$2 examples=$3
fail() { echo "FAIL: $*"; exit 1; }

# the OPENMP check, the work folder and pack.data
# shellcheck source=omp_packing.sh
. "$(dirname "$0")/omp_packing.sh"

# 300 shear steps of the packing, then the fixes LAMMPS actually created
cat > in.omp <<DECK
units           cgs
atom_style      sphere
boundary        p p f
comm_modify     vel yes
atom_modify     map array
read_data       pack.data
if "\${model} == sh" then "plugin load $plugin" &
  "pair_style gran/hertz/history/stribeck 1.5e7 1.5e7 1.5e5 0.0 1.0 0 vc 0.06" &
  else "pair_style gran/hertz/history 1.5e7 1.5e7 1.5e5 0.0 1.0 0"
pair_coeff      * *
neighbor        0.2 bin
neigh_modify    delay 0
timestep        1.0e-5
region          rup block INF INF INF INF 3.5 INF units box
group           walls type 2
group           up region rup
group           top intersect walls up
group           bottom subtract walls top
group           grains type 1
fix             frz walls freeze
fix             integ all nve/sphere
velocity        top set 0.5 0 0 units box
velocity        bottom set -0.5 0 0 units box
compute         rot grains erotate/sphere
thermo_style    custom step atoms ke c_rot press pxz pzz
thermo_modify   norm no format float %20.15g
thermo          20
run             300
info            fixes out log
DECK

run() {    # run NAME MODEL [LMP ARGS...]
  local name=$1 model=$2; shift 2
  OMP_NUM_THREADS=1 "$lmp" -nocite -screen none -in in.omp -log "log.$name" -var model "$model" "$@" \
    || fail "lmp $name: status $? ($(grep -m1 ERROR "log.$name"))"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on && $1 ~ /^[0-9]+$/' "log.$name" > "thermo.$name"
  [ "$(wc -l < "thermo.$name")" -eq 16 ] || fail "$name: not 16 thermo lines"
}
run ch       ch
run ch_omp   ch -sf omp -pk omp 2
run sh       sh
run sh_omp   sh -sf omp -pk omp 2

# which styles ran
for v in ch_omp sh_omp; do
  grep -q "^set 2 OpenMP thread(s) per MPI task" log.$v || fail "$v: not 2 threads"
  grep -q "style = nve/sphere/omp," log.$v || fail "$v: fix nve/sphere/omp did not run"
done
grep -q "^Last active /omp style is pair_style gran/hertz/history/omp" log.ch_omp \
  || fail "ch_omp: LAMMPS does not report gran/hertz/history/omp as the active /omp style"
grep -q "pair gran/hertz/history/omp, perpetual" log.ch_omp \
  || fail "ch_omp: stock's gran/hertz/history/omp did not run"
grep -q "^Loading plugin: gran/hertz/history with Stribeck" log.sh_omp || fail "sh_omp: plugin not loaded"
grep -q "pair gran/hertz/history/stribeck/omp, perpetual" log.sh_omp \
  || fail "sh_omp: gran/hertz/history/stribeck/omp did not run"
grep -q "^Last active /omp style is pair_style gran/hertz/history/stribeck/omp" log.sh_omp \
  || fail "sh_omp: LAMMPS does not report gran/hertz/history/stribeck/omp as the active /omp style"

# with and without the suffix: equal to round-off over the 300 steps.  Each column's
# difference is taken relative to the largest |value| of that column in the run (pxz
# crosses zero); measured (14 Dec 2026): CH /omp 3e-15; SH identical for 180 steps, then
# 1e-9 relative from step 200 on (6e-8 on pxz): tolerance 1e-6
compare() {    # compare A B
  paste "thermo.$1" "thermo.$2" | awk -v what="$1 vs $2" -v tol=1e-6 '
    { n = NF / 2; nl++
      for (k = 3; k <= n; k++) { a[nl, k] = $k; b[nl, k] = $(k + n)
        s = ($k < 0 ? -$k : $k); if (s > m[k]) m[k] = s } }
    END { for (l = 1; l <= nl; l++) for (k = 3; k <= n; k++) {
            d = a[l, k] - b[l, k]; if (d < 0) d = -d; r = d / (m[k] > 0 ? m[k] : 1)
            if (r > worst) worst = r
            if (r > tol) { print what ": line " l " column " k ": " a[l, k] " vs " b[l, k]; bad = 1 } }
          printf "%s: largest difference %.3g (relative to the column scale) over 300 steps\n", what, worst
          exit bad }'
}
compare ch ch_omp || fail "CH: gran/hertz/history/omp differs from the plain style beyond round-off"
compare sh sh_omp || fail "SH: -sf omp changed the numbers beyond round-off"
# SH at Vc 0.06 is not CH: the comparisons could fail
if cmp -s thermo.ch thermo.sh; then fail "SH at Vc 0.06 gives CH's numbers"; fi
echo "ok: CH ran gran/hertz/history/omp and SH gran/hertz/history/stribeck/omp on 2" \
     "threads; both agree with their runs without suffix to round-off"
