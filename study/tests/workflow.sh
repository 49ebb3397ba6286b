#!/bin/bash
# workflow.sh BUILD_DIR CASE [ARGS]: the study's Snakemake workflow (study/Snakefile).
# Scratch in $GS_WF_BASE (default BUILD_DIR/tests/workflow). Cases:
#   error REGEX YAML  `snakemake -n` and `snakemake --cores 1` on the malformed campaign YAML
#                     both fail with a "campaign: ERROR" matching REGEX, start no job and make
#                     no work folder; `python3 -m stribeck_study check` says the same with exit status 2
#   tiny    the tiny campaign (study/tests/campaign/tiny.yaml) through `snakemake --cores 2`:
#           the dry run's cost is the formula's (study/campaigns.md), 4 summary and 4 quake
#           rows with the work folder's code commit, a second dry run has nothing to do
#           (kept as the fixture of resume and slurm)
#   resume  the tiny campaign killed with SIGKILL (snakemake and every lmp) once its first
#           run has its row, then (after `snakemake --unlock`) the same command: the finished
#           runs do not run again, the 4 rows and 4 quake rows are those of `tiny`
#   twice   two tiny campaigns run side by side by two Snakemake processes in one folder,
#           sharing the packings the first made before: the second is not refused for a
#           lock, neither makes a packing again, each runs all its runs (a packing recorded
#           with another campaign's inputs hid them once), both give the rows of `tiny`
#   order   the tiny campaign with an order file (key order:): with --cores 1 and --cores 2
#           every selection of jobs by Snakemake's scheduler starts the next runs of the order
#           (the runs it names, then the others in definition order), and with --cores 1
#           the rows are appended in that order
#   faults  (setup) a campaign of two runs long enough to be killed between restart files,
#           straight through (kept in BUILD_DIR/tests/workflow/faults for the cases below)
#   kill    that campaign killed with SIGKILL (snakemake and lmp) once the SH run wrote a
#           restart file: after `snakemake --unlock` the same command finishes it, the SH
#           run from its restart file (lmp and fix restart/exact say at which step; code
#           column resumed@STEP; the other columns, its series and .params byte for byte the
#           straight run's), CH's row equal; and, its checkpoint kept (target
#           save_checkpoints), the campaign folder alone run elsewhere with new work and
#           packing folders continues SH from the checkpoint, which goes once its row is in
#   readonly  the work folder, then the campaign folder, on a read-only file system: a clear
#           ERROR naming it before any job, nothing run, runs.tsv as it was
#   fulltable the campaign folder on a full file system (tmpfs): the pending run runs, its
#           rows cannot be added: a clear ERROR, runs.tsv as it was byte for byte; with space
#           again the row is added without running again, equal to the straight one
#   fullwork  the work folder on a file system that fills up during the run: a clear ERROR
#           naming the full file system, runs.tsv as it was; with space again the run ends
#           (from its restart file if it wrote one: then byte for byte the straight run) and
#           its row is added
#   clone   a fresh `git clone` of the committed tree: `snakemake -n` has nothing to do for
#           every campaign whose runs.tsv holds all its runs, and for phic claims figures report;
#           one whose table lacks runs lists exactly those
#   slurm   the tiny campaign with the Slurm profile (study/profiles/slurm) on a
#           single-node Slurm (study/tests/slurm/single-node.sh): every run a batch job, the
#           rows equal to those of `tiny`; exit 77 where Slurm cannot start
# The mount cases need root (mount -t tmpfs); without it they exit 77 (skipped).
set -u
build=$(cd "$1" && pwd)
case=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
base=${GS_WF_BASE:-$build/tests/workflow}
PYTHON=${PYTHON:-/usr/bin/python3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
# the sanitizer build preloads libasan into every process of a test: these are tests of the
# study's workflow (Python, Snakemake), not of the plugin's memory; they run in the plain builds
case "${LD_PRELOAD:-}" in
  *libasan*) skip "the sanitizer build preloads libasan into every process; the workflow is tested in the plain builds" ;;
