"""Campaign tables (stribeck_analysis.tables): phi_c from committed rows equals phi_c from
the runs themselves; both volume-fraction conventions; malformed tables."""

import numpy as np
import pytest

from fixturegen import make_params, series, write_run
from stribeck_analysis.curves import curves
from stribeck_analysis.readers import FormatError, load_run
from stribeck_analysis.summary import PHI_Z0, phi_inner, summarize
from stribeck_analysis.tables import read_table
from test_cli import cli


def _campaign(tmp_path):
    rng = np.random.default_rng(5)
    runs = []
    for phi in np.round(np.arange(0.585, 0.6251, 0.005), 3):
        for seed in (1, 2, 3):
            p = make_params(model="CH", mu0=0.2, phi=phi, seed=seed)
            z = 5 + (0.02 + 0.08 * np.exp(-((phi - 0.605) / 0.012) ** 2)) * rng.standard_normal(600)
            runs.append(write_run(tmp_path / f"r{phi}_{seed}", p, series(p, np.full(600, 1e4), Z=z)))
    return runs


def test_phic_from_table_equals_phic_from_runs(tmp_path):
    runs = _campaign(tmp_path)
    out = cli("summary", "-q", *runs).stdout
    tsv = tmp_path / "runs.tsv"
    tsv.write_text(out)
    rows = read_table(tsv)
    assert len(rows) == 27 and rows[0].xi_Z_pieces == (rows[0].xi_Z,)
    for conv in ("centre", "inner"):
        from_runs = curves([summarize(load_run(r), 1) for r in runs], conv)[0].phic
        from_rows = curves(rows, conv)[0].phic
        # the table prints 6 digits: phi_c agrees to far below its error
        assert from_rows.value == pytest.approx(from_runs.value, abs=1e-4 * from_runs.err)
        assert from_rows.significance == pytest.approx(from_runs.significance, rel=1e-4)
    a = [ln.split("\t") for ln in out.splitlines()]
    assert a[0][-1] == "phi_inner"


def test_phi_inner_of_the_square_wall_layers():
    # Z0 = 17.12 cm at phi 0.63: the inner surfaces are (1 - pi/6) d = 0.4764 cm closer
    p = {"phi": 0.63, "Z0": PHI_Z0 / 0.63, "d": 1.0}
    assert phi_inner(p) == pytest.approx(0.63 * 17.1208 / (17.1208 - 0.476401), rel=1e-5)
    assert phi_inner({"phi": 0.63}) == pytest.approx(phi_inner(p))   # older tables
    assert phi_inner({"phi": 0.63, "phi_inner": 0.7}) == 0.7          # written by the deck


@pytest.mark.parametrize("text,msg", [
    ("", "no '# run model phi"),
    ("run\tmodel\n", "no '# run model phi"),
    ("# run\tmodel\tphi\n", "missing column"),
    ("# run\tmodel\tphi\tU\tVc\tmu0\tseed\txi_Z\tlambda_SH\nr\tCH\t0.6\t1\tinf\t0.2\t1\n",
     ":2: 7 fields, header has 9"),
    ("# run\tmodel\tphi\tU\tVc\tmu0\tseed\txi_Z\tlambda_SH\nr\tCH\tx\t1\tinf\t0.2\t1\t0.1\tinf\n",
     ":2: phi is not a number"),
    ("# run\tmodel\tphi\tU\tVc\tmu0\tseed\txi_Z\tlambda_SH\n", "no rows"),
])
def test_bad_tables(tmp_path, text, msg):
    f = tmp_path / "t.tsv"
    f.write_text(text)
    with pytest.raises(FormatError, match=msg):
        read_table(f)


def test_only_phic_reads_tables(tmp_path):
    f = tmp_path / "t.tsv"
    f.write_text("# run\tmodel\n")
    p = cli("summary", f, check=False)
    assert p.returncode == 2 and "only the phic command reads campaign tables" in p.stderr
