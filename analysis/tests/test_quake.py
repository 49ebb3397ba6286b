import os

import numpy as np
import pytest
from scipy.signal import lfilter

from fixturegen import FIXTURES, sawtooth
from stribeck_analysis.readers import load_run
from stribeck_analysis.quake import ccdf, detect_quakes, run_quakes, step_noise


@pytest.mark.parametrize("n_drops", [1, 2, 5, 12, 30])
@pytest.mark.parametrize("noise", [0.0, 1.0, 3.0])
def test_sawtooth_n_drops_n_events(n_drops, noise):
    rng = np.random.default_rng(n_drops)
    y = sawtooth(3000, n_drops, 1000.0, 1300.0) + noise * rng.standard_normal(3000)
    strain = np.linspace(0.2, 0.6, 3000)
    q = detect_quakes(y, strain)
    assert q.n_events == n_drops
    assert np.allclose(q.sizes, 300, atol=6 * noise + 300 / (3000 / n_drops) + 1e-9)
    assert q.rate == pytest.approx(n_drops / 0.4)
    assert q.quaking == (n_drops >= 3)


def test_irregular_drops_spread_over_samples():
    rng = np.random.default_rng(11)
    n, at = 4000, [300, 900, 1000, 2200, 3100, 3500]
    sizes = [100.0, 150.0, 90.0, 200.0, 120.0, 130.0]
    d = np.full(n, 0.25) + 0.5 * rng.standard_normal(n)
    for a, size in zip(at, sizes):
        d[a:a + 3] -= size / 3                  # each drop takes three samples ...
    d[2202] += 200 / 3                          # ... one pauses for a sample, then goes on
    d[2203] -= 200 / 3
    y = 1000 + np.cumsum(np.concatenate([[0], d]))
    q = detect_quakes(y)
    assert q.n_events == 6
    assert [e.peak for e in q.events] == at
    assert [e.trough for e in q.events] == [303, 903, 1003, 2204, 3103, 3503]
    assert q.sizes == pytest.approx(sizes, abs=4)


def test_small_drops_below_fraction_are_not_quakes():
    rng = np.random.default_rng(3)
    y = sawtooth(3000, 8, 1000.0, 1015.0) + 0.1 * rng.standard_normal(3000)  # 1.5 % drops
    assert detect_quakes(y).n_events == 0
    assert detect_quakes(y, frac=0.01).n_events == 8


def test_drop_below_noise_threshold_is_ignored():
    rng = np.random.default_rng(5)
    y = sawtooth(3000, 4, 1000.0, 1100.0) + 10.0 * rng.standard_normal(3000)
    q = detect_quakes(y)                       # drops 100 = 7 step-noise units < 10
    assert q.noise == pytest.approx(10 * np.sqrt(2), rel=0.1) and q.n_events == 0


@pytest.mark.parametrize("kind", ["white", "walk", "ar1_0.5", "ar1_0.99"])
def test_smooth_noise_gives_no_events(kind):
    total = 0
    for seed in range(25):
        e = np.random.default_rng(seed).standard_normal(5000)
        y = {"white": e, "walk": np.cumsum(e), "ar1_0.5": lfilter([1], [1, -0.5], e),
             "ar1_0.99": lfilter([1], [1, -0.99], e)}[kind]
        total += detect_quakes(100 + y, frac=0.0).n_events    # noise threshold alone
    assert total == 0


def test_step_noise_of_white_noise():
    e = np.random.default_rng(1).standard_normal(20000)
    assert step_noise(3 * e) == pytest.approx(3 * np.sqrt(2), rel=0.03)


def test_run_quakes_uses_window_only():
    run = load_run(os.path.join(FIXTURES, "sh_quake"))
    q = run_quakes(run)                       # the transient has 2 more drops
    assert q.n_events == 6 and q.quaking
    assert q.rel_sizes == pytest.approx(400 / 1400, abs=0.02)
    assert run_quakes(load_run(os.path.join(FIXTURES, "ch_smooth"))).n_events == 0


def test_ccdf():
    s, p = ccdf([3.0, 1.0, 2.0, 2.0])
    assert s.tolist() == [1, 2, 2, 3] and p.tolist() == [1.0, 0.75, 0.5, 0.25]


def test_collisional_bursts_are_not_quakes():
    # sudden rises as often as sudden drops (impact bursts of a collisional flow): many
    # drop events, but no time asymmetry, so no quaking verdict
    rng = np.random.default_rng(11)
    y = np.full(1000, 1000.0) + rng.normal(0, 5, 1000)
    for i in range(40, 1000, 50):
        y[i:i + 3] += 400.0                 # up in one step, down in one step three later
    q = detect_quakes(y)
    assert q.n_events >= 15 and q.n_rises >= 15
    assert not q.quaking
    assert detect_quakes(y, asym=0.5).quaking     # without the asymmetry rule it would quake


def test_sawtooth_has_no_sudden_rises():
    y = sawtooth(1000, 8, 800.0, 1200.0) + np.random.default_rng(2).normal(0, 2, 1000)
    q = detect_quakes(y)
    assert q.n_events == 8 and q.n_rises == 0 and q.quaking


def test_min_rate_holds_windows_to_a_rate():
    # 8 drops over a strain of 0.4: 20 per unit strain
    y = sawtooth(2000, 8, 800.0, 1200.0) + np.random.default_rng(4).normal(0, 2, 2000)
    strain = np.linspace(0.2, 0.6, 2000)
    assert detect_quakes(y, strain, min_rate=19.0).quaking
    assert not detect_quakes(y, strain, min_rate=21.0).quaking     # needs ceil(8.4) = 9
    assert detect_quakes(y, strain, min_rate=0.0, min_events=8).quaking


class _Run:
    """The part of readers.Run that quake.vote reads."""

    def __init__(self, cols, n):
        self.series = dict(cols, v_strain=np.linspace(0.0, 0.5, n))
        self.window = slice(0, n)

    def signal(self, name):
        col = f"v_{name}"
        if col not in self.series:
            raise ValueError(col)
        return self.series[col]


def test_vote_two_of_three_and_missing_energy():
    from stribeck_analysis.quake import vote
    n, rng = 2000, np.random.default_rng(8)
    quake = sawtooth(n, 10, 800.0, 1200.0) + rng.normal(0, 2, n)
    smooth = 1000.0 + rng.normal(0, 2, n)
    v = vote(_Run(dict(v_szz=quake, v_Z=quake / 200, v_eel=smooth), n))
    assert v.quaking is True and not v.missing and v.by["eel"].quaking is False
    v = vote(_Run(dict(v_szz=quake, v_Z=smooth / 200, v_eel=smooth), n))
    assert v.quaking is False
    v = vote(_Run(dict(v_szz=quake, v_Z=quake / 200, v_eel=np.zeros(n)), n))
    assert v.quaking is None and v.missing == ("eel",) and "eel missing" in v.detail
