"""The verdict engine on synthetic tables whose right verdicts are known (issue 18 item 6).

Each test builds a small :class:`stribeck_study.data.Study` by hand (rows as the campaign
tables give them, phi_c rows as phic.tsv gives them) and checks the verdict of one rule of
study/rules.md: agrees, disagrees, identity, inconclusive, not-reached, and a table on which
the former one-sided "SH on CH's curve" test passes wrongly (SH above CH) and R1.4d does not.
"""

import math

import numpy as np
import pytest

from stribeck_study import data as D
from stribeck_study.paper import PAIR
from stribeck_study import rules as R
from stribeck_study import tables as T

INNER = 1.028          # phi_inner / phi of the synthetic scene


def row(model, v, U, phi, seed=1, sigma=1e-4, se_rel=0.01, mu=0.3, I=1e-3, quake=None,
        campaign="synthetic", **kw):
    mu0, vc = (v, math.inf) if model == "CH" else (1.0, v)
    kn = 1.5e7
    r = dict(run=f"{model}{v:g}_U{U:g}_phi{phi:g}_s{seed}", model=model, mu0=mu0, Vc=vc, U=U,
             phi=phi, phi_inner=phi * INNER, seed=seed, n=501, strain_window=0.5, Kn=kn,
             gamman=1.5e5, Z0=10.79 / phi, szz=sigma * kn, szz_se=sigma * kn * se_rel,
             sxz=mu * sigma * kn, Z=5.0 + phi, xi_Z=0.1 + phi, sigma_star=sigma,
             gdot_star=U * 1e-4, mu_eff=mu, mu_eff_se=0.005, I=I,
             slipperiness=0.0 if model == "CH" else U / 17.0 / vc, campaign=campaign)
    r.update(kw)
    if quake is not None:
        r["quake"] = D.Quake(quake, "szz only", f"szz {'yes' if quake else 'no'}", 5 * quake)
    return r


def phic(model, v, U, value, err=0.003, conv="inner", status="ok", Kn="1.5e+07",
          gamman="150000"):
    return dict(Kn=Kn, gamman=gamman, model=model, mu0=str(v if model == "CH" else 1), Vc=str(math.inf if model == "CH"
                else v), lambda_SH="inf" if model == "CH" else str(1e-2 * v), U=str(U),
                scene="quick", N="500", convention=conv, prep="frictionless",
                phi_c="-" if value is None else str(value), err="-" if value is None else
                str(err), status=status)


def study(rows, phics):
    return D.Study("quick", rows, phics, {}, ["synthetic"])


def only(rows, **match):
    got = [r for r in rows if all(getattr(r, k) == v for k, v in match.items())]
    assert len(got) == 1, got
    return got[0]


# ---- R1.0 statistics ------------------------------------------------------------------------

def test_pull_and_about():
    assert R.by_pull(R.pull(0.631, 0.004, 0.630, 0.001)) == R.AGREES
    assert R.by_pull(R.pull(0.614, 0.004, 0.630, 0.001)) == R.DISAGREES
    # "almost five" = [4.5, 5.5]: 4.22 +- 0.17 reaches 4.56, 4.0 +- 0.1 does not
    assert R.about(4.22, 0.17, 4.5, 5.5) == R.AGREES
    assert R.about(4.0, 0.1, 4.5, 5.5) == R.DISAGREES


def test_equivalence_is_two_sided():
    assert R.equivalence(0.02, 0.01, 0.1) == "same"
    assert R.equivalence(+0.5, 0.05, 0.1) == "differ"      # above as much as below
    assert R.equivalence(-0.5, 0.05, 0.1) == "differ"
    assert R.equivalence(0.08, 0.05, 0.1) == "between"


def test_wls_scales_error_only_upward():
    x = np.log10([1e-3, 1e-2, 1e-1])
    exact = R.wls(x, 2.0 * x, [0.01] * 3)
    assert exact[0] == pytest.approx(2.0) and exact[1] == pytest.approx(0.01 / math.sqrt(2), rel=0.2)
    noisy = R.wls(x, 2.0 * x + np.array([0.1, -0.2, 0.1]), [0.01] * 3)
    assert noisy[1] > 10 * exact[1]


