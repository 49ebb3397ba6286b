#!/bin/bash
# scripts/install-deps.sh [GROUP...]: install, from Debian's archive, what a target needs.
# Idempotent: does nothing when every package is present. Needs root (or sudo) when not.
# Groups (default: build):
#   build     compilers, CMake, MPI, GoogleTest: the plugin and its test programs (make build)
#   analysis  numpy, scipy, matplotlib for /usr/bin/python3 (make demo, make test)
#   test      pytest, venv/pip (the analysis' install test), and munge + Slurm for the
#             single-node Slurm of the campaign test (make test)
#   study     Snakemake (Debian 12: 7.21) and YAML / JSON-schema for Python: the study's
#             workflow, study/workflow (make test: its tests)
#   cluster   FFTW3 for KSPACE of the cluster-style LAMMPS (make test-cluster)
#   valgrind  valgrind (make valgrind)
# No daemon is started or left enabled: services are kept from starting during the install
# (policy-rc.d) and, under systemd, disabled afterwards; the tests start their own.
# (The LAMMPS source package is fetched at configure time by cmake/get-stock-lammps.sh
# through a private apt configuration in the build folder: no root needed there.)
set -euo pipefail

declare -A G=(
  [build]="g++ make cmake ccache git xz-utils dpkg-dev libopenmpi-dev openmpi-bin googletest libgtest-dev python3"
  [analysis]="python3-numpy python3-scipy python3-matplotlib"
  [test]="python3-pytest python3-venv python3-pip python3-setuptools munge slurmctld slurmd slurm-client"
  [study]="snakemake python3-yaml python3-jsonschema"
  [cluster]="libfftw3-dev"
  [valgrind]="valgrind"
)
daemons="munge slurmctld slurmd"
groups=("$@")
[ ${#groups[@]} -gt 0 ] || groups=(build)
pkgs=()
for g in "${groups[@]}"; do
  [ -n "${G[$g]+x}" ] || { echo "install-deps: ERROR: unknown group '$g' (build analysis test study cluster valgrind)" >&2; exit 2; }
  pkgs+=(${G[$g]})
done

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: ${groups[*]}: all ${#pkgs[@]} packages present"
  exit 0
fi

echo "install-deps: ${groups[*]}: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
# keep the packages' services from starting (Debian's policy-rc.d; unless one exists already)
policy=""
if [ ! -e /usr/sbin/policy-rc.d ]; then
  policy=/usr/sbin/policy-rc.d
  printf '#!/bin/sh\nexit 101\n' | $SUDO tee "$policy" > /dev/null && $SUDO chmod 755 "$policy"
  trap '$SUDO rm -f "$policy"' EXIT
fi
$SUDO apt-get update -q
# --force-unsafe-io: dpkg without an fsync per file unpacked (thousands for scipy,
# matplotlib and Snakemake's dependencies); a crash during the install means installing again
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends \
  -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
if [ -d /run/systemd/system ]; then
  for d in $daemons; do
    if [[ " ${missing[*]} " == *" $d "* ]]; then $SUDO systemctl disable "$d" > /dev/null 2>&1 || true; fi
  done
fi
