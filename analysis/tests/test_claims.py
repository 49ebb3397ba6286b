"""The paper's claims from campaign tables (stribeck_analysis.claims, command `claims`):
synthetic tables with a known collapse slope, a flat regime B, SH below CH, a mu_eff
split and quaking cells give the numbers and verdicts they were made with."""

import math
import os

import numpy as np
import pytest

from fixturegen import png_size
from stribeck_analysis import claims as cl
from test_cli import cli

COLS = ("run model phi U Vc mu0 seed n strain_window Z Z_se xi_Z szz szz_se sxz sxz_se "
        "szz_bot szz_top sxz_bot sxz_top mu_eff mu_eff_se I sigma_star gdot_star "
        "slipperiness lambda_SH se_converged Kn gamman Z0 phi_inner code").split()
KN = 1.5e7
PHIC = 0.604


def _row(model, phi, U, sigma_star, mu=0.3, I=1e-3, seed=1, vc=None, mu0=None):
    vc = math.inf if model == "CH" else vc
    mu0 = mu0 if model == "CH" else 1.0
    szz = sigma_star * KN
    r = dict(run=f"{model}-{mu0}-{vc}_U{U}_phi{phi}_seed{seed}", model=model, phi=phi, U=U,
             Vc=vc, mu0=mu0, seed=seed, n=801, strain_window=0.8, Z=5.0, Z_se=0.01, xi_Z=0.1,
             szz=szz, szz_se=0.01 * szz, sxz=mu * szz, sxz_se=0.01 * szz, szz_bot=szz,
             szz_top=szz, sxz_bot=mu * szz, sxz_top=mu * szz, mu_eff=mu, mu_eff_se=0.002,
             I=I, sigma_star=sigma_star, gdot_star=1e-5 * U,
             slipperiness=0 if model == "CH" else U / 17.0 / vc,
             lambda_SH=math.inf if model == "CH" else 1e-2 * vc, se_converged="yes", Kn=KN,
             gamman=1.5e5, Z0=10.786 / phi, phi_inner=phi, code="test")
    return r


def _write(dirpath, rows, quakes=None, prep="frictionless"):
    os.makedirs(dirpath, exist_ok=True)
    with open(os.path.join(dirpath, "campaign.def"), "w") as fh:
        fh.write(f"scene = quick\nprep = {prep}\n")
    with open(os.path.join(dirpath, "runs.tsv"), "w") as fh:
        fh.write("# " + "\t".join(COLS) + "\n")
        for r in rows:
            fh.write("\t".join(str(r[c]) for c in COLS) + "\n")
    if quakes is not None:
        with open(os.path.join(dirpath, "quakes.tsv"), "w") as fh:
            fh.write("# run\tmodel\tphi\tU\tVc\tevents\tstrain_span\trate_per_strain\t"
                     "median_rel_drop\tmax_rel_drop\tnoise\tquaking\n")
            for name, q in quakes.items():   # q: the verdict, or (verdict, events)
                q, n = q if isinstance(q, tuple) else (q, 5 if q else 0)
                fh.write(f"{name}\tSH\t0\t0\t0\t{n}\t1\t5\t0.1\t0.2\t1\t"
                         f"{'yes' if q else 'no'}\n")
    return os.path.join(dirpath, "runs.tsv")


def _phic_tsv(path, values):
    with open(path, "w") as fh:
        fh.write("# model\tmu0\tVc\tlambda_SH\tU\tscene\tN\tconvention\tphi_c\terr\t"
                 "significance\truns\tprep\tcampaign\tstatus\n")
        for (model, mu0, vc, u), pc in values.items():
            fh.write(f"{model}\t{mu0}\t{vc}\t-\t{u}\tquick\t500\tinner\t{pc}\t0.004\t5\t30\t"
                     "frictionless\tx\tok\n")
    return str(path)


def _collapse_rows(mu0, vc, phic, sh_factor, slope=2.0, rng=None):
    """Regime A: S = G^slope (x noise); regime B: sigma* = 1e-3 dphi, SH = sh_factor x CH."""
    rng = rng or np.random.default_rng(1)
    rows = []
    for U in (1, 10, 100):
        for phi in np.round(phic + np.array([-0.04, -0.03, -0.02, 0.01, 0.02, 0.03]), 4):
            dphi = abs(phi - phic)
            G = 1e-5 * U * dphi ** (-4 / 3)
            for model in ("CH", "SH"):
                if phi < phic:
                    s = G ** slope * dphi * math.exp(0.02 * rng.standard_normal())
                else:
                    s = 1e-3 * dphi * (sh_factor if model == "SH" else 1.0)
                rows.append(_row(model, float(phi), U, s, vc=vc, mu0=mu0))
    return rows