esac
command -v snakemake > /dev/null || fail "no snakemake (scripts/install-deps.sh study installs Debian's)"
rows() { grep -vc '^#' "$1" 2>/dev/null || echo 0; }
st() { (cd "$top/study" && "$PYTHON" -m stribeck_study "$@"); }   # the study's commands
# smk DIR WORK ARGS...: snakemake in study/ (its own .snakemake metadata under DIR, or
# under $SMKDIR) on the campaign folder DIR
smk() {
  local d=$1 w=$2; shift 2
  (cd "$top/study" && snakemake --directory "${SMKDIR:-$d}" -s "$top/study/Snakefile" \
     --config campaign="$d" build="$build" work="$w" "$@")
}
sh=sh_U100_phi0.62_seed1 ch=ch_U100_phi0.62_seed1   # the runs of the faults campaign
faults=$base/faults                                   # its straight run (case faults)
mkfaults() {   # mkfaults DIR: the faults campaign in DIR/campaign.yaml
  mkdir -p "$1"; cat > "$1/campaign.yaml" <<'YAML'
# study/tests/workflow.sh faults: two runs long enough to be killed between restart files
scene: quick
phi: [0.62]
seeds: [1]
U: [100]
strain_transient: 0.02
strain_sample: 1.5
restart_every: 0.05
materials:
  sh: {model: sh, mu0: 1, Vc: 0.06}
  ch: {model: ch, mu0: 0.2}
YAML
}
row() { grep -P "^$2\t" "$1"; }                                          # row TABLE RUN
data() { row "$1" "$2" | awk -F'\t' -v OFS='\t' '{NF--; print}'; }     # ... but the code column
need_faults() { [ "$(rows "$faults/straight/faults/runs.tsv")" -eq 2 ] || fail "no straight campaign (case faults)"; }
# kill_at_restart CAMPAIGN WORK LOG: run the campaign (--cores 1), SIGKILL snakemake and lmp
# as soon as the SH run's first restart file is there; no row may be written by then
kill_at_restart() {
  setsid bash -c "$(declare -f smk); top=$top build=$build; smk $1 $2 --cores 1" > "$3" 2>&1 &
  local pid=$! i
  for i in $(seq 6000); do [ -f "$2/$sh.restart" ] && break; sleep 0.02; done
  [ -f "$2/$sh.restart" ] || { kill -9 -- -"$pid"; fail "no restart file of $sh after 120 s: $(tail -3 "$3")"; }
  kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null; sleep 0.5
  # (pgrep without the sanitizer build's LD_PRELOAD: it hangs in a futex with ASan preloaded)
  env -u LD_PRELOAD pgrep -f "$2" > /dev/null && fail "processes of the killed campaign survived"
  [ -s "$1/runs.tsv" ] && fail "the kill came after a row was written"
  smk "$1" "$2" --unlock > /dev/null 2>&1 || fail "snakemake --unlock failed"
}
mounted=()
cleanup() { for m in "${mounted[@]}"; do umount "$m" 2>/dev/null; done; }
trap cleanup EXIT
mnt() {   # mnt DIR SIZE [ro]: a tmpfs at DIR (skip the test where it cannot be mounted)
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2${3:+,$3}" tmpfs "$1" 2>/dev/null || skip "cannot mount a tmpfs (not root?)"
  mounted+=("$1")
}
# fill FILE: zeros until the file system is full (dd without the sanitizer build's LD_PRELOAD)
fill() { env -u LD_PRELOAD dd if=/dev/zero of="$1" bs=1k 2>/dev/null; }
# fill_when FILE FILLER: in the background, fill FILLER's file system once FILE exists (or
# after 60 s); $filler is its pid
fill_when() {
  ( for i in $(seq 1200); do [ -f "$1" ] && break; sleep 0.05; done; fill "$2"; true ) &
  filler=$!
}

