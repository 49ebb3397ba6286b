import math
import os

import numpy as np
import pytest
from scipy.signal import lfilter

from fixturegen import FIXTURES
from stribeck_analysis.readers import load_run
from stribeck_analysis.summary import (block_average, blocking_levels, naive_se,
                                       ratio_estimate, summarize)


def ar1(a, n, seed):
    rng = np.random.default_rng(seed)
    e = rng.standard_normal(n)
    e[0] /= math.sqrt(1 - a * a)          # start in the stationary state
    return lfilter([1.0], [1.0, -a], e)


def ar1_se(a, n):
    """Exact standard error of the mean of n AR(1) samples (unit innovations)."""
    var = 1 / (1 - a * a)
    g = (1 + a) / (1 - a) - 2 * a * (1 - a ** n) / (n * (1 - a) ** 2)
    return math.sqrt(var * g / n)


def test_ar1_block_error_beats_naive_and_matches_analytic():
    a, n = 0.9, 2 ** 14
    exact = ar1_se(a, n)
    ratios = []
    for seed in range(10):
        x = ar1(a, n, seed)
        est = block_average(x)
        assert est.converged
        assert est.se > 3 * naive_se(x)               # naive is ~4.4x too small
        assert 0.75 < est.se / exact < 1.25
        ratios.append(est.se / exact)
    assert abs(np.mean(ratios) - 1) < 0.1


def test_white_noise_block_error_equals_naive():
    x = np.random.default_rng(5).standard_normal(4096)
    est = block_average(x)
    assert est.converged and est.se == pytest.approx(1 / 64, rel=0.1)


def test_too_short_for_correlation_is_flagged():
    x = ar1(0.999, 256, 1)           # correlation time ~1000 samples > series
    est = block_average(x)
    assert not est.converged
    assert est.se == max(lv[2] for lv in blocking_levels(x))


def test_blocking_levels_halve():
    lv = blocking_levels(np.arange(100.0))
    assert [(b, n) for b, n, _, _ in lv] == [(1, 100), (2, 50), (4, 25), (8, 12)]


def test_ratio_estimate_delta_method():
    rng = np.random.default_rng(2)
    n = 20000
    b = 100 + rng.standard_normal(n)
    a = 30 + 2 * rng.standard_normal(n)
    est = ratio_estimate(a, b)
    assert est.value == pytest.approx(0.3, abs=0.002)
    assert est.se == pytest.approx(math.sqrt(4 + 0.09) / (100 * math.sqrt(n)), rel=0.1)
    exact = ratio_estimate(0.12 * b, b)
    assert exact.value == pytest.approx(0.12) and exact.se < 1e-12


def test_summarize_ch_fixture():
    s = summarize(load_run(os.path.join(FIXTURES, "ch_smooth")))
    p = s.params
    assert s.n_samples == 480                              # transient excluded
    assert s.szz.value == pytest.approx(5000, rel=2e-3)    # transient is 8e3..5e4
    assert s.szz_bot.value == pytest.approx(s.szz.value - 40, abs=0.01)
    assert s.szz_top.value == pytest.approx(s.szz.value + 40, abs=0.01)
    assert s.mu_eff.value == pytest.approx(0.12, rel=1e-4)
    # AR(1) noise with a = 0.8: the block error must exceed the naive one
    w = load_run(os.path.join(FIXTURES, "ch_smooth")).wall_mean("szz")[-480:]
    assert s.szz.se > 2 * naive_se(w)
    assert s.I.value == pytest.approx(p["gammadot"] / math.sqrt(s.szz.value / p["rho"]))
    assert s.sigma_star.value == pytest.approx(s.szz.value / 1.5e7)
    assert s.gdot_star == pytest.approx(p["gammadot"] / math.sqrt(1.5e7 / 1.854))
    assert s.slip == 0.0 and math.isinf(s.lambda_sh)
    z = load_run(os.path.join(FIXTURES, "ch_smooth")).series["v_Z"][-480:]
    assert s.xi_Z == pytest.approx(np.std(z, ddof=1))
    assert s.xi_Z_pieces == pytest.approx((np.std(z[:240], ddof=1), np.std(z[240:], ddof=1)))


def test_summarize_sh_dimensionless_numbers():
    s = summarize(load_run(os.path.join(FIXTURES, "sh_quake.params")))
    assert s.lambda_sh == pytest.approx(6e-4)     # the paper's pairing of Vc = 0.06
    assert s.slip == pytest.approx(s.params["gammadot"] / 0.06)
    assert s.szz.value == pytest.approx(1197.5, abs=1.0)
