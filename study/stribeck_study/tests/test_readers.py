"""The tables whose output study/results.md quotes (stribeck_study.diagnostics), made from the
committed campaign tables: each test asserts the numbers the report's text states, so a change of the
detector, a reader or a committed row that moves them fails here (not a verdict: R1's rows
are the verdict engine's, test_rules.py)."""

from stribeck_study import diagnostics


def test_fig7_u001_alpha_quakes_beta_smooth(capsys):
    """results.md, Fig. 7: at U = 0.01, SH V_c 0.06 at 0.627 inner (I 2.6e-5, 3.1e-5) quakes
    on two of three series in both seeds; CH mu0 0.2 at 0.616 and 0.627 inner is smooth in
    all four runs; SH at 0.611 quakes in neither seed."""
    rows = {}
    diagnostics.fig7_u001()
    for line in capsys.readouterr().out.splitlines():
        if line.startswith("#"):
            continue
        f = line.split("\t")
        rows[f[0]] = dict(phi=float(f[1]), I=float(f[5]), quaking=f[6])
    assert len(rows) == 28
    sh = {k: v for k, v in rows.items() if k.startswith("sh-vc0.06_")}
    ch = {k: v for k, v in rows.items() if k.startswith("ch-mu0.2_")}
    top = [v for v in sh.values() if abs(v["phi"] - 0.6269) < 1e-3]
    assert [v["quaking"] for v in top] == ["yes", "yes"]
    assert all(2e-5 < v["I"] < 4e-5 for v in top)
    jammed = [v for v in ch.values() if v["phi"] > 0.615]
    assert len(jammed) == 4 and all(v["quaking"] == "no" for v in jammed)
    assert all(5e-6 < v["I"] < 3e-5 for v in jammed)
    assert [v["quaking"] for v in sh.values() if abs(v["phi"] - 0.6111) < 1e-3] == ["no", "no"]
