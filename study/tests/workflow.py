#!/usr/bin/python3
"""workflow.py BUILD_DIR CASE [ARGS]: the study's Snakemake workflow (study/Snakefile), on a
build of the package. Scratch in $GS_WF_BASE (default BUILD_DIR/tests/workflow). Exit 0
(passed), 1 (FAIL: why) or 77 (SKIP: why). Cases:

  error REGEX YAML  `snakemake -n` and `snakemake --cores 1` on the malformed campaign YAML
                    both fail with a "campaign: ERROR" matching REGEX, start no job and make
                    no work folder; `python3 -m stribeck_study check` says the same, status 2
  tiny    the tiny campaign (campaign/tiny.yaml) through `snakemake --cores 2`: the dry
          run's cost is the formula's (study/campaigns.md), 4 summary and 4 quake rows with
          the work folder's code commit, a second dry run has nothing to do (the fixture of
          resume, twice and slurm)
  resume  the tiny campaign killed with SIGKILL (snakemake and every lmp) once its first run
          has its row, then (after `snakemake --unlock`) the same command: the finished runs
          do not run again, the 4 rows and 4 quake rows are those of `tiny`
  twice   two tiny campaigns run side by side by two Snakemake processes in one folder,
          sharing the packings the first made before: the second is not refused for a
          lock, neither makes a packing again, each runs all its runs, both give `tiny`'s rows
  order   the tiny campaign with an order file (key order:): with --cores 1 and --cores 2
          every selection of jobs by Snakemake's scheduler starts the next runs of the order,
          and with --cores 1 the rows are appended in that order
  faults  (setup) a campaign of two runs long enough to be killed between restart files,
          straight through (kept for the cases below)
  kill    that campaign killed with SIGKILL once the SH run wrote a restart file: after
          `snakemake --unlock` the same command finishes it, SH from its restart file (lmp
          and fix restart/exact say at which step; code column resumed@STEP; the other
          columns, its series and .params byte for byte the straight run's), CH's row equal;
          and, its checkpoint kept (target save_checkpoints), the campaign folder alone run
          elsewhere with new work and packing folders continues SH from the checkpoint
  readonly  the work folder, then the campaign folder, on a read-only file system: a clear
          ERROR naming it before any job, nothing run, runs.tsv as it was
  fulltable the campaign folder on a full file system (tmpfs): the run runs, its rows cannot
          be added: a clear ERROR, runs.tsv as it was; with space again the row is added
          without running again, equal to the straight one
  fullwork  the work folder fills up during the run: a clear ERROR naming the full file
          system, runs.tsv as it was; with space again the run ends and its row is added
  clone   a fresh `git clone`: `snakemake -n` has nothing to do for every complete
          campaign, for phic claims figures report and for a plain `snakemake -n`; one
          whose table lacks runs lists exactly those
  slurm   the tiny campaign with the Slurm profile (study/profiles/slurm) on a single-node
          Slurm (slurm/slurm.conf.in): every run a batch job, the rows equal to `tiny`'s
The mount cases need root (mount -t tmpfs); without it they are skipped.
"""

import glob
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.dirname(HERE)
TOP = os.path.dirname(STUDY)
PY = "/usr/bin/python3"
SH, CH = "sh_U100_phi0.62_seed1", "ch_U100_phi0.62_seed1"   # the runs of the faults campaign
FAULTS_YAML = """# study/tests/workflow.py faults: two runs long enough to be killed between restart files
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
"""
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
NOASAN = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}   # (pgrep hangs under ASan)
MOUNTED = []


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def skip(msg):
    print(f"SKIP: {msg}")
    sys.exit(77)


def ok(msg):
    print(f"ok: {msg}")


def read(path):
    return open(path).read() if os.path.isfile(path) else ""


def rows(path):
    return sum(1 for ln in read(path).splitlines() if not ln.startswith("#"))


def row(table, run):
    return next((ln for ln in read(table).splitlines() if ln.startswith(run + "\t")), None)


def row_files(c):
    return len(glob.glob(f"{c}/rows/*.tsv"))


def data(table, run):   # a row but its code column
    r = row(table, run)
    return r and r.rsplit("\t", 1)[0]


def mkdirs(*ds):
    for d in ds:
        os.makedirs(d, exist_ok=True)


def tiny(d):
    mkdirs(d)
    shutil.copy(os.path.join(HERE, "campaign", "tiny.yaml"), os.path.join(d, "campaign.yaml"))
    return d


