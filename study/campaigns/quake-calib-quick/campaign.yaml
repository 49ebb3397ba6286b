# Calibration of the quake detector Q2 (rules.md R2.Q, 21 Dec 2026, committed before its
# rows). Held-out seeds 21-23: no verdict rule selects them. CH (the plugin's style at vc
# inf: three series) at phi above each material's phi_c (U = 1: mu0 0.2 0.587, mu0 1 0.568
# centre), the false alarms; SH V_c 0.06 at the same phi, reported only (Q2's misses are
# measured on synthetic quakes). U = 0.01 for CH is quake-calib-quick-U0.01.
scene: quick
phi: [0.60, 0.61, 0.62]
seeds: [21, 22, 23]
U: [0.1, 1]
strain_transient: 0.1
strain_sample: 0.5
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}
  ch-mu1: {model: ch, mu0: 1.0, phi: [0.58, 0.59, 0.60]}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
