"""What the jobs of study/Snakefile do: the code snapshot, a packing, a shear run (resumed,
or rerun at a lower safety), its rows, checkpoints, the batched commit, quakes.tsv anew
(``python3 -m stribeck_study code|pack|run|checkpoint|sync|quakes ...``: cli.py).

The behaviour is that of the bash runner this replaced (study/scripts/campaign), step for step:
a run is done once its row is in CAMPAIGN/runs.tsv (written last, whole, renamed into
place under a lock); a run killed before continues from its restart file (in.shear -var
resume yes; code column "resumed@STEP") or from a committed checkpoint; a run stopped by
fix dt/check runs again at safety 0.2 (code column "safety0.2").
"""

import fcntl
import glob
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile

from . import campaign as C
from .data import analysis_table

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
DTCHECK = re.compile(r"^ERROR: Timestep .* exceeds .* the stable limit", re.M)


def die(msg):
    print(f"campaign: ERROR: {msg}", file=sys.stderr)
    sys.exit(2)


def note(msg):
    print(f"campaign: {msg}", file=sys.stderr)


def space_note(d):
    try:
        st = os.statvfs(d)
    except OSError:
        return "no such folder"
    free = st.f_bavail * st.f_frsize // 1024
    return f"file system full: {free} kB free" if free < 64 else f"read-only or no permission; {free} kB free"


def put_file(dest, text):
    """dest written whole through a temporary file renamed into place (old or new, never cut)."""
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(dest) + ".tmp.", dir=os.path.dirname(dest))
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, dest)
    except OSError:
        os.unlink(tmp)
        raise


def append_line(path, line, header=None):
    old = open(path).read() if os.path.isfile(path) and os.path.getsize(path) else (header + "\n" if header else "")
    put_file(path, old + line + "\n")


def lmp_of(build):
    out = subprocess.run([os.path.join(TOP, "scripts", "lmp-path"), build], capture_output=True, text=True)
    if out.returncode:
        die(f"no lmp for the build folder {build} (make build): {out.stderr.strip()}")
    return out.stdout.strip()


def code(work, build):
    """WORK/code: the decks and the plugin, with the commit of examples/ and src/ they came from."""
    c = os.path.join(work, "code")
    if os.path.isfile(os.path.join(c, "commit")):
        return
    plugin = os.path.join(build, "granularstribeckplugin.so")
    if not os.path.isfile(plugin):
        die(f"no plugin in {build} (make build)")
    tmp = c + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for f in ("examples/prepare/in.prepare", "examples/shear/in.shear"):
        shutil.copy(os.path.join(TOP, f), tmp)
    shutil.copy(plugin, tmp)
    git = lambda *a: subprocess.run(["git", "-C", TOP, *a], capture_output=True, text=True)  # noqa: E731
    h = git("log", "-1", "--format=%h", "--abbrev=10", "--", "examples", "src").stdout.strip() or "unknown"
    if git("diff", "--quiet", "HEAD", "--", "examples", "src").returncode:
        h += "+dirty"
    with open(os.path.join(tmp, "commit"), "w") as f:
        f.write(h + "\n")
    os.rename(tmp, c)


def find_run(camp, name):
    for r in camp["runs"]:
        if r["name"] == name:
            return r
    die(f"no run {name} in {camp['yaml']} (see: python3 -m stribeck_study list {camp['dir']})")


