#!/bin/bash
# regression.sh LMP PLUGIN EXAMPLES PACKING NP [MPIEXEC]
# examples/regression/in.regression with CH (stock gran/hertz/history) and with SH at
# vc inf on NP ranks, from the same packing: the final positions, velocities, forces and
# torques (%.17g), the contact forces and every column of the time series but v_eel must be
# identical; the summary lines must agree but for eel; and the run must exercise the cap
# (>= 5 % of the contacts sliding, |F_T| = mu0 |F_N|) and SH must tally an elastic energy.
# CH as the decks run it by default (chstyle plugin: the plugin's style at vc inf) must be
# stock's dump and SH's series with the energy, digit for digit: CH and SH then have the
# same three series for the quake detector.
set -eu
lmp=$1 plugin=$2 examples=$3 packing=$4 np=$5 mpiexec=${6:-mpirun}
run() {
  if [ "$np" -gt 1 ]; then "$mpiexec" -np "$np" "$lmp" "$@"; else "$lmp" "$@"; fi
}
for m in ch sh chp; do
  run -nocite -screen none -log reg_np${np}_$m.log -in "$examples/regression/in.regression" \
    -var plugin "$plugin" -var shear "$examples/shear/in.shear" -var packing "$packing" \
    -var model ${m:0:2} -var chstyle "$([ $m = chp ] && echo plugin || echo stock)" \
    -var out reg_np${np}_$m
done
a=reg_np${np}_ch b=reg_np${np}_sh c=reg_np${np}_chp
status=0
grep -q "^pair_style = gran/hertz/history/stribeck$" $c.params \
  || { echo "FAIL: chstyle plugin did not run gran/hertz/history/stribeck"; status=1; }
grep -q "^pair_style = gran/hertz/history$" $a.params \
  || { echo "FAIL: chstyle stock did not run gran/hertz/history"; status=1; }
if cmp -s $a.dump $c.dump && cmp -s $a.contacts $c.contacts && cmp -s $b.series $c.series; then
  echo "ok: CH as the plugin at vc inf: stock's dump and contacts, SH's series with v_eel"
else
  echo "FAIL: CH as the plugin at vc inf differs from stock CH or from SH vc inf"; status=1
fi
for ext in dump contacts; do
  if cmp -s $a.$ext $b.$ext; then
    echo "ok: $a.$ext and $b.$ext identical ($(wc -l < $a.$ext) lines)"
  else
    echo "FAIL: $a.$ext and $b.$ext differ:"; diff $a.$ext $b.$ext | head -6; status=1
  fi
done
# series: all columns but v_eel (11th)
if cmp -s <(cut -d' ' -f1-10,12 $a.series) <(cut -d' ' -f1-10,12 $b.series); then
  echo "ok: series identical but v_eel ($(grep -vc '^#' $a.series) samples)"
else
  echo "FAIL: series differ:"; diff <(cut -d' ' -f1-10,12 $a.series) \
    <(cut -d' ' -f1-10,12 $b.series) | head -6; status=1
fi
sa=$(grep '^summary:' $a.log | sed -e 's/ eel [^ ]*//' -e 's/ model [A-Z]*//' -e 's/ Vc [^ ]*//')
sb=$(grep '^summary:' $b.log | sed -e 's/ eel [^ ]*//' -e 's/ model [A-Z]*//' -e 's/ Vc [^ ]*//')
if [ -n "$sa" ] && [ "$sa" = "$sb" ]; then echo "ok: summaries agree: $sa"
else echo "FAIL: summaries differ:"; echo "  $sa"; echo "  $sb"; status=1; fi
/usr/bin/python3 - $a $b <<'EOF' || status=1
import sys
import numpy as np
from stribeck_analysis.readers import read_params
a, b = sys.argv[1:]
mu0 = float(read_params(a + ".params")["mu0"])
rows = [l.split() for l in open(a + ".contacts") if l[0].isdigit() or l[0] in "-."]
f = np.array([r for r in rows if len(r) == 2], float)
f = f[np.abs(f[:, 0]) > 0]
sliding = np.mean(f[:, 1] >= 0.99 * mu0 * np.abs(f[:, 0]))
print(f"{len(f)} contacts, {100 * sliding:.1f} % at the Coulomb cap mu0 = {mu0}")
eel = {r: float(l.split(" eel ")[1].split()[0]) for r in (a, b)
       for l in open(r + ".log") if l.startswith("summary:")}
print(f"<eel>: CH {eel[a]:g}, SH {eel[b]:g} erg")
ok = sliding >= 0.05 and eel[a] == 0.0 and eel[b] > 0.0
print("ok: the cap is exercised, SH tallies the elastic energy" if ok else
      "FAIL: too few sliding contacts or wrong energies")
sys.exit(0 if ok else 1)
EOF
exit $status
