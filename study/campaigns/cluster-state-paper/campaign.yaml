# For a cluster (issue 13 item 6): the state diagram of the paper's Fig. 8 in the paper scene
# (N = 2000): SH at thirteen phi x ten onset speeds Vc (6e-6 ... 6000 cm/s) at the paper's
# three driving speeds U = 0.01, 1 and 100 cm/s, one seed; quake verdicts go to quakes.tsv.
# Not run here: cost in study/results.md.
#   cd study && snakemake --profile workflow/profiles/slurm --config campaign=cluster-state-paper    # (was sbatch --time=48:00:00; now each run's: 3x its cost)
scene: paper
phi: ["0.55:0.67:0.01"]
seeds: [1]
U: [0.01, 1, 100]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-vc6e-6: {model: sh, mu0: 1, Vc: 6e-6}
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5}
  sh-vc6e-4: {model: sh, mu0: 1, Vc: 6e-4}
  sh-vc6e-3: {model: sh, mu0: 1, Vc: 6e-3}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
  sh-vc0.6: {model: sh, mu0: 1, Vc: 0.6}
  sh-vc6: {model: sh, mu0: 1, Vc: 6}
  sh-vc60: {model: sh, mu0: 1, Vc: 60}
  sh-vc600: {model: sh, mu0: 1, Vc: 600}
  sh-vc6000: {model: sh, mu0: 1, Vc: 6000}
