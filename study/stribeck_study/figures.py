"""The paper's figures from the committed tables, drawn as the paper draws them: closed
symbols CH, open SH; circles regime A (phi < phi_c), squares regime B; its reference lines;
N and the volume-fraction convention in every title; phi_c marked only where one was found
at that speed. The style is the package's (``stribeck_analysis.plots``)."""

import math
import os

import numpy as np

from stribeck_analysis import plots as PL
from stribeck_analysis.phic import xi_table
from stribeck_analysis.statediagram import columns

from . import paper as P
from . import rules as R
from .data import phi_of

plt = PL.plt
CONV = "inner"


def _sym(model, regime="A"):
    c = PL.COLORS[model]
    return dict(marker="o" if regime == "A" else "s", color=c, mec=c,
                mfc=c if model == "CH" else "none", ls="none")


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)
    return path


def _scene(S):
    return f"N = {S.N}, {CONV}"


# ---- Figs. 1-2 ---------------------------------------------------------------------------------

def paper_phic(model, v):
    """The paper's phi_c of a material: its pair's value (Figs. 4-5 captions), else Fig. 2a's
    CH value (line 143), else None (the paper marks the others without printing a number)."""
    for p in P.PAIRS:
        if (model == "CH" and math.isclose(v, p.mu0)) or (model == "SH" and math.isclose(v, p.vc)):
            return p.phic
    return P.CH_FIG2A.get(v) if model == "CH" else None


def fig1(S, path):
    """The paper's nine xi_Z panels (caption, line 122); where our scan is at another speed,
    ours at the nearest speed, and the title says so."""
    fig, axes = PL._figure(3, 3)
    fig.set_size_inches(11, 8.4)
    order = [0, 3, 6, 1, 4, 7, 2, 5, 8]       # columns: CH | SH at 0.01 | SH at 1
    for ax, k in zip(axes, order):
        model, v, u = P.FIG1_PANELS[k]
        have = sorted({r["U"] for r in S.material(model, v)
                       if r["campaign"].startswith("phic-")})
        name = R.mat(model, v)
        if not have:
            ax.text(0.5, 0.5, "not-reached:\nno phi_c scan", ha="center", va="center",
                    transform=ax.transAxes)
            ax.set(title=f"{name}, U = {u:g} (paper); {_scene(S)}", xlabel=PL.L_PHI,
                   ylabel=PL.L_XI)
            continue
        uu = min(have, key=lambda x: abs(math.log10(x / u)))
        rs = [r for r in S.material(model, v, uu) if r["campaign"].startswith("phic-")]
        tab = xi_table([phi_of(r, CONV) for r in rs], [r["xi_Z"] for r in rs],
                       seeds=[r.get("seed") for r in rs])
        ax.errorbar(tab.phi, tab.mean, yerr=tab.se, capsize=2, **_sym(model))
        ax.plot(tab.phi, tab.mean, color=PL.COLORS[model], lw=0.8)
        st = R.phic_state(S, model, v, uu, CONV)
        if st[0] == "found":
            ax.axvline(st[1], color="k", ls="--", lw=1,
                       label=rf"ours: $\phi_c$ = {st[1]:.4f} ± {st[2]:.4f}")
        else:
            ax.text(0.02, 0.97, "ours: no significant peak", transform=ax.transAxes,
                    va="top", fontsize=7)
        pv = paper_phic(model, v)
        if pv is not None:
            ax.axvspan(pv.value - pv.se, pv.value + pv.se, color="0.8", lw=0)
            ax.axvline(pv.value, color="0.4", ls=":", lw=1.2,
                       label=rf"paper: $\phi_c$ = {pv.text()} (line {pv.line})")
        if st[0] == "found" or pv is not None:
            ax.legend(fontsize=7)
        at = f"U = {uu:g}" if uu == u else f"ours at U = {uu:g}; paper's U = {u:g}: not-reached"
        ax.set(title=f"{name}, {at}\n{_scene(S)}", xlabel=PL.L_PHI, ylabel=PL.L_XI)
    return _save(fig, path)


