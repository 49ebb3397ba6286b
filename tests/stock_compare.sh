# stock_compare.sh, sourced by granular_stock.sh and walls_stock.sh: after the runs stock,
# absent, inf, big and finite of phases 1 and 2 (files VARIANT.PHASE.thermo and
# VARIANT.phasePHASE.dump in the current folder), compare_with_stock MIN_LINES WHAT fails
# (with the caller's fail) unless each phase has MIN_LINES thermo lines with column 4 not
# zero somewhere (WHAT: what a zero column would mean), absent, inf and big are stock's
# thermo and dump byte for byte, and finite differs from stock.
compare_with_stock() {
  local min=$1 what=$2 phase lines v
  for phase in 1 2; do
    lines=$(wc -l < stock.$phase.thermo)
    [ "$lines" -ge "$min" ] || fail "phase $phase: only $lines thermo lines"
    awk 'NR>2 && $4 != 0 {n++} END {exit !(n > 0)}' stock.$phase.thermo || fail "$what"
    for v in absent inf big; do
      cmp -s stock.$phase.thermo $v.$phase.thermo \
        || { diff stock.$phase.thermo $v.$phase.thermo | head -4; fail "$v phase $phase: thermo differs"; }
      cmp -s stock.phase$phase.dump $v.phase$phase.dump \
        || fail "$v phase $phase: dump differs in $(diff stock.phase$phase.dump $v.phase$phase.dump | grep -c '^<') lines"
    done
    cmp -s stock.phase$phase.dump finite.phase$phase.dump && fail "vc 0.05 phase $phase: same as stock"
  done
  return 0
}
