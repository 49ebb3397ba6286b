#!/bin/bash
# omp_stribeck.sh LMP PLUGIN EXAMPLES: gran/hertz/history/stribeck/omp against the serial
# style, on a packing of examples/pair/in.stribeck-shear (152 atoms, compressed and relaxed
# with stock CH) sheared for 300 steps at Vc 0.06 (the cap and the weakening both act):
#   1. 1 thread (-sf omp -pk omp 1): the serial style's numbers digit for digit (the /omp
#      loop adds force and torque contact by contact as compute() does);
#   2. 2 threads: the same to round-off (per-thread forces summed in another order):
#      forces of the first step within 1e-12 of their scale, the 300 steps within 1e-6;
#   3. history and restart across thread counts: a restart file written after 150 steps on
#      2 threads, read on 1 thread and by the serial style and run 150 steps more: these two
#      agree digit for digit, and both with the straight 2-thread run to round-off.
# Exit 77 (skipped) when this LAMMPS has no OPENMP package.
set -u
lmp=$1 plugin=$2 examples=$3
fail() { echo "FAIL: $*"; exit 1; }

if ! "$lmp" -h | sed -n '/^Installed packages:/,/^List of individual style options/p' \
     | grep -qw OPENMP; then
  echo "SKIP: this LAMMPS has no OPENMP package (make test-cluster builds one that has)"
  exit 77
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

{ echo "include $examples/pair/in.stribeck-shear"; echo "write_data pack.data"; } > in.pack
OMP_NUM_THREADS=1 "$lmp" -nocite -screen none -log log.pack -in in.pack -var model ch \
  -var nshear 0 -var nrelax 500 -var plugin "$plugin" || fail "packing: status $?"

# nsteps shear steps from the packing (or from a restart file), then the forces
cat > in.omp <<DECK
variable        from index data
variable        nsteps index 300
variable        write index none
units           cgs
atom_style      sphere
boundary        p p f
comm_modify     vel yes
atom_modify     map array
plugin load     $plugin
if "\${from} == data" then &
  "read_data pack.data" &
  "pair_style gran/hertz/history/stribeck 1.5e7 1.5e7 1.5e5 0.0 1.0 0 vc 0.06" &
  "pair_coeff * *" &
  else "read_restart \${from}"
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
if "\${from} == data" then &
  "velocity top set 0.5 0 0 units box" &
  "velocity bottom set -0.5 0 0 units box"
compute         rot grains erotate/sphere
compute         fmax all reduce max fx fz
thermo_style    custom step atoms ke c_rot pe press pxz pzz c_fmax[1] c_fmax[2]
thermo_modify   norm no format float %20.15g
thermo          30
run             \${nsteps}
if "\${write} != none" then "write_restart \${write}"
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
grep -q "^set 2 OpenMP thread(s) per MPI task" log.omp2 || fail "omp2: not 2 threads"
head -1 thermo.serial > thermo.serial0
head -1 thermo.omp2 > thermo.omp20
compare serial0 omp20 1e-12 || fail "2 threads: first-step forces beyond round-off"
compare serial omp2 1e-6 || fail "2 threads: 300 steps beyond round-off"
if cmp -s thermo.serial thermo.omp2; then echo "note: 2 threads gave identical thermo"; fi

# 3. history and restart across thread counts
run omp2a 2 -var nsteps 150 -var write half.restart
run omp2b_1 1 -var from half.restart -var nsteps 150
run omp2b_0 0 -var from half.restart -var nsteps 150
grep -q "restoring pair style gran/hertz/history/stribeck" log.omp2b_0 || fail "restart: style not restored"
grep -q "pair gran/hertz/history/stribeck/omp, perpetual" log.omp2b_1 || fail "restart: /omp not run"
cmp -s thermo.omp2b_1 thermo.omp2b_0 || fail "restart: 1 thread and serial differ after reading the file"
cmp -s forces.omp2b_1 forces.omp2b_0 || fail "restart: forces of 1 thread and serial differ"
tail -n +2 thermo.omp2b_0 > thermo.restarted
awk '$1 > 150' thermo.omp2 > thermo.straight
[ "$(wc -l < thermo.restarted)" -eq "$(wc -l < thermo.straight)" ] || fail "restart: line counts"
compare straight restarted 1e-6 || fail "restart: continuation beyond round-off of the straight run"
echo "ok: 2 threads = serial to round-off; restart files read across thread counts"
