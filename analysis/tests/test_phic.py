import math

import numpy as np
import pytest

from stribeck_analysis.phic import (AmbiguousPeakError, InsufficientDataError, NoPeakError,
                                    PhiC, XiTable, find_phic, null_threshold, phic_samples_needed,
                                    seeds_needed, xi_table)

PHI = np.round(np.arange(0.570, 0.6451, 0.005), 6)


def peak(phi, p0, w=0.01, skew=1.0, base=0.02, height=0.1):
    wid = np.where(phi < p0, w, skew * w)
    return base + height * np.exp(-((phi - p0) / wid) ** 2)


def table(x, se=1e-4, n=4):
    x = np.asarray(x, float)
    return XiTable(PHI[:len(x)], x, np.full(len(x), se), np.full(len(x), n),
                   np.full(len(x), se * math.sqrt(n)))


def samples(p0, n_samples, noise, seed, **kw):
    """n_samples noisy xi_Z values per phi (seeds x window pieces)."""
    rng = np.random.default_rng(seed)
    phi = np.repeat(PHI, n_samples)
    return phi, peak(phi, p0, **kw) + noise * rng.standard_normal(len(phi))


def test_parabola_vertex_exact():
    x = 1 - ((PHI - 0.6112) / 0.05) ** 2
    res = find_phic(table(x))
    assert res.value == pytest.approx(0.6112, abs=1e-12)


def test_known_peak_from_noisy_seeds_within_error():
    for seed in range(5):
        phi, xi = samples(0.6073, 8, 0.004, seed)
        res = find_phic(xi_table(phi, xi))
        assert res.err_spacing == pytest.approx(0.0025)
        assert abs(res.value - 0.6073) <= res.err
        assert res.significance > 10 and res.n_samples == 8


def test_skewed_peak_interpolation_error_bound():
    worst = max(abs(find_phic(table(peak(PHI, p0, w=0.008, skew=2))).value - p0)
                for p0 in np.linspace(0.600, 0.610, 41))
    assert 0.2 * 0.005 < worst <= 0.35 * 0.005      # the number quoted in phic's doc


def test_significance_is_two_sided_prominence():
    res = find_phic(table([1.0, 2.0, 3.0, 2.5, 2.0], se=0.1))
    assert res.significance == pytest.approx(1.0 / math.hypot(0.1, 0.1))  # right side
    assert res.err == pytest.approx(math.hypot(res.err_stat, 0.0025))
    # linear propagation through the 3-point interpolation, valid at this small noise
    h, a, b = 0.005, 1.0 / 0.005, -0.5 / 0.005
    dt_da, dt_db = -b / (a - b) ** 2, a / (a - b) ** 2
    grad = h * np.array([-dt_da / h, dt_da / h - dt_db / h, dt_db / h])
    assert res.err_stat == pytest.approx(0.1 * np.linalg.norm(grad), rel=0.1)


def test_dominance_rule():
    # peaks of significance 14.1 (left) and 8.5 (right), then 14.1 and 4.2
    base = [1.0, 2.0, 3.0, 1.0, 1.6, 2.2, 1.0]
    listing = r"ambiguous peaks.*phi=0\.579\d \(sig 14\.1\), phi=0\.594\d \(sig 8\.5\)"
    with pytest.raises(AmbiguousPeakError, match=listing):
        find_phic(table(base, se=0.1))
    res = find_phic(table([1.0, 2.0, 3.0, 1.0, 1.3, 1.6, 1.0], se=0.1))
    assert res.value == pytest.approx(0.58, abs=0.0025)
    assert [round(s, 2) for _, s in res.candidates] == [14.14, 4.24]


def test_insignificant_peak():
    with pytest.raises(NoPeakError, match="no significant peak"):
        find_phic(table([1.0, 1.1, 1.25, 1.1, 1.0], se=0.1))


def test_monotonic_has_no_peak():
    with pytest.raises(NoPeakError, match="maximum at the highest phi"):
        find_phic(table(np.linspace(0.01, 0.1, 8)))


def test_one_sample_per_phi_is_refused():
    with pytest.raises(InsufficientDataError, match="only one xi_Z sample"):
        find_phic(xi_table(PHI, peak(PHI, 0.607)))


def test_one_noisy_seed_refused_many_seeds_found():
    """The trial of the brief: with one seed the halves scatter like neighbouring phi.

    With 2 samples per phi the rule must mostly refuse, and whatever it accepts must lie
    within its error; with 200 samples it must always find phi_c to better than 0.004.
    """
    p0, noise = 0.6048, 0.08               # per-sample noise ~ peak height
    refused, pulls = 0, []
    for seed in range(20):
        phi, xi = samples(p0, 2, noise, seed, w=0.015)
        try:
            res = find_phic(xi_table(phi, xi))
            pulls.append((res.value - p0) / res.err)
        except (NoPeakError, AmbiguousPeakError):
            refused += 1
    assert refused >= 8 and max(map(abs, pulls)) <= 2
    for seed in range(5):
        phi, xi = samples(p0, 200, noise, seed, w=0.015)
        res = find_phic(xi_table(phi, xi))
        assert abs(res.value - p0) <= res.err < 0.004


