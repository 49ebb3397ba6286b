#!/usr/bin/python3
"""status.py JOBID: the state of a Slurm job for Snakemake's --cluster-status: running,
success or failed. squeue knows queued and running jobs; scontrol knows finished ones for
MinJobAge seconds. A job neither knows has ended: "success", and Snakemake then checks that
its outputs are there (a job that made none fails for that)."""
import subprocess
import sys

job = sys.argv[1]


def ask(*cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=60).stdout.strip()
    except (OSError, subprocess.TimeoutExpired):
        return ""


state = ask("squeue", "-h", "-j", job, "-o", "%T")
if not state:
    out = ask("scontrol", "show", "job", job)
    state = next((w.split("=", 1)[1] for w in out.split() if w.startswith("JobState=")), "")
state = state.split()[0] if state else ""
if state in ("", "COMPLETED"):
    print("success")
elif state in ("PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING"):
    print("running")
else:   # FAILED, CANCELLED, TIMEOUT, NODE_FAIL, OUT_OF_MEMORY, PREEMPTED, BOOT_FAIL, DEADLINE
    print("failed")
