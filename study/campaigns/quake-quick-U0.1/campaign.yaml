# The quaking time series (paper Fig. 7, issue 13 item 3): CH mu0 = 0.2 and SH Vc = 0.06
# cm/s at the same phi above phi_c (0.587 centre, 0.603 inner at U = 1: study/results.md) at
# the lowest inertial number affordable here, U = 0.1 cm/s (I about 1e-4 at phi 0.62 from
# the U = 1 runs' I/10). The paper's points: SH at I = 3.05e-5, CH at 1.35e-5 (U = 0.01).
# keep = series: the runs' .params/.series are committed (series/), for the figure.
#   cd study && snakemake --cores 2 --config campaign=quake-quick-U0.1 commit=yes
scene: quick
phi: [0.62]
seeds: [1]
U: [0.1]
strain_transient: 0.2
strain_sample: 0.5
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
