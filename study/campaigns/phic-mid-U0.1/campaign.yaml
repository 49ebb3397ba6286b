# Diagnostic D3 of rules.md (R2, 21 Dec 2026; committed before its rows): the 0.607 pair's
# phi_c at U = 0.1 cm/s in the scene mid (N = 980, 7 x 7 cm, the grains per wall area of
# quick and paper), the grid, seeds and strains of phic-quick-U0.1.
scene: mid
phi: ["0.57:0.61:0.01", 0.585, 0.595]
seeds: [1, 2, 3]
U: [0.1]
strain_transient: 0.1
strain_sample: 0.5

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper phi_c 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003