def test_error_is_honest_when_peak_node_hops():
    """Noisy but significant peaks: the bootstrap error covers the true phi_c."""
    pulls = []
    for seed in range(40):
        phi, xi = samples(0.6048, 4, 0.03, seed, w=0.02)
        try:
            res = find_phic(xi_table(phi, xi))
        except (AmbiguousPeakError, NoPeakError):   # 2 of 40 below the 1 % noise threshold
            continue
        pulls.append((res.value - 0.6048) / res.err)
    assert len(pulls) >= 30
    assert np.mean(np.abs(pulls) <= 1) >= 0.68 and max(map(abs, pulls)) < 3


def test_seeds_needed_scaling():
    assert seeds_needed(0.02, 0.005) == 16
    assert seeds_needed([0.01, 0.03], 0.01).tolist() == [1, 9]
    phi, xi = samples(0.6073, 8, 0.004, 0)
    tab = xi_table(phi, xi)
    res = find_phic(tab)
    quad = find_phic(XiTable(tab.phi, tab.mean, tab.se / 2, tab.n * 4, tab.std))
    assert quad.err_stat == pytest.approx(res.err_stat / 2, rel=0.1)       # 1/sqrt(n)
    made = PhiC(0.6, math.hypot(0.002, 0.0025), 0.002, 0.0025, 10.0, [], 8)
    assert phic_samples_needed(made, 0.003) == 12        # ceil(8 * 4e-6 / 2.75e-6)
    with pytest.raises(ValueError, match="sample phi more finely"):
        phic_samples_needed(made, 0.0025)


def test_xi_table_pools_equal_phi():
    tab = xi_table([0.6, 0.6000000001, 0.61, 0.61, 0.61], [1.0, 3.0, 2.0, 2.0, 5.0])
    assert tab.phi.tolist() == [0.6, 0.61] and tab.n.tolist() == [2, 3]
    assert tab.mean.tolist() == [2.0, 3.0]
    pooled = math.sqrt((1 * 2.0 + 2 * 3.0) / 3)          # (n-1)-weighted variances
    assert tab.std[0] == pytest.approx(math.sqrt(2)) and tab.std[1] == pytest.approx(math.sqrt(3))
    assert tab.se.tolist() == pytest.approx([pooled / math.sqrt(2), math.sqrt(3) / math.sqrt(3)])


def _noise_campaign(rng, seed_spread, noise, n_phi=10, n_seeds=3):
    """Flat xi_Z of a campaign's shape: one sample per run, seeds recurring at every phi."""
    phi = np.repeat(np.round(0.55 + 0.01 * np.arange(n_phi), 6), n_seeds)
    seeds = np.tile(np.arange(1, n_seeds + 1), n_phi)
    factor = 1 + seed_spread * rng.standard_normal(n_seeds)
    xi = 0.1 * factor[seeds - 1] * (1 + noise * rng.standard_normal(len(phi)))
    return phi, xi, seeds


@pytest.mark.parametrize("seed_spread,noise", [(0.0, 0.05), (0.02, 0.01), (0.02, 0.05)])
def test_false_alarm_rate_on_pure_noise(seed_spread, noise):
    """Pure noise of a campaign's shape yields a phi_c in at most 1 % of the trials.

    10 phi x 3 seeds, one xi_Z per run; with and without seeds that sit 2 % apart at
    every phi (the case that raised the old fixed threshold of 2 to 18-23 %). 1500 trials:
    at a true rate of 1 % the count is 15 +- 3.9, so 27 (1.8 %) is a 3-sigma bound.
    """
    rng = np.random.default_rng(7)
    hits = 0
    for _ in range(1500):
        phi, xi, seeds = _noise_campaign(rng, seed_spread, noise)
        try:
            find_phic(xi_table(phi, xi, seeds=seeds))
            hits += 1
        except (NoPeakError, AmbiguousPeakError):
            pass
    assert hits <= 27


def test_seed_effects_removed_and_counted():
    """A seed 3 % high at every phi is divided out; the peak is found as without it."""
    rng = np.random.default_rng(3)
    phi = np.repeat(PHI, 3)
    seeds = np.tile([1, 2, 3], len(PHI))
    clean = peak(phi, 0.6073) * (1 + 0.01 * rng.standard_normal(len(phi)))
    biased = clean * np.where(seeds == 2, 1.03, 1.0)
    tab = xi_table(phi, biased, seeds=seeds)
    f = tab.seed_factors
    assert f[2] / f[1] == pytest.approx(1.03, rel=0.01) and f[3] / f[1] == pytest.approx(1, abs=0.01)
    assert math.prod(f.values()) == pytest.approx(1.0)
    ref = find_phic(xi_table(phi, clean, seeds=seeds))
    assert find_phic(tab).value == pytest.approx(ref.value, abs=1e-3)


def test_threshold_grows_with_the_number_of_bumps():
    """Picking the best of more candidates needs a higher threshold (look-elsewhere)."""
    few = null_threshold(table(np.zeros(6), n=3))
    many = null_threshold(table(np.zeros(16), n=3))
    assert 2.0 < few < many
