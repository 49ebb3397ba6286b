"""The generated parts of ``study/results.md``: every count and per-figure table there comes
from ``study/tables/claims.tsv`` and ``study/tables/phic.tsv``. A part sits between a line
``<!-- generated: NAME -->`` and the next ``<!-- end -->``; :func:`rewrite` replaces what
is between them and keeps the rest of the file."""

import math
import os
import re
from collections import Counter

from .data import contact_of, read_tsv
from .rules import VERDICTS, Z_MAX

OLD_COUNTS_COMMIT = "56a7c85"


def _primary(rows, conv="inner", N="500"):
    return [r for r in rows if r["role"] == "primary" and r["convention"] == conv and r["N"] == N]


def _count(rows):
    c = Counter(r["verdict"] for r in rows)
    return {v: c.get(v, 0) for v in VERDICTS}


def _esc(s):
    return s.replace("|", "/")


def counts(rows, old):
    p = _primary(rows)
    c = _count(p)
    oc = Counter(r["verdict"] for r in old)
    judged = c["agrees"] + c["disagrees"]
    nj = sum(r["verdict"] not in VERDICTS for r in p)
    out = ["| | agrees | disagrees | identity | inconclusive | not-reached | reported, not judged "
           "| rows |", "|---|---|---|---|---|---|---|---|",
           f"| now, rule set R1 (primary rows: inner, N = 500) | {c['agrees']} | {c['disagrees']} "
           f"| {c['identity']} | {c['inconclusive']} | {c['not-reached']} | {nj} | {len(p)} |",
           f"| former claims.tsv (commit {OLD_COUNTS_COMMIT}) | {oc.get('agrees', 0)} | "
           f"{oc.get('disagrees', 0)} | - | - | {oc.get('not-reached', 0)} | - | {len(old)} |",
           "",
           f"{judged} primary rows are judged agree-or-disagree at {Z_MAX:g} standard errors or "
           f"by fixed bounds; at 2 standard errors about {0.05 * judged:.1f} of them would "
           "disagree from noise alone (rules.md R1.0). Secondary rows (all-phi fit, phi_A, the "
           "former Fig. 7 point, the centre convention, N = 2000) are counted apart:", "",
           "| rows | agrees | disagrees | identity | inconclusive | not-reached |",
           "|---|---|---|---|---|---|"]
    groups = {}
    for r in rows:
        if r in p:
            continue
        k = ("centre" if r["convention"] == "centre" else "inner") + ", " + r["role"]
        groups.setdefault(k, []).append(r)
    for k in sorted(groups):
        g = _count(groups[k])
        out.append(f"| {k} | " + " | ".join(str(g[v]) for v in VERDICTS) + " |")
    return out


def moved(rows, old):
    """Every row that carries a former verdict, beside the new one."""
    out = ["| rule | claim | role | former verdict | now | ours |", "|---|---|---|---|---|---|"]
    for r in rows:
        if r["old_verdict"] != "-":
            out.append(f"| {r['rule']} | {_esc(r['claim'])} | {r['role']} | {r['old_verdict']} | "
                       f"**{r['verdict']}** | {_esc(r['ours'])} |")
    return out