def fig2(S, path):
    """phi_c against mu0 (a) and lambda_SH (b), ours per U, the paper's values with their
    +- where it prints one; the limits 0.55 and 0.64 (line 141)."""
    fig, (a, b) = PL._figure(2)
    fig.set_size_inches(9, 3.8)
    for ax, model, key in ((a, "CH", "mu0"), (b, "SH", "lambda_SH")):
        rows = [r for r in S.phic_rows(CONV) if r["model"] == model and r["phi_c"] != "-"]
        for k, u in enumerate(sorted({float(r["U"]) for r in rows})):
            pts = sorted((float(r[key]), float(r["phi_c"]), float(r["err"])) for r in rows
                         if float(r["U"]) == u)
            x, y, e = map(np.array, zip(*pts))
            ax.errorbar(x, y, yerr=e, capsize=2, label=f"ours, U = {u:g} cm/s",
                        **dict(_sym(model), marker="os^dv"[k % 5]))
        lo, hi, _ = P.PHIC_LIMITS
        ax.axhline(0.64, color="0.5", ls=":", lw=1)
        ax.axhline(0.55, color="0.5", ls=":", lw=1)
    pv = [(m, v) for m, v in P.CH_FIG2A.items()] + [(p.mu0, p.phic) for p in P.PAIRS
                                                     if p.mu0 not in P.CH_FIG2A]
    a.errorbar([m for m, _ in pv], [v.value for _, v in pv], yerr=[v.se for _, v in pv],
               fmt="kx", capsize=2, label="paper (lines 143, 199)")
    lam = {p.vc: 1e-2 * p.vc for p in P.PAIRS}      # lambda_SH = 1e-2 Vc s/cm (SCENE.md)
    sv = [(lam[p.vc], p.phic) for p in P.PAIRS] + [(6e-2, P.TABLE1[1][3]), (6e-4, P.TABLE1[3][3])]
    b.errorbar([x for x, _ in sv], [v.value for _, v in sv], yerr=[v.se for _, v in sv],
               fmt="kx", capsize=2, label="paper (lines 147, 180, 199)")
    a.set(xscale="log", xlabel=r"Coulomb coefficient $\mu_0$ (–)", ylabel=r"$\phi_c$ (–)",
          title=f"(a) CH; paper at U = 0.1 cm/s; {_scene(S)}")
    b.set(xscale="log", xlabel=r"$\lambda_{SH} = m\gamma_N V_c/(K_N d)$ (–)",
          ylabel=r"$\phi_c$ (–)", title=f"(b) SH; {_scene(S)}")
    a.legend()
    b.legend()
    return _save(fig, path)


# ---- Figs. 4-5 ---------------------------------------------------------------------------------

def _collapse_panel(ax, S, p):
    d = R.design(S, p, CONV)
    if d is None:
        ax.set_title(f"pair {p.name}: not-reached (no CH phi_c at U = 1)")
        return
    pc = d.phic
    allg = []
    for model, v in (("CH", p.mu0), ("SH", p.vc)):
        for lab, key in (("A", d.key_A), ("B", d.key_B)):
            if key is None:
                continue
            pts = [q for q in R._at(S, model, v, key, CONV) if q["sigma_star"] > 0]
            if not pts:
                continue
            Sx = np.array([q["sigma_star"] for q in pts]) / abs(pts[0]["phi"] - pc)
            Se = np.array([q["sigma_se"] for q in pts]) / abs(pts[0]["phi"] - pc)
            Gx = np.array([q["gdot_star"] for q in pts]) / abs(pts[0]["phi"] - pc) ** (4 / 3)
            ax.errorbar(Gx, Sx, yerr=Se, capsize=2, elinewidth=0.8,
                        label=f"{model}, {lab}: phi {pts[0]['phi']:.4f}, "
                        f"U = {R.speeds_text(q['U'] for q in pts)}", **_sym(model, lab))
            if model == "CH" and lab == "A":
                allg = (Gx, Sx)
    fits = [r for r in R.r1_4a(S, CONV) if p.name in r.claim]
    if len(allg) and fits and fits[0].verdict != R.NOT_REACHED:
        G, Sx = allg
        g = np.geomspace(G.min(), G.max())
        slope = float(fits[0].ours)
        c = np.exp(np.mean(np.log(Sx) - slope * np.log(G)))
        ax.plot(g, c * g ** slope, "k--", lw=1,
                label=f"CH fit, A: {slope:.2f} ± {fits[0].err} ({fits[0].verdict})")
        cp = np.exp(np.mean(np.log(Sx) - p.slope.value * np.log(G)))
        ax.plot(g, cp * g ** p.slope.value, "k:", lw=1, label=f"paper's slope {p.slope.text()}")
    ax.set(xscale="log", yscale="log", xlabel=r"$\dot\gamma^* |\phi-\phi_c|^{-4/3}$ (–)",
           ylabel=r"$\sigma^*_{zz} |\phi-\phi_c|^{-1}$ (–)",
           title=f"pair {p.name}: CH µ0 = {p.mu0:g} / SH Vc = {p.vc:g}, "
                 rf"$\phi_c$ = {pc:.4f} (paper {p.phic.text()})" +
                 f"\ntwo-phi design; {_scene(S)}")
    ax.legend(fontsize=6)


