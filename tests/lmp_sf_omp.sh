#!/bin/bash
# lmp_sf_omp.sh ARGS...: the lmp executable $GS_LMP with "-sf omp -pk omp $GS_OMP_THREADS"
# first, so that scripts written for lmp (restart_roundtrip.sh) run the /omp variants of
# the styles on that many threads; exit 77 (skipped) where this LAMMPS has no OPENMP
if ! "$GS_LMP" -h | sed -n '/^Installed packages:/,/^List of individual style options/p' \
     | grep -qw OPENMP; then
  echo "SKIP: this LAMMPS has no OPENMP package (make test-cluster builds one that has)"
  exit 77
fi
export OMP_NUM_THREADS=$GS_OMP_THREADS
exec "$GS_LMP" -sf omp -pk omp "$GS_OMP_THREADS" "$@"
