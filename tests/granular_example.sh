#!/bin/bash
# granular_example.sh LMP PLUGIN DECK [NSTEPS]
# The example deck examples/granular/in.granular-stribeck (shortened to NSTEPS shear steps)
# at vc inf is stock pair granular digit for digit: the deck with granular/stribeck replaced
# by granular and the vc keyword dropped, nothing else changed, gives the same thermo and
# stress file (%.17g dump of every atom appended); at vc 0.05 the stress differs.
set -u
lmp=$1 plugin=$2 deck=$3 nsteps=${4:-1000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

cp "$deck" in.stribeck
echo "write_dump all custom final.dump id x y z vx vy vz fx fy fz tqx tqy tqz modify sort id format float %.17g" \
  >> in.stribeck
sed -e 's#^pair_style      granular/stribeck#pair_style      granular#' -e 's#vc ${vc} ##' \
  in.stribeck > in.stock
[ "$(diff in.stribeck in.stock | grep -c '^>')" -eq 2 ] || fail "the decks differ in more than 2 lines"
for v in stribeck:inf stock:inf stribeck:0.05; do
  d=${v%%:*} vc=${v##*:}
  mkdir "$d.$vc"
  (cd "$d.$vc" && "$lmp" -nocite -screen none -log log.lammps -in ../in.$d -var plugin "$plugin" \
     -var vc "$vc" -var nsteps "$nsteps") || fail "lmp in.$d vc $vc: status $?"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$d.$vc/log.lammps" > "$d.$vc/thermo"
done
grep -q "^pair_style      granular/stribeck" stribeck.inf/log.lammps || fail "not granular/stribeck"
n=$(grep -vc '^#' stock.inf/granular-stribeck.inf.stress)
[ "$n" -ge 2 ] || fail "only $n stress lines"
cmp -s stock.inf/thermo stribeck.inf/thermo || { diff stock.inf/thermo stribeck.inf/thermo | head -4; fail "thermo differs"; }
cmp -s stock.inf/granular-stribeck.inf.stress stribeck.inf/granular-stribeck.inf.stress || fail "stress file differs"
cmp -s stock.inf/final.dump stribeck.inf/final.dump || fail "final dump differs"
cmp -s stock.inf/final.dump stribeck.0.05/final.dump && fail "vc 0.05 gives stock's dump"
echo "ok: the example at vc inf is stock pair granular (thermo, $n stress lines, dump of" \
  "$(sed -n 4p stock.inf/final.dump) atoms identical); vc 0.05 differs"
