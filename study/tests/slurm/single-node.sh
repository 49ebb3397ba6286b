# study/tests/slurm/single-node.sh, sourced: slurm_up DIR starts a single-node Slurm from
# Debian's packages (munged, slurmctld, slurmd configured by slurm.conf.in beside this file,
# everything under DIR, SLURM_CONF exported) and stops it (and removes DIR) on exit. Calls
# skip (exit 77, the reason) where Slurm is not installed or cannot start.
slurm_up() {
  local dir=$1 c host port state i
  for c in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
    command -v $c > /dev/null || skip "$c not found (scripts/install-deps.sh test installs munge slurmctld slurmd slurm-client)"
  done
  [ "$(id -u)" -eq 0 ] || skip "this single-node Slurm runs its daemons as root; run the tests as root"
  case "${LD_PRELOAD:-}" in
    *libasan*) skip "the sanitizer build preloads libasan into every process; munged does not start under it" ;;
  esac
  SLURM_DIR=$dir
  trap slurm_down EXIT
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
      "$(dirname "${BASH_SOURCE[0]}")/slurm.conf.in" > "$dir/slurm.conf"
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
}
slurm_down() {
  local p
  for p in slurmd slurmctld munged; do
    [ -f "$SLURM_DIR/$p.pid" ] && kill "$(cat "$SLURM_DIR/$p.pid")" 2>/dev/null
  done
  sleep 1
  rm -rf "$SLURM_DIR"
}
