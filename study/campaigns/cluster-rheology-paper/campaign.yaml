# For a cluster (issue 13 item 6): the collapse and mu_eff(I) of the paper's Figs. 4-6 in the
# paper scene (N = 2000) over the paper's five decades of driving speed, U = 0.01 ... 100
# cm/s, for the four CH/SH pairs, on both sides of phi_c (0.55 ... 0.65), one seed. The
# time series of Fig. 7 (CH mu0 = 0.2 / SH Vc = 0.06 at U = 0.01) are among these runs
# (add keep = series to commit them). Not run here: cost in study/results.md.
#   cd study && snakemake --profile workflow/profiles/slurm --config campaign=cluster-rheology-paper    # (was sbatch --time=48:00:00; now each run's: 3x its cost)
scene: paper
phi: ["0.55:0.65:0.01"]
seeds: [1]
U: [0.01, 0.1, 1, 10, 100]
strain_transient: 0.2
strain_sample: 0.8

materials:
  ch-mu0.001: {model: ch, mu0: 0.001}
  ch-mu0.2: {model: ch, mu0: 0.2}
  ch-mu0.5: {model: ch, mu0: 0.5}
  ch-mu1: {model: ch, mu0: 1.0}
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
  sh-vc0.6: {model: sh, mu0: 1, Vc: 0.6}
  sh-vc6000: {model: sh, mu0: 1, Vc: 6000}
