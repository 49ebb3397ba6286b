# The volume-fraction convention, settled with the paper's four CH materials together
# (issue 12, item 1): phi_c of CH mu0 = 0.001, 0.2, 0.5, 1.0 at U = 10 cm/s, quick scene.
# U = 10: at U = 100 xi_Z(phi) shows no significant peak (study/campaigns/phic-quick-U100), and
# U = 1 costs ten times more; phi_c at U = 10 is compared with U = 1 for mu0 = 0.2
# (study/campaigns/phic-quick-U1) to check that it is the same.
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U10-ch commit=yes
scene: quick
phi: ["0.545:0.65:0.005"]
seeds: [1, 2, 3]
U: [10]
strain_transient: 0.3
strain_sample: 1.0

materials:
  ch-mu0.001: {model: ch, mu0: 0.001}  # paper phi_c 0.632
  ch-mu0.2: {model: ch, mu0: 0.2}  # 0.607 +- 0.003
  ch-mu0.5: {model: ch, mu0: 0.5}  # 0.586 +- 0.003
  ch-mu1: {model: ch, mu0: 1.0}  # 0.585 +- 0.002
