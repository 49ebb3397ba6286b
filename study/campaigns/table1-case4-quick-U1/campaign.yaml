# Table 1, case 4 (issue 19 item 4): V_c 0.006 cm/s, K_N = K_T = 15 MPa, gamma_N 1.5e7
# (lambda_SH 6e-4, paper phi_c 0.604, line 147), at U = 1, quick scene, packings compressed
# with that K_N. gamma_N 1.5e7 lowers the stable timestep about 100-fold (doc/timestep.md):
# costed first (`snakemake -n ... dt=3.6e-7`), on the coarsest grid that
# can show a phi_c of 0.604 +- 0.01 (inner; 0.585-0.595 centre is the peak of case 3).
# 17 Dec 2026, 21:15, before any run: K_N was written 1.5e7 (1.5 MPa); Table 1 says 15 MPa
# = 1.5e8 dyn/cm^2 (the cost is the same: the damping part sets the timestep).
#   cd study && snakemake -n --config campaign=table1-case4-quick-U1 dt=3.6e-7
# On a cluster pass the same dt=3.6e-7 (it sets only the cost and each job's Slurm time,
# three times the cost; the runs measure their own timestep): at the default dt = 3.6e-5
# the dry run prints 0.109 core-hours and the jobs would get the 10-minute minimum.
#   snakemake --profile workflow/profiles/slurm --config campaign=table1-case4-quick-U1 dt=3.6e-7
scene: quick
phi: [0.57, 0.58, 0.585, 0.59, 0.595, 0.60, 0.61]
seeds: [1]
U: [1]
strain_transient: 0.2
strain_sample: 0.8

materials:
  sh-case4: {model: sh, mu0: 1, Vc: 0.006, Kn: 1.5e8, kt: 1.5e8, gamman: 1.5e7}
