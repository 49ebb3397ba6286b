# The state diagram (paper Fig. 8, issue 13 item 4) at U = 100 cm/s, quick scene (N = 500):
# SH over phi (5 values, 0.02 apart, across every phi_c of study/results.md) x ten onset
# speeds Vc a decade apart (6e-6 ... 6000 cm/s: the paper's ten decades of slipperiness),
# one seed. The quake detector's verdict of each run goes to quakes.tsv (study/workflow/runs.py).
#   cd study && snakemake --cores 2 --config campaign=state-quick-U100 commit=yes
scene: quick
phi: ["0.57:0.65:0.02"]
seeds: [1]
U: [100]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-vc6e-6: {model: sh, mu0: 1, Vc: 6e-6}
  sh-vc6e-5: {model: sh, mu0: 1, Vc: 6e-5}
  sh-vc6e-4: {model: sh, mu0: 1, Vc: 6e-4}
  sh-vc6e-3: {model: sh, mu0: 1, Vc: 6e-3}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
  sh-vc0.6: {model: sh, mu0: 1, Vc: 0.6}
  sh-vc6: {model: sh, mu0: 1, Vc: 6}
  sh-vc60: {model: sh, mu0: 1, Vc: 60}
  sh-vc600: {model: sh, mu0: 1, Vc: 600}
  sh-vc6000: {model: sh, mu0: 1, Vc: 6000}
