#!/bin/bash
# restart_roundtrip.sh LMP PLUGIN EXAMPLES_DIR NP
# Runs the example packing for 1000 shear steps straight (writing a restart file half way)
# and again from that restart file, on NP ranks, and requires the final positions,
# velocities, forces and torques to be identical digit for digit (%.17g).
# GS_REFERENCE_LMP set: the straight run is also done with that lmp (the opt variant's
# tests: the exact style), and its dump must be the same digit for digit.
# GRANULAR_STRIBECK_LANES set and the opt kernel runs: its log must say that width.
set -eu
lmp=$1 plugin=$2 examples=$3 np=$4
here=$(cd "$(dirname "$0")" && pwd)
tag=rt_np$np
run() {
  if [ "$np" -gt 1 ]; then mpirun -np "$np" "$lmp" "$@"; else "$lmp" "$@"; fi
}
common=(-nocite -screen none -var plugin "$plugin" -var tag "$tag")
run "${common[@]}" -log $tag.write.log -in "$here/restart/in.restart-write" \
  -var deck "$examples/pair/in.stribeck-shear" -var model sh -var vc 0.06\
  -var nshear 500
run "${common[@]}" -log $tag.read.log -in "$here/restart/in.restart-read"
if [ -n "${GRANULAR_STRIBECK_LANES:-}" ] && grep -q 'stribeck/opt: contacts' $tag.write.log; then
  for log in $tag.write.log $tag.read.log; do
    if ! grep -q "stribeck/opt: contacts $GRANULAR_STRIBECK_LANES at a time" $log; then
      echo "FAIL: $log: not $GRANULAR_STRIBECK_LANES lanes:"; grep 'opt: contacts' $log; exit 1
    fi
  done
fi
grep -q "restoring pair style gran/hertz/history/stribeck" $tag.read.log
if grep -q "Unused restart file" $tag.read.log; then
  echo "FAIL: restart state not used:"; grep -A1 "Unused restart" $tag.read.log; exit 1
fi
n=$(grep -c . $tag.straight.dump)
if cmp -s $tag.straight.dump $tag.restarted.dump; then
  echo "ok: $n dump lines identical after the restart round trip on $np rank(s)"
else
  diff $tag.straight.dump $tag.restarted.dump | head -6
  echo "FAIL: $(diff $tag.straight.dump $tag.restarted.dump | grep -c '^<') of $n lines differ"
  exit 1
fi
if [ -n "${GS_REFERENCE_LMP:-}" ]; then
  mv $tag.straight.dump $tag.straight.tested.dump
  lmp=$GS_REFERENCE_LMP
  run "${common[@]}" -log $tag.reference.log -in "$here/restart/in.restart-write" \
    -var deck "$examples/pair/in.stribeck-shear" -var model sh -var vc 0.06 \
    -var nshear 500
  if cmp -s $tag.straight.dump $tag.straight.tested.dump; then
    echo "ok: the same $n dump lines from $GS_REFERENCE_LMP"
  else
    diff $tag.straight.dump $tag.straight.tested.dump | head -6
    echo "FAIL: $(diff $tag.straight.dump $tag.straight.tested.dump | grep -c '^<') of $n" \
      "lines differ from $GS_REFERENCE_LMP's"
    exit 1
  fi
fi