def test_collapse_slope_flatness_and_departure(tmp_path):
    rows = _collapse_rows(0.2, 0.06, PHIC, 0.25) + _collapse_rows(0.001, 6e-5, 0.63, 1.0)
    t = _write(tmp_path / "c", rows)
    phic = cl.read_phic(_phic_tsv(tmp_path / "phic.tsv", {("CH", 0.2, "inf", 1): PHIC,
                                                          ("SH", 1, 0.06, 1): PHIC}))
    data = cl.load_rows([t])
    pc = cl.pair_collapse(cl.PAIRS[2], data, phic)
    assert pc.phic == pytest.approx(PHIC) and pc.phic_source == "ours at U = 1"
    assert pc.col.fit_A.slope == pytest.approx(2.0, abs=0.02)
    assert pc.col.fit_B.slope == pytest.approx(0.0, abs=1e-6)
    assert pc.depart == pytest.approx(math.log10(0.25), abs=1e-9) and pc.n_matched == 9
    c = {x.claim: x for x in cl.collapse_claims(pc)}
    slope = c["collapse slope A, pair 0.607"]
    # 2.00 +- ~0.01 against the paper's 1.90 +- 0.07: within 3 combined errors
    assert slope.verdict == "agrees" and float(slope.ours) == pytest.approx(2.0, abs=0.02)
    assert c["collapse regime B flat, pair 0.607"].verdict == "agrees"
    assert c["collapse SH vs CH, pair 0.607"].verdict == "agrees"     # the paper: SH departs
    # the 0.630 pair: no phi_c of ours, the paper's is used and said; SH on CH: agrees
    pc630 = cl.pair_collapse(cl.PAIRS[0], data, phic)
    assert pc630.phic_source == "paper" and pc630.phic == 0.630
    c630 = {x.claim: x for x in cl.collapse_claims(pc630)}
    assert c630["collapse SH vs CH, pair 0.630"].verdict == "agrees"
    assert "phi_c 0.6300 (paper)" in c630["collapse SH vs CH, pair 0.630"].note


def test_slope_scan_finds_a_bent_branch(tmp_path):
    # slope 2 up to U = 10; at U = 100 the stress grows 10x instead of 100x (the
    # intermediate regime): all speeds give a lower slope, U <= 10 the 2 it was made with
    rows = _collapse_rows(0.2, 0.06, PHIC, 0.25)
    for r in rows:
        if r["U"] == 100 and r["phi"] < PHIC:
            for k in ("sigma_star", "szz", "szz_se"):
                r[k] /= 10
    data = cl.load_rows([_write(tmp_path / "c", rows)])
    phic = cl.read_phic(_phic_tsv(tmp_path / "phic.tsv", {("CH", 0.2, "inf", 1): PHIC,
                                                          ("SH", 1, 0.06, 1): PHIC}))
    scan = {(r[0], r[1], r[2]): r for r in cl.slope_scan(data, phic)}
    assert len(scan) == len(cl.PAIRS) * 3 * 3
    low, every = scan[("0.607", "U <= 10", 0.0)], scan[("0.607", "all", 0.0)]
    assert low[4] == "1,10" and low[5] == pytest.approx(2.0, abs=0.03)
    assert every[4] == "1,10,100" and every[5] < 1.8
    assert scan[("0.607", "U >= 10", 0.0)][5] < 1.5
    # phi_c moved: the rescaled points move, the slope with them
    assert scan[("0.607", "U <= 10", 0.005)][3] == pytest.approx(PHIC + 0.005)
    assert scan[("0.607", "U <= 10", 0.005)][5] != pytest.approx(low[5], abs=0.01)
    # the local exponents of CH's stress in U: 2 from 1 to 10, 1 from 10 to 100 below phi_c
    ex = [e for e in cl.speed_exponents(data, phic) if e[0] == "0.607"]
    assert len(ex) == 6
    for pair, phi, dphi, e1, e2, I in ex:
        assert dphi == pytest.approx(phi - PHIC, abs=1e-4)
        if phi < PHIC:
            assert e1 == pytest.approx(2.0, abs=0.1) and e2 == pytest.approx(1.0, abs=0.1)
        else:
            assert e1 == pytest.approx(0.0, abs=1e-9) and e2 == pytest.approx(0.0, abs=1e-9)
    # the claim row keeps every speed and gives the U <= 10 slope in its note
    c = {x.claim: x for x in cl.collapse_claims(
        cl.pair_collapse(cl.PAIRS[2], data, phic),
        cl.pair_collapse(cl.PAIRS[2], data, phic, speeds=lambda u: u <= 10))}
    assert float(c["collapse slope A, pair 0.607"].ours) == pytest.approx(every[5], abs=5e-3)
    assert f"at U <= 10 only: {low[5]:.2f}" in c["collapse slope A, pair 0.607"].note


