#!/bin/bash
# Install, from Debian's archive, what building and testing GRANULAR-STRIBECK needs.
# Idempotent: does nothing when every package is present.  Needs root (or sudo) when not.
# (The LAMMPS source package is fetched at configure time by cmake/get-stock-lammps.sh
# through a private apt configuration in the build folder: no root needed there.)
set -euo pipefail

pkgs=(g++ make cmake ccache git xz-utils dpkg-dev
      libopenmpi-dev openmpi-bin
      libfftw3-dev                            # KSPACE of the cluster-style LAMMPS (make test-cluster)
      valgrind                                # make valgrind
      googletest libgtest-dev
      python3 python3-numpy python3-scipy python3-matplotlib python3-pytest
      python3-venv python3-pip python3-setuptools
      munge slurmctld slurmd slurm-client)   # the single-node Slurm of the campaign test

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
