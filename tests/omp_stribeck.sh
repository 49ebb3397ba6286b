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

# the OPENMP check, the work folder and pack.data
# shellcheck source=omp_packing.sh
. "$(dirname "$0")/omp_packing.sh"

# nsteps shear steps from the packing (or from a restart file), then the forces
cat > in.omp <<DECK
variable        rd index 0        # 1: start from half.restart instead of the packing
variable        nsteps index 300
variable        wr index 0        # 1: write half.restart at the end
units           cgs
atom_style      sphere
boundary        p p f
comm_modify     vel yes
atom_modify     map array
plugin load     $plugin
if "\${rd} == 0" then &
  "read_data pack.data" &
  "pair_style gran/hertz/history/stribeck 1.5e7 1.5e7 1.5e5 0.0 1.0 0 vc 0.06" &
  "pair_coeff * *" &
  else "read_restart half.restart"
neighbor        0.2 bin
neigh_modify    delay 0
timestep        1.0e-5
region          rup block INF INF INF INF 3.5 INF units box
group           walls type 2
group           up region rup
group           top intersect walls up
group           bottom subtract walls top
group           grains type 1
# the fixes without their /omp variants (fix nve/sphere/omp rounds differently): what is
# compared is the pair style
suffix          off
fix             frz walls freeze
fix             integ all nve/sphere
if "\${rd} == 0" then &
  "velocity top set 0.5 0 0 units box" &
  "velocity bottom set -0.5 0 0 units box"
compute         rot grains erotate/sphere
compute         fmax all reduce max fx fz
thermo_style    custom step atoms ke c_rot pe press pxz pzz c_fmax[1] c_fmax[2]
thermo_modify   norm no format float %20.15g
thermo          30
run             \${nsteps}
if "\${wr} == 1" then "write_restart half.restart"
write_dump      all custom forces.\${tag} id fx fy fz tqx tqy tqz modify sort id format float %20.15g
DECK

run() {    # run NAME THREADS [LMP ARGS...]; THREADS 0: the serial style, no suffix
  local name=$1 nt=$2 sf=(); shift 2
  [ "$nt" -gt 0 ] && sf=(-sf omp -pk omp "$nt")
  OMP_NUM_THREADS=$(( nt > 0 ? nt : 1 )) "$lmp" -nocite -screen none -in in.omp \
    -log "log.$name" -var tag "$name" "${sf[@]}" "$@" \
    || fail "lmp $name: status $? ($(grep -m1 ERROR "log.$name"))"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on && $1 ~ /^[0-9]+$/' "log.$name" > "thermo.$name"
  [ -s "thermo.$name" ] || fail "$name: no thermo output"
}
compare() {    # compare A B TOL: each thermo column relative to its largest |value|
  paste "thermo.$1" "thermo.$2" | awk -v what="$1 vs $2" -v tol="$3" '
    { n = NF / 2; nl++
      for (k = 3; k <= n; k++) { a[nl, k] = $k; b[nl, k] = $(k + n)
        s = ($k < 0 ? -$k : $k); if (s > m[k]) m[k] = s } }
    END { for (l = 1; l <= nl; l++) for (k = 3; k <= n; k++) {
            d = a[l, k] - b[l, k]; if (d < 0) d = -d; r = d / (m[k] > 0 ? m[k] : 1)
            if (r > worst) worst = r
            if (r > tol) { print what ": line " l " column " k ": " a[l, k] " vs " b[l, k]; bad = 1 } }
          printf "%s: largest difference %.3g (relative to the column scale)\n", what, worst
          exit bad }'
}

# 1. one thread: digit for digit
run serial 0
run omp1 1
grep -q "pair gran/hertz/history/stribeck/omp, perpetual" log.omp1 \
  || fail "omp1: gran/hertz/history/stribeck/omp did not run"
grep -q "^Last active /omp style is pair_style gran/hertz/history/stribeck/omp" log.omp1 \
  || fail "omp1: LAMMPS does not report gran/hertz/history/stribeck/omp as the active /omp style"
cmp -s thermo.serial thermo.omp1 || { compare serial omp1 0; fail "1 thread: thermo differs"; }
cmp -s forces.serial forces.omp1 || fail "1 thread: final forces and torques differ"
echo "ok: 1 thread = serial digit for digit ($(wc -l < thermo.serial) thermo lines, forces, torques)"

# 2. two threads: round-off
run omp2 2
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
run sera 0 -var nsteps 150 -var wr 1
run sera_0 0 -var rd 1 -var nsteps 150
run sera_1 1 -var rd 1 -var nsteps 150
run sera_2 2 -var rd 1 -var nsteps 150
grep -q "restoring pair style gran/hertz/history/stribeck/omp" log.sera_1 \
  || fail "restart (a): the serial style's file not restored as /omp with -sf omp"
cmp -s thermo.sera_0 thermo.sera_1 || fail "restart (a): 1 thread and serial differ after reading"
cmp -s forces.sera_0 forces.sera_1 || fail "restart (a): forces of 1 thread and serial differ"
compare sera_0 sera_2 1e-6 || fail "restart (a): 2 threads beyond round-off of serial"
run omp2a 2 -var nsteps 150 -var wr 1
run omp2b_1 1 -var rd 1 -var nsteps 150
run omp2b_2 2 -var rd 1 -var nsteps 150
grep -q "restoring pair style gran/hertz/history/stribeck/omp" log.omp2b_1 \
  || fail "restart (b): style not restored"
compare omp2b_1 omp2b_2 1e-6 || fail "restart (b): 1 and 2 threads beyond round-off"
compare sera_0 omp2b_1 1e-6 || fail "restart (b): the 2-thread file's run beyond round-off of (a)"
echo "ok: 2 threads = serial to round-off; restart files read across thread counts"