def test_a_slope_far_from_the_papers_disagrees(tmp_path):
    rows = _collapse_rows(0.2, 0.06, PHIC, 0.25, slope=1.4)
    data = cl.load_rows([_write(tmp_path / "c", rows)])
    c = {x.claim: x for x in cl.collapse_claims(cl.pair_collapse(cl.PAIRS[2], data, {}))}
    assert c["collapse slope A, pair 0.607"].verdict == "disagrees"
    # and the pairs without any run are not reached
    none = cl.collapse_claims(cl.pair_collapse(cl.PAIRS[1], data, {}))
    assert {x.verdict for x in none} == {"not-reached"}


def test_mu_split_and_plateau(tmp_path):
    rng = np.random.default_rng(3)
    rows = []
    for k, I in enumerate(np.geomspace(1.1e-4, 1.1, 25)):
        for model in ("CH", "SH"):
            mu = 0.30 if model == "CH" or I > 1e-2 else 0.20
            rows.append(_row(model, 0.6 + 1e-4 * k, 1, 1e-4, mu=mu + 0.002 * rng.standard_normal(),
                             I=I, vc=0.06, mu0=0.2))
            rows.append(_row(model, 0.6 + 1e-4 * k, 1, 1e-4, I=I,
                             mu=0.125 + 0.002 * rng.standard_normal(), vc=6e-5, mu0=0.001))
    data = cl.load_rows([_write(tmp_path / "m", rows)])
    i_split, nb, nsig = cl.mu_split(cl._pair_rows(cl.PAIRS[2], data))
    assert i_split == pytest.approx(1e-2) and nsig == 4 and nb == 8   # 4 bins below 1e-2
    c = {x.claim: x for x in cl.mu_claims(data)}
    assert c["mu_eff SH/CH split, pair 0.607"].verdict == "agrees"    # 1e-2 vs 2e-2
    assert c["mu_eff plateau, pair 0.630"].verdict == "agrees"
    assert float(c["mu_eff plateau, pair 0.630"].ours) == pytest.approx(0.125, abs=0.003)


def test_mu_by_speed_and_bins(tmp_path):
    """SH of the 0.607 pair at 0.40 at U = 0.1 and 0.20 at U = 10, CH at 0.30 at both, all
    in one decade of I: the per-speed table tells the branches apart, while the bins (both
    speeds in each) see SH's mean on CH's curve."""
    rows = []
    for k, I in enumerate(np.geomspace(1.2e-3, 8e-3, 8)):
        for U, mu_sh in ((0.1, 0.40), (10, 0.20)):
            rows.append(_row("CH", 0.6 + 1e-4 * k, U, 1e-4, mu=0.30, I=I, mu0=0.2))
            rows.append(_row("SH", 0.6 + 1e-4 * k, U, 1e-4, mu=mu_sh, I=I, vc=0.06))
    rows.append(_row("SH", 0.65, 10, 1e-4, mu=0.5, I=0.5, vc=0.06))   # I above 2e-2: left out
    data = cl.load_rows([_write(tmp_path / "s", rows)])
    t = {(r[0], r[1], r[2]): r for r in cl.mu_by_speed(data)}
    assert set(t) == {("0.607", m, u) for m in ("CH", "SH") for u in (0.1, 10)}
    sh01, sh10, ch10 = t[("0.607", "SH", 0.1)], t[("0.607", "SH", 10)], t[("0.607", "CH", 10)]
    assert sh01[3] == 8 and sh01[8] == pytest.approx(0.40) and sh10[8] == pytest.approx(0.20)
    assert sh10[7] == pytest.approx(0.20) and ch10[8] == pytest.approx(0.30)
    assert sh01[9] == pytest.approx(0.1 / 17 / 0.06) and ch10[9] == 0
    bins = cl.mu_bins(cl._pair_rows(cl.PAIRS[2], data))
    assert [(b[0], b[1]) for b in bins] == [pytest.approx((1e-3, 10 ** -2.5)),
                                            pytest.approx((10 ** -2.5, 1e-2))]
    assert all(b[6] == pytest.approx(0.30) and not b[-1] for b in bins)
    assert cl.mu_split(cl._pair_rows(cl.PAIRS[2], data)) == (None, 2, 0)
    out = cli("claims", tmp_path / "s" / "runs.tsv", "--phic", tmp_path / "none.tsv",
              "--scan").stdout
    assert "0.607\tSH\t0.1\t8\t" in out


