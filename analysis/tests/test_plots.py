"""What the figures draw: axes, series, labels, marked values (``path=None`` returns the
figure unsaved); one saved file per kind checks the size and the PNG format."""

import os

import numpy as np
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.patches import Rectangle

from fixturegen import FIXTURES, png_size
from stribeck_analysis import plots
from stribeck_analysis.collapse import collapse
from stribeck_analysis.phic import find_phic, xi_table
from stribeck_analysis.quake import run_quakes
from stribeck_analysis.readers import load_run
from stribeck_analysis.rheology import plateau
from stribeck_analysis.statediagram import state_grid


def visible_axes(fig):
    return [ax for ax in fig.axes if ax.get_visible() and ax.get_label() != "<colorbar>"]


def legend_texts(ax):
    leg = ax.get_legend()
    return [t.get_text() for t in leg.get_texts()] if leg else []


def test_timeseries_two_panels_two_stresses_and_the_events(tmp_path):
    runs = [load_run(os.path.join(FIXTURES, n)) for n in ("ch_smooth", "sh_quake")]
    quakes = [run_quakes(r) for r in runs]
    fig = plots.plot_timeseries(runs, quakes)
    ch, sh = visible_axes(fig)
    assert ch.get_title().startswith("CH") and sh.get_title().startswith("SH")
    assert "$V_c$ = 0.06 cm/s" in sh.get_title() and "V_c" not in ch.get_title()
    for ax, run, q in zip((ch, sh), runs, quakes):
        assert "strain" in ax.get_xlabel() and "dyn/cm" in ax.get_ylabel()
        labels = [ln.get_label() for ln in ax.get_lines()]
        assert labels[:2] == [r"$\sigma_{zz}$", r"$\sigma_{xz}$"]
        szz, sxz = ax.get_lines()[:2]
        w = run.window
        np.testing.assert_array_equal(szz.get_xdata(), run.series["v_strain"][w])
        np.testing.assert_array_equal(szz.get_ydata(), run.wall_mean("szz")[w])
        np.testing.assert_array_equal(sxz.get_ydata(), run.wall_mean("sxz")[w])
        # the events are marked on sigma_zz at their peaks, and only when there are any
        assert len(labels) == 2 + (q.n_events > 0)
    events = sh.get_lines()[2]
    assert events.get_label() == "6 quake events" and len(events.get_xdata()) == 6
    out = plots.plot_timeseries(runs, quakes, tmp_path / "ts.png")
    assert png_size(out) == (2 * 3.4 * 150, 2.8 * 150)


def test_xi_phic_marks_phi_c_with_its_error():
    phi = np.repeat(np.round(np.arange(0.59, 0.6251, 0.005), 3), 4)
    xi = 0.02 + 0.08 * np.exp(-((phi - 0.607) / 0.012) ** 2)
    xi = xi + 1e-3 * np.random.default_rng(0).standard_normal(len(xi))
    tab = xi_table(phi, xi)
    pc = find_phic(tab)
    fig = plots.plot_xi_phic([("CH, mu0 = 0.2", "CH", tab, pc), ("SH", "SH", tab, None)])
    a, b = visible_axes(fig)
    assert a.get_title() == "CH, mu0 = 0.2" and "phi" in a.get_xlabel()
    assert r"\xi_Z" in a.get_ylabel()
    # the error bars of the mean, the connecting line, the phi_c line
    lines = a.get_lines()
    np.testing.assert_allclose(lines[-2].get_xdata(), tab.phi)
    np.testing.assert_allclose(lines[-2].get_ydata(), tab.mean)
    assert lines[-1].get_xdata()[0] == pytest.approx(pc.value)
    assert legend_texts(a) == [rf"$\phi_c$ = {pc.value:.4f} ± {pc.err:.4f}"]
    assert legend_texts(b) == []     # no phi_c: no line, no legend
    assert [ln.get_xdata()[0] for ln in b.get_lines()][-1] == pytest.approx(tab.phi[0])


def test_collapse_log_axes_regimes_and_fit():
    phi = np.array([0.60, 0.60, 0.60, 0.64, 0.64, 0.64])
    g = np.array([1e-6, 1e-5, 1e-4, 1e-6, 1e-5, 1e-4])
    dphi = np.abs(phi - 0.63)
    G = g * dphi ** (-4 / 3)
    S = np.where(phi < 0.63, 50 * G ** 2, 0.4)
    col = collapse(S * dphi, g, phi, 0.63)
    fig = plots.plot_collapse(col, ["CH"] * 3 + ["SH"] * 3)
    (ax,) = visible_axes(fig)
    assert ax.get_xscale() == ax.get_yscale() == "log"
    assert legend_texts(ax) == ["CH, regime A", "SH, regime B", "A: slope 2.00 ± 0.00"]
    assert ax.get_title() == r"$\phi_c$ = 0.6300"


def test_mu_I_series_per_model_and_plateau():
    I = np.array([1e-5, 2e-5, 1e-3, 1e-2])
    mu = np.array([0.12, 0.13, 0.2, 0.3])
    se = np.full(4, 0.01)
    plat = plateau(I, mu, se)
    fig = plots.plot_mu_I(I, mu, se, np.array(["CH", "SH", "SH", "CH"]), plat)
    (ax,) = visible_axes(fig)
    assert ax.get_xscale() == "log" and "inertial number" in ax.get_xlabel()
    texts = legend_texts(ax)            # lines first, then the error-bar series
    assert len(texts) == 3 and texts[0].startswith("plateau 0.1250 ± ")
    assert texts[1:] == ["CH", "SH"]
    assert "(I ≤ 1.0e-04)" in texts[0]
    assert ax.get_lines()[-1].get_ydata()[0] == pytest.approx(0.125)


def test_state_diagram_one_panel_per_speed_cells_and_hatching(tmp_path):
    g = state_grid([0.6, 0.62], [1.0, 10.0], [1e-3, 1e-4], [True, False], n_bins=2)
    fig = plots.plot_state_diagram([(0.01, g, [(0.0, 0.61)]), (1.0, g, []), (100.0, g, [])])
    panels = visible_axes(fig)
    assert [ax.get_title() for ax in panels] == [
        f"SH, U = {u} cm/s (hatched: quaking)" for u in ("0.01", "1", "100")]
    for ax in panels:
        (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
        np.testing.assert_allclose(mesh.get_array().filled(np.nan).ravel(),
                                   g.log_I.ravel(), equal_nan=True)
        hatched = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_hatch()]
        assert len(hatched) == int(g.quaking.sum()) == 1
    assert legend_texts(panels[0]) == [r"$\phi_c$"] and legend_texts(panels[1]) == []
    assert len(fig.axes) == 6                   # three panels, three colour bars
    out = plots.plot_state_diagram([(0.01, g, [])], tmp_path / "sd.png")
    assert png_size(out)[0] == 3.4 * 150


def test_drop_sizes_one_step_curve_per_run_with_events():
    runs = [load_run(os.path.join(FIXTURES, n)) for n in ("ch_smooth", "sh_quake")]
    res = [run_quakes(r) for r in runs]
    fig = plots.plot_drop_sizes(res, [r.prefix for r in runs])
    (ax,) = visible_axes(fig)
    assert legend_texts(ax) == ["sh_quake (6)"]      # the CH run has no events
    assert ax.get_yscale() == "log"
    (curve,) = ax.get_lines()
    assert curve.get_ydata()[0] == 1.0               # P(>= smallest drop) = 1