def fig45(S, path, names):
    fig, axes = PL._figure(len(names))
    fig.set_size_inches(5.2 * len(names), 4.4)
    for ax, n in zip(axes, names):
        _collapse_panel(ax, S, P.PAIR[n])
    return _save(fig, path)


# ---- Figs. 6-7 ---------------------------------------------------------------------------------

def _mu_panel(ax, S, p, window, title):
    rows = R.window_rows(S, p, window, CONV)
    st = R.phic_state(S, "CH", p.mu0, 1.0, CONV)
    pc = st[1] if st[0] == "found" else math.nan
    for model in ("CH", "SH"):
        for lab in ("A", "B"):
            rs = [r for r in rows if r["model"] == model and
                  ((phi_of(r, CONV) < pc) == (lab == "A"))]
            if rs:
                ax.errorbar([r["I"] for r in rs], [r["mu_eff"] for r in rs],
                            yerr=[r["mu_eff_se"] for r in rs], capsize=0, elinewidth=0.5,
                            label=f"{model} ({'phi < phi_c' if lab == 'A' else 'phi > phi_c'})"
                            f": {len(rs)}", **_sym(model, lab))
    ax.set(xscale="log", xlabel=PL.L_I, ylabel=PL.L_MU,
           title=title + f"\n{window['phi'][0]} <= phi <= {window['phi'][1]}, "
           f"{window['gdot'][0]:g} <= gammadot <= {window['gdot'][1]:g}; {_scene(S)}")
    return rows


def fig6(S, path):
    fig, (ax,) = PL._figure(1)
    fig.set_size_inches(6.4, 4.6)
    _mu_panel(ax, S, P.PAIR["0.630"], P.WINDOW_0630, "pair 0.630: CH µ0 0.001 / SH Vc 6e-5")
    ax.axhline(P.PLATEAU_0630.value, color="k", ls="--", lw=1,
               label="paper: stable stress ratio 0.125")
    row = R.r1_6b(S, CONV)[0]
    ax.text(0.02, 0.97, f"R1.6b: {row.verdict} (ours {row.ours})", transform=ax.transAxes,
            va="top", fontsize=7)
    # the paper's plateau sits at the lowest I it shows (Fig. 7's points, I ~ 1e-5): the axis
    # reaches down there, so that where our runs stop is seen
    lo, hi = ax.get_xlim()
    ax.set_xlim(min(lo, 1e-6), hi)
    ax.axvspan(1e-6, 1e-4, color="0.9", lw=0, label="paper's low-I decade: no run of ours"
               if all(r["I"] > 1e-4 for r in R.window_rows(S, P.PAIR["0.630"], P.WINDOW_0630, CONV))
               else "paper's low-I decade")
    ax.legend(loc="lower right")
    return _save(fig, path)