# ---- phi_c: agrees, disagrees, not-reached, identity ---------------------------------------------

def test_phic_pair_value_verdicts():
    S = study([], [phic("CH", 0.001, 1, 0.631, 0.004), phic("SH", 6e-5, 1, 0.610, 0.002),
                   phic("CH", 0.2, 1, None, status="NoPeakError: no significant peak")])
    rows = R.r1_2b(S, "inner")
    assert only(rows, models="CH mu0 0.001").verdict == R.AGREES
    assert only(rows, models="SH Vc 6e-05").verdict == R.DISAGREES
    assert only(rows, models="CH mu0 0.2").verdict == R.DISAGREES   # no peak where the paper has one
    # Fig. 2a is at U = 0.1, where no scan exists
    assert {r.verdict for r in R.r1_2a(S, "inner")} == {R.NOT_REACHED}


def test_identity_counted_apart():
    ch = [row("CH", 1.0, 1.0, phi, seed) for phi in (0.56, 0.58, 0.60) for seed in (1, 2)]
    sh = [dict(r, model="SH", mu0=1.0, Vc=6000.0, run="sh" + r["run"]) for r in ch]
    S = study(ch + sh, [phic("CH", 1.0, 1, 0.584), phic("SH", 6000.0, 1, 0.584)])
    f = only(R.r1_2f(S, "inner"), U="1")
    assert f.verdict == R.IDENTITY
    b = only(R.r1_2b(S, "inner"), models="SH Vc 6000")
    assert b.verdict == R.IDENTITY
    c = R.counts(R.r1_2b(S, "inner") + [f])
    assert c[R.IDENTITY] == 2 and c[R.AGREES] == 1
    # identical runs count once when pooled
    assert len(D.dedupe(ch + sh)) == len(ch)
    # one digit off: no longer an identity, but judged as a difference
    sh[0] = dict(sh[0], szz=sh[0]["szz"] * 1.01)
    S = study(ch + sh, [phic("CH", 1.0, 1, 0.584), phic("SH", 6000.0, 1, 0.584)])
    assert only(R.r1_2f(S, "inner"), U="1").verdict == R.AGREES


def test_speed_independence_needs_two_speeds():
    S = study([], [phic("SH", 0.06, 1, 0.605, 0.005)])
    assert only(R.r1_2h(S, "inner"), models="SH Vc 0.06").verdict == R.NOT_REACHED
    S = study([], [phic("SH", 0.06, 1, 0.605, 0.005), phic("SH", 0.06, 0.1, 0.604, 0.004)])
    assert only(R.r1_2h(S, "inner"), models="SH Vc 0.06").verdict == R.AGREES
    S = study([], [phic("SH", 0.06, 1, 0.605, 0.002), phic("SH", 0.06, 0.01, 0.585, 0.002)])
    assert only(R.r1_2h(S, "inner"), models="SH Vc 0.06").verdict == R.DISAGREES


# ---- collapse: the two-phi design -----------------------------------------------------------------

def pair_0630(slope=1.78, sh_shift=0.0, se_rel=0.01, speeds=(1.0, 10.0, 100.0)):
    """CH mu0 0.001 and SH Vc 6e-5 at phi 0.58, 0.59, 0.60 (A) and 0.62 (B, flat) centre;
    regime A sigma* ~ gdot*^slope; SH = CH x 10^sh_shift."""
    rows = []
    for u in speeds:
        for phi in (0.58, 0.59, 0.60):
            s = 1e-6 * (u ** slope) * (1 + phi)
            rows.append(row("CH", 0.001, u, phi, sigma=s, se_rel=se_rel))
            rows.append(row("SH", 6e-5, u, phi, sigma=s * 10 ** sh_shift, se_rel=se_rel))
        s = 1e-3 * u ** 0.01
        rows.append(row("CH", 0.001, u, 0.62, sigma=s, se_rel=se_rel))
        rows.append(row("SH", 6e-5, u, 0.62, sigma=s * 10 ** sh_shift, se_rel=se_rel))
    return study(rows, [phic("CH", 0.001, 1, 0.630)])


