#!/bin/bash
# slurm_campaign.sh BUILD_DIR
# Starts a single-node Slurm from Debian's packages (munged, slurmctld, slurmd configured by
# study/tests/slurm/slurm.conf.in, everything under a temporary folder), submits the tiny campaign
# study/tests/campaign/tiny.def as an array job (study/scripts/campaign slurm --submit), waits for it and
# requires its table to equal, row for row, that of the same campaign run locally.
# Exits 77 (ctest: skipped, with the reason) where Slurm is not installed or cannot start.
set -u
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; for f in "$dir"/*.log; do echo "== $f"; tail -5 "$f"; done; exit 1; }

# the single-node Slurm (skips with the reason where it cannot start; stopped on exit)
# shellcheck source=slurm/single-node.sh
. "$here/slurm/single-node.sh"
dir=$(mktemp -d /tmp/gs-slurm.XXXXXX)
chmod 700 "$dir"
slurm_up "$dir"

# the same tiny campaign, locally and as an array job
for c in local slurm; do mkdir -p "$dir/$c/tiny"; cp "$here/campaign/tiny.def" "$dir/$c/tiny/campaign.def"; done
"$top/study/scripts/campaign" run "$dir/local/tiny/campaign.def" --build "$build" --work "$dir/local/work/tiny" \
  > "$dir/local-run.log" 2>&1 || fail "local campaign failed: $(tail -3 "$dir/local-run.log")"
job=$("$top/study/scripts/campaign" slurm "$dir/slurm/tiny/campaign.def" --build "$build" \
        --work "$dir/slurm/work/tiny" --submit | tail -1)
[[ "$job" =~ ^[0-9]+$ ]] || fail "sbatch gave no job id: '$job'"
echo "ok: array job $job submitted"
for i in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && echo "ok: array job $job done after ${i} s" \
  || fail "array job $job still queued or running after 600 s"
cat "$dir"/slurm/work/tiny/slurm-*.out > "$dir/slurm-tasks.log" 2>/dev/null

a=$dir/local/tiny/runs.tsv b=$dir/slurm/tiny/runs.tsv
[ -s "$b" ] || fail "the array job wrote no table"
na=$(grep -vc '^#' "$a") nb=$(grep -vc '^#' "$b")
[ "$na" -eq 4 ] || fail "local table has $na rows, want 4"
if diff <(sort "$a") <(sort "$b") > "$dir/diff.log"; then
  echo "ok: the $nb summary rows of the array job equal those of the local run"
else
  cat "$dir/diff.log"; fail "array-job rows differ from the local ones"
fi
