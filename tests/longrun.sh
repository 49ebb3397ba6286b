#!/bin/bash
# longrun.sh BUILD_DIR [STEPS [WORK_DIR]]      (make longrun: STEPS 1000000; doc/reliability.md)
# A quick-scene SH shear run (examples/shear/in.shear, phi 0.63, U 1 cm/s, Vc 0.06, -sf opt)
# of about STEPS steps (default 1e6), sampled every 2 s (0.5 s below 5e5 steps) from outside:
# CPU time of the lmp process, steps done (rows of the .series), resident memory.  It must
# end with:
#   - the atom count of the start, and no nan/inf in the .series;
#   - memory bounded: the per-rank memory LAMMPS reports at the end (it counts the pages of
#     the contact histories, fix NEIGH_HISTORY) equal to the one at the start of the run,
#     and the resident memory of the last tenth within 5 % (and 4 MB) of the first tenth's;
#   - the CPU time per step of the last tenth of the run within 15 % of the first tenth's
#     (or within 4 combined standard errors, where the samples are noisier than that).
set -u
build=$(cd "$1" && pwd)
steps=${2:-1000000}
work=${3:-$build/longrun}
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
fail() { echo "FAIL: $*"; exit 1; }
lmp=$("$top/scripts/lmp-path" "$build") || fail "no lmp for $build (make build)"
plugin=$build/granularstribeckplugin.so
PYTHON=${PYTHON:-/usr/bin/python3}
[ -f "$plugin" ] || fail "no plugin in $build (make build)"
mkdir -p "$work" && cd "$work" || fail "cannot use $work"
pack=quick_phi0.63_seed1
if [ ! -f $pack.vars ]; then
  nice -n 19 "$lmp" -nocite -screen none -log prepare.log -in "$top/examples/prepare/in.prepare" \
    -var scene quick -var phi 0.63 -var seed 1 -var plugin "$plugin" -var out $pack \
    || fail "packing: $(grep -m1 ERROR prepare.log)"
fi
sh=(-nocite -screen none -sf opt -in "$here/longrun/in.longrun" -var shear "$top/examples/shear/in.shear"
    -var plugin "$plugin" -var scene quick -var phi 0.63 -var model sh -var vc 0.06 -var U 1)
# a short run gives the timestep, Z0 and the steps per sample (nevery) of this packing
nice -n 19 "$lmp" "${sh[@]}" -log dry.log -var out dry -var strain_transient 0 -var strain_sample 0.002 \
  || fail "dry run: $(grep -m1 ERROR dry.log)"
nevery=$(sed -n 's/^shear: .* a sample every \([0-9]*\) steps.*/\1/p' dry.log)
[ -n "$nevery" ] || fail "no 'a sample every' line in dry.log"
nsamples=$(( (steps + nevery / 2) / nevery ))
ntr=500   # transient 0.5 strain = 500 samples of dstrain 1e-3 (a fifth of a short run)
(( nsamples < 2500 )) && ntr=$((nsamples / 5))
(( ntr >= 10 )) || fail "STEPS $steps too few: $nsamples samples of $nevery steps"
strain_sample=$(awk -v n=$((nsamples - ntr)) 'BEGIN{printf "%.3f", n*1e-3}')
strain_transient=$(awk -v n=$ntr 'BEGIN{printf "%.3f", n*1e-3}')
echo "longrun: $((nsamples * nevery)) steps ($nevery per sample, strain $strain_transient + $strain_sample) in $work"
rm -f long.series samples.txt
start=$(date +%s)
nice -n 19 "$lmp" "${sh[@]}" -log long.log -var out long -var strain_transient "$strain_transient" \
  -var strain_sample "$strain_sample" &
pid=$!
tck=$(getconf CLK_TCK)
every=2; [ "$steps" -lt 500000 ] && every=0.5
while kill -0 $pid 2>/dev/null; do
  if [ -r /proc/$pid/stat ]; then
    cpu=$(awk -v t="$tck" '{printf "%.2f", ($14+$15)/t}' /proc/$pid/stat 2>/dev/null)
    rss=$(awk '/^VmRSS/ {print $2}' /proc/$pid/status 2>/dev/null)
    rows=$(grep -vc '^#' long.series 2>/dev/null)
    [ -n "$cpu" ] && [ -n "$rss" ] && echo "$(( $(date +%s) - start )) $cpu ${rows:-0} $rss" >> samples.txt
  fi
  sleep "$every"
