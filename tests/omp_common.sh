# tests/omp_common.sh, sourced by the /omp tests (omp_suffix.sh, omp_stribeck.sh) with lmp,
# plugin and examples set and fail() defined: skips (exit 77) when this LAMMPS has no OPENMP
# package, else makes and enters a temporary work folder (removed on exit) with pack.data, a
# packing of examples/pair/in.stribeck-shear (152 atoms, compressed and relaxed with stock CH
# on one thread, no suffix), and defines
#   run NAME THREADS [LMP ARGS...]  the scene tests/omp/in.omp-shear, log.NAME, thermo.NAME
#                                   (the thermo lines), forces.NAME; THREADS 0: no suffix,
#                                   else -sf omp -pk omp THREADS
#   compare A B TOL                 thermo.A against thermo.B, each column relative to its
#                                   largest |value| (pxz crosses zero); prints the largest
#                                   difference, fails beyond TOL
if ! "$lmp" -h | sed -n '/^Installed packages:/,/^List of individual style options/p' \
     | grep -qw OPENMP; then
  echo "SKIP: this LAMMPS has no OPENMP package (make test-cluster builds one that has)"
  exit 77
fi
deck=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/omp/in.omp-shear
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
{ echo "include $examples/pair/in.stribeck-shear"; echo "write_data pack.data"; } > in.pack
OMP_NUM_THREADS=1 "$lmp" -nocite -screen none -log log.pack -in in.pack -var model ch \
  -var nshear 0 -var nrelax 500 -var plugin "$plugin" || fail "packing: status $?"

run() {
  local name=$1 nt=$2 sf=(); shift 2
  [ "$nt" -gt 0 ] && sf=(-sf omp -pk omp "$nt")
  OMP_NUM_THREADS=$(( nt > 0 ? nt : 1 )) "$lmp" -nocite -screen none -in "$deck" \
    -log "log.$name" -var plugin "$plugin" -var tag "$name" "${sf[@]}" "$@" \
    || fail "lmp $name: status $? ($(grep -m1 ERROR "log.$name"))"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on && $1 ~ /^[0-9]+$/' "log.$name" > "thermo.$name"
  [ -s "thermo.$name" ] || fail "$name: no thermo output"
}

compare() {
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
