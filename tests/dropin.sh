#!/bin/bash
# dropin.sh LMP PLUGIN_DIR DECK: gran/hertz/history/stribeck is a drop-in for stock
# gran/hertz/history.  DECK (LAMMPS' own examples/pour/in.pour.2d) is run twice, with a
# full-precision dump of every atom appended: as it is, and with gran/hertz/history replaced
# by gran/hertz/history/stribeck and nothing else changed (the plugin comes from
# LAMMPS_PLUGIN_PATH).  Thermo output and dump must be identical.
set -u
lmp=$1 plugin_dir=$2 deck=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

cp "$deck" in.stock
echo "write_dump all custom final.dump id x y vx vy fx fy omegaz modify sort id format float %.17g" \
  >> in.stock
sed -e 's#^\(pair_style[[:space:]]\+\)gran/hertz/history[[:space:]]#\1gran/hertz/history/stribeck #' \
  in.stock > in.dropin
changed=$(diff in.stock in.dropin | grep -c '^>')
[ "$changed" -eq 1 ] || fail "the two decks differ in $changed lines, expected 1"
diff in.stock in.dropin | grep '^>'

for v in stock dropin; do
  mkdir "$v"
  if [ "$v" = dropin ]; then env=(LAMMPS_PLUGIN_PATH="$plugin_dir"); else env=(-u LAMMPS_PLUGIN_PATH); fi
  (cd "$v" && env "${env[@]}" "$lmp" -nocite -in ../in.$v -log log.lammps -screen none) \
    || fail "lmp on in.$v: status $?"
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$v/log.lammps" > "$v/thermo"
done
grep -q "^pair_style.*gran/hertz/history/stribeck" dropin/log.lammps || fail "no stribeck in log"
grep -q "^Loaded 1 plugins from $plugin_dir" dropin/log.lammps || fail "plugin not loaded"
n=$(sed -n '4p' stock/final.dump)
[ "$(wc -l < stock/thermo)" -gt 3 ] && [ "$n" -ge 100 ] || fail "only $n atoms poured"
cmp -s stock/thermo dropin/thermo || { diff stock/thermo dropin/thermo | head; fail "thermo differs"; }
cmp -s stock/final.dump dropin/final.dump || fail "final dump differs"
echo "ok: $n atoms after $(grep -o '[0-9]* steps' stock/log.lammps | tail -1), thermo ($(wc -l < stock/thermo) lines) and dump of" \
     "x, v, f, omega (%.17g) identical"
