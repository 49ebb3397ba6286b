# Diagnostic D1 of rules.md (R2, 21 Dec 2026; written and committed before its rows): CH
# mu0 = 1 at U = 0.1 cm/s (Fig. 2a's speed, line 138) between the grid points where
# phic-quick-U0.1-ch jumps (0.57 and 0.58 centre = 0.5847 and 0.5952 inner), and at 0.585
# centre. Strains as phic-quick-U0.1-ch, so that R2.0 pools the two scans for F4.
scene: quick
phi: [0.5725, 0.575, 0.5775, 0.585]
seeds: [1, 2, 3]
U: [0.1]
strain_transient: 0.1
strain_sample: 0.5

materials:
  ch-mu1: {model: ch, mu0: 1.0}  # paper 0.585 +- 0.002 (lines 143, 189)
