#!/bin/bash
# walls_needs_newer.sh RELEASE LMP PLUGIN DECK
# Against a LAMMPS older than RELEASE (fix wall/gran without GranularModel) the plugin loads
# without the stribeck wall fixes: `plugin load` says so (naming RELEASE), the plugin's
# other styles and stock's fix wall/gran work, and `fix ... wall/gran/stribeck` stops with
# exit status 1 and an ERROR naming RELEASE.
release=$1 lmp=$2 plugin=$3 deck=$4
out=$("$lmp" -nocite -log none -var plugin "$plugin" -in "$deck" 2>&1)
rc=$?
fail() { echo "FAIL: $*"; echo "$out" | tail -8; exit 1; }
[ "$rc" -ge 1 ] && [ "$rc" -le 127 ] || fail "exit status $rc, expected an error exit (1..127)"
echo "$out" | grep -q "^GRANULAR-STRIBECK: fix styles wall/gran/stribeck and wall/gran/region/stribeck are not available: they require LAMMPS $release or newer" \
  || fail "no message at plugin load naming LAMMPS $release"
echo "$out" | grep -q '^other styles: ok' \
  || fail "the plugin's other styles did not work before fix wall/gran/stribeck"
echo "$out" | grep -q '^not reached' && fail "fix wall/gran/stribeck did not stop the run"
err=$(echo "$out" | grep -E '^ERROR' | head -1)
echo "$err" | grep -qE "^ERROR: Fix style wall/gran/stribeck requires LAMMPS $release or newer .*this LAMMPS is [0-9]+ [A-Z][a-z]+ [0-9]+" \
  || fail "no ERROR naming LAMMPS $release and this version (got: ${err:-none})"
echo "ok: status $rc; load: $(echo "$out" | grep '^GRANULAR-STRIBECK: fix' | head -1)"
echo "ok: $err"