def test_two_phi_design_picks_the_grid_points():
    d = R.design(pair_0630(), PAIR["0.630"], "inner")
    assert d.key_A == 0.59 and d.key_B == 0.62     # nearest 0.610 and 0.640 (inner)


def test_regime_a_slope_agrees_and_disagrees():
    row_ok = only(R.r1_4a(pair_0630(1.78), "inner"), fig="4a")
    assert row_ok.verdict == R.AGREES and float(row_ok.ours) == pytest.approx(1.78, abs=0.01)
    assert only(R.r1_4a(pair_0630(1.2), "inner"), fig="4a").verdict == R.DISAGREES
    # two speeds: not reached (>= 3 speeds over >= 2 decades)
    assert only(R.r1_4a(pair_0630(1.78, speeds=(1.0, 10.0)), "inner"),
                fig="4a").verdict == R.NOT_REACHED


def test_regime_b_flat_and_inconclusive():
    S = pair_0630()
    assert only(R.r1_4c(S, "inner"), claim="regime B flat, pair 0.630, CH").verdict == R.AGREES
    # a slope of 0.19 with a large error straddles the 0.2 bound: inconclusive
    fit = (0.19, 0.05, 0, 3)
    assert R._flat(fit) == R.INCONCLUSIVE
    assert R._flat((0.6, 0.05, 0, 3)) == R.DISAGREES


def test_sh_on_ch_curve_agrees():
    assert only(R.r1_4d(pair_0630(sh_shift=0.0), "inner"), fig="4a").verdict == R.AGREES


def test_sh_near_ch_inconclusive():
    # SH 0.08 decade above CH with 5 % errors: neither on the curve nor off it
    S = pair_0630(sh_shift=0.08, se_rel=0.1)
    assert only(R.r1_4d(S, "inner"), fig="4a").verdict == R.INCONCLUSIVE


def old_one_sided(depart, depart_se, collapses=True):
    """The former claims.collapse_claims test: 'departs' only when SH lies below CH by
    more than 3 se and 0.1 decade; the Fig. 4 claim agrees when it does not depart."""
    departs = depart < -3.0 * depart_se and depart < -0.1
    return "agrees" if departs != collapses else "disagrees"


def test_sh_above_ch_fails_the_new_rule_not_the_old():
    S = pair_0630(sh_shift=+0.5)            # SH's stress 3x CH's: not on CH's curve
    d, se, n, _ = R.sh_vs_ch(S, PAIR["0.630"], 0.62, "inner")
    assert d == pytest.approx(0.5)
    assert old_one_sided(d, se) == "agrees"                       # the old test passes
    assert only(R.r1_4d(S, "inner"), fig="4a").verdict == R.DISAGREES   # R1.4d does not
    S = pair_0630(sh_shift=-0.5)
    assert only(R.r1_4d(S, "inner"), fig="4a").verdict == R.DISAGREES


# ---- Figs. 7-8: not-reached until the rows exist ----------------------------------------------------

def test_fig7_point_not_reached_without_u001():
    rows = [row("CH", 0.2, 0.1, 0.62, quake=False, campaign="quake-quick-U0.1", I=7e-5),
            row("SH", 0.06, 0.1, 0.62, quake=True, campaign="quake-quick-U0.1", I=1.4e-4,
                sigma=2.4e-5)]
    S = study(rows, [phic("CH", 0.2, 0.1, 0.604), phic("SH", 0.06, 0.1, 0.604)])
    out = R.r1_7c(S, "inner")
    prim = [r for r in out if r.role == "primary"]
    assert {r.verdict for r in prim} == {R.NOT_REACHED} and len(prim) == 4
    sec = {r.rule: r for r in out if r.role != "primary"}
    assert sec["R1.7d"].verdict == R.AGREES and sec["R1.7e"].verdict == R.AGREES
    assert sec["R1.7f"].verdict == R.DISAGREES         # ratio 4.17 +- 0.06: below 4.5
    assert "off-point" in sec["R1.7f"].note


