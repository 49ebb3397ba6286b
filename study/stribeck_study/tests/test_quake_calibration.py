"""The calibration of Q2 (rules.md R2.Q) on series whose answer is known."""

import numpy as np

from stribeck_analysis import quake as qk
from stribeck_study import quake_calibration as qc


class Run:
    """A smooth, noisy run of three series over a strain of 0.5."""

    def __init__(self, seed, n=1000):
        rng = np.random.default_rng(seed)
        self.window = slice(0, n)
        self.series = {"v_strain": np.linspace(0.1, 0.6, n),
                       "v_szz": 1000 + rng.normal(0, 3, n), "v_Z": 5 + rng.normal(0, 0.01, n),
                       "v_eel": 50 + rng.normal(0, 0.2, n)}

    def signal(self, name):
        return self.series[f"v_{name}"]


def test_synthetic_quakes_are_found_and_smooth_runs_are_not():
    for seed in range(5):
        run = Run(seed)
        syn = qc.Synthetic(run, seed)
        assert 7 <= syn.events <= 13            # 20 per unit strain over 0.5, jittered
        v = qk.vote(syn, **qc.R1)
        assert v.quaking is True
        assert all(q.n_events >= syn.events - 1 for q in v.by.values())
        assert qk.vote(run, **qc.R1).quaking is False


def test_choice_takes_the_fewest_misses_within_the_bounds():
    rows = [(dict(model="CH", U="0.1", I="1e-4", seed=str(21 + i)), Run(i)) for i in range(4)]
    chosen, ev, points = qc.choose(rows)
    assert len(points) == 48
    assert ev[None]["false_alarm"]["vote"] == 0 and ev[None]["miss"] == 0
    # every point has no false alarm here, so the ties go to the smallest constants
    assert chosen == dict(frac=0.05, k=10.0, min_rate=6.0, asym=3.0)
    # a drop of 0.2 of the mean is missed where the floor is 0.3
    assert qc.evaluate(rows, dict(frac=0.3, k=10.0, min_rate=6.0, asym=3.0))[None]["miss"] == 1
    assert qc.verdict_per_U(ev) == {0.1: "quaking"}
