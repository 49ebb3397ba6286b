#!/bin/bash
# A short SH shear run under valgrind memcheck (make valgrind; doc/reliability.md).
#
#   scripts/valgrind-shear.sh [BUILD]          (BUILD: build folder, default build)
#
# Prepares the quick packing (phi 0.63, seed 1, 550 atoms) natively, then runs
# examples/shear/in.shear with SH (Vc 0.06 cm/s, the plugin's exact path and, in a second
# run, its opt variant with -sf opt) for a few hundred steps under
#   valgrind --tool=memcheck --leak-check=full --track-origins=yes
# with Open MPI's own suppression file and scripts/valgrind.supp (noise of Open MPI's
# start-up and of LAMMPS outside the plugin; no suppression names a plugin frame or matches
# any object by wildcard).  Passes when no error and no lost block reported has a frame in
# granularstribeckplugin.so, and the run ended.
# Logs in BUILD/valgrind/.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$top/build}" && pwd) || exit 1
lmp=$("$top/scripts/lmp-path" "$build") || { echo "valgrind-shear: make build first"; exit 2; }
plugin=$build/granularstribeckplugin.so
[ -f "$plugin" ] || { echo "valgrind-shear: $plugin missing: make build first"; exit 2; }
command -v valgrind > /dev/null || { echo "valgrind-shear: valgrind not installed (scripts/install-deps.sh)"; exit 2; }
work=$build/valgrind
mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Open MPI's shared-memory transports confuse memcheck; a single rank needs none of them
export OMPI_MCA_btl=self OMPI_MCA_pml=ob1

pack=vg_quick
if [ ! -f $pack.restart ]; then
  "$lmp" -nocite -screen none -log log.prepare -in "$top/examples/prepare/in.prepare" \
    -var scene quick -var phi 0.63 -var seed 1 -var out $pack \
    || { echo "valgrind-shear: preparing the packing failed (log.prepare)"; exit 1; }
fi

supp=(--suppressions="$top/scripts/valgrind.supp")
[ -f /usr/share/openmpi/openmpi-valgrind.supp ] && supp+=(--suppressions=/usr/share/openmpi/openmpi-valgrind.supp)
# U = 10 cm/s: about 6e-6 strain a step at the advised dt; transient 0 + window 0.002 +
# probe 0.0005: about 400 steps (48 probe + 360 sampled)
shear=(-nocite -screen none -in "$top/examples/shear/in.shear" -var plugin "$plugin"
       -var scene quick -var packing $pack -var model sh -var vc 0.06 -var U 10
       -var strain_transient 0 -var strain_sample 0.006 -var dtprobe 0.0005
       -var dstrain 2e-4 -var dthermo 5e-4)
status=0
for variant in exact opt; do
  sf=(); [ $variant = opt ] && sf=(-sf opt)
  t0=$(date +%s)
  valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect,possible \
    --track-origins=yes --num-callers=30 --error-limit=no --show-error-list=yes \
    "${supp[@]}" --log-file=valgrind.$variant.log \
    "$lmp" "${sf[@]}" "${shear[@]}" -log log.shear.$variant -var out vg_$variant
  rc=$?
  t1=$(date +%s)
  steps=$(awk '/^Loop time of .* steps/ {s += $(NF-4)} END {print s + 0}' log.shear.$variant \
          2>/dev/null || echo 0)
  # error and leak records of valgrind's log: blank-line separated blocks; count those
  # with a frame in the plugin
  read -r nerr nplug < <(awk '
    /^==[0-9]+== *$/ { if (blk != "") { n++; if (blk ~ /granularstribeckplugin/) p++ }; blk = ""; next }
    /^==[0-9]+== (Invalid|Conditional|Use of uninit|Syscall param|Mismatched|Source and destination overlap|Argument .* fishy|[0-9,]+ (\([^)]*\) )?bytes in [0-9,]+ blocks are (definitely|indirectly|possibly))/ { blk = $0; next }
    blk != "" { blk = blk "\n" $0 }
    END { print n + 0, p + 0 }' valgrind.$variant.log)
  summary=$(grep -m1 'ERROR SUMMARY' valgrind.$variant.log | sed 's/^==[0-9]*== //')
  leaks=$(grep -E 'definitely lost:|indirectly lost:|possibly lost:' valgrind.$variant.log \
          | sed 's/^==[0-9]*== *//' | tr -s ' ' | paste -sd';' -)
  echo "valgrind-shear: $variant: lmp status $rc, $steps steps in $((t1 - t0)) s; $summary; $leaks"
  echo "valgrind-shear: $variant: $nerr unsuppressed error/leak records, $nplug with a plugin frame"
  if [ $rc -ne 0 ] || ! grep -q '^Total wall time' log.shear.$variant; then
    echo "valgrind-shear: $variant: the run did not end (log.shear.$variant)"; status=1
  fi
  [ "$steps" -ge 200 ] || { echo "valgrind-shear: $variant: only $steps steps"; status=1; }
  if [ "$nplug" -ne 0 ]; then
    echo "valgrind-shear: $variant: FAIL, records with plugin frames in $work/valgrind.$variant.log"
    status=1
  fi
done
[ $status -eq 0 ] && echo "valgrind-shear: clean in the plugin's frames"
exit $status