def test_fig7_at_the_paper_point():
    rows = [row("CH", 0.2, 0.01, 0.595, quake=False, I=1.5e-5, sigma=1e-4, se_rel=0.02),
            row("SH", 0.06, 0.01, 0.595, quake=True, I=3e-5, sigma=2e-5, se_rel=0.02)]
    S = study(rows, [phic("CH", 0.2, 0.01, 0.605), phic("SH", 0.06, 0.01, 0.603)])
    out = {r.rule: r for r in R.r1_7c(S, "inner") if r.role == "primary"}
    assert out["R1.7c"].verdict == R.AGREES
    assert out["R1.7d"].verdict == R.AGREES and out["R1.7e"].verdict == R.AGREES
    assert out["R1.7f"].verdict == R.AGREES            # 5.0 +- 0.14


def test_narrowing_not_reached_then_judged():
    rows = [row("SH", vc, 1.0, phi, quake=vc == 0.6 and phi > 0.6) for vc in (0.06, 0.6, 6.0)
            for phi in (0.60, 0.62, 0.64)]
    ph = [phic("SH", vc, u, 0.58) for vc in (0.06, 0.6, 6.0) for u in (1, 0.01)]
    S = study(rows, ph)
    assert R.r1_8c(S, "inner")[0].verdict == R.NOT_REACHED
    rows += [row("SH", vc, 0.01, phi, quake=True) for vc in (0.06, 0.6, 6.0)
             for phi in (0.60, 0.62, 0.64)]
    S = study(rows, ph)
    assert R.r1_8c(S, "inner")[0].verdict == R.AGREES


def test_quaking_only_above_phic_and_ch_specificity():
    rows = [row("SH", 0.6, 1.0, phi, quake=phi > 0.6) for phi in (0.56, 0.58, 0.62, 0.64)]
    S = study(rows, [phic("SH", 0.6, 1, 0.585)])
    assert R.r1_8a(S, "inner")[0].verdict == R.AGREES
    rows.append(row("SH", 0.6, 1.0, 0.54, quake=True))
    assert R.r1_8a(study(rows, [phic("SH", 0.6, 1, 0.585)]), "inner")[0].verdict == R.DISAGREES
    ch = [row("CH", 1.0, 1.0, 0.60 + 0.01 * k, seed=k, quake=k == 0) for k in range(25)]
    assert R.r1_8f(study(ch, [phic("CH", 1.0, 1, 0.585)]), "inner")[0].verdict == R.AGREES
    ch[1]["quake"] = D.Quake(True, "szz only", "szz yes", 5)
    assert R.r1_8f(study(ch, [phic("CH", 1.0, 1, 0.585)]), "inner")[0].verdict == R.DISAGREES


def test_phic_verdict_columns():
    raw = ["# model\tmu0\tVc\tlambda_SH\tU\tscene\tN\tconvention\tphi_c\terr\tsignificance\t"
           "runs\tprep\tcampaign\tstatus",
           "CH\t0.001\tinf\tinf\t1\tquick\t500\tinner\t0.631\t0.004\t6\t48\tfrictionless\tc\tok",
           "CH\t1\tinf\tinf\t100\tquick\t500\tinner\t-\t-\t-\t33\tfrictionless\tc\tNoPeakError: x"]
    out = T.phic_verdict_columns(raw, [study([], [])])
    assert out[0].split("\t")[-5:] == ["rule", "paper", "source", "verdict", "status"]
    assert out[1].split("\t")[14:18] == ["R1.2b", "0.630 +- 0.001", "180, 189", "agrees"]
    assert out[2].split("\t")[14] == "R1.2j"


