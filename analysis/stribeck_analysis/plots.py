"""Every figure of the analysis, in one shared style (matplotlib, Agg backend, PNG).

CH runs are drawn with filled symbols, SH runs with open ones, as in the paper. Every
``plot_*`` function writes its figure to ``path`` and returns the path; with
``path=None`` it returns the :class:`matplotlib.figure.Figure` instead, unsaved (for
tests, or for a caller that adds to it).
"""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

STYLE = {
    "figure.dpi": 120, "savefig.dpi": 150, "font.size": 9, "axes.labelsize": 9,
    "axes.titlesize": 9, "legend.fontsize": 7, "legend.frameon": False,
    "axes.grid": True, "grid.alpha": 0.3, "lines.markersize": 5,
    "xtick.direction": "in", "ytick.direction": "in",
}
COLORS = {"CH": "tab:blue", "SH": "tab:red"}
PANEL = (3.4, 2.8)   # inches per panel

L_PHI = r"volume fraction $\phi$ (–)"
L_XI = r"$\xi_Z$, std. dev. of $Z(t)$ (contacts/grain)"
L_STRAIN = r"shear strain $\gamma = Ut/Z_0$ (–)"
L_STRESS = r"wall stress (dyn/cm$^2$)"
L_I = r"inertial number $I = \dot\gamma d/\sqrt{\sigma_{zz}/\rho}$ (–)"
L_MU = r"$\mu_\mathrm{eff} = \sigma_{xz}/\sigma_{zz}$ (–)"
L_SLIP = r"$\log_{10}$ slipperiness $\dot\gamma d/V_c$ (–)"


def _figure(ncols=1, nrows=1, **kw):
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(nrows, ncols, figsize=(PANEL[0] * ncols, PANEL[1] * nrows),
                             squeeze=False, **kw)
    return fig, axes.ravel()


def _save(fig, path):
    fig.tight_layout()
    if path is None:
        return fig
    fig.savefig(path)
    plt.close(fig)
    return path


def _marker(model, fmt="o"):
    c = COLORS.get(model, "k")
    return dict(marker=fmt, color=c, mec=c, mfc=c if model == "CH" else "none", ls="none")


def plot_xi_phic(groups, path=None):
    """xi_Z(phi) with phi_c marked (the paper's Fig. 1), one panel per group.

    Parameters
    ----------
    groups : list of tuple
        ``(title, model, XiTable, PhiC or None)``.
    path : str
        PNG file.
    """
    ncols = min(3, len(groups))
    fig, axes = _figure(ncols, math.ceil(len(groups) / ncols))
    for ax, (title, model, tab, pc) in zip(axes, groups):
        ax.errorbar(tab.phi, tab.mean, yerr=tab.se, capsize=2, **_marker(model))
        ax.plot(tab.phi, tab.mean, color=COLORS.get(model, "k"), lw=0.8)
        if pc is not None:
            ax.axvline(pc.value, color="k", ls="--", lw=1,
                       label=rf"$\phi_c$ = {pc.value:.4f} ± {pc.err:.4f}")
            ax.axvspan(pc.value - pc.err, pc.value + pc.err, color="0.8", alpha=0.5)
            ax.legend()
        ax.set(xlabel=L_PHI, ylabel=L_XI, title=title)
    for ax in axes[len(groups):]:
        ax.set_visible(False)
    return _save(fig, path)


