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

for c in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v $c >/dev/null || skip "$c not found (scripts/install-deps.sh installs munge slurmctld slurmd slurm-client)"
done
[ "$(id -u)" -eq 0 ] || skip "this single-node Slurm runs its daemons as root; run the tests as root"
# the sanitizer build preloads the ASan runtime into every process of a test: munged does
# not start under it (and procps' pgrep hangs); the Slurm path is tested in the plain builds
case "${LD_PRELOAD:-}" in
  *libasan*) skip "the sanitizer build preloads libasan into every process; munged does not start under it (tested in the plain builds)" ;;
esac

dir=$(mktemp -d /tmp/gs-slurm.XXXXXX)
chmod 700 "$dir"
stop() {
  for p in slurmd slurmctld munged; do
    [ -f "$dir/$p.pid" ] && kill "$(cat "$dir/$p.pid")" 2>/dev/null
  done
  sleep 1
  rm -rf "$dir"
}
trap stop EXIT

# munge with a key of its own
dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge.key"
munged --socket="$dir/munge.socket" --key-file="$dir/munge.key" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" --force \
  || skip "munged did not start: $(tail -2 "$dir/munged.log" 2>/dev/null)"

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$dir/ctld" "$dir/d"
sed -e "s|@DIR@|$dir|g" -e "s|@HOST@|$host|g" -e "s|@USER@|$(id -un)|g" \
    -e "s|@PORT@|$port|g" -e "s|@PORT1@|$((port + 1))|g" -e "s|@CPUS@|$(nproc)|g" \
    "$here/slurm/slurm.conf.in" > "$dir/slurm.conf"
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -3 "$dir/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" || skip "slurmd did not start: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"
for i in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null | head -1)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || skip "the Slurm node did not become idle within 60 s (state '$state')"
echo "ok: single-node Slurm up ($host, port $port)"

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
