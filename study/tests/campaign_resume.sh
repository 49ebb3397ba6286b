#!/bin/bash
# campaign_resume.sh BUILD_DIR
# The tiny campaign study/tests/campaign/tiny.def run straight through, and again killed with
# SIGKILL (the runner and every lmp it started) once its first run has finished, then
# resumed: the resumed table must hold every run once, the runs finished before the kill
# must not run again, and its rows must equal those of the uninterrupted campaign.
set -u
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
dir=$(mktemp -d /tmp/gs-resume.XXXXXX)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for c in straight killed; do mkdir -p "$dir/$c/tiny"; cp "$here/campaign/tiny.def" "$dir/$c/tiny/campaign.def"; done
camp() { "$top/study/scripts/campaign" run "$dir/$1/tiny/campaign.def" --build "$build" --work "$dir/work/$1" --jobs 2; }

camp straight > "$dir/straight.log" 2>&1 || fail "uninterrupted campaign failed: $(tail -3 "$dir/straight.log")"

# the second campaign shares the packings (dir/work/packings): the kill hits shear runs
setsid bash -c "$(declare -f camp); top=$top dir=$dir build=$build; camp killed" > "$dir/killed.log" 2>&1 &
pid=$!
for i in $(seq 300); do
  [ -s "$dir/killed/tiny/runs.tsv" ] && [ "$(grep -vc '^#' "$dir/killed/tiny/runs.tsv")" -ge 1 ] && break
  sleep 0.2
done
kill -9 -- -"$pid" 2>/dev/null
wait "$pid" 2>/dev/null
sleep 0.5
before=$(grep -vc '^#' "$dir/killed/tiny/runs.tsv")
[ "$before" -ge 1 ] && [ "$before" -lt 4 ] || fail "the kill came at $before finished runs of 4: not mid-campaign"
# (pgrep without the sanitizer build's LD_PRELOAD: procps' pgrep hangs in a futex with
# the ASan runtime preloaded)
env -u LD_PRELOAD pgrep -f "$dir/work/killed" > /dev/null && fail "processes of the killed campaign survived"
echo "ok: campaign killed after $before of 4 runs"

camp killed > "$dir/resumed.log" 2>&1 || fail "resumed campaign failed: $(tail -3 "$dir/resumed.log")"
grep -q "4 runs, $((4 - before)) pending" "$dir/resumed.log" || fail "resume did not skip the finished runs: $(head -1 "$dir/resumed.log")"
ran=$(grep -c '^finished:' "$dir/resumed.log")
[ "$ran" -eq $((4 - before)) ] || fail "resume ran $ran runs, want $((4 - before))"
[ "$(grep -vc '^#' "$dir/killed/tiny/runs.tsv")" -eq 4 ] || fail "resumed table does not have 4 rows"
if diff <(sort "$dir/straight/tiny/runs.tsv") <(sort "$dir/killed/tiny/runs.tsv"); then
  echo "ok: after kill and resume, the 4 summary rows equal the uninterrupted campaign's"
else
  fail "rows differ after kill and resume"
fi
if diff <(sort "$dir/straight/tiny/quakes.tsv") <(sort "$dir/killed/tiny/quakes.tsv"); then
  echo "ok: and so do the 4 rows of the quake table"
else
  fail "quake rows differ after kill and resume"
fi
