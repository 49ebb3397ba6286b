#!/bin/bash
# analysis_install.sh ANALYSIS_DIR RUN_PREFIX: the analysis package installs as
#   python3 -m venv --system-site-packages venv
#   venv/bin/pip install --no-build-isolation --no-deps -e analysis
# without a download (pip --no-index), from a copy of ANALYSIS_DIR (so the tree stays
# clean), and its console script stribeck-analysis summarizes RUN_PREFIX.
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp -r "$1" "$work/analysis"
rm -rf "$work/analysis/tests"
# --without-pip: the venv runs the system pip (python3-pip), visible through the system
# site-packages; it installs into the venv
/usr/bin/python3 -m venv --without-pip --system-site-packages "$work/venv" || fail "venv"
"$work/venv/bin/python" -m pip install -q --no-index --no-build-isolation --no-deps -e "$work/analysis" \
  || fail "pip install -e"
cd "$work" || exit 1
out=$("$work/venv/bin/stribeck-analysis" summary "$2") || fail "stribeck-analysis: status $?"
echo "$out" | head -2
mu=$(echo "$out" | awk -F'\t' 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "mu_eff") k = i}
                                NR == 2 {print $k}')
# the fixture's sxz is 0.2 szz at every sample
awk -v m="$mu" 'BEGIN {exit !(m > 0.1999 && m < 0.2001)}' || fail "mu_eff '$mu', expected 0.2"
"$work/venv/bin/python" -c "
import io, stribeck_analysis, stribeck_analysis.readers
assert io.__file__ is None or 'stribeck' not in io.__file__
print('imported', stribeck_analysis.__file__)" || fail "import"
echo "ok: installed editable into a venv, stribeck-analysis summary gives mu_eff $mu"
