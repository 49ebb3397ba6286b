# Fig. 2b's V_c sweep at U = 1 cm/s (issue 19 item 5), quick scene: the V_c of the paper's ten
# decades that phic-quick-U1 lacks, below the weakening threshold and around it. Written 17
# Dec 2026 after study/rules.md (R1.2e, R1.2g, R1.3c judge it). Grids as phic-quick-U1's
# nearest materials: 6e-6 as 6e-5's, 6e-4 and 6e-3 as 0.06's, 6 as 0.6's. V_c = 6 is also
# Table 1's case 2 (V_c 6, K_N 1.5 MPa, gamma_N 1.5e5: lambda_SH 6e-2, paper phi_c 0.583).
# V_c = 60, 600, 6e4 are in phic-quick-U1-vcidentity.
#   cd study && snakemake --cores 1 --config campaign=phic-quick-U1-vcsweep
scene: quick
phi: ["0.55:0.64:0.01"]
seeds: [1, 2, 3]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-vc6e-6: {model: sh, mu0: 1, Vc: 6e-6, phi: ["0.55:0.59:0.01", "0.595:0.645:0.005"]}  # lambda 6e-8
  sh-vc6e-4: {model: sh, mu0: 1, Vc: 6e-4}  # lambda 6e-6
  sh-vc6e-3: {model: sh, mu0: 1, Vc: 6e-3}  # lambda 6e-5
  sh-vc6: {model: sh, mu0: 1, Vc: 6, phi: ["0.52:0.54:0.01", "0.545:0.595:0.005", "0.60:0.62:0.01"]}  # lambda 6e-2, case 2: 0.583
