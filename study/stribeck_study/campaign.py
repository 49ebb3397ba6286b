"""A campaign definition (study/campaigns/NAME/campaign.yaml): read, checked, expanded into runs;
the study's one reader of tab-separated tables (read_tsv) and its one map of scene to N.

Commands (``python3 -m stribeck_study check|list|cost DIR``): stribeck_study/cli.py.

The checks: campaign.schema.yaml beside this file (structure, keys, kinds of value), then the
numeric bounds here. Every scalar is kept as written (YAML BaseLoader): the names of runs
and packings are made of the definition's own spelling, as the bash runner that came before
(study/scripts/campaign, removed) made them, so that its rows name the same runs.
One name per parameter from definition to table: the keys are the names of the columns of
runs.tsv (U, Vc, mu0, Kn, gamman, phi, seed); the deck's own variable names (in.shear -var
vc, -var kn; in.prepare -var muprep, -var vcprep) are written in one place, deck_vars().
"""

import os
import re

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMA = os.path.join(HERE, "campaign.schema.yaml")
NUM = re.compile(r"^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$")
LIST_KEYS = ("phi", "seeds", "U")
#: grains of a scene (doc/scenes.md; in.prepare makes them; with the walls' a tenth more atoms)
SCENE_N = {"quick": 500, "paper": 2000}


class CampaignError(Exception):
    """A malformed definition: the message says where and what."""


class _Map(dict):
    """A mapping that remembers the line of each key."""
    lines = None


class _Loader(yaml.BaseLoader):
    """YAML with every scalar as text and duplicate keys refused."""


def _mapping(loader, node):
    out = _Map()
    out.lines = {}
    for knode, vnode in node.value:
        key = loader.construct_object(knode, deep=True)
        line = knode.start_mark.line + 1
        if key in out:
            inside = getattr(loader, "_gs_in_materials", False)
            raise CampaignError(f":{line}: material {key} defined twice" if inside
                                else f":{line}: key {key} given twice")
        if key == "materials":
            loader._gs_in_materials = True
        try:
            out[key] = loader.construct_object(vnode, deep=True)
        finally:
            if key == "materials":
                loader._gs_in_materials = False
        out.lines[key] = line
    return out


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def _num(x):
    return float("inf") if x == "inf" else float(x)


def _fmt(x):
    """A number as awk's printf "%.10g" prints it (as the bash runner named runs)."""
    return "%.10g" % x


def expand_phi(items, where):
    """phi list: numbers and ranges A:B:STEP (both ends included), sorted, unique."""
    out = []
    for item in items:
        if ":" in item:
            parts = item.split(":")
            if len(parts) != 3 or not all(NUM.match(p) for p in parts) or float(parts[2]) <= 0:
                raise CampaignError(f"{where}phi range '{item}': want A:B:STEP")
            a, b, s = (float(p) for p in parts)
            n = int((b - a) / s + 1e-6)
            out += [float(_fmt(a + i * s)) for i in range(n + 1)]
        else:
            out.append(float(item))
    if not out:
        raise CampaignError(f"{where}empty phi list")
    return [_fmt(x) for x in sorted(set(float(_fmt(x)) for x in out))]


def _schema_errors(doc):
    import jsonschema
    with open(SCHEMA) as f:
        schema = yaml.safe_load(f)
    known = list(schema["properties"])
    errors = sorted(jsonschema.Draft7Validator(schema).iter_errors(doc),
                    key=lambda e: [str(p) for p in e.absolute_path])
    for e in errors:
        path = list(e.absolute_path)
        parent = doc
        for p in path[:-1]:
            parent = parent[p]
        line = ""
        if isinstance(parent, _Map) and path and path[-1] in parent.lines:
            line = f":{parent.lines[path[-1]]}"
        where = ".".join(str(p) for p in path)
        if path[:1] == ["materials"] and len(path) >= 2:
            where = f"material {path[1]}" + "".join(f" {p}" for p in path[2:])
        if e.validator == "additionalProperties":
            extra = [k for k in e.instance if k not in e.schema.get("properties", {})]
            lines = getattr(e.instance, "lines", None) or {}
            k = extra[0]
            ln = f":{lines[k]}" if k in lines else line
            choices = " ".join(e.schema.get("properties", {}))
            if path == []:
                yield f"{ln}: unknown key '{k}' (known: {' '.join(known)})"
            else:
                yield f"{ln}: {where}: unknown key '{k}' ({choices})"
        elif e.validator == "required":
            k = re.match(r"'([^']*)'", e.message).group(1)
            if path == [] and k == "materials":
                yield ": no material (materials: NAME: {model: ch|sh, mu0: X, ...})"
            elif path == []:
                yield f": missing key '{k}'"
            elif k == "model":
                yield f": {where}: model: ch|sh missing"
            else:
                yield f": {where}: {k}: missing"
        elif e.validator == "enum":
            yield f"{line}: {where} {e.instance}: must be {' or '.join(e.validator_value)}"
        elif e.validator in ("pattern", "minItems", "minProperties") and "message" in e.schema:
            if e.validator == "pattern" and path[:1] == ["seeds"]:
                where = "seed"
            yield f"{line}: {where} '{e.instance}': {e.schema['message']}" \
                if e.validator == "pattern" else f"{line}: {e.schema['message']}"
        elif e.validator == "type":
            yield f"{line}: {where}: want {e.validator_value}, not '{e.instance}'"
        else:
            yield f"{line}: {where}: {e.message}"


