#!/bin/bash
# walls_dropin.sh LMP PLUGIN DECK NP MAXRUN
# The stribeck wall fixes (and pair styles) are drop-ins for stock's: DECK (one of LAMMPS'
# own examples with fix wall/gran or wall/gran/region) is run on NP ranks as it is, and with
# wall/gran -> wall/gran/stribeck, wall/gran/region -> wall/gran/region/stribeck,
# pair_style granular -> granular/stribeck and gran/hertz/history ->
# gran/hertz/history/stribeck, nothing else changed.  Both get plugin load at the top, every
# run longer than MAXRUN steps shortened to MAXRUN, and a %.17g dump of every atom (x, v, f,
# omega, torque) at the end (and continued lines joined).  Thermo output and dump must be
# identical; and the deck with vc 0 on every wall fix (frictionless sliding at the walls)
# must differ: the walls' friction is at work in the shortened runs.
set -u
lmp=$1 plugin=$2 deck=$3 np=$4 maxrun=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
name=$(basename "$deck")
fail() { echo "FAIL: $name np$np: $*"; exit 1; }

# the deck's data files (read_data) next to it
cp "$(dirname "$deck")"/*.data . 2>/dev/null
{ echo "plugin load $plugin"
  awk -v m="$maxrun" '
    { line = line $0 }
    line ~ /&[[:space:]]*$/ { sub(/&[[:space:]]*$/, " ", line); next }
    { $0 = line; line = "" }
    $1 == "run" && $2 + 0 > m { $2 = m }
    { print }' "$deck"
  echo "write_dump all custom final.dump id x y z vx vy vz fx fy fz omegax omegay omegaz" \
       "tqx tqy tqz modify sort id format float %.17g"
} > in.stock
sed -E -e 's#(wall/gran(/region)?)([[:space:]])#\1/stribeck\3#' \
  -e 's#^(pair_style[[:space:]]+)granular([[:space:]]|$)#\1granular/stribeck\2#' \
  -e 's#gran/hertz/history([[:space:]])#gran/hertz/history/stribeck\1#' in.stock > in.stribeck
nwall=$(diff in.stock in.stribeck | grep -c '^>.*wall/gran.*/stribeck')
[ "$nwall" -ge 1 ] || fail "no wall fix replaced"
diff in.stock in.stribeck | grep '^>'
sed -E 's#(wall/gran(/region)?/stribeck[[:space:]].*)[[:space:]](xplane|yplane|zplane|zcylinder|region)[[:space:]]#\1 vc 0 \3 #' \
  in.stribeck > in.vc0
[ "$(diff in.stribeck in.vc0 | grep -c '^>.* vc 0 ')" -eq "$nwall" ] || fail "vc 0 not set on every wall fix"

for v in stock stribeck vc0; do
  mpirun -np "$np" "$lmp" -nocite -screen none -log log.$v -in in.$v > out.$v 2>&1 \
    || { tail -5 out.$v; fail "lmp on in.$v: status $?"; }
  mv final.dump $v.dump
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' log.$v > thermo.$v
done
n=$(sed -n 4p stock.dump)
[ "$(wc -l < thermo.stock)" -gt 3 ] && [ "$n" -ge 10 ] || fail "only $n atoms"
cmp -s thermo.stock thermo.stribeck || { diff thermo.stock thermo.stribeck | head; fail "thermo differs"; }
cmp -s stock.dump stribeck.dump || fail "final dump differs"
cmp -s stock.dump vc0.dump && fail "vc 0 at the walls gives stock's dump: no wall friction in the run"
echo "ok: $name on $np rank(s), runs cut to $maxrun steps: $nwall wall fix line(s) replaced;" \
  "thermo ($(wc -l < thermo.stock) lines) and dump of $n atoms (x v f omega torque, %.17g) identical;" \
  "vc 0 at the walls differs"