def test_two_phi_grid_common_to_every_speed():
    S = pair_0630()
    # a speed whose grid lacks 0.59 and 0.62: no phi common to every speed on either side
    S.rows += [row("CH", 0.001, 0.1, 0.58), row("CH", 0.001, 0.1, 0.60)]
    d = R.design(S, PAIR["0.630"], "inner")
    assert d.key_B is None and d.key_A in (0.58, 0.60)
    assert only(R.r1_4c(S, "inner"), claim="regime B flat, pair 0.630, CH").verdict == \
        R.NOT_REACHED


def test_superseded_rows_are_counted_apart():
    rows = [row("SH", vc, 100.0, phi, quake=False) for vc in (0.06, 0.6, 6.0)
            for phi in (0.60, 0.62, 0.64)]
    S = study(rows, [phic("SH", vc, 1, 0.58) for vc in (0.06, 0.6, 6.0)])
    r100 = only(R.r1_8b(S, "inner"), U="100")
    assert r100.verdict == R.DISAGREES and r100.role == "superseded by R1.8b.1"
    assert R.counts([r100])[R.DISAGREES] == 0
    assert R.r1_8d(S, "inner")[0].verdict == R.NOT_REACHED      # 9 runs < 10


def test_report_rewrites_only_generated_parts(tmp_path):
    from stribeck_study import report
    t = tmp_path / "tables"
    t.mkdir()
    rows = R.r1_2b(study([], [phic("CH", 0.001, 1, 0.631, 0.004)]), "inner")
    T.write_claims(rows, t / "claims.tsv")
    (t / "claims-56a7c85.tsv").write_text("# claim\tpaper\tours\terr\tverdict\tcommand\tnote\n"
                                          "x\t1\t1\t0\tagrees\tc\tn\n")
    (t / "phic.tsv").write_text("# model\tmu0\tVc\tlambda_SH\tU\tscene\tN\tconvention\tphi_c\terr\t"
                                "significance\truns\tprep\tcampaign\trule\tpaper\tsource\tverdict\t"
                                "status\n")
    md = tmp_path / "results.md"
    md.write_text("hand text 1\n<!-- generated: counts -->\nstale\n<!-- end -->\nhand text 2\n")
    report.rewrite(str(md), str(t))
    once = md.read_text()
    assert "stale" not in once and once.startswith("hand text 1\n") and \
        once.endswith("<!-- end -->\nhand text 2\n")
    assert "| now, rule set R1 (primary rows: inner, N = 500) | 1 | 0 |" in once
    report.rewrite(str(md), str(t))
    assert md.read_text() == once


def test_table1_cases_by_their_contact():
    ph = [phic("SH", 0.6, 1, 0.585, 0.004), phic("SH", 0.6, 1, 0.583, 0.004, Kn="1.5e+06"),
          phic("SH", 6.0, 1, 0.595, 0.004)]
    S = study([], ph)
    # the case-1 row (Kn 0.15 MPa) is not the default SH Vc 0.6 (the 0.586 pair)
    assert only(R.r1_2b(S, "inner"), models="SH Vc 0.6").ours == "0.585"
    rows = {r.claim.split(":")[0]: r for r in R.r1_3a(S, "inner")}
    assert rows["Table 1 case 1"].verdict == R.AGREES and rows["Table 1 case 1"].ours == "0.583"
    assert rows["Table 1 case 2"].verdict == R.DISAGREES          # 0.595 +- 0.004 vs 0.583
    assert rows["Table 1 case 4"].verdict == R.NOT_REACHED
    b = {r.claim: r for r in R.r1_3b(S, "inner")}
    assert b["Table 1 cases 1 and 2: same phi_c"].verdict == R.DISAGREES   # 0.012 +- 0.0057
    assert b["Table 1 cases 3 and 4: same phi_c"].verdict == R.NOT_REACHED


