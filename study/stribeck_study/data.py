"""The committed tables of the study, read once: campaign rows, quake verdicts, kept series
and our phi_c (``study/tables/phic.tsv``).

Everything here reads files under ``study/``; the science it applies (readers, the quake
detector, phi_c) is the package's (``analysis/stribeck_analysis``).

- Rows. Only packings compressed frictionless (``prep = frictionless`` in the campaign
  definition), the default contact (Kn = 1.5e7, gamman = 1.5e5), one scene at a time. A run
  that two campaigns hold (same material, U, phi, seed and strain window) is kept once.
- Quaking of a run (rules.md R1.0): the detector of ``stribeck_analysis.quake`` on sigma_zz
  (mean of the walls), Z and the elastic energy where the run's series is kept
  (``series/``), two of three; on sigma_zz alone (``quakes.tsv``, label ``szz only``) where
  it is not.
"""

import contextlib
import io
import math
import os
from collections import defaultdict
from dataclasses import dataclass, field

from stribeck_analysis import cli as analysis_cli
from stribeck_analysis import quake as qk
from stribeck_analysis.readers import load_run
from stribeck_analysis.tables import read_table

from . import campaign as C
from .campaign import SCENE_N, read_tsv  # noqa: F401  (the study's one reader and map of N)

KN_DEFAULT, GAMMAN_DEFAULT = 1.5e7, 1.5e5
CONVENTIONS = ("inner", "centre")
#: the series the quake verdict reads (R1.0), as ``Run.signal`` names them
QUAKE_SIGNALS = ("szz", "Z", "eel")


def definition(cdir):
    """The campaign of the folder ``cdir`` (its ``campaign.yaml``, read and checked by
    campaign.py, the one parser of definitions); a malformed one stops with its
    ``campaign: ERROR``."""
    try:
        return C.load(cdir)
    except C.CampaignError as e:
        raise SystemExit("\n".join(f"campaign: ERROR: {ln}" for ln in str(e).splitlines())) from None


