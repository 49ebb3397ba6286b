# Table 1, case 1 (issue 19 item 4): V_c 0.6 cm/s, K_N = K_T = 0.15 MPa, gamma_N 1.5e5
# (lambda_SH 6e-2, paper phi_c 0.583, line 147), at U = 1, quick scene; its packings are
# compressed with that K_N (the runner names them by it). Case 2 is phic-quick-U1-vcsweep's
# V_c = 6, case 3 phic-quick-U1's V_c = 0.06; case 4 (K_N 15 MPa, gamma_N 1.5e7) is costed in
# table1-case4-quick-U1. Written 17 Dec 2026 after study/rules.md (R1.3a-b judge it). Grid as
# phic-quick-U1's V_c = 0.6.
#   cd study && snakemake --cores 1 --config campaign=table1-quick-U1
scene: quick
phi: ["0.52:0.54:0.01", "0.545:0.595:0.005", "0.60:0.62:0.01"]
seeds: [1, 2, 3]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-case1: {model: sh, mu0: 1, Vc: 0.6, Kn: 1.5e6, kt: 1.5e6, gamman: 1.5e5}
