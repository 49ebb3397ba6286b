# The finite-size check of phi_c (issue 12, item 5): the paper's scene (N = 2000, 10 x 10 cm
# cell, doc/scenes.md) at U = 1 cm/s for the CH mu0 = 0.2 / SH Vc = 0.06 pair, the same phi
# grid and strains as the quick scene's study/campaigns/phic-quick-U1. About 4x the cost per run.
# phi 0.575, 0.585 and 0.595 were added (16 Dec 2026) after the first 40 runs: CH's error
# (0.006) was mostly the grid's spacing (phic --target 0.005: "sample phi more finely"),
# and SH's xi_Z is a plateau over phi 0.57-0.60. Seed 3 was added then too: with two seeds
# SH's best candidate had significance 3.1 against a threshold of 3.8.
#   cd study && snakemake --cores 2 --config campaign=phic-paper-U1 commit=yes
scene: paper
phi: ["0.55:0.64:0.01", 0.575, 0.585, 0.595]
seeds: [1, 2, 3]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper phi_c 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003 (lambda_SH 6e-4)
