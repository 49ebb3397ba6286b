#!/bin/bash
# granular_stock.sh LMP PLUGIN DECK COMBO NP [NEWTON]
# pair granular/stribeck is stock pair granular digit for digit where vc is inf: DECK
# (tests/granular/in.stock-compare) runs the sub-model combination COMBO on NP ranks, phase 1
# (compress and shear, write a restart file) and phase 2 (from that file), with
#   stock   pair_style granular
#   absent  pair_style granular/stribeck, no vc keyword
#   inf     pair_style granular/stribeck, vc inf on every pair_coeff; phase 2 without
#           pair_style again after read_restart (stock needs it: its global cutoff is unset)
#   big     pair_style granular/stribeck, vc 1e30: the capped tangential models, with
#           stribeck_mu() = mu0 on every contact (at inf the style keeps stock's models)
#   finite  pair_style granular/stribeck, vc 0.05: must differ from stock
# Thermo (ke, the six pair virial components, %.17g) and the dump of every atom (x, v, f,
# omega, torque, %.17g) of both phases must be identical to stock's for absent, inf, big.
set -u
lmp=$1 plugin=$2 deck=$3 combo=$4 np=$5 newton=${6:-on}
# shellcheck source=stock_compare.sh
. "$(dirname "$0")/stock_compare.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $combo np$np newton $newton: $*"; exit 1; }

run() {    # run VARIANT PHASE STYLE VCARG REISSUE
  mpirun -np "$np" "$lmp" -nocite -screen none -log "$1.$2.log" -in "$deck" -var plugin "$plugin" \
    -var tag "$1" -var phase "$2" -var style "$3" -var combo "$combo" -var vcarg "$4" \
    -var reissue "$5" -var newton "$newton" > "$1.$2.out" 2>&1 \
    || { tail -5 "$1.$2.out"; fail "lmp $1 phase $2: status $?"; }
  awk '/^ *Step /{on=1} /^Loop time/{on=0} on' "$1.$2.log" > "$1.$2.thermo"
}

for phase in 1 2; do
  run stock $phase granular "" yes
  run absent $phase granular/stribeck "" yes
  run inf $phase granular/stribeck "vc inf" no
  run big $phase granular/stribeck "vc 1e30" yes
  run finite $phase granular/stribeck "vc 0.05" yes
done

grep -q "restoring pair style granular/stribeck from restart" inf.2.log || fail "no restart read"
compare_with_stock 9 "no pair virial"
n=$(sed -n 4p stock.phase2.dump)
echo "ok: $combo on $np rank(s), newton $newton: vc absent, vc inf, vc 1e30 identical to stock pair granular" \
  "(thermo ke and pair virial, dump of x v f omega torque of $n atoms, %.17g; phase 1 and after" \
  "read_restart); vc 0.05 differs"