def _series_panel(ax, run, q, title):
    w = run.window
    g = run.series["v_strain"][w]
    szz, sxz = run.wall_mean("szz")[w], run.wall_mean("sxz")[w]
    ax.plot(g, szz, color="tab:purple", lw=0.8, label=r"$\sigma_{zz}$")
    ax.plot(g, sxz, color="tab:green", lw=0.8, label=r"$\sigma_{xz}$")
    if q is not None and "szz" in q.by and q.by["szz"].events:
        pk = [e.peak for e in q.by["szz"].events]
        ax.plot(g[pk], szz[pk], "kv", ms=3, label=f"{len(pk)} drops")
    ax.set(xlabel=PL.L_STRAIN, ylabel=PL.L_STRESS, title=title)
    ax.legend(fontsize=6)


def fig7(S, path):
    fig = plt.figure(figsize=(12, 5.2))
    plt.rcParams.update(PL.STYLE)
    gs = fig.add_gridspec(2, 2, width_ratios=(1.6, 1))
    ax = fig.add_subplot(gs[:, 0])
    rows = _mu_panel(ax, S, P.PAIR["0.607"], P.WINDOW_0607,
                     "(a) pair 0.607: CH µ0 0.2 / SH Vc 0.06")
    ch = [r for r in rows if r["model"] == "CH"]
    if ch:
        imin = min(r["I"] for r in ch)
        low = [r for r in ch if r["I"] <= 10 * imin]
        wt = np.array([1 / r["mu_eff_se"] ** 2 for r in low])
        m = float(np.sum(wt * np.array([r["mu_eff"] for r in low])) / np.sum(wt))
        ax.axhline(m, color="k", ls="--", lw=1,
                   label=f"stable stress ratio (ours: CH, lowest decade of I) {m:.3f}")
    ax.axvline(P.I_SPLIT.value, color="0.4", ls=":", lw=1, label="I = 2e-2 (line 210)")
    ch01, sh01, pc, why = R.fig7_runs(S, CONV)
    pair = (ch01, sh01, "U = 0.01, the paper's point")
    if ch01 is None:
        prev = [r for r in S.rows if r["campaign"] == "quake-quick-U0.1"]
        pch = [r for r in prev if r["model"] == "CH"]
        psh = [r for r in prev if r["model"] == "SH"]
        pair = (pch[0] if pch else None, psh[0] if psh else None,
                "U = 0.1 (stars in a); the paper's point, U = 0.01: not-reached")
    for r, lab in ((pair[1], r"$\alpha$"), (pair[0], r"$\beta$")):
        if r is not None:
            ax.plot([r["I"]], [r["mu_eff"]], "*", color=PL.COLORS[r["model"]], ms=9,
                    mfc="none" if r["model"] == "SH" else PL.COLORS[r["model"]])
            ax.annotate(lab, (r["I"], r["mu_eff"]), xytext=(0, 14), textcoords="offset points",
                        ha="center", arrowprops=dict(arrowstyle="->", lw=0.8))
    ax.legend(loc="lower left", fontsize=6)
    for k, (r, lab) in enumerate(((pair[1], "(b) alpha, SH Vc 0.06"), (pair[0], "(c) beta, CH µ0 0.2"))):
        a = fig.add_subplot(gs[k, 1])
        if r is None or r["run"] not in S.series:
            a.text(0.5, 0.5, "not-reached: no kept series", ha="center", va="center",
                   transform=a.transAxes)
            a.set_title(lab + "; " + pair[2], fontsize=7)
            continue
        q = r.get("quake")
        _series_panel(a, S.series[r["run"]], q,
                      f"{lab}: phi {phi_of(r, CONV):.4f}, I = {r['I']:.2g}; {_scene(S)}\n"
                      f"{pair[2]}\n"
                      f"{'quaking' if q and q.quaking else 'not quaking'}: {q.detail if q else '-'}")
        a.title.set_fontsize(6)
    return _save(fig, path)


# ---- Fig. 8 ------------------------------------------------------------------------------------

