#!/bin/bash
# shear_restart.sh LMP PLUGIN EXAMPLES_DIR PACKING      (doc/reliability.md, "Faults and resume")
# examples/shear/in.shear (SH, -sf opt, U 100, strain 0.02 + 0.4) with restart_every 0 and
# with restart_every 0.05 (fix restart/exact: restart files during the run):
#  1. the .series, the .params and the summary line must be identical byte for byte;
#  2. the run resumed from the last restart file it wrote (its files copied to another name,
#     -var resume yes) must end with the same .series, .params and summary line, byte for
#     byte, and say that it took up the forces, torques and contact histories of the file.
set -u
lmp=$1 plugin=$2 examples=$3 pack=$4
fail() { echo "FAIL: $*"; exit 1; }
a=(-nocite -screen none -sf opt -in "$examples/shear/in.shear" -var plugin "$plugin" -var scene quick
   -var packing "$pack" -var model sh -var mu0 1 -var vc 0.06 -var U 100
   -var strain_transient 0.02 -var strain_sample 0.4)
rm -f rs0.* rs1.* rs2.*
"$lmp" "${a[@]}" -var out rs0 -log rs0.log || fail "restart_every 0: $(grep -m1 ERROR rs0.log)"
"$lmp" "${a[@]}" -var out rs1 -var restart_every 0.05 -log rs1.log || fail "restart_every 0.05: $(grep -m1 ERROR rs1.log)"
[ -s rs1.restart ] && [ -s rs1.resume ] || fail "restart_every 0.05 wrote no rs1.restart or rs1.resume"
[ -n "$(grep '^summary:' rs0.log)" ] || fail "no summary line"
cmp rs0.series rs1.series || fail "series differ"
cmp rs0.params rs1.params || fail "params differ"
[ "$(grep '^summary:' rs0.log)" = "$(grep '^summary:' rs1.log)" ] || fail "summary lines differ"
echo "ok: restart_every 0.05: series ($(grep -vc '^#' rs1.series) samples), params and summary identical to restart_every 0"
# the last restart file, as if the run had been killed after it
for f in restart resume series params; do cp rs1.$f rs2.$f; done
"$lmp" "${a[@]}" -var out rs2 -var restart_every 0.05 -var resume yes -log rs2.log || fail "resume: $(grep -m1 ERROR rs2.log)"
at=$(sed -n 's/^shear: resuming rs2 at step \([0-9]*\) of.*/\1/p' rs2.log)
[ -n "$at" ] && [ "$at" -gt 0 ] || fail "the resumed run did not say where it resumed"
grep -q "^fix restart/exact: continuing at step $at with the forces, torques and [1-9][0-9]* contact histories" rs2.log \
  || fail "fix restart/exact did not take up the state of the file"
if grep -A1 "Unused restart file" rs2.log | grep -q NEIGH_HISTORY; then fail "contact histories of the file unused"; fi
cmp rs1.series rs2.series || fail "resumed series differs"
cmp rs1.params rs2.params || fail "resumed params differ"
[ "$(grep '^summary:' rs1.log)" = "$(grep '^summary:' rs2.log)" ] || fail "resumed summary line differs"
echo "ok: resumed at step $at ($(grep -vc '^#' rs1.series) samples in all): series, params and summary identical byte for byte"
