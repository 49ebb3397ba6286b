# phi_c of the paper's eight materials at U = 100 cm/s, quick scene (N = 500)
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U100 commit=yes
# The paper's phi_c (../shared/reference/SCENE.md) lie between 0.583 and 0.632; the phi grid
# (0.005 apart) covers each of them +-0.02 in either volume-fraction convention
# (study/campaigns.md), one packing per phi and seed serving all eight materials.
# CH mu0 = 0.001 ran on the 0.005 grid (14 Dec 2026) and showed xi_Z falling with phi, no
# peak (study/results.md); the other seven take the 0.01 grid (15 Dec 2026: a third of the
# runs for the same phi range; CH mu0 = 0.2 keeps the 0.005 runs it has).
scene: quick
phi: ["0.545:0.65:0.005"]
seeds: [1, 2, 3]
U: [100]
strain_transient: 0.3
strain_sample: 1.0

materials:
  ch-mu0.001: {model: ch, mu0: 0.001}  # paper phi_c 0.632
  ch-mu0.2: {model: ch, mu0: 0.2, phi: ["0.545:0.565:0.005", "0.57:0.65:0.01"]}  # 0.607 +- 0.003
  ch-mu0.5: {model: ch, mu0: 0.5, phi: ["0.55:0.65:0.01"]}  # 0.586 +- 0.003
  ch-mu1: {model: ch, mu0: 1.0, phi: ["0.55:0.65:0.01"]}  # 0.585 +- 0.002
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5, phi: ["0.55:0.65:0.01"]}  # 0.630 +- 0.001 (lambda_SH 6e-7)
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06, phi: ["0.55:0.65:0.01"]}  # 0.607 +- 0.003 (lambda_SH 6e-4)
  sh-vc0.6: {model: sh, mu0: 1, Vc: 0.6, phi: ["0.55:0.65:0.01"]}  # 0.586 +- 0.003 (lambda_SH 6e-3)
  sh-vc6000: {model: sh, mu0: 1, Vc: 6000, phi: ["0.55:0.65:0.01"]}  # 0.585 +- 0.002 (lambda_SH 60)