def load(path):
    """The campaign of DIR/campaign.yaml (or of the YAML file PATH), checked and expanded.

    Returns a dict: name, dir, table, quakes, def (the definition as read), runs (a list of
    dicts name, material, U, phi, seed, packing, shear, prepare, in definition order),
    restart_every (0 where vars sets a tolerance), keep, scene. Raises CampaignError."""
    yml = os.path.join(path, "campaign.yaml") if os.path.isdir(path) else path
    cdir = os.path.dirname(os.path.abspath(yml))
    if not os.path.isfile(yml):
        raise CampaignError(f"{yml}: no campaign definition")
    try:
        with open(yml) as f:
            doc = yaml.load(f, Loader=_Loader)
    except CampaignError as e:
        raise CampaignError(f"{yml}{e}") from None
    except yaml.YAMLError as e:
        raise CampaignError(f"{yml}: not YAML: {e}") from None
    if not isinstance(doc, dict):
        raise CampaignError(f"{yml}: want a mapping of KEY: VALUE, not {type(doc).__name__}")
    for k in LIST_KEYS:   # a single value or a text of values: a list of them
        if isinstance(doc.get(k), str):
            doc[k] = doc[k].replace(",", " ").split()
    for m in (doc.get("materials") or {}).values() if isinstance(doc.get("materials"), dict) else ():
        if isinstance(m, dict) and isinstance(m.get("phi"), str):
            m["phi"] = m["phi"].replace(",", " ").split()
    if doc.get("materials") == "":
        doc["materials"] = _Map()
    errs = list(_schema_errors(doc))
    if errs:
        raise CampaignError("\n".join(f"{yml}{e}" for e in errs))
    w = f"{yml}: "

    def bound(what, v, lo, strict):
        x = _num(v)
        if (x <= lo) if strict else (x < lo):
            raise CampaignError(f"{w}{what} '{v}': must be a number {'>' if strict else '>='} {lo:g}")
    for u in doc["U"]:
        bound("U", u, 0, True)
    for k in ("strain_transient", "strain_sample"):
        bound(k, doc[k], 0, False)
    bound("strain_sample", doc["strain_sample"], 0, True)
    restart_every = doc.get("restart_every", "0.1")
    if _num(restart_every) < 0:
        raise CampaignError(f"{w}restart_every '{restart_every}': must be a strain >= 0 (0: no restart files)")
    vars_ = doc.get("vars", "")
    tol = re.search(r"(^|\s)-var\s+(tol|tolZ|dblock|strain_min)\s", vars_ + " ")
    if tol:
        raise CampaignError(f"{w}vars sets {tol.group(2)}: in.shear has no stopping rule "
                            "(the analysis' until-precise has: doc/timestep.md)")
    phi_all = expand_phi(doc["phi"], w)
    scene, prep = doc["scene"], doc.get("prep", "frictionless")
    runs = []
    for m, mat in doc["materials"].items():
        mw = f"{w}material {m}: "
        bound_m = lambda k, v, lo, strict: bound(f"material {m}: {k}", v, lo, strict)  # noqa: E731
        if _num(mat["mu0"]) < 0:
            raise CampaignError(f"{mw}mu0 {mat['mu0']}: must be >= 0")
        for k in ("Kn", "kt", "gamman"):
            if k in mat:
                bound_m(k, mat[k], 0, True)
        if mat["model"] == "sh" and "Vc" not in mat:
            raise CampaignError(f"{mw}SH needs Vc")
        if mat["model"] == "ch" and "Vc" in mat:
            raise CampaignError(f"{mw}Vc is for model sh only")
        if "Vc" in mat and _num(mat["Vc"]) < 0:
            raise CampaignError(f"{mw}Vc {mat['Vc']}: must be >= 0 or inf")
        shear, prepare, suffix, kprep, ksuffix = deck_vars(mat)
        phis = expand_phi(mat["phi"], mw) if "phi" in mat else phi_all
        for u in doc["U"]:
            for phi in phis:
                for seed in doc["seeds"]:
                    runs.append(dict(
                        name=f"{m}_U{u}_phi{phi}_seed{seed}", material=m, U=u, phi=phi, seed=seed,
                        packing=f"{scene}_phi{phi}_seed{seed}" + (suffix if prep == "own" else "") + ksuffix,
                        shear=f"{shear} -var U {u} -var strain_transient {doc['strain_transient']}"
                              f" -var strain_sample {doc['strain_sample']} {vars_}",
                        prepare=f"-var scene {scene} -var phi {phi} -var seed {seed} "
                                + (prepare if prep == "own" else "") + kprep))
    names = [r["name"] for r in runs]
    if len(set(names)) != len(names):
        dup = sorted(n for n in set(names) if names.count(n) > 1)[0]
        raise CampaignError(f"{w}run {dup} named twice (a phi listed twice in another spelling?)")
    order = read_order(os.path.join(cdir, doc["order"]), set(names)) if "order" in doc else []
    return dict(name=os.path.basename(cdir), dir=cdir, yaml=yml, table=os.path.join(cdir, "runs.tsv"),
                rows=os.path.join(cdir, "rows"),
                quakes=os.path.join(cdir, "quakes.tsv"), definition=doc, runs=runs, scene=scene,
                prep=prep, keep=doc.get("keep", "none"), restart_every=restart_every,
                strain=float(doc["strain_transient"]) + float(doc["strain_sample"]), order=order)