def analysis_table(*argv):
    """The lines of the table the package's analysis command ``argv`` prints (its
    ``stribeck_analysis.cli``, called in this process: the same text as on its command
    line); none where it fails (its error on stderr)."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = analysis_cli.main(list(argv))
    return [] if rc else out.getvalue().splitlines()


def contact_of(r):
    """``(Kn, gamman)`` of a phic.tsv row (the default where the table predates them)."""
    try:
        return float(r.get("Kn", KN_DEFAULT)), float(r.get("gamman", GAMMAN_DEFAULT))
    except ValueError:
        return KN_DEFAULT, GAMMAN_DEFAULT


def phi_of(r, convention):
    """phi of a row in a convention (inner: between the walls' inner surfaces)."""
    return r["phi_inner"] if convention == "inner" else r["phi"]


def gammadot_of(r, convention):
    """U / Z0 with Z0 of the convention (the inner gap is the smaller)."""
    z0 = r["Z0"] if convention == "centre" else r["Z0"] * r["phi"] / r["phi_inner"]
    return r["U"] / z0


def same_material(r, model, value):
    """CH rows by mu0, SH rows by Vc (mu0 = 1)."""
    if r["model"] != model:
        return False
    v = r["mu0"] if model == "CH" else r["Vc"]
    return math.isclose(float(v), float(value), rel_tol=1e-6)


def identity_key(r):
    """What makes two runs the same run (R1.0): phi, U, seed and the measured averages."""
    return (round(r["phi"], 9), r["U"], r.get("seed"), r["szz"], r["sxz"], r["Z"], r["xi_Z"])


def dedupe(rows):
    """``rows`` with runs identical by construction (:func:`identity_key`) counted once."""
    seen, out = set(), []
    for r in rows:
        k = identity_key(r)
        if k not in seen:
            seen.add(k)
            out.append(r)
    return out


@dataclass
class Quake:
    """The quake verdict of one run (R1.0)."""

    quaking: bool
    label: str            # "szz, Z, eel" or "szz only"
    detail: str           # e.g. "szz yes (34), Z yes (12), eel no (2)"
    events: int           # sigma_zz events
    by: dict = field(default_factory=dict)


def quake_of_series(run):
    """Two-of-three verdict of a kept run."""
    by = {s: qk.run_quakes(run, s) for s in QUAKE_SIGNALS}
    n = sum(q.quaking for q in by.values())
    detail = ", ".join(f"{s} {'yes' if q.quaking else 'no'} ({q.n_events})"
                       for s, q in by.items())
    return Quake(n >= 2, ", ".join(QUAKE_SIGNALS), detail, by["szz"].n_events, by)


@dataclass
class Study:
    """Rows, quake verdicts, series and phi_c of one scene."""

    scene: str
    rows: list
    phic: list
    series: dict           # run name -> stribeck_analysis.readers.Run
    campaigns: list
    designed: dict = None  # (model, value) -> {centre phi: set of U} of the definitions (R1.0.1)

    @property
    def N(self):
        return SCENE_N[self.scene]

    def phic_rows(self, convention):
        """The phic.tsv rows of this scene, frictionless packings, the default contact."""
        return [r for r in self.phic if r["convention"] == convention and
                r["scene"] == self.scene and r.get("prep", "frictionless") == "frictionless"
                and contact_of(r) == (KN_DEFAULT, GAMMAN_DEFAULT)]

    def phic_row(self, model, value, U, convention, kn=KN_DEFAULT, gamman=GAMMAN_DEFAULT):
        """The phic.tsv row of a material (CH by mu0, SH by Vc; contact Kn, gamman) at U,
        or None."""
        for r in self.phic:
            if r["model"] != model or r["convention"] != convention or \
                    r["scene"] != self.scene or r.get("prep", "frictionless") != "frictionless" \
                    or contact_of(r) != (kn, gamman):
                continue
            v = r["mu0"] if model == "CH" else r["Vc"]
            if math.isclose(float(v), float(value), rel_tol=1e-6) and \
                    math.isclose(float(r["U"]), float(U)):
                return r
        return None

    def phic_value(self, model, value, U, convention):
        """``(phi_c, err)`` or None (no row, or no phi_c); the default contact."""
        r = self.phic_row(model, value, U, convention)
        if r is None or r["phi_c"] == "-":
            return None
        return float(r["phi_c"]), float(r["err"])

    def material(self, model, value, U=None):
        """Rows of one material (at one U)."""
        return [r for r in self.rows if same_material(r, model, value)
                and (U is None or math.isclose(r["U"], U))]


def load(top, scene="quick", phic_path=None):
    """The :class:`Study` of ``scene`` from the committed tables under ``top`` (the
    repository): ``study/campaigns/*/runs.tsv`` with their ``campaign.yaml``, ``quakes.tsv``
    and ``series/``, and ``study/tables/phic.tsv`` (or ``phic_path``)."""
    cdir = os.path.join(top, "study", "campaigns")
    rows, seen, series, camps = [], set(), {}, []
    for name in sorted(os.listdir(cdir)):
        d = os.path.join(cdir, name)
        table = os.path.join(d, "runs.tsv")
        if not os.path.isfile(table) or os.path.getsize(table) == 0:
            continue
        camp = definition(d)
        if camp["prep"] != "frictionless" or camp["scene"] != scene:
            continue
        camps.append(name)
        quakes = {q["run"]: q for q in read_tsv(os.path.join(d, "quakes.tsv"))}
        kept = {}
        sdir = os.path.join(d, "series")
        if os.path.isdir(sdir):
            for f in sorted(os.listdir(sdir)):
                if f.endswith(".params") and \
                        os.path.exists(os.path.join(sdir, f[:-7] + ".series")):
                    kept[f[:-7]] = os.path.join(sdir, f)
        try:
            trs = read_table(table)
        except Exception:      # a table being written: header only
            continue
        for tr in trs:
            p = dict(tr.params)
            if p.get("Kn", KN_DEFAULT) != KN_DEFAULT or \
                    p.get("gamman", GAMMAN_DEFAULT) != GAMMAN_DEFAULT:
                continue
            p["campaign"] = name
            key = tuple(p.get(k) for k in ("model", "mu0", "Vc", "U", "phi", "seed",
                                           "strain_window"))
            if key in seen:
                continue
            seen.add(key)
            if p["run"] in kept:
                run = load_run(kept[p["run"]])
                series[p["run"]] = run
                p["quake"] = quake_of_series(run)
            elif p["run"] in quakes:
                q = quakes[p["run"]]
                p["quake"] = Quake(q["quaking"] == "yes", "szz only",
                                   f"szz {q['quaking']} ({q['events']})", int(q["events"]))
            rows.append(p)
    phic = read_tsv(phic_path or os.path.join(top, "study", "tables", "phic.tsv"))
    return Study(scene, rows, phic, series, camps, designed_grids(cdir, scene))


def designed_grids(cdir, scene):
    """R1.0.1: the (centre phi, U) each material's campaign definitions design, default
    contact, frictionless packings of ``scene``: ``{(model, value): {phi: set of U}}`` from
    every ``campaign.yaml`` (campaign.py)."""
    out = {}
    for name in sorted(os.listdir(cdir)):
        if not os.path.isfile(os.path.join(cdir, name, "campaign.yaml")):
            continue
        camp = definition(os.path.join(cdir, name))
        if camp["scene"] != scene or camp["prep"] != "frictionless":
            continue
        mats = camp["definition"]["materials"]
        for r in camp["runs"]:
            m = mats[r["material"]]
            if float(m.get("Kn", KN_DEFAULT)) != KN_DEFAULT or \
                    float(m.get("gamman", GAMMAN_DEFAULT)) != GAMMAN_DEFAULT:
                continue
            key = ("CH", float(m["mu0"])) if m["model"] == "ch" else ("SH", float(m["Vc"]))
            out.setdefault(key, {}).setdefault(round(float(r["phi"]), 4), set()).add(float(r["U"]))
    return out


def seed_points(rows, convention):
    """Seed averages per (model, U, phi): dicts with ``model U phi n sigma_star sigma_se
    gdot_star I mu mu_se``; the error is the seeds' standard error, or the run's block
    error where there is one seed."""
    import numpy as np
    groups = defaultdict(list)
    for r in rows:
        groups[(r["model"], r["U"], round(phi_of(r, convention), 4))].append(r)
    out = []
    for (model, u, phi), rs in sorted(groups.items()):
        s = np.array([r["sigma_star"] for r in rs], float)
        mu = np.array([r["mu_eff"] for r in rs], float)
        if len(rs) > 1:
            s_se = s.std(ddof=1) / math.sqrt(len(s))
            mu_se = mu.std(ddof=1) / math.sqrt(len(mu))
        else:
            s_se, mu_se = rs[0]["szz_se"] / rs[0]["Kn"], rs[0]["mu_eff_se"]
        I = [r["I"] for r in rs if r["I"] > 0 and math.isfinite(r["I"])]
        out.append(dict(model=model, U=u, phi=phi, n=len(rs), sigma_star=float(s.mean()),
                        I=float(np.exp(np.mean(np.log(I)))) if I else math.inf,
                        sigma_se=float(s_se), gdot_star=float(rs[0]["gdot_star"]),
                        mu=float(mu.mean()), mu_se=float(mu_se)))
    return out
