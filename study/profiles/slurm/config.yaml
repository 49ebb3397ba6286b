# Snakemake profile: every job of study/Snakefile as a Slurm batch job (issue 20).
#   cd study && snakemake --profile profiles/slurm --config campaign=NAME
# Snakemake 7.21's own --slurm executor stops at once without accounting (it asks sacct for
# an account and needs $USER): the generic cluster mode is used, sbatch --parsable to
# submit, status.py (squeue, then scontrol) for the state of a job. Add sbatch options
# (partition, account, ...) to `cluster`; runtime is the run rule's estimate in minutes.
cluster: "mkdir -p .snakemake/slurm && sbatch --parsable --job-name=gs-{rule} --ntasks=1 --cpus-per-task={threads} --time={resources.runtime} --output=.snakemake/slurm/%j.out"
cluster-status: "status.py"
cluster-cancel: "scancel"
default-resources: ["runtime=60"]
jobs: 100
latency-wait: 30
max-status-checks-per-second: 2
rerun-incomplete: true
printshellcmds: false
