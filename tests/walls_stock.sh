#!/bin/bash
# walls_stock.sh LMP PLUGIN DECK COMBO NP
# fix wall/gran/stribeck and wall/gran/region/stribeck are stock's fixes digit for digit
# where vc is inf: DECK (tests/walls/in.stock-compare) runs the wall combination COMBO on NP
# ranks, phase 1 (pour into a turning drum, write a restart file) and phase 2 (from that
# file, the fixes given again), with
#   stock   wall/gran, wall/gran/region and stock's pair style
#   absent  the stribeck fixes and pair style, no vc keyword
#   inf     the same, vc inf on every wall fix
#   big     vc 1e30: the capped tangential models, with stribeck_mu() = mu0 on every contact
#   finite  vc 0.05: must differ from stock
# Thermo (ke, rotational ke, %.17g) and the dump of every atom (x, v, f, omega, torque,
# %.17g) of both phases must be identical to stock's for absent, inf, big.
set -u
lmp=$1 plugin=$2 deck=$3 combo=$4 np=$5
# shellcheck source=stock_compare.sh
. "$(dirname "$0")/stock_compare.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $combo np$np: $*"; exit 1; }

run() {    # run VARIANT PHASE WALL PAIR VCARG
  mpirun -np "$np" "$lmp" -nocite -screen none -log "$1.$2.log" -in "$deck" -var plugin "$plugin" \
    -var tag "$1" -var phase "$2" -var wall "$3" -var pair "$4" -var combo "$combo" \
    -var vcarg "$5" > "$1.$2.out" 2>&1 \
    || { tail -5 "$1.$2.out"; fail "lmp $1 phase $2: status $?"; }
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$1.$2.log" > "$1.$2.thermo"
}

for phase in 1 2; do
  run stock $phase wall/gran stock ""
  run absent $phase wall/gran/stribeck stribeck ""
  run inf $phase wall/gran/stribeck stribeck "vc inf"
  run big $phase wall/gran/stribeck stribeck "vc 1e30"
  run finite $phase wall/gran/stribeck stribeck "vc 0.05"
done

grep -q "^fix .*wall/gran.*/stribeck.* vc inf" inf.2.log || fail "no stribeck wall fix in the log"
compare_with_stock 8 "no rotation"
n=$(sed -n 4p stock.phase2.dump)
echo "ok: $combo on $np rank(s): vc absent, vc inf, vc 1e30 identical to stock's wall fixes" \
  "(thermo ke and rotational ke, dump of x v f omega torque of $n atoms, %.17g; phase 1 and" \
  "after read_restart); vc 0.05 differs"
