# Calibration of the quake detector Q2 at U = 0.01 cm/s (rules.md R2.Q, 21 Dec 2026,
# committed before its rows): CH mu0 0.2 (the plugin's style at vc inf) at Fig. 7's phi,
# held-out seeds 21-22 (no verdict rule selects them): false alarms where beta is judged.
scene: quick
phi: [0.61]
seeds: [21, 22]
U: [0.01]
strain_transient: 0.1
strain_sample: 0.5
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}
