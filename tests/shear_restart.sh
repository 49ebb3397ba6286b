#!/bin/bash
# shear_restart.sh LMP PLUGIN EXAMPLES_DIR PACKING      (doc/reliability.md, "Faults and resume")
# examples/shear/in.shear (SH, -sf opt, U 100, strain 0.02 + 0.05) with restart_every 0 and
# with restart_every 0.01 (7 restart files during the run): the .series, the .params and
# the summary line must be identical byte for byte, and the restart files be there.
set -u
lmp=$1 plugin=$2 examples=$3 pack=$4
fail() { echo "FAIL: $*"; exit 1; }
a=(-nocite -screen none -sf opt -in "$examples/shear/in.shear" -var plugin "$plugin" -var scene quick
   -var packing "$pack" -var model sh -var mu0 1 -var vc 0.06 -var U 100
   -var strain_transient 0.02 -var strain_sample 0.05)
rm -f rs0.* rs1.*
"$lmp" "${a[@]}" -var out rs0 -log rs0.log || fail "restart_every 0: $(grep -m1 ERROR rs0.log)"
"$lmp" "${a[@]}" -var out rs1 -var restart_every 0.01 -log rs1.log || fail "restart_every 0.01: $(grep -m1 ERROR rs1.log)"
n=$(grep -c "^ *write_restart rs1.restart.part noinit" rs1.log)
[ "$n" -ge 5 ] && [ -s rs1.restart ] && [ -s rs1.resume ] && ls rs1.win.* > /dev/null 2>&1 \
  || fail "restart_every 0.01 wrote $n restart files, or no rs1.restart/.resume/.win"
cmp rs0.series rs1.series || fail "series differ"
cmp rs0.params rs1.params || fail "params differ"
[ "$(grep '^summary:' rs0.log)" = "$(grep '^summary:' rs1.log)" ] || fail "summary lines differ"
[ -n "$(grep '^summary:' rs0.log)" ] || fail "no summary line"
echo "ok: with $n restart files written during the run, series ($(grep -vc '^#' rs1.series) samples), params and summary identical to restart_every 0"