case "$case" in
  error)
    regex=$1 yml=$2
    d=$(mktemp -d "$base/error.XXXXXX" 2>/dev/null || { mkdir -p "$base"; mktemp -d "$base/error.XXXXXX"; })
    cp "$yml" "$d/campaign.yaml"
    for a in -n "--cores 1"; do
      # shellcheck disable=SC2086
      out=$(smk "$d" "$d/work" $a 2>&1); rc=$?
      [ $rc -ne 0 ] || fail "snakemake $a accepted it: $out"
      echo "$out" | grep -q "campaign: ERROR: .*$regex" || fail "snakemake $a: no ERROR matching '$regex' in: $out"
      echo "$out" | grep -q "^rule \|^localrule " && fail "snakemake $a started a job: $out"
    done
    [ -e "$d/work" ] && fail "a work folder was made"
    out=$(st check "$d" 2>&1); rc=$?
    [ $rc -eq 2 ] && echo "$out" | grep -q "campaign: ERROR: .*$regex" || fail "stribeck_study check: status $rc: $out"
    rm -rf "$d"
    echo "ok: refused: $(echo "$out" | grep -m1 ERROR)" ;;

  tiny)
    d=$base/tiny; rm -rf "$d"; mkdir -p "$d/tiny"
    cp "$here/campaign/tiny.yaml" "$d/tiny/campaign.yaml"
    # the cost, as study/campaigns.md gives it: steps = strain Z0/phi / (U dt), Z0 = 10.786
    # cm/phi, 550 atoms (quick), 0.2 us per atom-step, dt 3.6e-5 s
    want=$(awk 'BEGIN { for (i = 0; i < 2; i++) { phi = i ? 0.62 : 0.58
      h += 2 * 0.07 * (10.786 / phi) / (100 * 3.6e-5) * 550 * 0.2e-6 / 3600 }
      printf "%.3g core-hours at dt = 3.6e-05 s, 0.2 us per atom-step", h }')
    dry=$(smk "$d/tiny" "$d/work/tiny" -n 2>&1) || fail "dry run: $dry"
    echo "$dry" | grep -q "campaign tiny: 4 runs, 4 pending, $want" || fail "dry run's cost is not $want: $dry"
    echo "$dry" | grep -Eq "^run +4 " || fail "dry run does not list 4 runs: $dry"
    echo "ok: dry run: 4 runs pending, $want"
    t0=$SECONDS
    smk "$d/tiny" "$d/work/tiny" --cores 2 > "$d/smk.log" 2>&1 || fail "snakemake: $(tail -5 "$d/smk.log")"
    for t in runs quakes; do
      [ "$(rows "$d/tiny/$t.tsv")" -eq 4 ] || fail "$t.tsv: $(rows "$d/tiny/$t.tsv") rows, want 4"
    done
    code=$(cat "$d/work/tiny/code/commit")
    [ "$(awk -F'\t' -v c="$code" '!/^#/ && $NF == c' "$d/tiny/runs.tsv" | wc -l)" -eq 4 ] \
      || fail "the code column is not the work folder's commit $code: $(cut -f1,30- "$d/tiny/runs.tsv")"
    for n in $(st list "$d/tiny" | cut -d' ' -f1); do
      row "$d/tiny/runs.tsv" "$n" > /dev/null && row "$d/tiny/quakes.tsv" "$n" > /dev/null || fail "no rows of $n"
    done
    echo "ok: snakemake --cores 2: the 4 runs' summary and quake rows in $((SECONDS - t0)) s, code column $code"
    again=$(smk "$d/tiny" "$d/work/tiny" -n 2>&1)
    echo "$again" | grep -q "Nothing to be done" || fail "a second dry run has something to do: $again"
    echo "ok: then snakemake -n: nothing to be done" ;;

  resume)
    ref=$base/tiny/tiny
    [ "$(rows "$ref/runs.tsv")" -eq 4 ] || fail "no table of the tiny case ($ref)"
    d=$base/resume; rm -rf "$d"; mkdir -p "$d/tiny"; cp "$here/campaign/tiny.yaml" "$d/tiny/campaign.yaml"
    w=$d/work/tiny
    setsid bash -c "$(declare -f smk); top=$top build=$build; smk $d/tiny $w --cores 2" > "$d/killed.log" 2>&1 &
    pid=$!
    for i in $(seq 1500); do [ "$(rows "$d/tiny/runs.tsv")" -ge 1 ] && break; sleep 0.2; done
    kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null; sleep 0.5
    before=$(rows "$d/tiny/runs.tsv")
    [ "$before" -ge 1 ] && [ "$before" -lt 4 ] || fail "the kill came at $before finished runs of 4: not mid-campaign"
    env -u LD_PRELOAD pgrep -f "$w" > /dev/null && fail "processes of the killed campaign survived"
    echo "ok: snakemake and its lmp killed (SIGKILL) after $before of 4 runs"
    smk "$d/tiny" "$w" --unlock > /dev/null 2>&1 || fail "snakemake --unlock failed"
    smk "$d/tiny" "$w" --cores 2 > "$d/resumed.log" 2>&1 || fail "resumed campaign: $(tail -5 "$d/resumed.log")"
    grep -q "campaign tiny: 4 runs, $((4 - before)) pending" "$d/resumed.log" || fail "not $((4 - before)) pending: $(head -3 "$d/resumed.log")"
    ran=$(grep -c '^finished: ' "$d/resumed.log")
    [ "$ran" -eq $((4 - before)) ] || fail "the resumed campaign ran $ran runs, want $((4 - before))"
    for t in runs quakes; do
      diff <(sort "$ref/$t.tsv") <(sort "$d/tiny/$t.tsv") || fail "$t.tsv after kill and resume differs from the tiny case's"
    done
    echo "ok: resumed: $ran runs, the $before finished not again; the 4 rows of runs.tsv and quakes.tsv those of the uninterrupted campaign" ;;

  twice)
    # two campaigns side by side, two Snakemake processes in one folder (its .snakemake),
    # their work folders beside each other sharing the packings, which a makes; b's code
    # snapshot is there before (so that only the packings could bring b's runs into its DAG)
    ref=$base/tiny/tiny
    [ "$(rows "$ref/runs.tsv")" -eq 4 ] || fail "no table of the tiny case ($ref)"
    d=$base/twice; rm -rf "$d"; mkdir -p "$d/smk"; export SMKDIR=$d/smk
    for c in a b; do mkdir -p "$d/$c/tiny"; cp "$here/campaign/tiny.yaml" "$d/$c/tiny/campaign.yaml"; done
    smk "$d/b/tiny" "$d/work/b" --cores 1 "$d/work/b/code/commit" > "$d/b0.log" 2>&1 || fail "b's code: $(tail -3 "$d/b0.log")"
    # the packings first, by a (Snakemake records them with a's inputs; a Snakemake whose DAG
    # has a job locks its outputs until it ends, so a campaign making packings and one
    # reading them cannot run side by side in one folder: by design)
    smk "$d/a/tiny" "$d/work/a" --cores 1 "$d/work/packings/quick_phi0.58_seed1.vars" \
      "$d/work/packings/quick_phi0.62_seed1.vars" > "$d/a0.log" 2>&1 || fail "a's packings: $(tail -3 "$d/a0.log")"
    smk "$d/a/tiny" "$d/work/a" --cores 1 > "$d/a.log" 2>&1 &
    pid=$!
    for i in $(seq 600); do ls "$d/work/a/log."* > /dev/null 2>&1 && break; sleep 0.2; done
    ls "$d/work/a/log."* > /dev/null 2>&1 || { kill $pid; fail "campaign a started no run: $(tail -3 "$d/a.log")"; }
    smk "$d/b/tiny" "$d/work/b" --cores 1 > "$d/b.log" 2>&1 || { wait $pid; fail "the second Snakemake in the folder: $(grep -A2 -i 'lock\|error' "$d/b.log" | head -5)"; }
    kill -0 $pid 2>/dev/null && running=", a still running" || running=""
    wait $pid || fail "the first Snakemake: $(tail -5 "$d/a.log")"
    grep -q "^rule packing" "$d/a.log" "$d/b.log" && fail "a packing made again"
    [ "$(grep -c '^finished: ' "$d/b.log")" -eq 4 ] || fail "b ran $(grep -c '^finished: ' "$d/b.log") runs, want 4: $(grep -A6 'Job stats' "$d/b.log" | head -8)"
    for c in a b; do
      diff <(sort "$ref/runs.tsv") <(sort "$d/$c/tiny/runs.tsv") > /dev/null || fail "campaign $c: rows differ from the tiny case's"
    done
    echo "ok: two Snakemake in one folder side by side (b started while a ran$running): b ran its 4 runs on a's packings, none made again; each the tiny case's 4 rows" ;;

  order)
    d=$base/order; rm -rf "$d"
    # named: the last run of the definition, then the second; the others in definition order
    want="sh_U100_phi0.62_seed1 ch_U100_phi0.62_seed1 ch_U100_phi0.58_seed1 sh_U100_phi0.58_seed1"
    for c in 1 2; do
      mkdir -p "$d/c$c/tiny"
      { cat "$here/campaign/tiny.yaml"; echo "order: order"; } > "$d/c$c/tiny/campaign.yaml"
      printf '# the order of the test\nsh_U100_phi0.62_seed1\n\nch_U100_phi0.62_seed1   # second\n' > "$d/c$c/tiny/order"
      got=$(st list "$d/c$c/tiny" | cut -d' ' -f1 | tr '\n' ' ')
      [ "$got" = "$want " ] || fail "stribeck_study list: '$got', want '$want'"
      # the packings are shared (d/work/packings): the second campaign starts with runs
      smk "$d/c$c/tiny" "$d/work/c$c" --cores $c > "$d/c$c.log" 2>&1 || fail "--cores $c: $(tail -5 "$d/c$c.log")"
      [ "$(rows "$d/c$c/tiny/runs.tsv")" -eq 4 ] || fail "--cores $c: $(rows "$d/c$c/tiny/runs.tsv") rows, want 4"
      for n in $want; do grep -q "^finished: $n$" "$d/c$c.log" || fail "--cores $c: $n did not run (its job ran another?)"; done
      # the runs each selection of jobs started ("Select jobs to execute..." then "rule X:")
      rounds=$(awk '/^Select jobs to execute/ { if (r != "") print r; r = "" }
                    /^rule run_/ { n = $2; sub(/^run_/, "", n); sub(/:$/, "", n); r = r " " n }
                    END { if (r != "") print r }' "$d/c$c.log")
      [ -n "$rounds" ] || fail "--cores $c: no run started in the log"
      left=$want k=0
      while read -r round; do
        k=$((k + 1)) n=$(wc -w <<< "$round")
        [ "$n" -le "$c" ] || fail "--cores $c: $n runs started at once: $round"
        next=$(tr ' ' '\n' <<< "$left" | head -n "$n" | sort | tr '\n' ' ')
        [ "$(tr ' ' '\n' <<< "$round" | sort | tr '\n' ' ')" = "$next" ] \
          || fail "--cores $c: selection $k started '$round', the order's next are '$next' (all: $rounds)"
        left=$(tr ' ' '\n' <<< "$left" | tail -n +$((n + 1)) | tr '\n' ' ')
      done <<< "$rounds"
      [ -z "${left// }" ] || fail "--cores $c: runs never started: $left"
      echo "ok: --cores $c: the runs started in the order's selections: $(tr '\n' '|' <<< "$rounds" | sed 's/|$//')"
    done
    got=$(grep -v '^#' "$d/c1/tiny/runs.tsv" | cut -f1 | tr '\n' ' ')
    [ "$got" = "$want " ] || fail "--cores 1: rows appended as '$got', want '$want'"
    echo "ok: --cores 1: runs.tsv's rows in the order: $want" ;;

  faults)
    rm -rf "$faults"; mkfaults "$faults/straight/faults"
    smk "$faults/straight/faults" "$faults/work/straight" --cores 2 > "$faults/straight.log" 2>&1 \
      || fail "straight campaign: $(tail -5 "$faults/straight.log")"
    [ "$(rows "$faults/straight/faults/runs.tsv")" -eq 2 ] || fail "straight campaign: not 2 rows"
    ls "$faults/work/straight/$sh".restart "$faults/work/straight/$sh".resume 2>/dev/null && fail "restart files left after the row"
    echo "ok: straight campaign of 2 runs; its restart files removed once the rows were in" ;;

  kill)
    need_faults
    d=$base/kill; rm -rf "$d"; mkfaults "$d/killed/faults"; w=$d/work/killed
    kill_at_restart "$d/killed/faults" "$w" "$d/killed.log"
    killed_at=$(grep -vc '^#' "$w/$sh.series") total=$(grep -vc '^#' "$faults/work/straight/$sh.series")
    [ "$killed_at" -lt "$total" ] || fail "$sh had all its $total samples when killed"
    echo "ok: snakemake and lmp killed (SIGKILL) with no row, $sh at sample $killed_at of $total; snakemake --unlock"
    # the target save_checkpoints keeps SH's latest restart in the campaign folder (what a
    # session commits); that folder alone, elsewhere, with new work and packing folders (a
    # fresh clone on another machine), continues SH from it
    smk "$d/killed/faults" "$w" --cores 1 save_checkpoints > "$d/ckpt.log" 2>&1 || fail "save_checkpoints: $(tail -3 "$d/ckpt.log")"
    [ -f "$d/killed/faults/resume/$sh.tar.xz" ] || fail "no checkpoint resume/$sh.tar.xz: $(tail -3 "$d/ckpt.log")"
    mkdir -p "$d/other"; cp -r "$d/killed/faults" "$d/other/faults"; rm -rf "$d/other/faults/.snakemake"
    smk "$d/other/faults" "$d/other/work/faults" --cores 1 > "$d/other.log" 2>&1 || fail "campaign from the checkpoint: $(tail -5 "$d/other.log")"
    grep -q "^campaign: $sh continues from the checkpoint $d/other/faults/resume/$sh.tar.xz" "$d/other.log" \
      || fail "the copy did not start from the checkpoint"
    o=$(row "$d/other/faults/runs.tsv" $sh)
    [[ "$o" =~ resumed@[0-9]+$ ]] || fail "from the checkpoint: code column without resumed@: $o"
    [ "$(data "$faults/straight/faults/runs.tsv" $sh)" = "$(data "$d/other/faults/runs.tsv" $sh)" ] || fail "from the checkpoint: $sh's row differs"
    cmp -s "$faults/work/straight/$sh.series" "$d/other/work/faults/$sh.series" || fail "from the checkpoint: series differs"
    [ -e "$d/other/faults/resume/$sh.tar.xz" ] && fail "checkpoint left after its row was in"
    echo "ok: elsewhere, from the checkpoint alone: $sh ${o##*$'\t'}, row but the code column and series byte for byte the straight run's; checkpoint removed"
    smk "$d/killed/faults" "$w" --cores 1 > "$d/resumed.log" 2>&1 || fail "resumed campaign: $(tail -5 "$d/resumed.log")"
    ran=$(grep -c '^finished: ' "$d/resumed.log")
    [ "$ran" -eq 2 ] || fail "the resumed campaign ran $ran runs, want 2"
    at=$(sed -n "s/^campaign: $sh resumed from its restart file at step \([0-9]*\)$/\1/p" "$d/resumed.log")
    [ -n "$at" ] && [ "$at" -gt 0 ] || fail "$sh did not resume from a restart file: $(cat "$d/resumed.log")"
    grep -q "^shear: resuming $sh at step $at of" "$w/log.$sh" || fail "lmp's log does not say it resumed at step $at"
    grep -q "^fix restart/exact: continuing at step $at with the forces, torques and" "$w/log.$sh" \
      || fail "fix restart/exact did not take up the state of the restart file"
    a=$faults/straight/faults/runs.tsv b=$d/killed/faults/runs.tsv
    [ "$(rows "$b")" -eq 2 ] || fail "resumed table has $(rows "$b") rows, want 2"
    row "$b" $sh | grep -Pq "\tresumed@$at$|\t[^\t]* resumed@$at$" || fail "$sh's code column does not say resumed@$at: $(row "$b" $sh | awk -F'\t' '{print $NF}')"
    [ "$(data "$a" $sh)" = "$(data "$b" $sh)" ] || fail "$sh's resumed row differs from the straight one"
    cmp -s "$faults/work/straight/$sh.series" "$w/$sh.series" || fail "$sh's series differs from the straight run's"
    cmp -s "$faults/work/straight/$sh.params" "$w/$sh.params" || fail "$sh's .params differs from the straight run's"
    [ "$(row "$a" $ch)" = "$(row "$b" $ch)" ] || fail "$ch's row differs"
    echo "ok: $sh resumed at step $at (lmp and fix restart/exact say so): row but the code column (resumed@$at), series and .params byte for byte the straight run's; $ch's row equal"
    ls "$w/$sh.restart" "$w/$sh.resume" 2>/dev/null && fail "restart files left after the row"
    echo "ok: its restart files removed once its row was in" ;;

  readonly)
    need_faults
    d=$base/ro; rm -rf "$d"; mkdir -p "$d/smk"; export SMKDIR=$d/smk
    mnt "$d/mnt" 1m; mkfaults "$d/mnt/faults"; mount -o remount,ro "$d/mnt" || skip "cannot remount read-only"
    out=$(smk "$d/mnt/faults" "$d/mnt/work" --cores 1 2>&1); rc=$?
    [ $rc -ne 0 ] && grep -q "campaign: ERROR: work folder $d/mnt/work cannot be made ($d/mnt is not writable) (read-only" <<< "$out" \
      || fail "read-only work folder: status $rc, '$out'"
    grep -q "^rule \|^localrule " <<< "$out" && fail "a job started: $out"
    echo "ok: read-only work folder: status $rc, '$(grep ERROR <<< "$out")', no job"
    # the campaign folder read-only, with the straight campaign's table of one row in it
    umount "$d/mnt"; mounted=(); mnt "$d/mnt" 1m; mkfaults "$d/mnt/faults"
    grep -v "^$ch" "$faults/straight/faults/runs.tsv" > "$d/mnt/faults/runs.tsv"
    cp "$d/mnt/faults/runs.tsv" "$d/runs.before"
    mount -o remount,ro "$d/mnt" || skip "cannot remount read-only"
    out=$(smk "$d/mnt/faults" "$d/work" --cores 1 2>&1); rc=$?
    [ $rc -ne 0 ] && grep -q "campaign: ERROR: campaign folder (runs.tsv) $d/mnt/faults is not writable (read-only" <<< "$out" \
      || fail "read-only campaign folder: status $rc, '$out'"
    grep -q "^rule \|^localrule " <<< "$out" && fail "a job started: $out"
    ls "$d/work/log."* 2>/dev/null && fail "a run started although its row could not be written"
    cmp -s "$d/runs.before" "$d/mnt/faults/runs.tsv" || fail "runs.tsv changed"
    echo "ok: read-only campaign folder: status $rc, '$(grep ERROR <<< "$out")'; nothing run, runs.tsv as it was" ;;

  fulltable)
    need_faults
    d=$base/fulltable; rm -rf "$d"; mkdir -p "$d/smk"; export SMKDIR=$d/smk
    mnt "$d/mnt" 64k; mkfaults "$d/mnt/faults"
    grep -v "^$ch" "$faults/straight/faults/runs.tsv" > "$d/mnt/faults/runs.tsv"
    cp "$d/mnt/faults/runs.tsv" "$d/runs.before"
    # the start-up check must pass: fill the disk once the run is going
    fill_when "$d/work/log.$ch" "$d/mnt/filler"
    mkdir -p "$d/work"; ln -sfn "$faults/work/packings" "$d/packings"
    out=$(smk "$d/mnt/faults" "$d/work" --cores 1 2>&1); rc=$?
    wait $filler
    d_re=$(sed 's/[]\\[*^$()+?{}|.]/\\&/g' <<< "$d")    # the folder as a literal in the ERE
    [ $rc -ne 0 ] && grep -Eq "campaign: ERROR: cannot add the (quake )?row of $ch to $d_re/mnt/faults/(runs|quakes)\.tsv \(file system full" <<< "$out" \
      || fail "full campaign folder: status $rc, '$out'"
    cmp -s "$d/runs.before" "$d/mnt/faults/runs.tsv" || fail "runs.tsv changed on the full disk"
    echo "ok: full campaign folder: status $rc, '$(grep ERROR <<< "$out" | head -1)'; runs.tsv as it was, byte for byte"
    rm -f "$d/mnt/filler"
    out=$(smk "$d/mnt/faults" "$d/work" --cores 1 2>&1) || fail "with space again: $out"
    grep -q "$ch had ended before it was stopped: adding its row" <<< "$out" || fail "the run ran again: $out"
    [ "$(row "$faults/straight/faults/runs.tsv" $ch)" = "$(row "$d/mnt/faults/runs.tsv" $ch)" ] || fail "the added row differs from the straight one"
    [ "$(row "$faults/straight/faults/runs.tsv" $sh)" = "$(row "$d/mnt/faults/runs.tsv" $sh)" ] || fail "the row that was there changed"
    row "$d/mnt/faults/quakes.tsv" $ch > /dev/null || fail "no quake row of $ch"
    echo "ok: with space again the row was added without running again, equal to the straight one" ;;

  fullwork)
    need_faults
    d=$base/fullwork; rm -rf "$d"; mkdir -p "$d/smk"; export SMKDIR=$d/smk; mkfaults "$d/faults"
    grep -v "^$ch" "$faults/straight/faults/runs.tsv" > "$d/faults/runs.tsv"
    cp "$d/faults/runs.tsv" "$d/runs.before"
    # room for the packing and the run's copy of the plugin (11 MB in the sanitizer build)
    mnt "$d/mnt" $(( 8 + $(du -m "$build/granularstribeckplugin.so" | cut -f1) ))m
    mkdir -p "$d/mnt/packings"; cp "$faults/work/packings/"quick_phi0.62_seed1.{restart,data,vars} "$d/mnt/packings/"
    # fill the disk once the run has written its first restart file
    fill_when "$d/mnt/work/$ch.restart" "$d/mnt/filler"
    out=$(smk "$d/faults" "$d/mnt/work" --cores 1 2>&1); rc=$?
    wait $filler
    [ $rc -ne 0 ] && grep -q "campaign: ERROR: run $ch failed: the file system of $d/mnt/work is full or not writable (file system full" <<< "$out" \
      || fail "full work folder: status $rc, '$out'"
    cmp -s "$d/runs.before" "$d/faults/runs.tsv" || fail "runs.tsv changed"
    echo "ok: full work folder: status $rc, '$(grep ERROR <<< "$out" | head -1)'; runs.tsv as it was"
    rm -f "$d/mnt/filler"
    out=$(smk "$d/faults" "$d/mnt/work" --cores 1 2>&1) || fail "with space again: $out"
    if grep -q "$ch resumed from its restart file" <<< "$out"; then
      [ "$(data "$faults/straight/faults/runs.tsv" $ch)" = "$(data "$d/faults/runs.tsv" $ch)" ] || fail "the resumed row differs from the straight one"
      cmp -s "$d/mnt/work/$ch.series" "$faults/work/straight/$ch.series" || fail "the resumed series differs"
      echo "ok: with space again $ch resumed from its restart file $(grep -o 'at step [0-9]*' <<< "$out" | head -1): series and row (but the code column) the straight run's"
    else
      [ "$(row "$faults/straight/faults/runs.tsv" $ch)" = "$(row "$d/faults/runs.tsv" $ch)" ] || fail "the row differs from the straight one"
      echo "ok: with space again $ch ran from the start (no restart file had been written): row equal to the straight one"
    fi ;;

  clone)
    d=$base/clone; rm -rf "$d"
    git clone -q --no-hardlinks "$top" "$d/repo" || fail "git clone $top"
    [ -e "$d/repo/study/.snakemake" ] && fail "the clone has .snakemake metadata"
    n=0 nc=0
    for y in "$d"/repo/study/campaigns/*/campaign.yaml; do
      c=$(basename "$(dirname "$y")")
      [ -s "$(dirname "$y")/runs.tsv" ] || continue
      p=$(cd "$d/repo/study" && "$PYTHON" -m stribeck_study list "$(dirname "$y")" | grep -c ' pending$')
      out=$(cd "$d/repo/study" && snakemake -n --config campaign="$c" build="$build" 2>&1) || fail "$c: $out"
      if [ "$p" -eq 0 ]; then
        echo "$out" | grep -q "Nothing to be done" || fail "complete campaign $c has something to do: $out"
        n=$((n + 1))
      else
        # jobs of the rule run, or of the rules run_NAME of a campaign with an order
        j=$(awk '$1 == "total" && s { exit } /^Job stats/ { s = 1 } s && $1 ~ /^run(_|$)/ { n += $2 } END { print n + 0 }' <<< "$out")
        [ "$j" -eq "$p" ] || fail "$c lacks $p rows but the dry run lists $j runs: $out"
        echo "ok: $c: its $p runs missing from runs.tsv are the dry run's jobs"
        nc=$((nc + 1))
      fi
    done
    [ "$n" -ge 9 ] || fail "only $n complete campaigns found"
    echo "ok: fresh clone: nothing to be done for each of the $n complete campaigns"
    out=$(cd "$d/repo/study" && snakemake -n phic claims figures report --config campaign="phic-quick-U1" build="$build" 2>&1) || fail "$out"
    echo "$out" | grep -q "Nothing to be done" || fail "fresh clone: tables, figures or results.md to be made again: $out"
    out=$(cd "$d/repo/study" && snakemake -n 2>&1) || fail "$out"
    echo "$out" | grep -q "Nothing to be done" || fail "fresh clone: plain snakemake -n has something to do: $out"
    echo "ok: and for the targets phic, claims, figures and report, and for a plain snakemake -n"
    rm -rf "$d" ;;

  slurm)
    ref=$base/tiny/tiny/runs.tsv
    [ "$(rows "$ref")" -eq 4 ] || fail "no table of the tiny case ($ref)"
    d=$(mktemp -d /tmp/gs-wf-slurm.XXXXXX); chmod 700 "$d"
    # shellcheck source=slurm/single-node.sh
    . "$here/slurm/single-node.sh"
    slurm_up "$d"
    mkdir -p "$d/tiny"; cp "$here/campaign/tiny.yaml" "$d/tiny/campaign.yaml"
    t0=$SECONDS
    smk "$d/tiny" "$d/work" --profile "$top/study/profiles/slurm" > "$d/smk.log" 2>&1 \
      || fail "snakemake --profile slurm: $(tail -8 "$d/smk.log"; cat "$d"/tiny/.snakemake/slurm/*.out 2>/dev/null | tail -5)"
    jobs=$(grep -c "Submitted job .* with external jobid" "$d/smk.log")
    [ "$jobs" -ge 4 ] || fail "only $jobs batch jobs submitted, want the 4 runs at least: $(tail -5 "$d/smk.log")"
    echo "ok: $jobs batch jobs (code, packings, runs) through Slurm in $((SECONDS - t0)) s"
    diff <(sort "$ref") <(sort "$d/tiny/runs.tsv") || fail "rows of the Slurm jobs differ from the local ones"
    echo "ok: the 4 rows of the batch jobs equal the local run's" ;;
  *) fail "unknown case $case" ;;
esac