def faults_campaign(d):
    mkdirs(d)
    open(os.path.join(d, "campaign.yaml"), "w").write(FAULTS_YAML)
    return d


def smk_cmd(d, w, *a):
    return ["snakemake", "--directory", os.environ.get("SMKDIR", d), "-s", os.path.join(STUDY, "Snakefile"),
            "--config", f"campaign={d}", f"build={BUILD}", f"work={w}", *a]


def smk(d, w, *a):
    """(status, output) of snakemake in study/ on the campaign folder d, work folder w."""
    p = subprocess.run(smk_cmd(d, w, *a), cwd=STUDY, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p.returncode, p.stdout


def smk_bg(d, w, log, *a):
    return subprocess.Popen(smk_cmd(d, w, *a), cwd=STUDY, stdout=open(log, "w"), stderr=subprocess.STDOUT,
                            start_new_session=True)


def kill_all(p, w):
    """SIGKILL snakemake and its lmp (its session); none of them may survive."""
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    p.wait()
    time.sleep(0.5)
    if subprocess.run(["pgrep", "-f", w], env=NOASAN, capture_output=True).returncode == 0:
        fail("processes of the killed campaign survived")


def study(*a):
    p = subprocess.run([PY, "-m", "stribeck_study", *a], cwd=STUDY, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def wait_for(cond, seconds, step=0.05):
    t = time.time()
    while time.time() - t < seconds:
        if cond():
            return True
        time.sleep(step)
    return cond()


def mnt(d, size, ro=False):
    mkdirs(d)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}" + (",ro" if ro else ""), "tmpfs", d],
                      capture_output=True).returncode:
        skip("cannot mount a tmpfs (not root?)")
    MOUNTED.append(d)


def remount_ro(d):
    if subprocess.run(["mount", "-o", "remount,ro", d], capture_output=True).returncode:
        skip("cannot remount read-only")


def fill_when(path, filler, seconds=60):
    """In the background: fill filler's file system with zeros once path exists."""
    if os.fork() == 0:
        wait_for(lambda: os.path.exists(path), seconds)
        try:
            with open(filler, "wb") as f:
                while True:
                    f.write(b"\0" * 1024)
                    f.flush()
        except OSError:
            pass
        os._exit(0)


def straight():
    return os.path.join(BASE, "faults", "straight", "faults", "runs.tsv")


def need_faults():
    if rows(straight()) != 2:
        fail("no straight campaign (case faults)")


def kill_at_restart(d, w, log):
    """Run the faults campaign (--cores 1) and SIGKILL it once SH's first restart file is
    there; no row may be written by then."""
    p = smk_bg(d, w, log, "--cores", "1")
    if not wait_for(lambda: os.path.isfile(f"{w}/{SH}.restart"), 120, 0.02):
        kill_all(p, w)
        fail(f"no restart file of {SH} after 120 s: {read(log)[-300:]}")
    kill_all(p, w)
    if row_files(d) or rows(f"{d}/runs.tsv"):
        fail("the kill came after a row was written")
    if smk(d, w, "--unlock")[0]:
        fail("snakemake --unlock failed")


def case_error(regex, yml):
    mkdirs(BASE)
    d = tempfile.mkdtemp(prefix="error.", dir=BASE)
    shutil.copy(yml, os.path.join(d, "campaign.yaml"))
    for a in (["-n"], ["--cores", "1"]):
        rc, out = smk(d, f"{d}/work", *a)
        if rc == 0:
            fail(f"snakemake {' '.join(a)} accepted it: {out}")
        if not re.search(f"campaign: ERROR: .*{regex}", out):
            fail(f"snakemake {' '.join(a)}: no ERROR matching '{regex}' in: {out}")
        if re.search(r"^(local)?rule ", out, re.M):
            fail(f"snakemake {' '.join(a)} started a job: {out}")
    if os.path.exists(f"{d}/work"):
        fail("a work folder was made")
    rc, out = study("check", d)
    if rc != 2 or not re.search(f"campaign: ERROR: .*{regex}", out):
        fail(f"stribeck_study check: status {rc}: {out}")
    shutil.rmtree(d)
    ok("refused: " + next(ln for ln in out.splitlines() if "ERROR" in ln))