done
wait $pid; rc=$?
wall=$(( $(date +%s) - start ))
[ $rc -eq 0 ] || fail "lmp exit status $rc: $(grep -m1 ERROR long.log)"
"$PYTHON" - "$nevery" "$nsamples" "$wall" <<'PY'
import re, sys
import numpy as np
nevery, nsamples, wall = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
log = open("long.log").read()
bad = []
def check(ok, msg):
    print(("ok: " if ok else "FAIL: ") + msg)
    if not ok: bad.append(msg)
# atoms: the packing's count, and the count after the run
n0 = int(re.search(r"^\s*(\d+) atoms$", log, re.M).group(1)) if re.search(r"^\s*(\d+) atoms$", log, re.M) else None
n1 = int(re.search(r"^longrun: atoms (\d+) after step (\d+)", log, re.M).group(1))
laststep = int(re.search(r"^longrun: atoms (\d+) after step (\d+)", log, re.M).group(2))
loops = re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms", log, re.M)
counts = {int(a) for _, a in loops}
check(len(counts) == 1 and n1 in counts, f"atom count {n1} at the end = {sorted(counts)} of every run of the deck")
check(laststep == nsamples * nevery, f"{laststep} steps run, want {nsamples * nevery}")
s = np.loadtxt("long.series", comments="#")
check(np.isfinite(s).all(), f"{s.shape[0]} samples x {s.shape[1]} columns of the series, all finite")
check(s.shape[0] == nsamples + 1, f"{s.shape[0]} samples, want {nsamples + 1}")
mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = ([\d.]+)", log)
check(len(mem) >= 2 and mem[-1] == mem[-2], f"memory per rank LAMMPS reports: {mem[-2]} MB at the start of the long run, {mem[-1]} MB after it")
t = np.loadtxt("samples.txt")           # wall s, cpu s, rows, rss kB
t = t[t[:, 2] > 1]
steps = (t[:, 2] - 1) * nevery
tot = nsamples * nevery
first = (steps >= 0.0 * tot) & (steps <= 0.1 * tot)
last = steps >= 0.9 * tot
def cost(m):
    st, cp = steps[m], t[m, 1]
    if len(st) < 3: return np.nan, np.nan
    per = np.diff(cp) / np.maximum(np.diff(st), 1)
    per = per[np.diff(st) > 0]
    c = (cp[-1] - cp[0]) / (st[-1] - st[0])
    return c, per.std(ddof=1) / np.sqrt(len(per)) if len(per) > 1 else np.nan
c1, e1 = cost(first); c2, e2 = cost(last)
print(f"longrun: CPU time per step: first tenth {c1*1e6:.2f} +- {e1*1e6:.2f} us, last tenth {c2*1e6:.2f} +- {e2*1e6:.2f} us "
      f"(ratio {c2/c1:.3f}); whole run {t[-1,1]:.0f} s CPU, {wall} s wall")
# within noise: 15 %, or 4 combined standard errors of the per-sample costs where those are
# larger (other processes on the cores change the cost per step through the caches)
if not (np.isfinite(c1) and np.isfinite(c2)) and tot < 500000:
    # a short run (make test's 1e5 steps) on busy cores can leave fewer than 3 CPU samples
    # in a tenth (the series is written in bursts): its cost is the 1e6-step run's check
    print(f"skip: per-step cost: fewer than 3 samples in a tenth of a {tot}-step run "
          "(make longrun measures it)")
else:
    lim = max(0.15, 4 * np.hypot(e1 / c1, e2 / c2))
    check(abs(c2 / c1 - 1) < lim, f"per-step cost flat: last/first tenth {c2/c1:.3f} (limit 1 +- {lim:.3f})")
r1, r2 = np.median(t[first, 3]), np.median(t[last, 3])
check(r2 - r1 < max(0.05 * r1, 4096), f"resident memory {r1/1024:.1f} MB in the first tenth, {r2/1024:.1f} MB in the last (max {t[:,3].max()/1024:.1f} MB)")
Z = s[:, 3]
print(f"longrun: Z {Z[:len(Z)//10].mean():.3f} in the first tenth, {Z[-len(Z)//10:].mean():.3f} in the last; "
      + re.search(r"^summary: .*", log, re.M).group(0)[:160])
sys.exit(1 if bad else 0)
PY
