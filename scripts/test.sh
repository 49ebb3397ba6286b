#!/bin/bash
# make test (scripts/test.sh BUILD [CMAKE_ARGS...]): install what building needs, build LAMMPS
# and the plugin, install what the tests need, run ctest (all but label long) and pytest, and
# say where the time went.  Exit status: the first failing step's.
set -u
build=$1; shift
top=$(cd "$(dirname "$0")/.." && pwd)
nproc=$(nproc 2>/dev/null || echo 2)
python=/usr/bin/python3
times=() status=0
step() {    # step NAME COMMAND...: run it (unless an earlier step failed), time it
  local name=$1 t0=$SECONDS; shift
  if [ $status -eq 0 ]; then "$@" || status=$?; fi
  times+=("$name $((SECONDS - t0)) s")
}
cd "$top"
step "apt (build)" scripts/install-deps.sh build
[ -f "$build/CMakeCache.txt" ] || step configure cmake -S . -B "$build" "$@"
step build cmake --build "$build" -j"$nproc"
step "apt (tests)" scripts/install-deps.sh analysis test study
step ctest ctest --test-dir "$build" --output-on-failure -j"$nproc" -LE long
grep -h '^SKIP: ' "$build/Testing/Temporary/LastTest.log" 2>/dev/null \
  | sed 's/^/make test: skipped test: /'
[ -d analysis/tests ] && step "pytest (analysis)" bash -c "cd analysis && $python -m pytest -q"
[ -f study/pytest.ini ] && step "pytest (study)" bash -c "cd study && $python -m pytest -q"
echo "make test: wall time $SECONDS s: $(IFS=,; echo "${times[*]}" | sed 's/,/, /g')"
exit $status