def case_tiny():
    d = os.path.join(BASE, "tiny")
    shutil.rmtree(d, ignore_errors=True)
    c, w = tiny(f"{d}/tiny"), f"{d}/work/tiny"
    # the cost, as study/campaigns.md gives it: steps = strain Z0/phi / (U dt), Z0 = 10.786
    # cm/phi, 550 atoms (quick), 0.2 us per atom-step, dt 3.6e-5 s
    h = sum(2 * 0.07 * (10.786 / phi) / (100 * 3.6e-5) * 550 * 0.2e-6 / 3600 for phi in (0.58, 0.62))
    want = f"{h:.3g} core-hours at dt = 3.6e-05 s, 0.2 us per atom-step"
    rc, dry = smk(c, w, "-n")
    if rc or f"campaign tiny: 4 runs, 4 pending, {want}" not in dry:
        fail(f"dry run's cost is not {want}: {dry}")
    if not re.search(r"^run +4 ", dry, re.M):
        fail(f"dry run does not list 4 runs: {dry}")
    ok(f"dry run: 4 runs pending, {want}")
    t0 = time.time()
    rc, out = smk(c, w, "--cores", "2")
    if rc:
        fail(f"snakemake: {out[-600:]}")
    for t in ("runs", "quakes"):
        if rows(f"{c}/{t}.tsv") != 4:
            fail(f"{t}.tsv: {rows(f'{c}/{t}.tsv')} rows, want 4")
    code = read(f"{w}/code/commit").strip()
    if sum(1 for ln in read(f"{c}/runs.tsv").splitlines()[1:] if ln.rsplit("\t", 1)[1] == code) != 4:
        fail(f"the code column is not the work folder's commit {code}")
    for n in (ln.split()[0] for ln in study("list", c)[1].splitlines()):
        if not (row(f"{c}/runs.tsv", n) and row(f"{c}/quakes.tsv", n)):
            fail(f"no rows of {n}")
    ok(f"snakemake --cores 2: the 4 runs' summary and quake rows in {time.time() - t0:.0f} s, code column {code}")
    if "Nothing to be done" not in smk(c, w, "-n")[1]:
        fail("a second dry run has something to do")
    ok("then snakemake -n: nothing to be done")


def ref_tiny():
    ref = os.path.join(BASE, "tiny", "tiny")
    if rows(f"{ref}/runs.tsv") != 4:
        fail(f"no table of the tiny case ({ref})")
    return ref


def same_rows(a, b):
    return sorted(read(a).splitlines()) == sorted(read(b).splitlines())


def case_resume():
    ref = ref_tiny()
    d = os.path.join(BASE, "resume")
    shutil.rmtree(d, ignore_errors=True)
    c, w = tiny(f"{d}/tiny"), f"{d}/work/tiny"
    p = smk_bg(c, w, f"{d}/killed.log", "--cores", "2")
    wait_for(lambda: row_files(c) >= 1, 300, 0.2)
    kill_all(p, w)
    before = row_files(c)
    if not 1 <= before < 4:
        fail(f"the kill came at {before} finished runs of 4: not mid-campaign")
    ok(f"snakemake and its lmp killed (SIGKILL) after {before} of 4 runs")
    if smk(c, w, "--unlock")[0]:
        fail("snakemake --unlock failed")
    rc, out = smk(c, w, "--cores", "2")
    if rc:
        fail(f"resumed campaign: {out[-600:]}")
    if f"campaign tiny: 4 runs, {4 - before} pending" not in out:
        fail(f"not {4 - before} pending: {out[:300]}")
    ran = len(re.findall(r"^finished: ", out, re.M))
    if ran != 4 - before:
        fail(f"the resumed campaign ran {ran} runs, want {4 - before}")
    for t in ("runs", "quakes"):
        if not same_rows(f"{ref}/{t}.tsv", f"{c}/{t}.tsv"):
            fail(f"{t}.tsv after kill and resume differs from the tiny case's")
    ok(f"resumed: {ran} runs, the {before} finished not again; the 4 rows of runs.tsv and quakes.tsv "
       "those of the uninterrupted campaign")