def plot_phic_trend(rows, path=None, paper=None):
    """phi_c vs mu0 (CH) and vs lambda_SH (SH), the paper's Fig. 2.

    Parameters
    ----------
    rows : list of dict
        Keys ``model``, ``mu0``, ``lambda_sh``, ``U``, ``phic``, ``err``.
    path : str
    paper : dict, optional
        ``{"CH": {mu0: (phi_c, err)}, "SH": {lambda_SH: (phi_c, err)}}``: the paper's
        values, drawn as black crosses.
    """
    fig, axes = _figure(2)
    for ax, model, key, xl in ((axes[0], "CH", "mu0", r"Coulomb coefficient $\mu_0$ (–)"),
                               (axes[1], "SH", "lambda_sh",
                                r"$\lambda_{SH} = m\gamma_N V_c/(K_N d)$ (–)")):
        sel = [r for r in rows if r["model"] == model]
        for k, u in enumerate(sorted({r["U"] for r in sel})):
            pts = sorted((r[key], r["phic"], r["err"]) for r in sel if r["U"] == u)
            x, y, e = map(np.array, zip(*pts))
            ax.errorbar(x, y, yerr=e, capsize=2, label=f"U = {u:g} cm/s",
                        **_marker(model, "osd^v"[k % 5]))
        if paper and paper.get(model):
            pts = sorted(paper[model].items())
            ax.errorbar([x for x, _ in pts], [v for _, (v, _) in pts],
                        yerr=[e for _, (_, e) in pts], fmt="kx", capsize=2, label="paper")
            sel = sel or [None]
        ax.set_xscale("log")
        ax.set(xlabel=xl, ylabel=r"critical volume fraction $\phi_c$ (–)", title=model)
        if sel:
            ax.legend()
    return _save(fig, path)


def plot_collapse(col, models, path=None, title=""):
    """Rescaled sigma* vs gammadot* (the paper's Figs. 4-5).

    Parameters
    ----------
    col : stribeck_analysis.collapse.Collapse
    models : array_like of str
        Model of each point of ``col``.
    path, title : str
    """
    fig, (ax,) = _figure()
    models = np.asarray(models)
    for r, fmt in (("A", "o"), ("B", "s")):
        for model in ("CH", "SH"):
            m = (col.regime == r) & (models == model)
            if m.any():
                ax.plot(col.G[m], col.S[m], label=f"{model}, regime {r}", **_marker(model, fmt))
    if col.fit_A is not None:
        g = np.geomspace(col.G[col.regime == "A"].min(), col.G[col.regime == "A"].max())
        ax.plot(g, 10 ** col.fit_A.intercept * g ** col.fit_A.slope, "k--", lw=1,
                label=f"A: slope {col.fit_A.slope:.2f} ± {col.fit_A.slope_se:.2f}")
    ax.set(xscale="log", yscale="log",
           xlabel=r"$\dot\gamma^* |\phi-\phi_c|^{-4/3}$, $\dot\gamma^* = \dot\gamma d/"
                  r"\sqrt{K_N/\rho}$ (–)",
           ylabel=r"$\sigma^*_{zz} |\phi-\phi_c|^{-1}$, $\sigma^* = \sigma_{zz}/K_N$ (–)",
           title=title or rf"$\phi_c$ = {col.phi_c:.4f}")
    ax.legend()
    return _save(fig, path)


def plot_mu_I(I, mu, mu_se, models, plat, path=None, title=""):
    """mu_eff(I) with the low-I plateau (the paper's Fig. 6)."""
    fig, (ax,) = _figure()
    _mu_panel(ax, I, mu, mu_se, models, plat, title,
              plat and f"plateau {plat.value:.4f} ± {plat.se:.2g} (I ≤ {plat.I_max:.1e})")
    return _save(fig, path)


def _mu_panel(ax, I, mu, mu_se, models, plat, title, plat_label):
    """One mu_eff(I) panel: CH and SH with error bars, the plateau as a dashed line."""
    I, mu, mu_se = (np.asarray(a, float) for a in (I, mu, mu_se))
    models = np.asarray(models, str)
    for model in ("CH", "SH"):
        m = (models == model) & np.isfinite(I) & (I > 0)
        if m.any():
            ax.errorbar(I[m], mu[m], yerr=mu_se[m], capsize=2, label=model, **_marker(model))
    if plat is not None:
        ax.axhline(plat.value, color="k", ls="--", lw=1, label=plat_label)
    ax.set(xscale="log", xlabel=L_I, ylabel=L_MU, title=title)
    ax.legend()


