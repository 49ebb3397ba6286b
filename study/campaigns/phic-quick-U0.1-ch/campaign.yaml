# Fig. 2a's condition (issue 19 item 3; caption, line 138: "mu0 in the CH model, with U=0.1
# cm/s"): CH phi_c at U = 0.1 for mu0 = 0.001, 0.5 and 1.0 (mu0 = 0.2 is phic-quick-U0.1),
# quick scene, strains as phic-quick-U0.1. Written 17 Dec 2026 after study/rules.md (R1.2a-d,
# R1.2i). Grids as phic-quick-U1's for the same mu0, trimmed to the peak's neighbourhood at
# U = 1 (0.631, 0.593, 0.583 inner: doc/results of 16 Dec).
#   cd study && snakemake --cores 1 --config campaign=phic-quick-U0.1-ch
scene: quick
phi: [0.58]
seeds: [1, 2, 3]
U: [0.1]
strain_transient: 0.1
strain_sample: 0.5

materials:
  ch-mu0.001: {model: ch, mu0: 0.001, phi: ["0.59:0.64:0.01", 0.605, 0.615, 0.625]}
  ch-mu0.5: {model: ch, mu0: 0.5, phi: ["0.55:0.60:0.01", 0.565, 0.575]}
  ch-mu1: {model: ch, mu0: 1.0, phi: ["0.54:0.59:0.01", 0.555, 0.565]}