def case_twice():
    # two Snakemake processes in one folder (its .snakemake), work folders side by side
    # sharing the packings, which a makes; b's code snapshot is there before (so that only
    # the packings could bring b's runs into its DAG)
    ref = ref_tiny()
    d = os.path.join(BASE, "twice")
    shutil.rmtree(d, ignore_errors=True)
    mkdirs(f"{d}/smk")
    os.environ["SMKDIR"] = f"{d}/smk"
    a, b = tiny(f"{d}/a/tiny"), tiny(f"{d}/b/tiny")
    rc, out = smk(b, f"{d}/work/b", "--cores", "1", f"{d}/work/b/code/commit")
    if rc:
        fail(f"b's code: {out[-300:]}")
    # the packings first, by a (a Snakemake whose DAG has a job locks its outputs until it
    # ends, so a campaign making packings and one reading them cannot run side by side)
    rc, out = smk(a, f"{d}/work/a", "--cores", "1", *(f"{d}/work/packings/quick_phi{x}_seed1.vars" for x in ("0.58", "0.62")))
    if rc:
        fail(f"a's packings: {out[-300:]}")
    p = smk_bg(a, f"{d}/work/a", f"{d}/a.log", "--cores", "1")
    if not wait_for(lambda: glob.glob(f"{d}/work/a/log.*"), 120, 0.2):
        p.kill()
        fail(f"campaign a started no run: {read(f'{d}/a.log')[-300:]}")
    rc, bout = smk(b, f"{d}/work/b", "--cores", "1")
    running = ", a still running" if p.poll() is None else ""
    if rc:
        p.wait()
        fail(f"the second Snakemake in the folder: {bout[-600:]}")
    if p.wait():
        fail(f"the first Snakemake: {read(f'{d}/a.log')[-600:]}")
    if re.search(r"^rule packing", read(f"{d}/a.log") + bout, re.M):
        fail("a packing made again")
    if len(re.findall(r"^finished: ", bout, re.M)) != 4:
        fail(f"b ran {len(re.findall(r'^finished: ', bout, re.M))} runs, want 4")
    for c in (a, b):
        if not same_rows(f"{ref}/runs.tsv", f"{c}/runs.tsv"):
            fail(f"campaign {c}: rows differ from the tiny case's")
    ok(f"two Snakemake in one folder side by side (b started while a ran{running}): b ran its 4 runs on a's "
       "packings, none made again; each the tiny case's 4 rows")


def case_order():
    d = os.path.join(BASE, "order")
    shutil.rmtree(d, ignore_errors=True)
    # named: the last run of the definition, then the second; the others in definition order
    want = [SH, CH, "ch_U100_phi0.58_seed1", "sh_U100_phi0.58_seed1"]
    for cores in (1, 2):
        c = tiny(f"{d}/c{cores}/tiny")
        open(f"{c}/campaign.yaml", "a").write("order: order\n")
        open(f"{c}/order", "w").write(f"# the order of the test\n{SH}\n\n{CH}   # second\n")
        got = [ln.split()[0] for ln in study("list", c)[1].splitlines()]
        if got != want:
            fail(f"stribeck_study list: {got}, want {want}")
        rc, out = smk(c, f"{d}/work/c{cores}", "--cores", str(cores))
        if rc or rows(f"{c}/runs.tsv") != 4:
            fail(f"--cores {cores}: {rows(f'{c}/runs.tsv')} rows, want 4: {out[-600:]}")
        for n in want:
            if not re.search(f"^finished: {n}$", out, re.M):
                fail(f"--cores {cores}: {n} did not run (its job ran another?)")
        # the runs each selection of jobs started ("Select jobs to execute..." then "rule X:")
        rounds = [re.findall(r"^rule run_(\S+):", r, re.M) for r in out.split("Select jobs to execute")]
        rounds = [r for r in rounds if r]
        if not rounds:
            fail(f"--cores {cores}: no run started in the log")
        left = list(want)
        for k, r in enumerate(rounds, 1):
            if len(r) > cores:
                fail(f"--cores {cores}: {len(r)} runs started at once: {r}")
            if sorted(r) != sorted(left[:len(r)]):
                fail(f"--cores {cores}: selection {k} started {r}, the order's next are {left[:len(r)]} (all: {rounds})")
            left = left[len(r):]
        if left:
            fail(f"--cores {cores}: runs never started: {left}")
        ok(f"--cores {cores}: the runs started in the order's selections: {rounds}")
    got = [ln.split("\t")[0] for ln in read(f"{d}/c1/tiny/runs.tsv").splitlines()[1:]]
    if got != want:
        fail(f"--cores 1: rows appended as {got}, want {want}")
    ok(f"--cores 1: runs.tsv's rows in the order: {' '.join(want)}")


