# Table 1 case 1 at U = 0.316 cm/s: a diagnostic of R1.3a's `disagrees` for case 1 (rule
# R1.3d of study/rules.md, written 18 Dec 2026 before any row of this campaign). Not one of
# the paper's conditions: the paper's Table 1 is judged at U = 1 (R1.3a, R1.3b).
# Case 1's grains (K_N = K_T 0.15 MPa) are 10 times softer than case 2's (1.5 MPa). At
# U = 1 their collisional contacts last longer (Z at phi 0.52-0.545: 2.39-2.81 times case 2's;
# Hertz: 10^(2/5) = 2.51) and xi_Z has no significant peak. At U = 1/sqrt(10) = 0.316 the
# Hertz stiffness number K_N / (rho d^2 gammadot^2), and so the ratio of contact time to
# shear time, is case 2's at U = 1. Same material, packings (prepared with K_N 0.15 MPa,
# those of table1-quick-U1) and window as table1-quick-U1; the grid is case 1's and case 2's
# transition region, 0.54-0.59 centre (0.553-0.606 inner), two seeds.
# Cost: `snakemake -n` (printed before it ran, in the commit that added this file).
#   cd study && snakemake --cores 1 --config campaign=table1-case1-quick-U0.316
scene: quick
phi: ["0.54:0.59:0.005"]
seeds: [1, 2]
U: [0.316]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-case1: {model: sh, mu0: 1, Vc: 0.6, Kn: 1.5e6, kt: 1.5e6, gamman: 1.5e5}