def read_order(path, names):
    """The run names of an order file (key order: of campaign.yaml): one a line, '#' starts a
    comment; each must be a run of the campaign, and named once."""
    if not os.path.isfile(path):
        raise CampaignError(f"{path}: no such order file (key order: of campaign.yaml)")
    out = []
    with open(path) as f:
        for i, raw in enumerate(f, 1):
            words = raw.split("#", 1)[0].split()
            if not words:
                continue
            if len(words) > 1:
                raise CampaignError(f"{path}:{i}: '{' '.join(words)}': want one run name a line")
            if words[0] not in names:
                raise CampaignError(f"{path}:{i}: {words[0]} is not a run of this campaign "
                                    "(python3 -m stribeck_study list DIR)")
            if words[0] in out:
                raise CampaignError(f"{path}:{i}: {words[0]} named twice")
            out.append(words[0])
    return out


def ordered(camp, runs):
    """runs (of camp) in the order they are to run: those named by the campaign's order file
    first, in its order, then the others in definition order."""
    rank = {n: i for i, n in enumerate(camp["order"])}
    return sorted(runs, key=lambda r: rank.get(r["name"], len(rank)))   # (stable)


def deck_vars(mat):
    """(in.shear arguments, in.prepare arguments and packing-name suffix of prep: own, those of
    the contact constants) of a material: the one place where the definition's names meet the
    decks' (Vc -> -var vc, Kn -> -var kn). Packings are compressed with the material's Kn, kt,
    gamman (and named by them) whatever prep says."""
    deck = {"Kn": "kn", "kt": "kt", "gamman": "gamman"}
    extra = "".join(f" -var {deck[k]} {v}" for k, v in mat.items() if k in deck)
    ksuffix = "".join(f"_{deck[k]}{v}" for k, v in mat.items() if k in deck)
    if mat["model"] == "sh":
        return (f"-var model sh -var mu0 {mat['mu0']} -var vc {mat['Vc']}{extra}",
                f"-var prepmodel sh -var muprep {mat['mu0']} -var vcprep {mat['Vc']}",
                f"_mu{mat['mu0']}_vc{mat['Vc']}", extra, ksuffix)
    return (f"-var model ch -var mu0 {mat['mu0']}{extra}", f"-var muprep {mat['mu0']}", f"_mu{mat['mu0']}",
            extra, ksuffix)


def read_tsv(path):
    """Rows of a ``# a b c`` headed tab-separated file as dicts of strings (none if the file
    is not there); a row of another length than the header's is left out."""
    if not os.path.exists(path):
        return []
    with open(path) as fh:
        cols = [c.strip() for c in fh.readline().lstrip("#").strip().split("\t")]
        rows = (ln.rstrip("\n").split("\t") for ln in fh)
        return [dict(zip(cols, f)) for f in rows if len(f) == len(cols)]


def done_runs(table):
    """Names of the runs with a row in the table (runs.tsv)."""
    return {r["run"] for r in read_tsv(table)}


def row_file(camp, name):
    """The row file of a run, ROWS/NAME.tsv: the header of runs.tsv and the run's row (each
    finished run writes its own; runs.tsv is made of them)."""
    return os.path.join(camp["rows"], name + ".tsv")


def done(camp):
    """Names of the finished runs: a row file, or a row in runs.tsv (one not yet converted)."""
    rows = os.listdir(camp["rows"]) if os.path.isdir(camp["rows"]) else []
    return {f[:-4] for f in rows if f.endswith(".tsv")} | done_runs(camp["table"])


def pending(camp):
    d = done(camp)
    return [r for r in camp["runs"] if r["name"] not in d]


def cost(camp, runs, dt=3.6e-5, us=0.2):
    """Core-hours of runs: steps = strain * Z0/phi / (U dt), Z0 = 10.786 cm/phi (both
    scenes), atoms of the scene (N and the walls' N / 10), us microseconds per atom-step."""
    atoms = SCENE_N[camp["scene"]] * 11 // 10
    return sum(camp["strain"] * (10.786 / float(r["phi"])) / (float(r["U"]) * dt) * atoms * us * 1e-6 / 3600
               for r in runs)


def cost_line(camp, dt=3.6e-5, us=0.2):
    p = pending(camp)
    return (f"campaign {camp['name']}: {len(camp['runs'])} runs, {len(p)} pending, "
            f"{cost(camp, p, dt, us):.3g} core-hours at dt = {dt:g} s, {us:g} us per atom-step")