def case_faults():
    f = os.path.join(BASE, "faults")
    shutil.rmtree(f, ignore_errors=True)
    c = faults_campaign(f"{f}/straight/faults")
    rc, out = smk(c, f"{f}/work/straight", "--cores", "2")
    if rc or rows(f"{c}/runs.tsv") != 2:
        fail(f"straight campaign: {out[-600:]}")
    if glob.glob(f"{f}/work/straight/{SH}.restart") + glob.glob(f"{f}/work/straight/{SH}.resume"):
        fail("restart files left after the row")
    ok("straight campaign of 2 runs; its restart files removed once the rows were in")


def case_kill():
    need_faults()
    f = os.path.join(BASE, "faults")
    d = os.path.join(BASE, "kill")
    shutil.rmtree(d, ignore_errors=True)
    c, w = faults_campaign(f"{d}/killed/faults"), f"{d}/work/killed"
    kill_at_restart(c, w, f"{d}/killed.log")
    at_kill, total = rows(f"{w}/{SH}.series"), rows(f"{f}/work/straight/{SH}.series")
    if at_kill >= total:
        fail(f"{SH} had all its {total} samples when killed")
    ok(f"snakemake and lmp killed (SIGKILL) with no row, {SH} at sample {at_kill} of {total}; snakemake --unlock")
    # the target save_checkpoints keeps SH's latest restart in the campaign folder (what a
    # session commits); that folder alone, elsewhere, with new work and packing folders (a
    # fresh clone on another machine), continues SH from it
    rc, out = smk(c, w, "--cores", "1", "save_checkpoints")
    if rc or not os.path.isfile(f"{c}/resume/{SH}.tar.xz"):
        fail(f"no checkpoint resume/{SH}.tar.xz: {out[-300:]}")
    o = f"{d}/other/faults"
    shutil.copytree(c, o)
    shutil.rmtree(f"{o}/.snakemake", ignore_errors=True)
    rc, out = smk(o, f"{d}/other/work/faults", "--cores", "1")
    if rc:
        fail(f"campaign from the checkpoint: {out[-600:]}")
    if not re.search(f"^campaign: {SH} continues from the checkpoint {o}/resume/{SH}.tar.xz", out, re.M):
        fail("the copy did not start from the checkpoint")
    r = row(f"{o}/runs.tsv", SH)
    if not re.search(r"resumed@[0-9]+$", r or ""):
        fail(f"from the checkpoint: code column without resumed@: {r}")
    if data(straight(), SH) != data(f"{o}/runs.tsv", SH):
        fail(f"from the checkpoint: {SH}'s row differs")
    if read(f"{f}/work/straight/{SH}.series") != read(f"{d}/other/work/faults/{SH}.series"):
        fail("from the checkpoint: series differs")
    if os.path.exists(f"{o}/resume/{SH}.tar.xz"):
        fail("checkpoint left after its row was in")
    ok(f"elsewhere, from the checkpoint alone: {SH} {r.rsplit(chr(9), 1)[1]}, row but the code column and series "
       "byte for byte the straight run's; checkpoint removed")
    rc, out = smk(c, w, "--cores", "1")
    if rc:
        fail(f"resumed campaign: {out[-600:]}")
    if len(re.findall(r"^finished: ", out, re.M)) != 2:
        fail("the resumed campaign did not run 2 runs")
    m = re.search(f"^campaign: {SH} resumed from its restart file at step ([0-9]+)$", out, re.M)
    if not m or int(m[1]) <= 0:
        fail(f"{SH} did not resume from a restart file: {out}")
    at, log = m[1], read(f"{w}/log.{SH}")
    if not re.search(f"^shear: resuming {SH} at step {at} of", log, re.M):
        fail(f"lmp's log does not say it resumed at step {at}")
    if not re.search(f"^fix restart/exact: continuing at step {at} with the forces, torques and", log, re.M):
        fail("fix restart/exact did not take up the state of the restart file")
    b = f"{c}/runs.tsv"
    if rows(b) != 2 or not re.search(f"(\t| )resumed@{at}$", row(b, SH)):
        fail(f"{SH}'s code column does not say resumed@{at}: {row(b, SH)}")
    if data(straight(), SH) != data(b, SH):
        fail(f"{SH}'s resumed row differs from the straight one")
    for ext in ("series", "params"):
        if read(f"{f}/work/straight/{SH}.{ext}") != read(f"{w}/{SH}.{ext}"):
            fail(f"{SH}'s .{ext} differs from the straight run's")
    if row(straight(), CH) != row(b, CH):
        fail(f"{CH}'s row differs")
    ok(f"{SH} resumed at step {at} (lmp and fix restart/exact say so): row but the code column (resumed@{at}), "
       f"series and .params byte for byte the straight run's; {CH}'s row equal")
    if os.path.exists(f"{w}/{SH}.restart") or os.path.exists(f"{w}/{SH}.resume"):
        fail("restart files left after the row")
    ok("its restart files removed once its row was in")


