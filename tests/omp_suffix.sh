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

# the OPENMP check, the work folder, pack.data, run and compare
# shellcheck source=omp_common.sh
. "$(dirname "$0")/omp_common.sh"

# 300 shear steps of tests/omp/in.omp-shear, thermo every 20 steps: 16 lines
run ch 0 -var model ch
run ch_omp 2 -var model ch
run sh 0 -var model sh
run sh_omp 2 -var model sh
for v in ch ch_omp sh sh_omp; do
  [ "$(wc -l < "thermo.$v")" -eq 16 ] || fail "$v: not 16 thermo lines"
done

# which styles ran
for v in ch_omp sh_omp; do
  grep -Eq "^ *(set|using) 2 OpenMP thread\(s\) per MPI task" log.$v || fail "$v: not 2 threads"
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

# with and without the suffix: equal to round-off over the 300 steps.  Measured (14 Dec
# 2026): CH /omp 3e-15; SH identical for 180 steps, then 1e-9 relative from step 200 on (6e-8
# on pxz): tolerance 1e-6
compare ch ch_omp 1e-6 || fail "CH: gran/hertz/history/omp differs from the plain style beyond round-off"
compare sh sh_omp 1e-6 || fail "SH: -sf omp changed the numbers beyond round-off"
# SH at Vc 0.06 is not CH: the comparisons could fail
if cmp -s thermo.ch thermo.sh; then fail "SH at Vc 0.06 gives CH's numbers"; fi
echo "ok: CH ran gran/hertz/history/omp and SH gran/hertz/history/stribeck/omp on 2" \
     "threads; both agree with their runs without suffix to round-off"
