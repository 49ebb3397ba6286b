import numpy as np
import pytest

from stribeck_analysis.statediagram import columns, state_grid


def test_state_grid_cells():
    phi = [0.58, 0.59, 0.61, 0.63, 0.63, 0.64]
    slip = [1e2, 1.15e2, 1e-1, 1e-1, 1.1e-1, 1e-3]     # 3 columns (decades 2, -1, -3)
    I = [1e-2, 1e-4, 1e-3, 1e-5, 1e-3, 1e-6]
    q = [False, False, True, True, False, False]
    g = state_grid(phi, slip, I, q, n_bins=3, phi_range=(0.58, 0.64))
    assert g.phi_edges == pytest.approx([0.58, 0.60, 0.62, 0.64], abs=1e-9)
    assert g.x == pytest.approx([-3, (-2 + np.log10(0.11)) / 3, 2 + np.log10(1.15) / 2])
    assert g.count.tolist() == [[0, 0, 2], [0, 1, 0], [1, 2, 0]]
    assert g.log_I[0, 2] == pytest.approx(-3) and g.log_I[2, 1] == pytest.approx(-4)
    assert np.isnan(g.log_I[0, 0])
    # majority rule: 1 of 2 quaking counts as quaking
    assert g.quaking.tolist() == [[False, False, False], [False, True, False],
                                  [False, True, False]]


def test_columns_split_at_gaps():
    assert columns([0.0, 0.1, 0.25, 1.0, -2.0]).tolist() == [1, 1, 1, 2, 0]
    assert columns([]).tolist() == []
