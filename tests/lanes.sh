#!/bin/bash
# lanes.sh W COMMAND...: COMMAND with the opt kernel forced to W lanes
# (GRANULAR_STRIBECK_LANES=W); skipped (77) where the CPU cannot run that kernel: 4 and 8
# lanes need AVX2 (8 lanes run in AVX-512F code where the CPU has it, else in AVX2 code)
w=$1
shift
flags=$(grep -m1 '^flags' /proc/cpuinfo 2> /dev/null)
case $w in
  1 | 2) ;;
  4 | 8)
    if ! [[ " $flags " == *" avx2 "* ]]; then
      echo "skip: $w lanes need AVX2, which this CPU lacks"
      exit 77
    fi
    if [ "$w" = 8 ] && ! [[ " $flags " == *" avx512f "* ]]; then
      echo "note: no AVX-512F here: the 8-lane kernel runs in AVX2 code"
    fi
    ;;
  *) echo "lanes.sh: W must be 1, 2, 4 or 8, not $w"; exit 2 ;;
esac
export GRANULAR_STRIBECK_LANES=$w
exec "$@"
