# The frictionless-packing baseline of SH Vc = 0.06 at U = 10 cm/s (issue 12, item 1): the
# protocol's effect on SH's phi_c is study/campaigns/phic-quick-U10-ownprep (prep = own) against
# this (the same phi, seeds and strains, packings compressed frictionless, as
# study/campaigns/phic-quick-U10-ch for CH).
#   cd study && snakemake --cores 2 --config campaign=phic-quick-U10-sh commit=yes
scene: quick
phi: ["0.545:0.65:0.005"]
seeds: [1, 2, 3]
U: [10]
strain_transient: 0.3
strain_sample: 1.0

materials:
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # paper phi_c 0.607 +- 0.003 (lambda_SH 6e-4)
