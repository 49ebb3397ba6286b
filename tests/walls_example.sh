#!/bin/bash
# walls_example.sh LMP PLUGIN DECK [NSTEPS]
# The example deck examples/granular/in.drum-stribeck (shortened to NSTEPS turning steps) at
# vc inf is stock pair granular and fix wall/gran/region digit for digit: the deck with the
# two stribeck styles replaced by stock's and the vc keywords dropped, nothing else changed,
# gives the same thermo and output file (%.17g dump of every atom appended); at vc 0.05 the
# output differs.
set -u
lmp=$1 plugin=$2 deck=$3 nsteps=${4:-2000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

cp "$deck" in.stribeck
echo "write_dump all custom final.dump id x y z vx vy vz fx fy fz tqx tqy tqz modify sort id format float %.17g" \
  >> in.stribeck
sed -e 's#^pair_style      granular/stribeck#pair_style      granular#' -e 's#vc ${vc} ##' \
  -e 's#^\(fix .*\)wall/gran/region/stribeck#\1wall/gran/region#' in.stribeck > in.stock
[ "$(diff in.stribeck in.stock | grep -c '^>')" -eq 4 ] || fail "the decks differ in other than 4 lines"
for v in stribeck:inf stock:inf stribeck:0.05; do
  d=${v%%:*} vc=${v##*:}
  mkdir "$d.$vc"
  (cd "$d.$vc" && "$lmp" -nocite -screen none -log log.lammps -in ../in.$d -var plugin "$plugin" \
     -var vc "$vc" -var nsteps "$nsteps") || fail "lmp in.$d vc $vc: status $?"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$d.$vc/log.lammps" > "$d.$vc/thermo"
done
grep -q "^fix .*wall/gran/region/stribeck" stribeck.inf/log.lammps || fail "not wall/gran/region/stribeck"
out=drum-stribeck.inf.out
n=$(grep -vc '^#' stock.inf/$out)
[ "$n" -ge 2 ] || fail "only $n output lines"
cmp -s stock.inf/thermo stribeck.inf/thermo || { diff stock.inf/thermo stribeck.inf/thermo | head -4; fail "thermo differs"; }
cmp -s stock.inf/$out stribeck.inf/$out || fail "output file differs"
cmp -s stock.inf/final.dump stribeck.inf/final.dump || fail "final dump differs"
cmp -s stock.inf/final.dump stribeck.0.05/final.dump && fail "vc 0.05 gives stock's dump"
echo "ok: the drum at vc inf is stock pair granular + fix wall/gran/region (thermo, $n output" \
  "lines, dump of $(sed -n 4p stock.inf/final.dump) atoms identical); vc 0.05 differs;" \
  "tilt at the end: inf $(tail -1 stock.inf/$out | awk '{print $3}'), 0.05 $(tail -1 stribeck.0.05/drum-stribeck.0.05.out | awk '{print $3}') degrees"
