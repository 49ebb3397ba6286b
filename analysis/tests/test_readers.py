import math
import os
import shutil

import numpy as np
import pytest

from fixturegen import FIXTURES
from stribeck_analysis.readers import (FormatError, load_run, read_fix_ave_time, read_log,
                                  read_params)

BAD = os.path.join(FIXTURES, "bad")


def test_read_params_types_and_inf():
    p = read_params(os.path.join(FIXTURES, "ch_smooth.params"))
    assert p["model"] == "CH" and p["N"] == 2000 and isinstance(p["N"], int)
    assert p["phi"] == 0.62 and p["Kn"] == 1.5e7
    assert math.isinf(p["Vc"])
    assert p["Z0"] == pytest.approx(2000 * 0.5393 / (100 * 0.62))


def test_read_series_columns_and_values():
    s = read_fix_ave_time(os.path.join(FIXTURES, "sh_quake.series"))
    assert len(s) == 12 and len(s["v_strain"]) == 600
    assert s["TimeStep"][:3].tolist() == [1000, 2000, 3000]
    assert s["v_strain"][120] == pytest.approx(0.2)
    # wall stresses are split by +-10 around the wall mean in the fixture
    assert np.allclose(s["v_szz_top"] - s["v_szz_bot"], 20.0, atol=1e-2)


def test_read_log_blocks_warning_skipped():
    blocks = read_log(os.path.join(FIXTURES, "log.4Feb25.shear.g++.1"))
    assert [b.complete for b in blocks] == [True, True]
    assert blocks[0].columns["Step"].tolist() == [0, 100, 200]
    assert blocks[0].columns["Press"].tolist() == [0, 12.5, 11.25]
    assert blocks[1].columns["c_Zmean"][-1] == 5.3
    assert list(blocks[1].columns) == ["Step", "Time", "v_strain", "c_Zmean"]


def test_read_log_unterminated_block(tmp_path):
    text = open(os.path.join(FIXTURES, "log.4Feb25.shear.g++.1")).read()
    cut = text[:text.rindex("Loop time")]
    (tmp_path / "log.dead").write_text(cut + "       600   0.006   2.3e-05   5.35\n"
                                       "ERROR: Lost atoms: original 2000 current 1999\n")
    blocks = read_log(tmp_path / "log.dead")
    assert blocks[-1].complete is False
    assert blocks[-1].columns["Step"].tolist() == [200, 300, 400, 500, 600]


@pytest.mark.parametrize("name, lineno, words", [
    ("empty.series", None, "empty file"),
    ("header_only.series", 2, "second line"),
    ("truncated.series", 31, "truncated last line: 6 fields, expected 12"),
    ("nonnumeric.series", 21, "non-numeric"),
    ("foreign.series", 1, "not a fix ave/time file"),
    ("chunk.series", 1, "not a fix ave/time file"),
])
def test_bad_series_clear_error(name, lineno, words):
    with pytest.raises(FormatError) as exc:
        read_fix_ave_time(os.path.join(BAD, name))
    e = exc.value
    assert isinstance(e, ValueError) and e.lineno == lineno and words in str(e)
    assert name in str(e)


def test_series_nan_and_restart_errors(tmp_path):
    lines = open(os.path.join(FIXTURES, "ch_smooth.series")).read().splitlines()
    (tmp_path / "nan.series").write_text("\n".join(lines[:10] + [lines[10].replace(
        lines[10].split()[3], "-nan", 1)]) + "\n")
    with pytest.raises(FormatError, match=r"nan.series:11: non-finite"):
        read_fix_ave_time(tmp_path / "nan.series")
    (tmp_path / "again.series").write_text("\n".join(lines[:10] + lines[2:5]) + "\n")
    with pytest.raises(FormatError, match=r"again.series:11: TimeStep 1000 does not incr"):
        read_fix_ave_time(tmp_path / "again.series")


@pytest.mark.parametrize("name, words", [
    ("empty.params", "empty params file"),
    ("noequals.params", ":2: expected 'key = value'"),
])
def test_bad_params(name, words):
    with pytest.raises(FormatError, match=words):
        read_params(os.path.join(BAD, name))


def test_load_run_missing_keys(tmp_path):
    shutil.copy(os.path.join(BAD, "missing.params"), tmp_path / "x.params")
    shutil.copy(os.path.join(FIXTURES, "sh_quake.series"), tmp_path / "x.series")
    with pytest.raises(FormatError, match="missing key.*U, gammadot"):
        load_run(tmp_path / "x")


def test_params_come_from_file_not_name(tmp_path):
    d = tmp_path / "CH_phi0.99_U100"
    d.mkdir()
    for ext in (".params", ".series"):
        shutil.copy(os.path.join(FIXTURES, "sh_quake" + ext), d / ("phi0.99" + ext))
    run = load_run(str(d / "phi0.99.params"))
    assert run["model"] == "SH" and run["phi"] == 0.62 and run["U"] == 0.01
    assert run.window.sum() == 480


def test_run_signals():
    run = load_run(os.path.join(FIXTURES, "ch_smooth"))
    assert run.signal("szz") == pytest.approx(run.series["v_szz_bot"] + 40, abs=0.01)
    assert run.signal("sxz") == pytest.approx(run.series["v_sxz_top"])
    assert run.signal("Z") is run.series["v_Z"] and run.signal("v_eel") is run.series["v_eel"]
    with pytest.raises(ValueError, match="has no column 'v_pressure'"):
        run.signal("pressure")