def one_row_table(c):
    open(f"{c}/runs.tsv", "w").write("".join(ln + "\n" for ln in read(straight()).splitlines() if not ln.startswith(CH)))
    return read(f"{c}/runs.tsv")


def case_readonly():
    need_faults()
    d = os.path.join(BASE, "ro")
    shutil.rmtree(d, ignore_errors=True)
    mkdirs(f"{d}/smk")
    os.environ["SMKDIR"] = f"{d}/smk"
    mnt(f"{d}/mnt", "1m")
    faults_campaign(f"{d}/mnt/faults")
    remount_ro(f"{d}/mnt")
    rc, out = smk(f"{d}/mnt/faults", f"{d}/mnt/work", "--cores", "1")
    if rc == 0 or f"campaign: ERROR: work folder {d}/mnt/work cannot be made ({d}/mnt is not writable) (read-only" not in out:
        fail(f"read-only work folder: status {rc}, '{out}'")
    if re.search(r"^(local)?rule ", out, re.M):
        fail(f"a job started: {out}")
    ok(f"read-only work folder: status {rc}, no job")
    # the campaign folder read-only, with the straight campaign's table of one row in it
    subprocess.run(["umount", f"{d}/mnt"])
    MOUNTED.clear()
    mnt(f"{d}/mnt", "1m")
    before = one_row_table(faults_campaign(f"{d}/mnt/faults"))
    remount_ro(f"{d}/mnt")
    rc, out = smk(f"{d}/mnt/faults", f"{d}/work", "--cores", "1")
    if rc == 0 or f"campaign: ERROR: campaign folder (runs.tsv) {d}/mnt/faults is not writable (read-only" not in out:
        fail(f"read-only campaign folder: status {rc}, '{out}'")
    if re.search(r"^(local)?rule ", out, re.M) or glob.glob(f"{d}/work/log.*"):
        fail(f"a job started: {out}")
    if read(f"{d}/mnt/faults/runs.tsv") != before:
        fail("runs.tsv changed")
    ok(f"read-only campaign folder: status {rc}; nothing run, runs.tsv as it was")


def case_fulltable():
    need_faults()
    d = os.path.join(BASE, "fulltable")
    shutil.rmtree(d, ignore_errors=True)
    mkdirs(f"{d}/smk", f"{d}/work")
    os.environ["SMKDIR"] = f"{d}/smk"
    mnt(f"{d}/mnt", "64k")
    c = faults_campaign(f"{d}/mnt/faults")
    before = one_row_table(c)
    # the start-up check must pass: fill the disk once the run is going
    fill_when(f"{d}/work/log.{CH}", f"{d}/mnt/filler")
    os.symlink(os.path.join(BASE, "faults", "work", "packings"), f"{d}/packings")
    rc, out = smk(c, f"{d}/work", "--cores", "1")
    os.wait()
    if rc == 0 or not re.search(f"campaign: ERROR: cannot add the (quake )?row of {CH} to {re.escape(c)}/(rows/{CH}|quakes)"
                                r"\.tsv \(file system full", out):
        fail(f"full campaign folder: status {rc}, '{out}'")
    if read(f"{c}/runs.tsv") != before:
        fail("runs.tsv changed on the full disk")
    ok(f"full campaign folder: status {rc}; runs.tsv as it was, byte for byte")
    os.unlink(f"{d}/mnt/filler")
    rc, out = smk(c, f"{d}/work", "--cores", "1")
    if rc or f"{CH} had ended before it was stopped: adding its row" not in out:
        fail(f"with space again, the run ran again: {out}")
    if row(straight(), CH) != row(f"{c}/runs.tsv", CH) or row(straight(), SH) != row(f"{c}/runs.tsv", SH):
        fail(f"the rows differ from the straight ones: {read(f'{c}/runs.tsv')} (straight: {read(straight())}); {out}")
    if not row(f"{c}/quakes.tsv", CH):
        fail(f"no quake row of {CH}")
    ok("with space again the row was added without running again, equal to the straight one")


