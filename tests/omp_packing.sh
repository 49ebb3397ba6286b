# tests/omp_packing.sh, sourced by the /omp tests with lmp, plugin and examples set: skips
# (exit 77) when this LAMMPS has no OPENMP package, else makes and enters a temporary work
# folder (removed on exit) with pack.data, a packing of examples/pair/in.stribeck-shear (152
# atoms, compressed and relaxed with stock CH on one thread, no suffix)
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