def pack(camp, work, packs, name):
    """Prepare the packing NAME once (flock: campaigns sharing the folder wait for each other);
    written under NAME.part.* and renamed when complete."""
    pvars = next((r["prepare"] for r in camp["runs"] if r["packing"] == name), None)
    if pvars is None:
        die(f"no packing {name} in {camp['yaml']}")
    os.makedirs(packs, exist_ok=True)
    p = os.path.join(packs, name)
    with open(p + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if os.path.isfile(p + ".vars"):
            return
        lmp = lmp_of(os.environ["GS_BUILD"])
        rc = subprocess.call(["nice", "-n", "19", lmp, "-nocite", "-screen", "none", "-log", name + ".log",
                              "-in", os.path.join(work, "code", "in.prepare"), *pvars.split(),
                              "-var", "plugin", os.path.join(work, "code", "granularstribeckplugin.so"),
                              "-var", "out", name + ".part"], cwd=packs)
        if rc:
            die(f"preparing packing {name} failed: {p}.log")
        for ext in ("restart", "data", "vars"):   # .vars last: it says the packing is complete
            os.rename(f"{p}.part.{ext}", f"{p}.{ext}")


def analysis(what, params):
    """(header, row) of the analysis' table of one run, or (None, None) where it fails."""
    lines = analysis_table(what, "-q", params)
    if not lines:
        return None, None
    return lines[0], [ln for ln in lines if not ln.startswith("#")][0]


def append_row(camp, work, name, code_note):
    """The run's summary row into its row file (last), its quake row into quakes.tsv, its
    series into series/ (keep: series); then its restart files and checkpoint go."""
    params = os.path.join(work, name + ".params")
    header, row = analysis("summary", params)
    if row is None:
        die(f"summary of {name} failed")
    qheader, qrow = analysis("quake", params)
    if qrow is None:
        note(f"warning: quake detection of {name} failed (its summary row is kept)")
    cdir, table = camp["dir"], camp["table"]
    try:
        lock = open(table + ".lock", "w")
    except OSError:
        die(f"cannot write in {cdir} ({space_note(cdir)}): row of {name} not added")
    with lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if qrow is not None and name not in C.done_runs(camp["quakes"]):
                append_line(camp["quakes"], name + "\t" + qrow.split("\t", 1)[1], qheader)
        except OSError:
            die(f"cannot add the quake row of {name} to {camp['quakes']} ({space_note(cdir)}); it is as it was")
        if camp["keep"] == "series":
            try:
                os.makedirs(os.path.join(cdir, "series"), exist_ok=True)
                for ext in ("params", "series"):
                    put_file(os.path.join(cdir, "series", f"{name}.{ext}"),
                             open(os.path.join(work, f"{name}.{ext}")).read())
            except OSError:
                die(f"cannot keep the series of {name} in {cdir}/series ({space_note(cdir)})")
        rowf = C.row_file(camp, name)
        if not os.path.exists(rowf):
            commit = open(os.path.join(work, "code", "commit")).read().strip()
            try:
                os.makedirs(camp["rows"], exist_ok=True)
                put_file(rowf, f"{header}\tcode\n{name}\t{row.split(chr(9), 1)[1]}\t{commit}{code_note}\n")
            except OSError:
                die(f"cannot add the row of {name} to {rowf} ({space_note(cdir)}); runs.tsv is as it was, "
                    f"the run's files are in {work}")
    for f in (f"{work}/{name}.restart", f"{work}/{name}.restart.part", f"{work}/{name}.resume",
              f"{cdir}/resume/{name}.tar.xz"):
        if os.path.exists(f):
            os.unlink(f)


def run(camp, work, packs, name):
    r = find_run(camp, name)
    if name in C.done(camp):
        print(f"done already: {name}")
        return
    lmp = lmp_of(os.environ["GS_BUILD"])
    log = os.path.join(work, "log." + name)
    restart, resume = os.path.join(work, name + ".restart"), os.path.join(work, name + ".resume")
    has_safety = " -var safety " in f" {r['shear']} "

    def shear(*extra):
        cmd = ["nice", "-n", "19", lmp, "-nocite", "-screen", "none", "-sf", "opt", "-log", "log." + name,
               "-in", "code/in.shear", "-var", "plugin", "code/granularstribeckplugin.so",
               "-var", "scene", camp["scene"], "-var", "packing", os.path.join(packs, r["packing"]),
               "-var", "out", name, "-var", "restart_every", camp["restart_every"], *r["shear"].split(), *extra]
        return subprocess.call(cmd, cwd=work) == 0

    def failed(what):
        text = open(log).read() if os.path.isfile(log) else ""
        why = next((ln for ln in text.splitlines() if ln.startswith("ERROR")), "")
        if space_note(work).startswith("file system full") or not os.access(work, os.W_OK):
            die(f"{what}: the file system of {work} is full or not writable ({space_note(work)}): free space and "
                f"run again (it resumes from {name}.restart if there is one)" + (f"; LAMMPS: {why}" if why else ""))
        die(f"{what}: {why or 'no ERROR line'} ({log})")

    def logtext():
        return open(log).read() if os.path.isfile(log) else ""

    code_note, safety = "", []
    # an earlier attempt stopped by fix dt/check: this run is the one at the lower safety
    if os.path.isfile(log + ".dtcheck") and not has_safety:
        safety, code_note = ["-var", "safety", "0.2"], " safety0.2"
    # killed before its row was written: an ended run only needs its row
    params = os.path.join(work, name + ".params")
    if re.search(r"^summary:", logtext(), re.M) and os.path.isfile(params) \
            and re.search(r"^ended = ", open(params).read(), re.M):
        note(f"{name} had ended before it was stopped: adding its row")
        append_row(camp, work, name, code_note)
        print(f"finished: {name} (ended before, row added)")
        return
    ckpt = os.path.join(camp["dir"], "resume", name + ".tar.xz")
    if not os.path.isfile(restart) and os.path.isfile(ckpt):
        try:
            with tarfile.open(ckpt) as t:
                t.extractall(work)
        except (OSError, tarfile.TarError):
            die(f"checkpoint {ckpt} cannot be unpacked")
        if not (os.path.isfile(restart) and os.path.isfile(resume)):
            die(f"checkpoint {ckpt} lacks {name}.restart or {name}.resume")
        note(f"{name} continues from the checkpoint {ckpt}")
    if os.path.isfile(restart) and os.path.isfile(resume):
        n = 1
        while os.path.exists(f"{log}.killed{n}"):
            n += 1
        if os.path.isfile(log):
            os.rename(log, f"{log}.killed{n}")
        shear(*safety, "-var", "resume", "yes") or failed(f"resuming run {name} from {restart} failed")
        at = re.search(r"^shear: resuming .* at step ([0-9]*) of ", logtext(), re.M)
        at or failed(f"run {name} did not say where it resumed")
        code_note += f" resumed@{at.group(1)}"
        note(f"{name} resumed from its restart file at step {at.group(1)}")
    elif safety:
        shear(*safety) or failed(f"run {name} failed at safety 0.2 too")
    elif not shear():
        # fix dt/check stopped it (the limit fell below dt during the run): again at safety 0.2
        if DTCHECK.search(logtext()) and not has_safety:
            os.rename(log, log + ".dtcheck")
            for f in (restart, resume):
                if os.path.exists(f):
                    os.unlink(f)
            note(f"{name} stopped by fix dt/check; again at safety 0.2")
            shear("-var", "safety", "0.2") or failed(f"run {name} failed at safety 0.2 too")
            code_note = " safety0.2"
        else:
            failed(f"run {name} failed")
    if not re.search(r"^summary:", logtext(), re.M):
        die(f"run {name} ended without its summary line")
    append_row(camp, work, name, code_note)
    print(f"finished: {name}")


def checkpoint(camp, work):
    c = os.path.join(camp["dir"], "resume")
    os.makedirs(c, exist_ok=True)
    kept = dropped = 0
    for r in C.pending(camp):
        n = r["name"]
        files = [f"{n}.restart", f"{n}.resume", f"{n}.code", f"{n}.series"]
        if not all(os.path.isfile(os.path.join(work, f)) for f in files if f != f"{n}.code"):
            continue
        # copied first, restart before series (the run goes on writing its series, which
        # then holds at least the restart's samples), then packed
        snap = tempfile.mkdtemp(prefix=".ckpt.", dir=work)
        try:
            shutil.copy(os.path.join(work, "code", "commit"), os.path.join(snap, f"{n}.code"))
            for f in files:
                if f != f"{n}.code":
                    shutil.copy(os.path.join(work, f), snap)
            fd, tmp = tempfile.mkstemp(prefix=f".{n}.", dir=c)
            os.close(fd)
            with tarfile.open(tmp, "w:xz") as t:
                for f in files:
                    t.add(os.path.join(snap, f), arcname=f)
        finally:
            shutil.rmtree(snap, ignore_errors=True)
        os.chmod(tmp, 0o644)
        os.replace(tmp, os.path.join(c, f"{n}.tar.xz"))
        kept += 1
    done = C.done(camp)
    for f in glob.glob(os.path.join(c, "*.tar.xz")):
        if os.path.basename(f)[:-len(".tar.xz")] in done:
            os.unlink(f)
            dropped += 1
    if not os.listdir(c):
        os.rmdir(c)
    print(f"campaign {camp['name']}: {kept} checkpoints kept, {dropped} of finished runs removed")


def walltime(camp, work):
    """CAMPAIGN/walltime.tsv: the wall seconds of each finished run (Snakemake's benchmark
    files, CAMPAIGN/.benchmarks or, of runs before row files, WORK/benchmarks; rows of runs
    whose files are gone are kept)."""
    path = os.path.join(camp["dir"], "walltime.tsv")
    out = {r["run"]: f"{r['run']}\t{r['wall_s']}" for r in C.read_tsv(path)}
    done = C.done(camp)
    for r in camp["runs"]:
        b = C.read_tsv(os.path.join(camp["dir"], ".benchmarks", r["name"] + ".tsv")) or \
            C.read_tsv(os.path.join(work, "benchmarks", r["name"] + ".tsv"))
        if r["name"] in done and b:   # (its cpu_time misses lmp: sampled)
            out[r["name"]] = f"{r['name']}\t{float(b[0]['s']):.1f}"
    if out:
        put_file(path, "# run\twall_s\n" + "".join(out[r["name"]] + "\n" for r in camp["runs"] if r["name"] in out))


def writable(camp):
    """The work, campaign and packing folders (made by the jobs if not there yet) can be
    written: else an ERROR, before any job starts."""
    for path, what in ((camp["work"], "work folder"), (camp["dir"], "campaign folder (runs.tsv)"),
                       (camp["packs"], "packing folder")):
        d = path
        while not os.path.isdir(d):
            d = os.path.dirname(d)
        if not os.access(d, os.W_OK):
            st = os.statvfs(d)
            why = f"read-only or no permission; {st.f_bavail * st.f_frsize // 1024} kB free"
            made = "is not writable" if d == path else f"cannot be made ({d} is not writable)"
            raise OSError(f"campaign: ERROR: {what} {path} {made} ({why})")


def sync(camp, work):
    """Wall times, checkpoints, then the campaign folder's new rows and checkpoints in one
    commit (under the table's lock: no row is half written while it is added)."""
    walltime(camp, work)
    if os.path.isdir(os.path.join(work, "code")):
        checkpoint(camp, work)
    cdir = camp["dir"]
    with open(camp["table"] + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        git = lambda *a: subprocess.run(["git", "-C", cdir, *a], capture_output=True, text=True)  # noqa: E731
        table(camp)
        # the campaign's outputs only (not its locks, nor a .snakemake folder beside them)
        paths = [p for p in ("rows", "runs.tsv", "quakes.tsv", "walltime.tsv", "series", "resume")
                 if os.path.exists(os.path.join(cdir, p)) or git("ls-files", "--", p).stdout.strip()]
        if paths:
            git("add", "-A", "--", *paths)
        if not paths or git("diff", "--cached", "--quiet", "--", *paths).returncode == 0:
            print(f"campaign {camp['name']}: nothing to commit")
            return
        rows = len(C.done(camp))
        ck = len(glob.glob(os.path.join(cdir, "resume", "*.tar.xz")))
        out = git("commit", "-q", "-m", f"campaign {camp['name']}: {rows} of {len(camp['runs'])} rows, "
                  f"checkpoints of {ck} unfinished runs", "--", *paths)
        if out.returncode:
            die(f"commit of {cdir} failed: {out.stderr.strip()}")
        print(f"campaign {camp['name']}: committed ({rows} of {len(camp['runs'])} rows)")


def requake(camp, work):
    """quakes.tsv anew, one row per run of runs.tsv whose series is still in the work folder,
    by today's quake detector (for when its rule changes); the rows of runs whose series are
    gone are kept. Under the table's lock: it can run while the campaign does."""
    if not C.done(camp):
        die(f"no rows in {camp['dir']}")
    with open(camp["table"] + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        names = [r["run"] for r in C.read_tsv(camp["table"])]
        names += sorted(C.done(camp) - set(names))
        params = [os.path.join(work, n + ".params") for n in names if os.path.isfile(os.path.join(work, n + ".params"))]
        if not params:
            die(f"no series of {camp['dir']} in {work}")
        lines = analysis_table("quake", "-q", *params)
        new = [lines[0]] + [re.sub(r"\.params$", "", os.path.basename(ln.split("\t", 1)[0])) + "\t"
                            + ln.split("\t", 1)[1] for ln in lines[1:]]
        have = {ln.split("\t", 1)[0] for ln in new[1:]}
        if os.path.isfile(camp["quakes"]):
            new += [ln for ln in open(camp["quakes"]).read().splitlines()[1:] if ln.split("\t", 1)[0] not in have]
        put_file(camp["quakes"], "\n".join(new) + "\n")
    print(f"campaign-quakes: {len(new) - 1} rows in {camp['quakes']} ({len(params)} from series)")


def table(camp, text=None):
    """runs.tsv from the row files: its rows (``text``, default the file's) in their order,
    then the rows of the row files it lacks, in the order they were written."""
    lines = (open(camp["table"]).read() if text is None and os.path.isfile(camp["table"]) else text or "").splitlines()
    have = {ln.split("\t", 1)[0] for ln in lines[1:]}
    files = glob.glob(os.path.join(camp["rows"], "*.tsv"))
    new = sorted((f for f in files if os.path.basename(f)[:-4] not in have), key=lambda f: (os.stat(f).st_mtime, f))
    for f in new:
        head, row = open(f).read().splitlines()[:2]
        lines = lines or [head]
        lines.append(row)
    if new or text is not None:
        put_file(camp["table"], "".join(ln + "\n" for ln in lines))


def convert(camp):
    """The rows of runs.tsv that have no row file yet (appended there by a runner before
    row files) each into its row file; runs.tsv is left as it is. Idempotent."""
    lines = open(camp["table"]).read().splitlines() if os.path.isfile(camp["table"]) else []
    made = 0
    for ln in lines[1:]:
        f = C.row_file(camp, ln.split("\t", 1)[0])
        if ln.strip() and not os.path.exists(f):
            os.makedirs(camp["rows"], exist_ok=True)
            put_file(f, f"{lines[0]}\n{ln}\n")
            made += 1
    print(f"campaign {camp['name']}: {made} row files made, {len(lines[1:]) - made} there")