def case_fullwork():
    need_faults()
    f, d = os.path.join(BASE, "faults"), os.path.join(BASE, "fullwork")
    shutil.rmtree(d, ignore_errors=True)
    mkdirs(f"{d}/smk")
    os.environ["SMKDIR"] = f"{d}/smk"
    c = faults_campaign(f"{d}/faults")
    before = one_row_table(c)
    # room for the packing and the run's copy of the plugin (11 MB in the sanitizer build)
    mnt(f"{d}/mnt", f"{8 + os.path.getsize(f'{BUILD}/granularstribeckplugin.so') // 2**20 + 1}m")
    mkdirs(f"{d}/mnt/packings")
    for ext in ("restart", "data", "vars"):
        shutil.copy(f"{f}/work/packings/quick_phi0.62_seed1.{ext}", f"{d}/mnt/packings/")
    # fill the disk once the run has written its first restart file
    fill_when(f"{d}/mnt/work/{CH}.restart", f"{d}/mnt/filler")
    rc, out = smk(c, f"{d}/mnt/work", "--cores", "1")
    os.wait()
    if rc == 0 or f"campaign: ERROR: run {CH} failed: the file system of {d}/mnt/work is full or not writable " \
                  "(file system full" not in out:
        fail(f"full work folder: status {rc}, '{out}'")
    if read(f"{c}/runs.tsv") != before:
        fail("runs.tsv changed")
    ok(f"full work folder: status {rc}; runs.tsv as it was")
    os.unlink(f"{d}/mnt/filler")
    rc, out = smk(c, f"{d}/mnt/work", "--cores", "1")
    if rc:
        fail(f"with space again: {out}")
    if f"{CH} resumed from its restart file" in out:
        if data(straight(), CH) != data(f"{c}/runs.tsv", CH) or \
                read(f"{d}/mnt/work/{CH}.series") != read(f"{f}/work/straight/{CH}.series"):
            fail("the resumed row or series differs from the straight one")
        ok(f"with space again {CH} resumed from its restart file: series and row (but the code column) the straight run's")
    else:
        if row(straight(), CH) != row(f"{c}/runs.tsv", CH):
            fail("the row differs from the straight one")
        ok(f"with space again {CH} ran from the start (no restart file had been written): row equal to the straight one")


def case_clone():
    d = os.path.join(BASE, "clone")
    shutil.rmtree(d, ignore_errors=True)
    if subprocess.run(["git", "clone", "-q", "--no-hardlinks", TOP, f"{d}/repo"]).returncode:
        fail(f"git clone {TOP}")
    st = f"{d}/repo/study"
    if os.path.exists(f"{st}/.snakemake"):
        fail("the clone has .snakemake metadata")
    n = 0
    for y in sorted(glob.glob(f"{st}/campaigns/*/campaign.yaml")):
        cd, c = os.path.dirname(y), os.path.basename(os.path.dirname(y))
        if not rows(f"{cd}/runs.tsv"):
            continue
        listed = subprocess.run([PY, "-m", "stribeck_study", "list", cd], cwd=st, capture_output=True, text=True).stdout
        p = listed.count(" pending\n")
        out = subprocess.run(["snakemake", "-n", "--config", f"campaign={c}", f"build={BUILD}"], cwd=st,
                             capture_output=True, text=True)
        if out.returncode:
            fail(f"{c}: {out.stdout}{out.stderr}")
        out = out.stdout + out.stderr
        if p == 0:
            if "Nothing to be done" not in out:
                fail(f"complete campaign {c} has something to do: {out}")
            n += 1
        else:
            # jobs of the rule run, or of the rules run_NAME of a campaign with an order
            stats = out.split("Job stats:")[1].split("total")[0]
            j = sum(int(m[1]) for m in re.finditer(r"^run(?:_\S+)? +(\d+)", stats, re.M))
            if j != p:
                fail(f"{c} lacks {p} rows but the dry run lists {j} runs: {out}")
            ok(f"{c}: its {p} runs missing from runs.tsv are the dry run's jobs")
    if n < 9:
        fail(f"only {n} complete campaigns found")
    ok(f"fresh clone: nothing to be done for each of the {n} complete campaigns")
    for a in (["phic", "claims", "figures", "report", "--config", "campaign=phic-quick-U1", f"build={BUILD}"], []):
        out = subprocess.run(["snakemake", "-n", *a], cwd=st, capture_output=True, text=True)
        if out.returncode or "Nothing to be done" not in out.stdout + out.stderr:
            fail(f"fresh clone: snakemake -n {' '.join(a[:4])} has something to do: {out.stdout}{out.stderr}")
    ok("and for the targets phic, claims, figures and report, and for a plain snakemake -n")
    shutil.rmtree(d)


