# V_c = 60, 600 and 6e4 cm/s at U = 1 (Fig. 2b's top decades, issue 19 item 5): if no contact
# slides faster than 60 cm/s in these runs, SH is CH mu0 = 1 digit for digit, as V_c = 6000
# was in all 84 matched rows (R1.0, "Runs identical by construction"; R1.2f). Three phi of
# CH mu0 = 1's grid (phic-quick-U1), seed 1: each row is compared with CH mu0 = 1's; where
# all are identical, phi_c of these V_c is CH mu0 = 1's by identity, not by agreement.
#   cd study && snakemake --cores 1 --config campaign=phic-quick-U1-vcidentity
scene: quick
phi: [0.56, 0.58, 0.60]
seeds: [1]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-vc60: {model: sh, mu0: 1, Vc: 60}
  sh-vc600: {model: sh, mu0: 1, Vc: 600}
  sh-vc6e4: {model: sh, mu0: 1, Vc: 6e4}