def _state_rows(quaking, ch_events=3, sh_events=20):
    """SH cells at U = 1 and 100 x 3 Vc x 3 phi, quaking (sh_events drops) where
    quaking(U, vc, phi), and the CH mu0 = 1 limit of each U and phi with ch_events drops
    (its verdict "quaking" when ch_events >= 3: the detector's absolute rule)."""
    rows, quakes = [], {}
    for U in (1, 100):
        for phi in (0.58, 0.62, 0.64):
            r = _row("CH", phi, U, 1e-4, mu0=1.0)
            rows.append(r)
            quakes[r["run"]] = (ch_events >= 3, ch_events)
            for vc in (6e-5, 0.06, 6000.0):
                r = _row("SH", phi, U, 1e-4, vc=vc)
                rows.append(r)
                q = quaking(U, vc, phi)
                quakes[r["run"]] = (q, sh_events if q else ch_events)
    return rows, quakes


def test_a_plateau_still_falling_is_not_reached(tmp_path):
    # mu_eff = 0.125 + 0.04 log10(I / 1e-3) over I = 1e-3 .. 1e-2: no plateau in the data
    rows = []
    for k, I in enumerate(np.geomspace(1e-3, 1e-2, 12)):
        for model in ("CH", "SH"):
            rows.append(_row(model, 0.64 + 1e-4 * k, 1, 1e-4, I=I, vc=6e-5, mu0=0.001,
                             mu=0.125 + 0.04 * math.log10(I / 1e-3)))
    data = cl.load_rows([_write(tmp_path / "t", rows)])
    b, b_se, low = cl.plateau_trend(cl.PAIRS[0], data, 1e-2)
    assert b == pytest.approx(0.04, abs=1e-9) and low[2] == 8       # I <= 2e-3: 4 x 2
    c = {x.claim: x for x in cl.mu_claims(data)}["mu_eff plateau, pair 0.630"]
    assert c.verdict == "not-reached" and "still falls toward low I" in c.note


def test_state_diagram_trends(tmp_path):
    rows, quakes = _state_rows(lambda U, vc, phi: U == 1 and vc == 0.06 and phi > PHIC)
    data = cl.load_rows([_write(tmp_path / "s", rows, quakes)])
    phic = {("SH", vc, 1.0): (PHIC, 0.004) for vc in (6e-5, 0.06, 6000.0)}
    c = [x.verdict for x in cl.state_claims(data, phic)]
    assert c == ["agrees", "agrees", "agrees"]
    # a quaking run below phi_c breaks the first trend
    quakes[[r["run"] for r in rows if r["phi"] == 0.58 and r["model"] == "SH"][0]] = (True, 20)
    data = cl.load_rows([_write(tmp_path / "s2", rows, quakes)])
    assert cl.state_claims(data, phic)[0].verdict == "disagrees"


def test_state_diagram_beyond_ch_limit(tmp_path):
    # every dense SH cell "quakes" by the detector, but only Vc = 0.06 has more drops than
    # the CH limit (20 against 12: p = 0.11, not beyond; 40 against 12: p = 7e-6, beyond)
    rows, quakes = _state_rows(lambda U, vc, phi: U == 1 and phi > PHIC, ch_events=12,
                               sh_events=12)
    for r in rows:
        if r["model"] == "SH" and r["U"] == 1 and r["phi"] > PHIC:
            quakes[r["run"]] = (True, 40 if r["Vc"] == 0.06 else 20)
    data = cl.load_rows([_write(tmp_path / "b", rows, quakes)])
    by = {(r["Vc"], r["phi"], r["U"]): r for r in cl.state_rows(data)}
    assert by[(0.06, 0.62, 1)]["beyond_ch"] is True
    assert by[(0.06, 0.62, 1)]["beyond_ch_p"] == pytest.approx(
        __import__("scipy.stats").stats.binom.sf(39, 52, 0.5))
    assert by[(6000.0, 0.62, 1)]["beyond_ch"] is False       # 20 against 12
    assert by[(6e-5, 0.58, 1)]["beyond_ch"] is False          # not quaking, 12 against 12
    phic = {("SH", vc, 1.0): (PHIC, 0.004) for vc in (6e-5, 0.06, 6000.0)}
    c = cl.state_claims(data, phic)
    assert [x.verdict for x in c] == ["agrees", "agrees", "agrees"]
    assert "by the detector alone 6 of 18 quake" in c[1].note
    # without CH runs the CH limit is SH at Vc >= 1000 U: Vc = 6000 at U = 1 (its own cell
    # left out), none at U = 100, whose runs are left out
    data = cl.load_rows([_write(tmp_path / "nb", [r for r in rows if r["model"] == "SH"],
                                {k: v for k, v in quakes.items() if not k.startswith("CH")})])
    by = {(r["Vc"], r["phi"], r["U"]): r for r in cl.state_rows(data)}
    assert by[(0.06, 0.62, 1)]["beyond_ch"] is True           # 40 against 20
    assert by[(6e-5, 0.62, 1)]["beyond_ch"] is False          # 20 against 20
    assert by[(6000.0, 0.62, 1)]["beyond_ch"] is None         # the limit itself
    assert all(r["beyond_ch"] is None for k, r in by.items() if k[2] == 100)
    assert "12 SH runs without a CH limit left out" in cl.state_claims(data, phic)[0].note


