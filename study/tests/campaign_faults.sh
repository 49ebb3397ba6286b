#!/bin/bash
# campaign_faults.sh BUILD_DIR CASE      (doc/reliability.md, "Faults and resume")
# A campaign of two runs (SH and CH, quick scene, phi 0.62, U 100, strain 0.02 + 1.5,
# restart_every 0.05) run straight through once (case setup, kept in build/tests/faults),
# then:
#   kill      the same campaign killed with SIGKILL (runner and lmp) after the SH run wrote
#             a restart file, and run again: the SH run continues from its restart file (not
#             from the start), its series and .params are the straight run's byte for byte,
#             its row too but for the code column, which says resumed@STEP; the CH run's
#             row is the straight one's
#   clone     as kill, then `campaign checkpoint` keeps the SH run's latest restart in the
#             campaign folder (resume/NAME.tar.xz, what a session commits); that folder alone
#             is copied to another place and run there with a new, empty work and packing
#             folder (a fresh clone on a fresh machine): the SH run continues from the
#             checkpoint, its series and row are the straight run's byte for byte (but the
#             code column, resumed@STEP), and the checkpoint is removed once its row is in
#   readonly  the work folder, and then the campaign folder, on a read-only file system: a
#             clear ERROR, exit status 2, nothing run, runs.tsv as it was
#   fulltable the campaign folder on a full file system (tmpfs): the pending run runs, its
#             rows cannot be added: a clear ERROR, runs.tsv as it was byte for byte; with
#             space again the rows are added without running again, equal to the straight one
#   fullwork  the work folder on a file system that fills up during the run: a clear ERROR
#             naming the full file system, runs.tsv as it was; with space again the run ends
#             (from its restart file if it wrote one: then byte for byte as the straight
#             run) and its row is added
# The mount cases need root (mount -t tmpfs); without it they exit 77 (skipped).
set -u
build=$(cd "$1" && pwd)
case=$2
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
base=$build/tests/faults
PYTHON=${PYTHON:-/usr/bin/python3}
fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
sh=sh_U100_phi0.62_seed1 ch=ch_U100_phi0.62_seed1
mkdef() {   # mkdef DIR: the campaign definition in DIR/campaign.def
  mkdir -p "$1"
  cat > "$1/campaign.def" <<'DEF'
# study/tests/campaign_faults.sh: two runs long enough to be killed between restart files
scene            = quick
phi              = 0.62
seeds            = 1
U                = 100
strain_transient = 0.02
strain_sample    = 1.5
restart_every    = 0.05
material sh = model=sh mu0=1 vc=0.06
material ch = model=ch mu0=0.2
DEF
}
camp() { "$top/study/scripts/campaign" run "$1/campaign.def" --build "$build" --work "$2" --jobs "${3:-1}"; }
rows_equal() {   # rows_equal TABLE_A TABLE_B RUN: the rows of RUN are identical
  diff <(grep -P "^$3\t" "$1") <(grep -P "^$3\t" "$2") > /dev/null
}
data_equal() {   # data_equal TABLE_A TABLE_B RUN: the rows of RUN identical but the code column
  diff <(grep -P "^$3\t" "$1" | awk -F'\t' -v OFS='\t' '{NF--; print}') \
       <(grep -P "^$3\t" "$2" | awk -F'\t' -v OFS='\t' '{NF--; print}') > /dev/null
}
stat_equal() {   # stat_equal TABLE_A TABLE_B RUN: Z and szz within 4 combined block errors
  "$PYTHON" - "$@" <<'PY'
import sys, math
def row(path, name):
    lines = open(path).read().splitlines()
    head = lines[0].lstrip("# ").split("\t")
    for l in lines[1:]:
        f = l.split("\t")
        if f[0] == name:
            return dict(zip(head, f))
    sys.exit(f"FAIL: no row {name} in {path}")
a, b = row(sys.argv[1], sys.argv[3]), row(sys.argv[2], sys.argv[3])
bad = 0
for q in ("Z", "szz", "sxz"):
    d = float(b[q]) - float(a[q]); s = math.hypot(float(a[q + "_se"]), float(b[q + "_se"]))
    print(f"  {q}: straight {float(a[q]):.6g} +- {float(a[q+'_se']):.2g}, resumed {float(b[q]):.6g} +- {float(b[q+'_se']):.2g}: {d/s:+.2f} sigma")
    bad += abs(d) > 4 * s
sys.exit(1 if bad else 0)
PY
}
# fill FILE: write zeros until the file system is full (dd without the sanitizer build's
# LD_PRELOAD: coreutils' dd aborts under ASan, an aligned_alloc it calls is "invalid")
fill() { env -u LD_PRELOAD dd if=/dev/zero of="$1" bs=1k 2>/dev/null; }
# fill_when FILE FILLER: in the background, fill the file system of FILLER once FILE exists
# (or after 60 s); $filler is its pid
fill_when() {
  ( for i in $(seq 1200); do [ -f "$1" ] && break; sleep 0.05; done; fill "$2"; true ) &
  filler=$!
}
# kill_at_restart CAMPAIGN WORK LOG: run the campaign, SIGKILL runner and lmp as soon as the
# SH run's first restart file is there (the run has most of its strain ahead: a run takes
# 3 s on a fast machine, a fixed wait let it end before the kill); no row may be written
kill_at_restart() {
  setsid bash -c "$(declare -f camp); top=$top build=$build; camp $1 $2 1" > "$3" 2>&1 &
  local pid=$! i
  for i in $(seq 3000); do [ -f "$2/$sh.restart" ] && break; sleep 0.02; done
  [ -f "$2/$sh.restart" ] || { kill -9 -- -"$pid"; fail "no restart file of $sh after 60 s: $(tail -2 "$3")"; }
  kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null; sleep 0.5
  # (pgrep without the sanitizer build's LD_PRELOAD: it hangs in a futex with ASan preloaded)
  env -u LD_PRELOAD pgrep -f "$2" > /dev/null && fail "processes of the killed campaign survived"
  [ -s "$1/runs.tsv" ] && fail "the kill came after a row was written"
}
mounted=()
cleanup() { for m in "${mounted[@]}"; do umount "$m" 2>/dev/null; done; }
trap cleanup EXIT
mnt() {   # mnt DIR SIZE [ro]: a tmpfs at DIR (skip the test where it cannot be mounted)
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2${3:+,$3}" tmpfs "$1" 2>/dev/null || skip "cannot mount a tmpfs (not root?)"
  mounted+=("$1")
}

