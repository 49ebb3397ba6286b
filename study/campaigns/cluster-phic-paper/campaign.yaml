# For a cluster (issue 13 item 6; issue 12's Figs. 1-2 at the paper's size and speeds): phi_c
# of the paper's eight materials in the paper scene (N = 2000) at U = 0.01 and 1 cm/s, the
# two speeds of the paper's Figs. 1-2, three seeds. Not run here: see `snakemake
# -n` in study/results.md ("For a cluster").
#   cd study && snakemake --profile workflow/profiles/slurm --config campaign=cluster-phic-paper    # (was sbatch --time=24:00:00; now each run's: 3x its cost)
scene: paper
phi: ["0.545:0.65:0.005"]
seeds: [1, 2, 3]
U: [0.01, 1]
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
