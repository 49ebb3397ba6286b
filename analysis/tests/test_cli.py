import contextlib
import io
import math
import os
import subprocess

import numpy as np
import pytest

from fixturegen import FIXTURES, HERE, make_params, png_size, sawtooth, series, write_run
from stribeck_analysis.cli import main

ANALYSIS = os.path.dirname(HERE)


def cli(*args, check=True):
    """``stribeck_analysis.cli.main(args)`` in this process (the command line without the
    start-up of a new interpreter; test_module_entry_point runs that once)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main([str(a) for a in args])
        except SystemExit as e:          # argparse: --help, usage errors
            rc = e.code
    p = subprocess.CompletedProcess(args, rc, out.getvalue(), err.getvalue())
    if check:
        assert p.returncode == 0, p.stderr
    return p


def test_module_entry_point():
    """``python3 -m stribeck_analysis`` runs the same main() and passes its exit status."""
    env = dict(os.environ, PYTHONPATH=ANALYSIS)
    p = subprocess.run(["/usr/bin/python3", "-m", "stribeck_analysis", "summary",
                        os.path.join(FIXTURES, "sh_quake")],
                       capture_output=True, text=True, env=env, cwd=ANALYSIS)
    assert p.returncode == 0, p.stderr
    assert p.stdout == cli("summary", os.path.join(FIXTURES, "sh_quake")).stdout
    p = subprocess.run(["/usr/bin/python3", "-m", "stribeck_analysis", "summary", "/nonexistent"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 2 and "No such file" in p.stderr


def table(stdout, first="# run"):
    """Rows of the table whose header starts with ``first`` as dicts of strings."""
    lines = stdout.splitlines()
    i = next(k for k, ln in enumerate(lines) if ln.startswith(first))
    keys = lines[i][2:].split("\t")
    rows = []
    for ln in lines[i + 1:]:
        if ln.startswith("#"):
            break
        rows.append(dict(zip(keys, ln.split("\t"))))
    return rows


def test_help_lists_commands():
    out = cli("--help").stdout
    for c in ("summary", "phic", "collapse", "rheology", "quake", "statediagram",
              "timeseries"):
        assert c in out
    sub = cli("timeseries", "--help").stdout
    assert "-o PNG, --output PNG" in sub and "--signal" in sub


def test_timeseries_end_to_end(tmp_path):
    fig = tmp_path / "demo.png"
    p = cli("timeseries", os.path.join(FIXTURES, "ch_smooth"),
            os.path.join(FIXTURES, "sh_quake.params"), "-o", fig, "--compare-paper")
    ch, sh = table(p.stdout)
    # sigma_zz: SH's 6 drops of 400 over a strain of 0.4, a third of its mean stress
    assert float(sh["events_per_strain"]) == pytest.approx(15.0, rel=0.01)
    assert float(sh["median_drop_over_mean"]) == pytest.approx(400 / 1197.5, rel=0.05)
    assert ch["events_per_strain"] == "0" and ch["median_drop_over_mean"] == "-"
    assert "the paper (Lo & Tsai, lines 233-235" in p.stdout
    assert "CH's mean sigma_zz is 4.18 times SH's" in p.stdout
    assert ch["model"] == "CH" and sh["model"] == "SH"
    assert float(ch["mean_szz"]) == pytest.approx(5000, rel=2e-3)
    assert float(ch["mean_sxz"]) == pytest.approx(600, rel=2e-3)
    assert float(sh["mean_szz"]) == pytest.approx(1197.5, abs=1.0)
    assert float(sh["mean_sxz"]) == pytest.approx(0.2 * 1197.5, abs=0.3)
    assert (ch["quake_events"], sh["quake_events"]) == ("0", "6")
    assert (ch["quaking"], sh["quaking"]) == ("no", "yes")
    assert png_size(fig)[0] == 2 * 3.4 * 150


def test_summary_end_to_end():
    p = cli("summary", os.path.join(FIXTURES, "sh_quake"))
    (row,) = table(p.stdout)
    assert float(row["mu_eff"]) == pytest.approx(0.2, rel=1e-4)
    assert float(row["lambda_SH"]) == pytest.approx(6e-4)
    assert int(row["n"]) == 480
    assert float(row["szz_top"]) - float(row["szz_bot"]) == pytest.approx(20, abs=0.02)


def test_bad_file_reports_file_and_line(tmp_path):
    for ext in (".params", ".series"):
        src = os.path.join(FIXTURES, "sh_quake" + ext)
        if ext == ".series":
            src = os.path.join(FIXTURES, "bad", "truncated.series")
        (tmp_path / ("r" + ext)).write_bytes(open(src, "rb").read())
    p = cli("summary", tmp_path / "r", check=False)
    assert p.returncode == 2
    assert "r.series:31: truncated last line" in p.stderr and p.stdout == ""


def xi_curve(phi, phi_c=0.607):
    return 0.02 + 0.08 * np.exp(-((phi - phi_c) / 0.012) ** 2)


def test_phic_end_to_end(tmp_path):
    """18 runs (9 phi x 2 seeds) whose Z(t) noise follows a xi_Z peak at 0.607."""
    rng = np.random.default_rng(0)
    runs = []
    for phi in np.round(np.arange(0.585, 0.6251, 0.005), 3):
        for seed in (1, 2):
            p = make_params(model="CH", mu0=0.2, phi=phi, seed=seed)
            z = 5 + xi_curve(phi) * rng.standard_normal(800)
            runs.append(write_run(tmp_path / f"r{phi}_{seed}", p,
                                  series(p, np.full(800, 1e4), Z=z)))
    proc = cli("phic", *runs, "-o", tmp_path / "xi.png", "--trend", tmp_path / "t.png",
               "--target", 0.003)
    (row,) = table(proc.stdout, "# model")
    assert row["status"] == "ok" and row["n_phi"] == "9"
    assert abs(float(row["phi_c"]) - 0.607) <= float(row["err"]) <= 0.004
    # one sample per run (2 seeds per phi); the count the --target formula gives
    need = 2 * float(row["err_stat"]) ** 2 / (0.003 ** 2 - float(row["err_spacing"]) ** 2)
    assert int(row["samples_needed"]) == max(2, math.ceil(need))
    assert "read 18/18 runs" in proc.stderr and "read 1/18" not in proc.stderr
    assert png_size(tmp_path / "t.png")[0] == 2 * 3.4 * 150


def test_phic_reports_why_not(tmp_path):
    runs = []
    for phi in (0.60, 0.61, 0.62):
        for seed in (1, 2):     # a run is one xi_Z sample: two seeds per phi
            p = make_params(phi=phi, seed=seed)
            z = 5 + 0.05 * np.random.default_rng(int(phi * 100) + seed).standard_normal(400)
            runs.append(write_run(tmp_path / f"r{phi}_{seed}", p,
                                  series(p, np.full(400, 1e4), Z=z)))
    (row,) = table(cli("phic", *runs).stdout, "# model")
    assert row["phi_c"] == "-" and row["status"].startswith("NoPeakError")


def test_collapse_end_to_end(tmp_path):
    """sigma* built from S = 50 G^2 (phi < 0.63) and S = 0.4 (phi > 0.63)."""
    kn, rho, runs = 1.5e7, 1.854, []
    for phi in (0.60, 0.615, 0.64, 0.65):
        dphi = abs(phi - 0.63)
        for u in (0.01, 0.1, 1.0, 10.0, 100.0):
            p = make_params(model="CH", mu0=0.001, phi=phi, U=u)
            G = p["gammadot"] / math.sqrt(kn / rho) * dphi ** (-4 / 3)
            S = 50 * G ** 2 if phi < 0.63 else 0.4
            runs.append(write_run(tmp_path / f"c{phi}_{u}", p,
                                  series(p, np.full(64, S * dphi * kn))))
    rows = table(cli("collapse", *runs, "--phic", 0.63, "-o", tmp_path / "c.png").stdout,
                 "# regime")
    a, b = rows
    assert a["n"] == b["n"] == "10"
    assert float(a["slope"]) == pytest.approx(2.0, abs=1e-3)
    assert abs(float(b["slope"])) < 1e-3 and float(b["spread_log10_S"]) < 1e-3


def test_rheology_and_statediagram_end_to_end(tmp_path):
    runs = []
    rng = np.random.default_rng(1)
    for u in (0.01, 1.0):
        for vc in (6e-4, 0.06, 6.0):
            for phi in (0.59, 0.61, 0.63):
                p = make_params(model="SH", Vc=vc, phi=phi, U=u)
                quakes = u == 0.01 and vc == 0.06 and phi > 0.6
                szz = (sawtooth(300, 5, 800.0, 1200.0) if quakes else
                       np.full(300, 2000.0)) + rng.standard_normal(300)
                runs.append(write_run(tmp_path / f"s{u}_{vc}_{phi}", p,
                                      series(p, szz, 0.125 * szz)))
    out = cli("rheology", *runs, "-o", tmp_path / "mu.png").stdout
    (plat,) = table(out, "# plateau")
    assert float(plat["mu_eff"]) == pytest.approx(0.125, abs=1e-3)
    proc = cli("statediagram", *runs, "--bins", 3, "-o", tmp_path / "sd.png")
    cells = table(proc.stdout, "# U")
    assert len(cells) == 18
    hatched = {(c["U"], round(float(c["log10_slip"]))) for c in cells if c["quaking"] == "yes"}
    assert hatched == {("0.01", -2)}
    assert sum(c["quaking"] == "yes" for c in cells) == 2   # the phi = 0.61, 0.63 bins
    assert png_size(tmp_path / "sd.png")[0] == 2 * 3.4 * 150
