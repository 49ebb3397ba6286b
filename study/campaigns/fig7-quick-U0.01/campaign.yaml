# Fig. 7 at the paper's I (rules.md R2, F30-F32; 21 Dec 2026, committed before its rows):
# the 0.607 pair at U = 0.01 cm/s, at the one phi where seeds 1-2 of phic-quick-U0.01 come
# nearest to both of the paper's points, 0.61 centre (0.627 inner): geometric mean I of SH
# 2.83e-5 (alpha: 3.05e-5) and of CH 1.02e-5 (beta: 1.35e-5), summed squared log10 distance
# 0.015, against 0.148 at 0.60 centre. One phi for both (line 235: "their volume fractions
# are exactly the same"). Seeds 4 and 5 here; seed 3 is in phic-quick-U0.01-seed3. Seeds 1-2
# were read before R2 and are secondary rows. Series kept: the detector reads all three.
scene: quick
phi: [0.61]
seeds: [4, 5]
U: [0.01]
strain_transient: 0.1
strain_sample: 0.5
keep: series

materials:
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # alpha, I = 3.05e-5 (line 224)
  ch-mu0.2: {model: ch, mu0: 0.2}  # beta, I = 1.35e-5 (line 226)
