"""The readers and the summary on real outputs of examples/shear/in.shear.

Fixtures in fixtures/real/ come from the regression deck (examples/regression, quick scene,
phi 0.63, SH at Vc = inf, 1 rank, LAMMPS 4Feb2025): reg_np1_sh.params, .series and its log,
whose last line `summary: ...` is the deck's own time averages over the window.
"""
import math
import os

import pytest

from fixturegen import FIXTURES
from stribeck_analysis.readers import load_run, read_log
from stribeck_analysis.summary import summarize

PREFIX = os.path.join(FIXTURES, "real", "reg_np1_sh")


def deck_summary():
    with open(PREFIX + ".log") as f:
        line = next(ln for ln in f if ln.startswith("summary:"))
    words = line.split()[1:]
    return dict(zip(words[::2], words[1::2]))


def test_params_read_from_the_outputs():
    run = load_run(PREFIX)
    assert run["model"] == "SH"
    assert run["scene"] == "quick"
    assert run["N"] == 500
    assert math.isinf(run["Vc"])
    assert run["phi"] == pytest.approx(0.63, abs=1e-9)
    assert run["gammadot"] == pytest.approx(run["U"] / run["Z0"], rel=1e-12)


def test_summary_equals_the_decks_own_time_averages():
    s = summarize(load_run(PREFIX))
    deck = deck_summary()
    assert s.n_samples == int(deck["samples"]) == 31
    for ours, key in ((s.szz.value, "szz"), (s.sxz.value, "sxz"), (s.Z.value, "Z"),
                      (s.xi_Z, "xi_Z"), (s.mu_eff.value, "mu_eff"), (s.I.value, "I"),
                      (s.szz_bot.value, "szz_bot"), (s.szz_top.value, "szz_top")):
        assert ours == pytest.approx(float(deck[key]), rel=1e-8), key


def test_log_thermo_blocks_of_the_real_log():
    blocks = read_log(PREFIX + ".log")
    shear = [b for b in blocks if "v_strain" in b.columns]
    assert shear, "no thermo block with v_strain"
    strain = shear[0].columns["v_strain"]
    assert strain[0] == 0.0
    assert strain[-1] == pytest.approx(0.02, abs=1e-9)    # 0.005 transient + 0.015 window
    assert all(b.complete for b in blocks)
