#!/bin/bash
# stock_packages_error.sh SOURCE_DIR LAMMPS_TREE VERSION: configuring with a package name
# that is not a package of that LAMMPS stops with an error naming it and listing the
# packages there; a lower-case name of a real package is accepted.  The unpacked tree of
# this build is linked into a fresh build folder (nothing is downloaded or unpacked).
set -u
src=$1 tree=$2 version=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/b/_deps"
ln -s "$tree" "$work/b/_deps/$(basename "$tree")"
out=$(cmake -S "$src" -B "$work/b" -D STOCK_LAMMPS_VERSION="$version" \
        -D STOCK_LAMMPS_PACKAGES=kspace,NOSUCHPKG 2>&1)
status=$?
msg=$(echo "$out" | tr -s ' \n' ' ')
echo "$out" | grep -A4 'CMake Error' | head -8
[ $status -ne 0 ] || { echo "FAIL: configure succeeded"; exit 1; }
echo "$msg" | grep -q "STOCK_LAMMPS_PACKAGES: 'NOSUCHPKG' is not a package of LAMMPS $version; its packages are: .*GRANULAR.*KSPACE" \
  || { echo "FAIL: no error naming NOSUCHPKG and the packages"; exit 1; }
if echo "$msg" | grep -q "'KSPACE' is not a package"; then echo "FAIL: kspace refused"; exit 1; fi
echo "ok: an unknown package stops the configure, naming it and the packages of LAMMPS $version"