def slurm_up(d):
    """A single-node Slurm from Debian's packages (munged, slurmctld, slurmd, everything
    under d, SLURM_CONF exported); skipped where it cannot start."""
    for c in ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol"):
        if not shutil.which(c):
            skip(f"{c} not found (scripts/install-deps.sh test installs munge slurmctld slurmd slurm-client)")
    if os.getuid() != 0:
        skip("this single-node Slurm runs its daemons as root; run the tests as root")
    if "libasan" in os.environ.get("LD_PRELOAD", ""):
        skip("the sanitizer build preloads libasan into every process; munged does not start under it")
    open(f"{d}/munge.key", "wb").write(os.urandom(1024))
    os.chmod(f"{d}/munge.key", 0o400)
    if subprocess.run(["munged", f"--socket={d}/munge.socket", f"--key-file={d}/munge.key", f"--pid-file={d}/munged.pid",
                       f"--log-file={d}/munged.log", f"--seed-file={d}/munged.seed", "--force"]).returncode:
        skip(f"munged did not start: {read(f'{d}/munged.log')[-200:]}")
    host, port = socket.gethostname().split(".")[0], 20000 + random.randrange(20000)
    mkdirs(f"{d}/ctld", f"{d}/d")
    conf = read(os.path.join(HERE, "slurm", "slurm.conf.in"))
    for k, v in (("DIR", d), ("HOST", host), ("USER", "root"), ("PORT1", port + 1), ("PORT", port), ("CPUS", os.cpu_count())):
        conf = conf.replace(f"@{k}@", str(v))
    open(f"{d}/slurm.conf", "w").write(conf)
    os.environ["SLURM_CONF"] = f"{d}/slurm.conf"
    for daemon in ("slurmctld", "slurmd"):
        if subprocess.run([daemon, "-f", f"{d}/slurm.conf"]).returncode:
            skip(f"{daemon} did not start: {read(f'{d}/{daemon}.log')[-300:]}")
    state = lambda: subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True).stdout.split("\n")[0]  # noqa: E731
    if not wait_for(lambda: state() == "idle", 60, 1):
        skip(f"the Slurm node did not become idle within 60 s (state '{state()}')")
    ok(f"single-node Slurm up ({host}, port {port})")


def slurm_down(d):
    for p in ("slurmd", "slurmctld", "munged"):
        try:
            os.kill(int(read(f"{d}/{p}.pid")), signal.SIGTERM)
        except (ValueError, OSError):
            pass
    time.sleep(1)
    shutil.rmtree(d, ignore_errors=True)


def case_slurm():
    ref = ref_tiny()
    d = tempfile.mkdtemp(prefix="gs-wf-slurm.", dir="/tmp")
    try:
        slurm_up(d)
        c = tiny(f"{d}/tiny")
        t0 = time.time()
        rc, out = smk(c, f"{d}/work", "--profile", os.path.join(STUDY, "profiles", "slurm"))
        if rc:
            fail(f"snakemake --profile slurm: {out[-800:]}")
        jobs = len(re.findall(r"Submitted job .* with external jobid", out))
        if jobs < 4:
            fail(f"only {jobs} batch jobs submitted, want the 4 runs at least: {out[-300:]}")
        ok(f"{jobs} batch jobs (code, packings, runs) through Slurm in {time.time() - t0:.0f} s")
        if not same_rows(f"{ref}/runs.tsv", f"{c}/runs.tsv"):
            fail("rows of the Slurm jobs differ from the local ones")
        ok("the 4 rows of the batch jobs equal the local run's")
    finally:
        slurm_down(d)


if __name__ == "__main__":
    BUILD, CASE, ARGS = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3:]
    BASE = os.environ.get("GS_WF_BASE", os.path.join(BUILD, "tests", "workflow"))
    # the sanitizer build preloads libasan into every process of a test: these test the
    # study's workflow (Python, Snakemake), not the plugin's memory
    if "libasan" in os.environ.get("LD_PRELOAD", ""):
        skip("the sanitizer build preloads libasan into every process; the workflow is tested in the plain builds")
    if not shutil.which("snakemake"):
        fail("no snakemake (scripts/install-deps.sh study installs Debian's)")
    fn = globals().get(f"case_{CASE}") or (lambda *a: fail(f"unknown case {CASE}"))
    try:
        fn(*ARGS)
    finally:
        for m in MOUNTED:
            subprocess.run(["umount", m], capture_output=True)