def fig8(S, path):
    """State diagrams at U = 0.01, 1, 100: five phi bins x the slipperiness columns, colour
    log10 I, hatched where at least half the cell's runs quake (R1.0), phi_c of each Vc as
    a closed circle only at the speed where it was found."""
    speeds = (0.01, 1.0, 100.0)
    fig, axes = PL._figure(3)
    fig.set_size_inches(13, 4.2)
    allI = [math.log10(r["I"]) for r in S.rows if r["model"] == "SH" and "quake" in r
            and r["U"] in speeds and r["I"] > 0 and math.isfinite(r["I"])]
    vmin, vmax = (min(allI), max(allI)) if allI else (-5, 0)
    mesh = None
    for ax, u in zip(axes, speeds):
        rs = R.sh_quake_rows(S, u)
        ax.grid(False)
        if not rs:
            ax.text(0.5, 0.5, "not-reached: no SH runs\nwith a quake verdict", ha="center",
                    va="center", transform=ax.transAxes)
            ax.set(title=f"SH, U = {u:g} cm/s; {_scene(S)}", xlabel=PL.L_SLIP, ylabel=PL.L_PHI)
            continue
        ph = np.array([phi_of(r, CONV) for r in rs])
        x = np.log10([r["slipperiness"] for r in rs])
        col = columns(x)
        ncol = col.max() + 1
        cx = np.array([x[col == c].mean() for c in range(ncol)])
        edges = np.linspace(ph.min(), ph.max() + 1e-12, 6)
        b = np.clip(np.searchsorted(edges, ph, side="right") - 1, 0, 4)
        logI = np.full((5, ncol), np.nan)
        qk = np.zeros((5, ncol), bool)
        for i in range(5):
            for j in range(ncol):
                m = (b == i) & (col == j)
                if m.any():
                    logI[i, j] = np.mean(np.log10([rs[k]["I"] for k in np.nonzero(m)[0]]))
                    qk[i, j] = np.mean([rs[k]["quake"].quaking for k in np.nonzero(m)[0]]) >= 0.5
        xe = PL._edges(cx)
        mesh = ax.pcolormesh(xe, edges, np.ma.masked_invalid(logI), cmap="viridis",
                             vmin=vmin, vmax=vmax, shading="flat")
        for i, j in zip(*np.nonzero(qk)):
            ax.add_patch(PL.Rectangle((xe[j], edges[i]), xe[j + 1] - xe[j],
                                      edges[i + 1] - edges[i], fill=False, hatch="///",
                                      ec="w", lw=0))
        pts = []
        for vc in sorted({r["Vc"] for r in rs}):
            st = R.phic_state(S, "SH", vc, u, CONV)
            if st[0] == "found":
                pts.append((float(np.mean([math.log10(r["slipperiness"]) for r in rs
                                           if r["Vc"] == vc])), st[1]))
        if pts:
            px, py = zip(*pts)
            ax.plot(px, py, "o", color="k", mfc="k", label=r"$\phi_c$ (found at this U)")
            ax.legend(loc="lower right", fontsize=6)
        nsz = sum(r["quake"].label == "szz only" for r in rs)
        ax.set(xlabel=PL.L_SLIP, ylabel=PL.L_PHI,
               title=f"SH, U = {u:g} cm/s; {_scene(S)}\nhatched: quaking; "
               + (f"szz only ({nsz} of {len(rs)} runs)" if nsz else "2 of szz, Z, eel"))
    if mesh is not None:
        fig.colorbar(mesh, ax=axes[-1], label=r"$\log_{10} I$ (–)")
    return _save(fig, path)


def phic_figures(S, d):
    os.makedirs(d, exist_ok=True)
    return [fig1(S, os.path.join(d, "fig1_xi_Z.png")),
            fig2(S, os.path.join(d, "fig2_phic_trend.png"))]


def rheology_figures(S, d):
    os.makedirs(d, exist_ok=True)
    return [fig45(S, os.path.join(d, "fig4_collapse.png"), ("0.630", "0.585")),
            fig45(S, os.path.join(d, "fig5_collapse.png"), ("0.607", "0.586")),
            fig6(S, os.path.join(d, "fig6_mu_I.png")),
            fig7(S, os.path.join(d, "fig7_timeseries.png")),
            fig8(S, os.path.join(d, "fig8_state_diagram.png"))]


def all_figures(S, d):
    return phic_figures(S, d) + rheology_figures(S, d)