def plot_timeseries(runs, quakes, path=None):
    """sigma_xz and sigma_zz vs strain of runs side by side (the paper's Fig. 7 b-c).

    Parameters
    ----------
    runs : list of stribeck_analysis.readers.Run
    quakes : list of QuakeResult or None
        Detected events per run (marked on sigma_zz).
    path : str
    """
    fig, axes = _figure(len(runs), sharey=False)
    for ax, run, q in zip(axes, runs, quakes):
        w = run.window
        g = run.series["v_strain"][w]
        szz, sxz = run.wall_mean("szz")[w], run.wall_mean("sxz")[w]
        ax.plot(g, szz, color="tab:purple", lw=0.8, label=r"$\sigma_{zz}$")
        ax.plot(g, sxz, color="tab:green", lw=0.8, label=r"$\sigma_{xz}$")
        if q is not None and q.events:
            pk = [e.peak for e in q.events]
            ax.plot(g[pk], szz[pk], "kv", ms=4, label=f"{q.n_events} quake events")
        p = run.params
        vc = "" if p["model"] == "CH" else f", $V_c$ = {p['Vc']:g} cm/s"
        ax.set(xlabel=L_STRAIN, ylabel=L_STRESS,
               title=f"{p['model']}, $\\phi$ = {p['phi']:.4g}, U = {p['U']:g} cm/s{vc}")
        ax.legend()
    return _save(fig, path)


def plot_drop_sizes(results, labels, path=None):
    """Distribution (CCDF) of relative drop sizes of several runs."""
    from .quake import ccdf
    fig, (ax,) = _figure()
    sizes = [q.rel_sizes for q in results if q.n_events]
    for q, lab in zip(results, labels):
        if q.n_events:
            s, p = ccdf(q.rel_sizes)
            ax.step(s, p, where="post", label=f"{os.path.basename(lab)} ({q.n_events})")
    wide = sizes and np.max(np.concatenate(sizes)) > 10 * np.min(np.concatenate(sizes))
    ax.set(xscale="log" if wide else "linear", yscale="log",
           xlabel=r"drop size / peak value $\Delta y/y$ (–)",
           ylabel=r"$P(\geq \Delta y/y)$ (–)")
    if any(q.n_events for q in results):
        ax.legend()
    return _save(fig, path)


def plot_state_diagram(panels, path=None):
    """State diagrams (the paper's Fig. 8), one panel per driving speed.

    Parameters
    ----------
    panels : list of tuple
        ``(U, StateGrid, phic_points)`` (see :mod:`stribeck_analysis.statediagram`) with
        ``phic_points`` a list of ``(log10 slipperiness, phi_c)`` drawn as closed circles.
    path : str
    """
    fig, axes = _figure(len(panels))
    vals = np.concatenate([g.log_I[np.isfinite(g.log_I)] for _, g, _ in panels])
    vmin, vmax = (vals.min(), vals.max()) if len(vals) else (-5, 0)
    for ax, (u, g, pts) in zip(axes, panels):
        xe = _edges(g.x)
        ax.grid(False)
        mesh = ax.pcolormesh(xe, g.phi_edges, np.ma.masked_invalid(g.log_I), cmap="viridis",
                             vmin=vmin, vmax=vmax, shading="flat")
        for i, j in zip(*np.nonzero(g.quaking)):
            ax.add_patch(Rectangle((xe[j], g.phi_edges[i]), xe[j + 1] - xe[j],
                                   g.phi_edges[i + 1] - g.phi_edges[i], fill=False,
                                   hatch="///", ec="w", lw=0))
        if pts:
            px, py = zip(*pts)
            ax.plot(px, py, "o", color="k", mfc="k", label=r"$\phi_c$")
            ax.legend(loc="upper left")
        ax.set(xlabel=L_SLIP, ylabel=L_PHI, title=f"SH, U = {u:g} cm/s (hatched: quaking)")
        fig.colorbar(mesh, ax=ax, label=r"$\log_{10} I$ (–)")
    return _save(fig, path)


def _edges(centres):
    c = np.asarray(centres, float)
    if len(c) == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])

