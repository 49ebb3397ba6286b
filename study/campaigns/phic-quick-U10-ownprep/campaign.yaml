# The preparation protocol's effect on phi_c (issue 12, item 1): the CH mu0 = 0.2 / SH
# Vc = 0.06 pair at U = 10 cm/s as in study/campaigns/phic-quick-U10-ch, but every packing
# compressed with the material's own friction (prep = own) instead of frictionless.
# (U = 10: at U = 100 cm/s xi_Z shows no phi_c, study/campaigns/phic-quick-U100.)
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U10-ownprep commit=yes
scene: quick
phi: ["0.545:0.65:0.005"]
seeds: [1, 2, 3]
U: [10]
strain_transient: 0.3
strain_sample: 1.0
prep: own

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper phi_c 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003 (lambda_SH 6e-4)
