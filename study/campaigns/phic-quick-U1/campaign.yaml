# phi_c of the paper's eight materials at U = 1 cm/s, quick scene (N = 500).
# The CH mu0 = 0.2 / SH Vc = 0.06 pair (paper: phi_c = 0.607 +- 0.003 for both), 10 phi x 3
# seeds, ran first, on 13 Dec 2026, with the runner this file replaces (its rows carry code
# run.sh@8e0b6d9, see README.md). The six others (15 Dec 2026) each take a phi list of
# their own: 0.005 apart over the paper's phi_c in both volume-fraction conventions
# (inner = the paper's value, centre about 0.017 lower, doc/scenes.md) and the place where
# the material's xi_Z drops at U = 10 cm/s (study/campaigns/phic-quick-U10-ch), +-0.02, and
# 0.01 apart beyond: CH mu0 = 0.001 first ran on 0.595-0.645 alone, where its xi_Z is a
# plateau (0.35-0.49) ending in a drop with no left flank, significance 2.4 against 3.15.
# CH first: the four CH values together settle the convention (issue 12, item 1).
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U1 commit=yes
scene: quick
phi: ["0.55:0.64:0.01"]
seeds: [1, 2, 3]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper phi_c 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003 (lambda_SH 6e-4)
  ch-mu0.001: {model: ch, mu0: 0.001, phi: ["0.55:0.59:0.01", "0.595:0.645:0.005"]}  # 0.632; U = 10 drop 0.615-0.63
  ch-mu0.5: {model: ch, mu0: 0.5, phi: ["0.52:0.54:0.01", "0.545:0.595:0.005", "0.60:0.62:0.01"]}  # 0.586 +- 0.003; drop 0.57-0.58
  ch-mu1: {model: ch, mu0: 1.0, phi: ["0.52:0.53:0.01", "0.535:0.59:0.005", "0.60:0.61:0.01"]}  # 0.585 +- 0.002; drop 0.56-0.57
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5, phi: ["0.55:0.59:0.01", "0.595:0.645:0.005"]}  # 0.630 +- 0.001 (lambda 6e-7)
  sh-vc0.6: {model: sh, mu0: 1, Vc: 0.6, phi: ["0.52:0.54:0.01", "0.545:0.595:0.005", "0.60:0.62:0.01"]}  # 0.586 +- 0.003 (lambda 6e-3)
  sh-vc6000: {model: sh, mu0: 1, Vc: 6000, phi: ["0.52:0.53:0.01", "0.535:0.59:0.005", "0.60:0.61:0.01"]}  # 0.585 +- 0.002 (lambda 60)
