#!/bin/bash
# omp_stribeck.sh LMP PLUGIN EXAMPLES: gran/hertz/history/stribeck/omp against the serial
# style, on a packing of examples/pair/in.stribeck-shear (152 atoms, compressed and relaxed
# with stock CH) sheared for 300 steps at Vc 0.06 (the cap and the weakening both act):
#   1. 1 thread (-sf omp -pk omp 1, the fixes without suffix): the serial style's numbers
#      digit for digit (the /omp loop adds force and torque contact by contact as compute()
#      does);
#   2. 2 threads: the same to round-off (per-thread forces summed in another order):
#      forces of the first step within 1e-12 of their scale, the 300 steps within 1e-6;
#   3. history and restart across thread counts: a restart file written after 150 steps by
#      the serial style, read by it and by /omp on 1 and 2 threads, and one written on 2
#      threads read on 1 and 2, each run 150 steps more: serial and 1 thread agree digit for
#      digit, the others with them to round-off (1e-6).
# Exit 77 (skipped) when this LAMMPS has no OPENMP package.
set -u
lmp=$1 plugin=$2 examples=$3
fail() { echo "FAIL: $*"; exit 1; }

# the OPENMP check, the work folder, pack.data, run and compare
# shellcheck source=omp_common.sh
. "$(dirname "$0")/omp_common.sh"
# the scene (tests/omp/in.omp-shear) at Vc 0.06, thermo every 30 steps, with the fixes
# without their /omp variants (fix nve/sphere/omp rounds differently): what is compared is
# the pair style
sc=(-var model sh -var fixes off -var dthermo 30)

# 1. one thread: digit for digit
run serial 0 "${sc[@]}"
run omp1 1 "${sc[@]}"
grep -q "pair gran/hertz/history/stribeck/omp, perpetual" log.omp1 \
  || fail "omp1: gran/hertz/history/stribeck/omp did not run"
grep -q "^Last active /omp style is pair_style gran/hertz/history/stribeck/omp" log.omp1 \
  || fail "omp1: LAMMPS does not report gran/hertz/history/stribeck/omp as the active /omp style"
cmp -s thermo.serial thermo.omp1 || { compare serial omp1 0; fail "1 thread: thermo differs"; }
cmp -s forces.serial forces.omp1 || fail "1 thread: final forces and torques differ"
echo "ok: 1 thread = serial digit for digit ($(wc -l < thermo.serial) thermo lines, forces, torques)"

# 2. two threads: round-off
run omp2 2 "${sc[@]}"
grep -Eq "^ *(set|using) 2 OpenMP thread\(s\) per MPI task" log.omp2 || fail "omp2: not 2 threads"
head -1 thermo.serial > thermo.serial0
head -1 thermo.omp2 > thermo.omp20
compare serial0 omp20 1e-12 || fail "2 threads: first-step forces beyond round-off"
compare serial omp2 1e-6 || fail "2 threads: 300 steps beyond round-off"
if cmp -s thermo.serial thermo.omp2; then echo "note: 2 threads gave identical thermo"; fi

# 3. history and restart across thread counts.  A restart file names the style that wrote
# it (under -sf omp: the /omp style).  (a) written by the serial style after 150 steps,
# read by the serial style and by /omp on 1 and on 2 threads (-sf omp); (b) written on 2
# threads, read on 1 and on 2 threads.  A plain restart does not continue a granular run
# to round-off (read_restart recomputes the forces, which caps the histories: 1e-2 here;
# fix restart/exact and restart_roundtrip.sh, run with -sf omp by ctest, cover that): the
# runs that read a file are compared with each other
run sera 0 "${sc[@]}" -var nsteps 150 -var wr 1
run sera_0 0 "${sc[@]}" -var rd 1 -var nsteps 150
run sera_1 1 "${sc[@]}" -var rd 1 -var nsteps 150
run sera_2 2 "${sc[@]}" -var rd 1 -var nsteps 150
grep -q "restoring pair style gran/hertz/history/stribeck/omp" log.sera_1 \
  || fail "restart (a): the serial style's file not restored as /omp with -sf omp"
cmp -s thermo.sera_0 thermo.sera_1 || fail "restart (a): 1 thread and serial differ after reading"
cmp -s forces.sera_0 forces.sera_1 || fail "restart (a): forces of 1 thread and serial differ"
compare sera_0 sera_2 1e-6 || fail "restart (a): 2 threads beyond round-off of serial"
run omp2a 2 "${sc[@]}" -var nsteps 150 -var wr 1
run omp2b_1 1 "${sc[@]}" -var rd 1 -var nsteps 150
run omp2b_2 2 "${sc[@]}" -var rd 1 -var nsteps 150
grep -q "restoring pair style gran/hertz/history/stribeck/omp" log.omp2b_1 \
  || fail "restart (b): style not restored"
compare omp2b_1 omp2b_2 1e-6 || fail "restart (b): 1 and 2 threads beyond round-off"
compare sera_0 omp2b_1 1e-6 || fail "restart (b): the 2-thread file's run beyond round-off of (a)"
echo "ok: 2 threads = serial to round-off; restart files read across thread counts"
