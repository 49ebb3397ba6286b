# Diagnostic D2 of rules.md (R2, 21 Dec 2026; committed before its rows): seed 3 of
# phic-quick-U0.01's grid for the 0.607 pair at U = 0.01 cm/s, pooled with it by R2.0 (same
# strains). CH runs as the plugin's style at vc inf (examples/shear/in.shear, chstyle plugin:
# stock's trajectory, with the elastic energy). Its 0.61 centre runs are also Fig. 7's alpha
# and beta (F30-F32, seed 3): they go first (./order), then the rest from the top of phi.
scene: quick
phi: [0.57, 0.58, 0.585, 0.59, 0.595, 0.60, 0.61]
seeds: [3]
U: [0.01]
strain_transient: 0.1
strain_sample: 0.5
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}  # paper 0.607 +- 0.003
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}  # 0.607 +- 0.003
order: order