def test_r13d_diagnostic_judged_only_when_complete(tmp_path):
    """R1.3d: case 1 at U 0.316 against case 2 at U 1; not-reached until its campaign's
    every run has a row, then agrees / disagrees by the pull; counted apart (diagnostic)."""
    cdir = tmp_path / "table1-case1-quick-U0.316"
    cdir.mkdir()
    (cdir / "campaign.yaml").write_text(
        "scene: quick\nphi: [0.55, 0.56, 0.57]\nseeds: [1, 2]\nU: [0.316]\n"
        "strain_transient: 0.2\nstrain_sample: 0.8\nmaterials:\n"
        "  sh-case1: {model: sh, mu0: 1, Vc: 0.6, Kn: 1.5e6, kt: 1.5e6, gamman: 1.5e5}\n")
    case2 = phic("SH", 6.0, 1, 0.5816, 0.0034)

    def verdict(value, runs, err=0.003, status="ok"):
        c1 = dict(phic("SH", 0.6, 0.316, value, err, status=status, Kn="1.5e+06"), runs=str(runs))
        rows = R.r1_3d(study([], [case2, c1]), "inner", cdir=str(cdir))
        assert len(rows) == 1 and rows[0].role == "diagnostic"
        return rows[0]

    assert verdict(0.5816, 5).verdict == R.NOT_REACHED         # 5 of 6 runs: not judged
    assert "5 of 6 runs" in verdict(0.5816, 5).note
    assert verdict(0.584, 6).verdict == R.AGREES               # +0.0024, se 0.0045
    assert verdict(0.5944, 6).verdict == R.DISAGREES           # +0.0128: z 2.8
    nopeak = verdict(None, 6, status="NoPeakError: no significant peak: best candidate 0.55")
    assert nopeak.verdict == R.DISAGREES and nopeak.ours == "no significant peak"
    assert verdict(None, 6, status="InsufficientDataError: x").verdict == R.NOT_REACHED
    assert R.counts(R.r1_3d(study([], [case2, dict(phic("SH", 0.6, 0.316, 0.584, Kn="1.5e+06"),
                                                    runs="6")]), "inner", cdir=str(cdir))) == \
        {v: 0 for v in R.VERDICTS}


def test_phic_row_takes_the_scan_not_a_shorter_campaign():
    # a campaign of two phi (a longer window) before the scan in phic.tsv must not shadow it:
    # the first match has no phi_c, the scan of 39 runs has one
    window = dict(phic("SH", 0.06, 1, None), runs="4", campaign="window")
    scan = dict(phic("SH", 0.06, 1, 0.5825), runs="39", campaign="scan")
    S = study([], [window, scan])
    assert S.phic_row("SH", 0.06, 1, "inner")["campaign"] == "scan"
    S = study([], [scan, window])
    assert S.phic_row("SH", 0.06, 1, "inner")["campaign"] == "scan"
    assert S.phic_row("SH", 0.6, 1, "inner") is None


def test_findings_report_counts_each_convention_and_both():
    from stribeck_study import report
    rows = [dict(finding=f, role="primary", convention=c, verdict=v, fig="1", claim="c",
                 source="1", paper="p", ours="0.6", err="0.003")
            for f, vi, vc in (("F1", "agrees", "agrees"), ("F2", "agrees", "disagrees"),
                              ("F10", "not-reached", "not-reached"))
            for c, v in (("inner", vi), ("centre", vc))]
    out = report.findings_counts(rows)
    assert out[2] == "| inner | 2 | 0 | 0 | 0 | 1 | 0 | 3 |"
    assert out[3] == "| centre | 1 | 1 | 0 | 0 | 1 | 0 | 3 |"
    assert out[4] == "| the same verdict in both | 1 | 0 | 0 | 0 | 1 | 0 | 2 |"
    assert out[-1] == "Verdicts that differ between the conventions: F2 (agrees inner, disagrees centre)."
    table = report.findings(rows)
    assert len(table) == 2 + 3 and "| F2 | 1 | c (1) | p | 0.6 +- 0.003 | **agrees** |" in table[3]