case "$case" in
  setup)
    rm -rf "$base"; mkdef "$base/straight/faults"
    camp "$base/straight/faults" "$base/work/straight" 2 > "$base/straight.log" 2>&1 \
      || fail "straight campaign: $(tail -3 "$base/straight.log")"
    [ "$(grep -vc '^#' "$base/straight/faults/runs.tsv")" -eq 2 ] || fail "straight campaign: not 2 rows"
    ls "$base/work/straight/$sh".restart "$base/work/straight/$sh".resume 2>/dev/null && fail "restart files left after the row"
    echo "ok: straight campaign of 2 runs; its restart files removed once the rows were in" ;;
  kill)
    d=$(mktemp -d "$base/kill.XXXXXX"); mkdef "$d/faults"; w=$base/work/$(basename "$d")
    kill_at_restart "$d/faults" "$w" "$d/killed.log"
    killed_at=$(grep -vc '^#' "$w/$sh.series")
    total=$(grep -vc '^#' "$base/work/straight/$sh.series")
    [ "$killed_at" -lt "$total" ] || fail "$sh had all its $total samples when it was killed (the kill came too late)"
    echo "ok: killed with SIGKILL at sample $killed_at of $total of $sh"
    camp "$d/faults" "$w" 1 > "$d/resumed.log" 2>&1 || fail "resumed campaign: $(tail -3 "$d/resumed.log")"
    at=$(sed -n "s/^campaign: $sh resumed from its restart file at step \([0-9]*\)$/\1/p" "$d/resumed.log")
    [ -n "$at" ] && [ "$at" -gt 0 ] || fail "$sh did not resume from a restart file: $(cat "$d/resumed.log")"
    grep -q "^shear: resuming $sh at step $at of" "$w/log.$sh" || fail "lmp log does not say it resumed at step $at"
    grep -qP "^$sh\t.*resumed@$at\$" "$d/faults/runs.tsv" || fail "the row of $sh does not say resumed@$at"
    grep -q "^fix restart/exact: continuing at step $at with the forces, torques and" "$w/log.$sh" \
      || fail "fix restart/exact did not take up the state of the restart file"
    cmp -s "$w/$sh.series" "$base/work/straight/$sh.series" || fail "the series of the resumed run differs from the straight run's"
    cmp -s "$w/$sh.params" "$base/work/straight/$sh.params" || fail ".params of the resumed run differs"
    data_equal "$base/straight/faults/runs.tsv" "$d/faults/runs.tsv" "$sh" || fail "the row of the resumed run differs from the straight one"
    echo "ok: $sh resumed at step $at (killed at sample $killed_at): its series ($(grep -vc '^#' "$w/$sh.series") samples), .params and row (but the code column, resumed@$at) are the straight run's byte for byte"
    rows_equal "$base/straight/faults/runs.tsv" "$d/faults/runs.tsv" "$ch" || fail "row of $ch differs from the straight one"
    echo "ok: the row of $ch (run after the resume, from the start) is the straight one's" ;;
  clone)
    d=$(mktemp -d "$base/clone.XXXXXX"); mkdef "$d/a/faults"; w=$base/work/$(basename "$d")
    kill_at_restart "$d/a/faults" "$w" "$d/killed.log"
    out=$("$top/study/scripts/campaign" checkpoint "$d/a/faults/campaign.def" --build "$build" --work "$w" 2>&1) \
      || fail "checkpoint: $out"
    [ -f "$d/a/faults/resume/$sh.tar.xz" ] || fail "no checkpoint $d/a/faults/resume/$sh.tar.xz: $out"
    echo "ok: killed; checkpoint of $sh: $(du -k "$d/a/faults/resume/$sh.tar.xz" | cut -f1) kB ($out)"
    # the other machine: the campaign folder only (what git has), new work and packing folders
    mkdir -p "$d/b"; cp -r "$d/a/faults" "$d/b/faults"
    camp "$d/b/faults" "$d/b/work/faults" 1 > "$d/resumed.log" 2>&1 || fail "campaign on the clone: $(tail -3 "$d/resumed.log")"
    grep -q "^campaign: $sh continues from the checkpoint $d/b/faults/resume/$sh.tar.xz" "$d/resumed.log" \
      || fail "$sh did not start from the checkpoint: $(head -5 "$d/resumed.log")"
    at=$(sed -n "s/^campaign: $sh resumed from its restart file at step \([0-9]*\)$/\1/p" "$d/resumed.log")
    [ -n "$at" ] && [ "$at" -gt 0 ] || fail "$sh did not resume from a restart file: $(cat "$d/resumed.log")"
    cmp -s "$d/b/work/faults/$sh.series" "$base/work/straight/$sh.series" || fail "the series of the run continued on the clone differs from the straight run's"
    data_equal "$base/straight/faults/runs.tsv" "$d/b/faults/runs.tsv" "$sh" || fail "the row of the run continued on the clone differs from the straight one"
    grep -qP "^$sh\t.*resumed@$at\$" "$d/b/faults/runs.tsv" || fail "the row of $sh does not say resumed@$at"
    rows_equal "$base/straight/faults/runs.tsv" "$d/b/faults/runs.tsv" "$ch" || fail "row of $ch differs from the straight one"
    [ -e "$d/b/faults/resume/$sh.tar.xz" ] && fail "the checkpoint was left after the row was in"
    echo "ok: $sh continued on the clone from its checkpoint at step $at: series and row (but the code column, resumed@$at) the straight run's byte for byte; checkpoint removed" ;;
  readonly)
    d=$base/ro; rm -rf "$d"; mkdir -p "$d"
    mnt "$d/mnt" 1m; mkdef "$d/mnt/faults"; mount -o remount,ro "$d/mnt" || skip "cannot remount read-only"
    out=$("$top/study/scripts/campaign" run "$d/mnt/faults/campaign.def" --build "$build" --work "$d/mnt/work" 2>&1); rc=$?
    [ $rc -eq 2 ] && grep -q "campaign: ERROR: work folder $d/mnt/work cannot be made" <<< "$out" \
      || fail "read-only work folder: status $rc, '$out'"
    echo "ok: read-only work folder: status 2, '$out'"
    # the campaign folder read-only, with the straight campaign's table of one row in it
    umount "$d/mnt"; mounted=(); mnt "$d/mnt" 1m; mkdef "$d/mnt/faults"
    grep -v "^$ch" "$base/straight/faults/runs.tsv" > "$d/mnt/faults/runs.tsv"
    cp "$d/mnt/faults/runs.tsv" "$d/runs.before"
    mount -o remount,ro "$d/mnt" || skip "cannot remount read-only"
    out=$("$top/study/scripts/campaign" run "$d/mnt/faults/campaign.def" --build "$build" --work "$d/work" 2>&1); rc=$?
    [ $rc -eq 2 ] && grep -q "campaign: ERROR: campaign folder (runs.tsv) $d/mnt/faults is not writable (read-only" <<< "$out" \
      || fail "read-only campaign folder: status $rc, '$out'"
    ls "$d/work/log."* 2>/dev/null && fail "a run started although its row could not be written"
    cmp -s "$d/runs.before" "$d/mnt/faults/runs.tsv" || fail "runs.tsv changed"
    echo "ok: read-only campaign folder: status 2, '$out'; nothing run, runs.tsv as it was" ;;
  fulltable)
    d=$base/fulltable; rm -rf "$d"; mkdir -p "$d"
    mnt "$d/mnt" 64k; mkdef "$d/mnt/faults"
    grep -v "^$ch" "$base/straight/faults/runs.tsv" > "$d/mnt/faults/runs.tsv"
    cp "$d/mnt/faults/runs.tsv" "$d/runs.before"
    # the runner's start-up probe must pass: fill the disk once the run is going
    fill_when "$d/work/log.$ch" "$d/mnt/filler"
    mkdir -p "$d/work"; ln -sfn "$base/work/packings" "$d/packings"
    out=$("$top/study/scripts/campaign" run "$d/mnt/faults/campaign.def" --build "$build" --work "$d/work" 2>&1); rc=$?
    wait $filler
    d_re=$(sed 's/[]\\[*^$()+?{}|.]/\\&/g' <<< "$d")    # the folder as a literal in the ERE (build-matrix/20260704+dfsg-2)
    [ $rc -ne 0 ] && grep -Eq "campaign: ERROR: cannot add the (quake )?row of $ch to $d_re/mnt/faults/(runs|quakes)\.tsv \(file system full" <<< "$out" \
      || fail "full campaign folder: status $rc, '$out'"
    cmp -s "$d/runs.before" "$d/mnt/faults/runs.tsv" || fail "runs.tsv changed on the full disk"
    echo "ok: full campaign folder: status $rc, '$(grep ERROR <<< "$out" | head -1)'; runs.tsv as it was, byte for byte"
    rm -f "$d/mnt/filler"
    out=$("$top/study/scripts/campaign" run "$d/mnt/faults/campaign.def" --build "$build" --work "$d/work" 2>&1) \
      || fail "with space again: $out"
    grep -q "$ch had ended before it was stopped: adding its row" <<< "$out" || fail "the run ran again: $out"
    rows_equal "$base/straight/faults/runs.tsv" "$d/mnt/faults/runs.tsv" "$ch" || fail "the added row differs from the straight one"
    rows_equal "$base/straight/faults/runs.tsv" "$d/mnt/faults/runs.tsv" "$sh" || fail "the row that was there changed"
    grep -qP "^$ch\t" "$d/mnt/faults/quakes.tsv" || fail "no quake row of $ch"
    echo "ok: with space again the row was added without running again, equal to the straight one" ;;
  fullwork)
    d=$base/fullwork; rm -rf "$d"; mkdir -p "$d"; mkdef "$d/faults"
    grep -v "^$ch" "$base/straight/faults/runs.tsv" > "$d/faults/runs.tsv"
    cp "$d/faults/runs.tsv" "$d/runs.before"
    # room for the packing and the run's copy of the plugin (11 MB in the sanitizer build)
    mnt "$d/mnt" $(( 8 + $(du -m "$build/granularstribeckplugin.so" | cut -f1) ))m
    mkdir -p "$d/mnt/packings"; cp "$base/work/packings/"quick_phi0.62_seed1.{restart,data,vars} "$d/mnt/packings/"
    # fill the disk once the run has written its first restart file
    fill_when "$d/mnt/work/$ch.restart" "$d/mnt/filler"
    out=$("$top/study/scripts/campaign" run "$d/faults/campaign.def" --build "$build" --work "$d/mnt/work" 2>&1); rc=$?
    wait $filler
    [ $rc -ne 0 ] && grep -q "campaign: ERROR: run $ch failed: the file system of $d/mnt/work is full or not writable (file system full" <<< "$out" \
      || fail "full work folder: status $rc, '$out'"
    cmp -s "$d/runs.before" "$d/faults/runs.tsv" || fail "runs.tsv changed"
    echo "ok: full work folder: status $rc, '$(grep ERROR <<< "$out")'; runs.tsv as it was"
    rm -f "$d/mnt/filler"
    out=$("$top/study/scripts/campaign" run "$d/faults/campaign.def" --build "$build" --work "$d/mnt/work" 2>&1) \
      || fail "with space again: $out"
    if grep -q "$ch resumed from its restart file" <<< "$out"; then
      data_equal "$base/straight/faults/runs.tsv" "$d/faults/runs.tsv" "$ch" || fail "the resumed row differs from the straight one"
      cmp -s "$d/mnt/work/$ch.series" "$base/work/straight/$ch.series" || fail "the resumed series differs"
      echo "ok: with space again $ch resumed from its restart file $(grep -o 'at step [0-9]*' <<< "$out"): series and row (but the code column) the straight run's"
    else
      rows_equal "$base/straight/faults/runs.tsv" "$d/faults/runs.tsv" "$ch" || fail "the row differs from the straight one"
      echo "ok: with space again $ch ran from the start (no restart file had been written): row equal to the straight one"
    fi ;;
  *) fail "case $case: setup, kill, readonly, fulltable or fullwork" ;;
esac
