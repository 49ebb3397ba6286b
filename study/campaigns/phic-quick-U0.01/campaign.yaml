# U = 0.01 cm/s, the paper's lowest speed (issue 19 item 1), quick scene (N = 500). Written
# 17 Dec 2026 after study/rules.md (R1) and before any of its rows. One campaign serves:
# - phi_c of the 0.607 pair (CH mu0 0.2 / SH Vc 0.06) at U = 0.01 (R1.2b, R1.2h: phi_c
#   against U over two decades). The grid is placed from U = 0.1 and 1, where both peak at
#   0.59 (centre; 0.603-0.605 inner): 0.57-0.61 centre = 0.585-0.627 inner.
# - Fig. 7 b-c at the paper's point (R1.7c): the grid phi in (phi_c, 0.613] inner nearest
#   0.613 is 0.595 centre (0.611 inner); its series are kept (keep = series) for Z, the
#   elastic energy and the stresses (R1.0 quaking, two of three series).
# - the U = 0.01 points of the two-phi collapse (R1.0): 0.607 pair phi_A = 0.57, phi_B =
#   0.60 (centre); 0.630 pair (CH mu0 0.001 / SH Vc 6e-5) phi_A = 0.59, phi_B = 0.62.
# - the low-I end of mu_eff(I) (R1.6b, R1.7a-b) and the U = 0.01 column of Fig. 8 (Vc 0.06,
#   6e-5 only: R1.8c needs three common Vc, so it stays not-reached with this campaign).
# Cost (snakemake -n): printed before it ran; the runs go in the order of ./order (key order:,
# below) (seed 1 of the Fig. 7 point first).
#   cd study && snakemake --cores 1 --config campaign=phic-quick-U0.01 commit=yes   # commits every 30 min
scene: quick
phi: [0.57, 0.58, 0.585, 0.59, 0.595, 0.60, 0.61]
seeds: [1, 2]
U: [0.01]
strain_transient: 0.1
strain_sample: 0.5
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003, 0.604 (case 3)
  ch-mu0.001: {model: ch, mu0: 0.001, phi: [0.59, 0.62]}  # 0.632; pair 0.630 +- 0.001
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5, phi: [0.59, 0.62]}  # pair 0.630 +- 0.001
order: order                  # the runs named in ./order first, in its order
