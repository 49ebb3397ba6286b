#!/bin/bash
# skip.sh REASON: stands in for a test that cannot apply to this LAMMPS (tests/versions.cmake)
echo "SKIP: $1"
exit 77