def test_a_run_in_two_campaigns_counts_once(tmp_path):
    rows = [_row("SH", 0.6, 1, 1e-4, vc=0.6, seed=s) for s in (1, 2)]
    a = _write(tmp_path / "a", rows)
    b = _write(tmp_path / "b", rows[:1] + [_row("SH", 0.61, 1, 1e-4, vc=0.6)])
    data = cl.load_rows([a, b])
    assert len(data) == 3 and [r["campaign"] for r in data] == ["a", "a", "b"]


def test_own_prep_campaigns_are_left_out(tmp_path):
    t = _write(tmp_path / "own", _collapse_rows(0.2, 0.06, PHIC, 0.25), prep="own")
    assert cl.load_rows([t]) == []


def test_cli_writes_claims_and_figures(tmp_path):
    rows = _collapse_rows(0.2, 0.06, PHIC, 0.25)
    t = _write(tmp_path / "c", rows)
    ph = _phic_tsv(tmp_path / "phic.tsv", {("CH", 0.2, "inf", 1): PHIC})
    out, figs = tmp_path / "claims.tsv", tmp_path / "figs"
    p = cli("claims", t, "--phic", ph, "-o", str(out), "--figures", str(figs))
    assert p.returncode == 0, p.stderr
    lines = out.read_text().splitlines()
    assert lines[0] == "# claim\tpaper\tours\terr\tverdict\tcommand\tnote"
    verdicts = {ln.split("\t")[0]: ln.split("\t")[4] for ln in lines[1:]}
    assert verdicts["collapse slope A, pair 0.607"] == "agrees"
    assert verdicts["time series stress ratio CH/SH"] == "not-reached"
    assert set(verdicts.values()) <= {"agrees", "disagrees", "not-reached"}
    for f in ("fig4_collapse.png", "fig5_collapse.png", "fig6_mu_I.png"):
        assert png_size(figs / f)[0] > 300
    bad = cli("claims", str(tmp_path / "c" / "campaign.def"), "--phic", ph, check=False)
    assert bad.returncode == 2 and "claims reads campaign tables" in bad.stderr


def _phic_both(path, centre, inner, U=1):
    with open(path, "w") as fh:
        fh.write("# model\tmu0\tVc\tlambda_SH\tU\tscene\tN\tconvention\tphi_c\terr\t"
                 "significance\truns\tprep\tcampaign\tstatus\n")
        for conv, vals in (("centre", centre), ("inner", inner)):
            for mu0, v in vals.items():
                fh.write(f"CH\t{mu0}\tinf\tinf\t{U}\tquick\t500\t{conv}\t{v}\t0.004\t5\t30\t"
                         "frictionless\tx\tok\n")
    return str(path)


def test_convention_decided_by_all_four_ch_values(tmp_path):
    paper = {k: v for k, (v, _) in cl.PAPER_CH_PHIC.items()}
    inner = {k: v + 0.002 for k, v in paper.items()}
    centre = {k: v - 0.017 for k, v in paper.items()}
    t = _phic_both(tmp_path / "phic.tsv", centre, inner)
    res = {r.convention: r for r in cl.convention_test(t)}
    # pulls: 0.002/hypot(0.004, paper err) each, and -0.017/... for centre
    assert res["inner"].dof == 4 and res["inner"].p > 0.5
    assert res["centre"].chi2 == pytest.approx(sum((0.017 / math.hypot(0.004, e)) ** 2
                                                   for _, e in cl.PAPER_CH_PHIC.values()))
    out = cli("convention", t).stdout
    assert "# decided: inner (p >= 0.01; centre p < 0.01)" in out
    # three of four: no decision
    del inner[1.0], centre[1.0]
    out = cli("convention", _phic_both(tmp_path / "p3.tsv", centre, inner)).stdout
    assert "# undecided: not all four CH materials" in out