def figure(rows, figs):
    """The primary and secondary rows (inner, N = 500) of the given figures, and the centre
    convention's verdict beside."""
    centre = {(r["rule"], r["claim"], r["U"], r["role"]): r["verdict"]
              for r in rows if r["convention"] == "centre"}
    out = ["| rule | claim (tex line) | paper | ours | err | verdict | centre | data: phi; U | note |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["convention"] != "inner" or r["N"] != "500" or r["fig"] not in figs:
            continue
        role = "" if r["role"] == "primary" else f" *({r['role']})*"
        cv = centre.get((r["rule"], r["claim"], r["U"], r["role"]), "-")
        out.append(f"| {r['rule']} | {_esc(r['claim'])} ({r['source']}){role} | "
                   f"{_esc(r['paper'])} | {_esc(r['ours'])} | {_esc(r['err'])} | "
                   f"**{r['verdict']}** | {cv} | {_esc(r['phi'])}; {r['U']} | {_esc(r['note'])} |")
    return out


def n2000(rows):
    out = ["| rule | claim (tex line) | paper | ours | err | verdict (inner) | note |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["N"] == "2000" and r["convention"] == "inner":
            out.append(f"| {r['rule']} | {_esc(r['claim'])} ({r['source']}) | {_esc(r['paper'])} | "
                       f"{_esc(r['ours'])} | {_esc(r['err'])} | **{r['verdict']}** | "
                       f"{_esc(r['note'][:160])} |")
    return out


def phic(ph):
    """phi_c per material and speed, both conventions side by side."""
    by = {}
    for r in ph:
        k = (r["model"], r["mu0"], r["Vc"], r["U"], r["scene"], r["prep"], r["campaign"],
             r.get("Kn", ""), r.get("gamman", ""))
        by.setdefault(k, {})[r["convention"]] = r

    def val(r):
        if r is None:
            return "-"
        if r["phi_c"] == "-":
            m = re.search(r"best candidate phi=([0-9.]+) \(sig ([0-9.]+)\) < ([0-9.]+)", r["status"])
            return f"none (best {m.group(1)}, sig {m.group(2)} < {m.group(3)})" if m else \
                "none: " + r["status"].split(":")[0]
        return f"{float(r['phi_c']):.4f} +- {float(r['err']):.4f}"
    out = ["| material | U | N | prep | phi_c inner | phi_c centre | paper (line) | rule | "
           "verdict inner | verdict centre | campaign |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for k in sorted(by, key=lambda k: (k[4] != "quick", float(k[3]), k[0], float(k[1]),
                                      float(k[2]))):
        d = by[k]
        i, c = d.get("inner"), d.get("centre")
        r = i or c
        mat = f"CH mu0 {r['mu0']}" if r["model"] == "CH" else f"SH Vc {r['Vc']}"
        if contact_of(r) != (1.5e7, 1.5e5):
            mat += f" (Kn {float(r['Kn']):g}, gamman {float(r['gamman']):g})"
        out.append(f"| {mat} | {r['U']} | {r['N']} | {r['prep']} | {val(i)} | {val(c)} | "
                   f"{r['paper']} ({r['source']}) | {r['rule']} | {i['verdict'] if i else '-'} | "
                   f"{c['verdict'] if c else '-'} | {r['campaign']} |")
    return out


#: the CH values of the paper as printed (line 143 for 0.001, pair values otherwise)
PAPER_CH = {"0.001": (0.632, 0.0), "0.2": (0.607, 0.003), "0.5": (0.586, 0.003),
            "1": (0.585, 0.002)}


def convention(ph):
    """The former convention check (R1.0: printed, it no longer chooses): chi^2 of the four
    CH phi_c at U = 1 against the paper's, with only the paper's own +-."""
    from scipy.stats import chi2
    out = ["| convention | mu0 0.001 | mu0 0.2 | mu0 0.5 | mu0 1 | chi^2 (dof) | p |",
           "|---|---|---|---|---|---|---|"]
    for conv in ("inner", "centre"):
        cells, c2, n = [], 0.0, 0
        for m, (pv, pe) in PAPER_CH.items():
            r = [x for x in ph if x["model"] == "CH" and x["mu0"] == m and x["U"] == "1" and
                 x["scene"] == "quick" and x["convention"] == conv and x["phi_c"] != "-"]
            if not r:
                cells.append("-")
                continue
            v, e = float(r[0]["phi_c"]), float(r[0]["err"])
            z = (v - pv) / math.hypot(e, pe)
            c2, n = c2 + z * z, n + 1
            cells.append(f"{v:.4f} (pull {z:+.1f})")
        out.append(f"| {conv} | " + " | ".join(cells) + f" | {c2:.1f} ({n}) | "
                   f"{chi2.sf(c2, n):.2g} |")
    return out


R2_VERDICTS = ("agrees", "disagrees", "inconclusive", "identity", "not-reached", "reported")


def _short(v):
    return {"not-reached": "n-r", "inconclusive": "inconcl."}.get(v, v)


def _num(r):
    if r["ours"] in ("", "-"):
        return "-"
    if r["err"] in ("", "-"):
        return r["ours"]
    try:
        float(r["err"])
    except ValueError:       # a statistic in words (the total drop of a monotonic series)
        return f"{r['ours']}; {r['err']}"
    return f"{r['ours']} +- {r['err']}"


def findings(rows):
    """One line per finding of rule set R2: the claim, the paper's value, ours and the
    verdict in each convention (both are primary)."""
    by = {}
    for r in rows:
        by.setdefault((r["role"], r["finding"]), {})[r["convention"]] = r
    out = ["| id | fig | the paper's claim (tex line) | paper | ours, inner | verdict, inner "
           "| ours, centre | verdict, centre |", "|---|---|---|---|---|---|---|---|"]
    for (role, fid), c in by.items():
        i, e = c.get("inner"), c.get("centre")
        r = i or e
        tag = "" if role == "primary" else f" *({role})*"
        out.append(f"| {fid} | {r['fig']} | {_esc(r['claim'])} ({r['source']}){tag} | "
                   f"{_esc(r['paper'])} | {_num(i) if i else '-'} | "
                   f"**{_short(i['verdict']) if i else '-'}** | {_num(e) if e else '-'} | "
                   f"**{_short(e['verdict']) if e else '-'}** |")
    return out


def findings_counts(rows):
    """Findings per verdict, in each convention and in both."""
    prim = [r for r in rows if r["role"] == "primary"]
    conv = {c: {r["finding"]: r["verdict"] for r in prim if r["convention"] == c}
            for c in ("inner", "centre")}
    both = {f: v for f, v in conv["inner"].items() if conv["centre"].get(f) == v}
    out = ["| findings (primary) | " + " | ".join(R2_VERDICTS) + " | all |",
           "|---|" + "---|" * (len(R2_VERDICTS) + 1)]
    for label, d in (("inner", conv["inner"]), ("centre", conv["centre"]),
                     ("the same verdict in both", both)):
        c = Counter(d.values())
        out.append(f"| {label} | " + " | ".join(str(c.get(v, 0)) for v in R2_VERDICTS) +
                   f" | {len(d)} |")
    diff = sorted((f for f in conv["inner"] if conv["centre"].get(f) != conv["inner"][f]),
                  key=lambda f: int(f[1:]))
    out += ["", "Verdicts that differ between the conventions: " +
            (", ".join(f"{f} ({conv['inner'][f]} inner, {conv['centre'][f]} centre)"
                       for f in diff) if diff else "none") + "."]
    return out


def blocks(tables_dir):
    rows = read_tsv(os.path.join(tables_dir, "claims.tsv"))
    fpath = os.path.join(tables_dir, "findings.tsv")
    fr = read_tsv(fpath) if os.path.exists(fpath) else []
    old = read_tsv(os.path.join(tables_dir, f"claims-{OLD_COUNTS_COMMIT}.tsv"))
    ph = read_tsv(os.path.join(tables_dir, "phic.tsv"))
    return {"counts": counts(rows, old), "moved": moved(rows, old),
            "fig1-2": figure(rows, {"1", "2", "2a", "2b"}), "fig3": figure(rows, {"3"}),
            "fig4-5": figure(rows, {"4a", "4b", "5a", "5b"}), "fig6": figure(rows, {"6"}),
            "fig7": figure(rows, {"7", "7a", "7b", "7c", "7b-c"}),
            "fig8": figure(rows, {"8", "8c", "7-8"}), "n2000": n2000(rows), "phic": phic(ph),
            "convention": convention(ph), "findings": findings(fr),
            "findings-counts": findings_counts(fr)}


def rewrite(path, tables_dir):
    gen = blocks(tables_dir)
    with open(path) as fh:
        lines = fh.read().split("\n")
    out, i, seen = [], 0, set()
    while i < len(lines):
        m = re.match(r"<!-- generated: ([\w.-]+) -->$", lines[i])
        out.append(lines[i])
        i += 1
        if not m:
            continue
        name = m.group(1)
        if name not in gen:
            raise SystemExit(f"{path}: unknown generated part {name!r}")
        seen.add(name)
        while i < len(lines) and lines[i] != "<!-- end -->":
            i += 1
        if i == len(lines):
            raise SystemExit(f"{path}: generated part {name!r} has no '<!-- end -->'")
        out += gen[name]
    with open(path, "w") as fh:
        fh.write("\n".join(out))
    return sorted(seen)
