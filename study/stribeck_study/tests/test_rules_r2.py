"""Rule set R2 (study/rules.md) on synthetic studies whose right verdicts are known: each
verdict kind, equivalence that noise can only make inconclusive, both conventions, the
every-seed combination, not-reached for missing rows and for a missing detector Q2; and the
pooled phi_c estimator against phic.tsv on the committed rows."""

import math
import os

import numpy as np
import pytest

from stribeck_analysis import quake as qk
from stribeck_analysis.curves import curves
from stribeck_analysis.tables import TableRun

from stribeck_study import data as D
from stribeck_study import rules as R
from stribeck_study import rules_r2 as Q
from stribeck_study.tests.test_rules import phic, row, study

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")


def by_conv(rows):
    assert [r.convention for r in rows] == list(D.CONVENTIONS)
    return {r.convention: r for r in rows}


def fixed_phic(monkeypatch, table):
    """Replace the pooled estimator by ``{(model, value, U, conv): state}``."""
    def fake(S, model, v, U, conv, extra=(), contact=None):
        return table.get((model, float(v), float(U), conv), ("missing", "no scan"))
    monkeypatch.setattr(Q, "pooled_phic", fake)


# ---- R2.0 statistics ----------------------------------------------------------------------------

def test_equivalence_two_one_sided_at_1645():
    assert Q.equiv(0.002, 0.003, 0.0105) == Q.AGREES          # 0.002 + 0.0049 <= 0.0105
    assert Q.equiv(0.002, 0.006, 0.0105) == Q.INCONCLUSIVE
    assert Q.equiv(-0.03, 0.005, 0.0105) == Q.DISAGREES       # either sign
    assert Q.equiv(0.03, 0.005, 0.0105) == Q.DISAGREES
    assert Q.differs(0.03, 0.005, 0.0105) == Q.AGREES
    assert Q.differs(0.002, 0.003, 0.0105) == Q.DISAGREES


@pytest.mark.parametrize("d", [0.0, 0.004, 0.009, 0.02, 0.05])
def test_more_noise_never_makes_an_agreement(d):
    seen = [Q.equiv(d, s, 0.0105) for s in np.linspace(0, 0.05, 200)]
    # along increasing s: once not agrees, never agrees again; disagrees turns inconclusive
    first_not = next((i for i, v in enumerate(seen) if v != Q.AGREES), len(seen))
    assert Q.AGREES not in seen[first_not:]
    assert seen[-1] == Q.INCONCLUSIVE


def test_about_and_every_seed():
    assert Q.about(5.0, 0.1, 4.5, 5.5) == Q.AGREES
    assert Q.about(24, 11, 4.5, 5.5) == Q.DISAGREES           # R1 accepted it
    assert Q.about(6.0, 1.0, 4.5, 5.5) == Q.INCONCLUSIVE
    assert Q.about(3.0, 0.2, 4.5, 5.5) == Q.DISAGREES
    assert Q.combine_runs([Q.AGREES] * 3) == Q.AGREES
    assert Q.combine_runs([Q.AGREES, Q.AGREES, Q.DISAGREES]) == Q.INCONCLUSIVE
    assert Q.combine_runs([Q.AGREES, Q.DISAGREES, Q.DISAGREES]) == Q.DISAGREES
    assert Q.seed_log_mean([5.0, 5.0], [0.01, 0.01]) is None   # fewer than 3 seeds


# ---- phi_c values: both conventions, noise, no peak, missing rows ---------------------------------

def test_phic_value_both_conventions(monkeypatch):
    fixed_phic(monkeypatch, {("CH", 0.2, 0.1, "inner"): ("found", 0.606, 0.002, None),
                             ("CH", 0.2, 0.1, "centre"): ("found", 0.585, 0.002, None)})
    got = by_conv(Q.f2(study([], [])))
    assert got["inner"].verdict == Q.AGREES and got["centre"].verdict == Q.DISAGREES
    assert got["inner"].role == "primary" and got["centre"].role == "primary"


def test_phic_value_noise_gives_inconclusive_not_agrees(monkeypatch):
    for err, want in ((0.001, Q.AGREES), (0.006, Q.INCONCLUSIVE), (0.05, Q.INCONCLUSIVE)):
        fixed_phic(monkeypatch, {("CH", 0.2, 0.1, c): ("found", 0.609, err, None)
                                 for c in D.CONVENTIONS})
        assert {r.verdict for r in Q.f2(study([], []))} == {want}, err
    # a clear disagreement with more noise becomes inconclusive, never agrees
    for err, want in ((0.002, Q.DISAGREES), (0.02, Q.INCONCLUSIVE)):
        fixed_phic(monkeypatch, {("CH", 0.2, 0.1, c): ("found", 0.580, err, None)
                                 for c in D.CONVENTIONS})
        assert {r.verdict for r in Q.f2(study([], []))} == {want}, err


