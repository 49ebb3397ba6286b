# V_c = 60 cm/s at U = 1 (Fig. 2b, lambda_SH 0.6), written 17 Dec 2026 after the rows of
# phic-quick-U1-vcidentity showed that V_c = 60 is not CH mu0 = 1 by construction: at phi
# 0.58 and 0.60 (seed 1) a contact slid faster than 60 cm/s and the trajectory departed
# (window means within 0.2 block errors of CH mu0 = 1's); V_c = 600 and 6e4 were identical
# in all three runs. So V_c = 60 gets its own phi_c scan, on CH mu0 = 1's grid. Judged by
# R1.2e-f and R1.3c (study/rules.md) like the rest of the sweep.
#   cd study && snakemake --cores 1 --config campaign=phic-quick-U1-vc60
scene: quick
phi: ["0.52:0.53:0.01", "0.535:0.59:0.005", "0.60:0.61:0.01"]
seeds: [1, 2, 3]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-vc60: {model: sh, mu0: 1, Vc: 60}
