# phi_c of the CH mu0 = 0.2 / SH Vc = 0.06 pair at U = 0.1 cm/s, quick scene (N = 500), over
# a narrow phi window (issue 12, item 5): the pair's phi_c at U = 1 is 0.587 / 0.590
# (centre), 0.603 / 0.605 (inner); the window covers both conventions +-0.02. At U = 0.1
# a run costs ten times a U = 1 run per strain: the strains are half of U = 1's.
# phi 0.585 and 0.595 were added (16 Dec 2026) after the first 30 runs: both materials peak
# at 0.59, and the error of phi_c (0.005) was then all the grid's spacing.
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U0.1 commit=yes
scene: quick
phi: ["0.57:0.61:0.01", 0.585, 0.595]
seeds: [1, 2, 3]
U: [0.1]
strain_transient: 0.1
strain_sample: 0.5

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper phi_c 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003 (lambda_SH 6e-4)
