# N = 2000 (paper scene), the 0.607 pair at U = 1 (issue 19 item 6): does the plateau of
# xi_Z (phic-paper-U1: CH 0.27-0.30 over phi 0.595-0.606 inner, then 0.09 at 0.611) sharpen
# into the paper's peak when the window is longer? The paper states no window length (its
# "number of samples" n, line 125, is not given). One run with a window four times
# phic-paper-U1's (0.8 -> 3.2) at two phi of the plateau (0.58 and 0.59 centre = 0.595 and
# 0.606 inner); its kept series gives xi_Z over the first 0.8, 1.6 and 3.2 of the window
# (the first 0.8 must equal phic-paper-U1's row: the same trajectory, digit for digit).
# Written 17 Dec 2026 after study/rules.md; reported, not judged (no rule: the paper has no
# window). Cost: `snakemake -n` (below, before it ran).
#   cd study && snakemake --cores 1 --config campaign=phic-paper-U1-window
scene: paper
phi: [0.58, 0.59]
seeds: [1, 2]
U: [1]
strain_transient: 0.2
strain_sample: 3.2
keep: series

materials:
  ch-mu0.2: {model: ch, mu0: 0.2}
  sh-vc0.06: {model: sh, mu0: 1, Vc: 0.06}