def test_phic_value_no_peak_and_missing(monkeypatch):
    fixed_phic(monkeypatch, {("SH", 0.06, 1.0, c): ("no-peak", "no significant peak", None)
                             for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f6(study([], []))} == {Q.DISAGREES}
    assert {r.verdict for r in Q.f7(study([], []))} == {Q.NOT_REACHED}


def test_f4_waits_for_the_fine_grid(monkeypatch):
    fixed_phic(monkeypatch, {("CH", 1.0, 0.1, c): ("found", 0.585, 0.002, None)
                             for c in D.CONVENTIONS})
    ctx = Q.Ctx(progress={Q.CH1FINE: (3, 12)})
    rows = Q.f4(study([], []), ctx)
    assert {r.verdict for r in rows} == {Q.NOT_REACHED}
    assert "phic-quick-U0.1-ch1fine: 3 of 12 runs" in rows[0].note
    ctx = Q.Ctx(progress={Q.CH1FINE: (12, 12)})
    assert {r.verdict for r in Q.f4(study([], []), ctx)} == {Q.AGREES}


def test_monotone_drop(monkeypatch):
    vals = {0.001: 0.630, 0.2: 0.607, 0.5: 0.586, 1.0: 0.560}
    fixed_phic(monkeypatch, {("CH", m, 0.1, c): ("found", v, 0.002, None)
                             for m, v in vals.items() for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f10(study([], []))} == {Q.AGREES}
    vals[0.5] = 0.640          # a step rises by far more than the margin
    fixed_phic(monkeypatch, {("CH", m, 0.1, c): ("found", v, 0.002, None)
                             for m, v in vals.items() for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f10(study([], []))} == {Q.DISAGREES}
    fixed_phic(monkeypatch, {("CH", 0.001, 0.1, c): ("found", 0.63, 0.002, None)
                             for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f10(study([], []))} == {Q.NOT_REACHED}


def test_speed_independence_two_decades(monkeypatch):
    rows = [row("SH", 6e-5, u, 0.6) for u in (0.01, 1.0)]
    S = study(rows, [])
    table = {("SH", 6e-5, 1.0, c): ("found", 0.628, 0.002, None) for c in D.CONVENTIONS}
    table.update({("SH", 6e-5, 0.01, c): ("found", 0.627, 0.002, None) for c in D.CONVENTIONS})
    fixed_phic(monkeypatch, table)
    assert {r.verdict for r in Q.f15(S)} == {Q.AGREES}
    table.update({("SH", 6e-5, 0.01, c): ("found", 0.600, 0.002, None) for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f15(S)} == {Q.DISAGREES}
    # only U = 1: no material spans two decades
    fixed_phic(monkeypatch, {("SH", 6e-5, 1.0, c): ("found", 0.628, 0.002, None)
                             for c in D.CONVENTIONS})
    assert {r.verdict for r in Q.f15(study([row("SH", 6e-5, 1.0, 0.6)], []))} == {Q.NOT_REACHED}


# ---- identity, slopes ----------------------------------------------------------------------------

def test_identity():
    ch = [row("CH", 1.0, 1.0, phi, seed) for phi in (0.56, 0.58, 0.60) for seed in (1, 2)]
    sh = [dict(r, model="SH", mu0=1.0, Vc=6000.0, run="sh" + r["run"]) for r in ch]
    assert {r.verdict for r in Q.f8(study(ch + sh, []))} == {Q.IDENTITY}
    assert {r.verdict for r in Q.f8(study(ch, []))} == {Q.NOT_REACHED}


def pair_0630(slope=1.78, se_rel=0.01, speeds=(0.01, 1.0, 100.0), jitter=0.0):
    rows = []
    for i, u in enumerate(speeds):
        for phi in (0.58, 0.59, 0.60):
            # +j, -j, +j decades: the slope stays, the scatter about the line grows
            s = 1e-6 * (u ** slope) * (1 + phi) * 10 ** (jitter * (-1) ** i)
            rows.append(row("CH", 0.001, u, phi, sigma=s, se_rel=se_rel))
        rows.append(row("CH", 0.001, u, 0.62, sigma=1e-3 * u ** 0.01, se_rel=se_rel))
    return study(rows, [phic("CH", 0.001, 1, 0.630, conv=c) for c in D.CONVENTIONS])


def test_slope_verdicts_and_noise():
    assert {r.verdict for r in Q.f19(pair_0630(1.78))} == {Q.AGREES}
    assert {r.verdict for r in Q.f19(pair_0630(1.2))} == {Q.DISAGREES}
    # scatter about the line inflates the slope's error: an agreement turns inconclusive
    assert {r.verdict for r in Q.f19(pair_0630(1.78, jitter=0.3))} == {Q.INCONCLUSIVE}
    assert {r.verdict for r in Q.f19(pair_0630(1.78, speeds=(1.0, 10.0)))} == {Q.NOT_REACHED}


# ---- quaking: Q2 missing, Q2 present, every seed ---------------------------------------------------

def fig7_study(quakes=(True, True, True), ratio=5.0, seeds=(3, 4, 5), I_sh=3.05e-5):
    rows, series = [], {}
    for s, q in zip(seeds, quakes):
        sh = row("SH", 0.06, 0.01, 0.61, seed=s, sigma=1e-5, I=I_sh)
        ch = row("CH", 0.2, 0.01, 0.61, seed=s, sigma=1e-5 * ratio, I=1.35e-5)
        rows += [sh, ch]
        series[sh["run"]], series[ch["run"]] = q, False   # what the fake vote returns
    S = D.Study("quick", rows, [], series, ["synthetic"])
    return S


def fake_q2(monkeypatch):
    monkeypatch.setattr(qk, "Q2", dict(k=10, frac=0.1, min_rate=12, asym=3), raising=False)
    monkeypatch.setattr(qk, "vote", lambda run, **kw: run, raising=False)


def test_quaking_findings_wait_for_q2(monkeypatch):
    monkeypatch.delattr(qk, "Q2", raising=False)
    S = fig7_study()
    for fn in (Q.f30, Q.f31, Q.f33, Q.f34, Q.f35, Q.f36, Q.f38):
        rows = fn(S)
        assert {r.verdict for r in rows} == {Q.NOT_REACHED}, fn.__name__
        assert "Q2 not calibrated" in rows[0].note


def test_quaking_every_seed(monkeypatch):
    fake_q2(monkeypatch)
    assert {r.verdict for r in Q.f30(fig7_study((True, True, True)))} == {Q.AGREES}
    assert {r.verdict for r in Q.f30(fig7_study((True, True, False)))} == {Q.INCONCLUSIVE}
    assert {r.verdict for r in Q.f30(fig7_study((True, False, False)))} == {Q.DISAGREES}
    assert {r.verdict for r in Q.f31(fig7_study())} == {Q.AGREES}      # CH never quakes
    # a seed missing, or a run off the paper's I: not reached
    assert {r.verdict for r in Q.f30(fig7_study(seeds=(3, 4)))} == {Q.NOT_REACHED}
    off = Q.f30(fig7_study(I_sh=1e-3))
    assert {r.verdict for r in off} == {Q.NOT_REACHED} and "off-point" in off[0].note


def test_quaking_at_u100(monkeypatch):
    fake_q2(monkeypatch)
    rows = [row("SH", 0.6, 100.0, 0.58 + 0.002 * i, seed=1) for i in range(10)]
    S = D.Study("quick", rows, [], {r["run"]: False for r in rows}, ["synthetic"])
    assert {r.verdict for r in Q.f36(S)} == {Q.AGREES}
    S.series.update({r["run"]: True for r in rows[:3]})
    assert {r.verdict for r in Q.f36(S)} == {Q.DISAGREES}
    # held-out seeds are never read
    rows = [dict(r, seed=21) for r in rows]
    S = D.Study("quick", rows, [], {r["run"]: True for r in rows}, ["synthetic"])
    assert {r.ours for r in Q.f36(S)} == {"0 of 0 quake"}


def test_stress_ratio_over_seeds():
    assert {r.verdict for r in Q.f32(fig7_study(ratio=5.0))} == {Q.AGREES}
    assert {r.verdict for r in Q.f32(fig7_study(ratio=2.0))} == {Q.DISAGREES}
    got = Q.f32(fig7_study(seeds=(3, 4)), Q.Ctx(progress={Q.SEED3: (0, 14), Q.FIG7: (0, 4)}))
    assert {r.verdict for r in got} == {Q.NOT_REACHED}


# ---- pooled phi_c -----------------------------------------------------------------------------------

def scan(campaign, phis, seeds, peak=0.60):
    rng = np.random.default_rng(abs(hash(campaign)) % 2 ** 32)
    return [row("CH", 0.2, 0.1, phi, seed=s, campaign=campaign, strain_window=0.5, lambda_SH=math.inf,
                xi_Z=0.05 + 0.5 * math.exp(-((phi - peak) / 0.008) ** 2) + 0.005 * rng.standard_normal())
            for phi in phis for s in seeds]


def test_pooled_phic_pools_scans_only():
    grid = [0.57 + 0.01 * i for i in range(7)]
    a = scan("scan-a", grid, (1, 2))
    b = scan("scan-b", grid, (3,))
    two = scan("two-phi", (0.59, 0.61), (4,))       # not a scan: never stands for a phi_c
    held = scan("held", grid, (21,))                # calibration seeds
    S = study(a + b + two + held, [])
    pooled = Q.pooled_rows(S, "CH", 0.2, 0.1)
    assert {r["campaign"] for r in pooled} == {"scan-a", "scan-b"}
    st = Q.pooled_phic(S, "CH", 0.2, 0.1, "centre")
    want = curves([TableRun(r) for r in a + b], "centre")[0].phic
    assert st[0] == "found" and st[1] == pytest.approx(want.value) and abs(st[1] - 0.60) < 0.01
    # the campaign R2 names as pooled with a scan joins it
    assert {r["campaign"] for r in Q.pooled_rows(S, "CH", 0.2, 0.1, ("two-phi",))} == \
        {"scan-a", "scan-b", "two-phi"}


@pytest.mark.skipif(not os.path.isfile(os.path.join(TOP, "study", "tables", "phic.tsv")),
                    reason="needs the committed tables")
def test_pooled_phic_reproduces_phic_tsv():
    """Until a material has two scan campaigns, its pooled phi_c is its campaign's."""
    S = D.load(TOP, "quick")
    for model, v, u in (("CH", 0.001, 0.1), ("CH", 0.5, 0.1), ("SH", 0.06, 1.0)):
        for conv in D.CONVENTIONS:
            r = S.phic_row(model, v, u, conv)
            st = Q.pooled_phic(S, model, v, u, conv)
            assert st[0] == "found", (model, v, u, conv, st)
            assert f"{st[1]:.6g}" == r["phi_c"] and f"{st[2]:.6g}" == r["err"]


# ---- the finding column -------------------------------------------------------------------------------

def test_finding_of_r1_rows():
    def r1(rule, models="-", U="1", claim="", N=500):
        return R.Row(rule, "-", claim, "-", "-", "-", "-", "-", models, "-", U, N)
    assert Q.finding_of(r1("R1.2b", "CH mu0 0.2", "0.1")) == "F2"
    assert Q.finding_of(r1("R1.2b", "CH mu0 0.2", "1")) == "F16"      # another speed
    assert Q.finding_of(r1("R1.2b", "SH Vc 0.06", "1")) == "F6"
    assert Q.finding_of(r1("R1.1a", "SH Vc 0.06", "0.01")) == "F9"
    assert Q.finding_of(r1("R1.1a", "SH Vc 6e+04", "1")) == "F9"
    assert Q.finding_of(r1("R1.2b", "SH Vc 6000", "1")) == "F8"
    assert Q.finding_of(r1("R1.4a", claim="regime-A slope, pair 0.586 (two-phi)")) == "F22"
    assert Q.finding_of(r1("R1.4d", claim="SH indistinguishable from CH, pair 0.585")) == "F8"
    assert Q.finding_of(r1("R1.7f")) == "F32"
    assert Q.finding_of(r1("R1.2j")) == "-"
    assert Q.finding_of(r1("R1.2b", "CH mu0 0.2", "1", N=2000)) == "-"


def test_ch_smooth_with_clopper_pearson(monkeypatch):
    fake_q2(monkeypatch)
    fixed_phic(monkeypatch, {("CH", 0.2, 0.1, c): ("found", 0.58, 0.002, None)
                             for c in D.CONVENTIONS})

    def S(n, k):
        rows = [row("CH", 0.2, 0.1, 0.60, seed=i + 1, I=1e-4) for i in range(n)]
        return D.Study("quick", rows, [], {r["run"]: i < k for i, r in enumerate(rows)},
                       ["synthetic"])
    assert {r.verdict for r in Q.f38(S(30, 0))} == {Q.AGREES}
    assert {r.verdict for r in Q.f38(S(30, 15))} == {Q.DISAGREES}
    assert {r.verdict for r in Q.f38(S(3, 0))} == {Q.INCONCLUSIVE}     # too few runs


def test_quaking_below_phic(monkeypatch):
    fake_q2(monkeypatch)
    fixed_phic(monkeypatch, {("SH", 0.06, 1.0, c): ("found", 0.60, 0.002, None)
                             for c in D.CONVENTIONS})
    rows = [row("SH", 0.06, 1.0, phi) for phi in (0.55, 0.62)]
    S = D.Study("quick", rows, [], {rows[0]["run"]: False, rows[1]["run"]: True}, ["s"])
    assert {r.verdict for r in Q.f33(S)} == {Q.AGREES}
    S.series[rows[0]["run"]] = True
    assert {r.verdict for r in Q.f33(S)} == {Q.DISAGREES}
