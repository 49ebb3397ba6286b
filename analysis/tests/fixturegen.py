"""Writers of synthetic run files in the exact format of doc/output-format.md.

Used by the tests (runs written into tmp_path) and, run as a script, to regenerate the
committed fixtures in ``fixtures/``::

    /usr/bin/python3 analysis/tests/fixturegen.py
"""

import math
import os
import struct

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
#: the committed fixtures
FIXTURES = os.path.join(HERE, "fixtures")

V_MEAN = 0.5393          # cm^3, mean grain volume for d_w = 1 cm (SCENE.md)
COLUMNS = ("v_time v_strain v_Z v_Zspread v_rattlers v_sxz_bot v_szz_bot v_sxz_top "
           "v_szz_top v_eel v_ke").split()


def png_size(path):
    """(width, height) in pixels of a PNG file."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", head[16:24])


def make_params(**over):
    """Paper-scene parameters; Z0 and gammadot follow from phi and U unless given."""
    p = dict(model="SH", scene="paper", N=2000, Lx=10.0, Ly=10.0, Z0=None, phi=0.62,
             U=0.01, gammadot=None, d=1.0, rho=1.854, m=1.0, Kn=1.5e7, Kt=1.5e7,
             gamman=1.5e5, mu0=1.0, Vc=0.06, dt=1e-5, seed=1,
             strain_transient=0.2, strain_sample=0.4)
    p.update(over)
    if p["model"] == "CH":
        p["Vc"] = math.inf
    if p["Z0"] is None:
        p["Z0"] = p["N"] * V_MEAN / (p["Lx"] * p["Ly"] * p["phi"])
    if p["gammadot"] is None:
        p["gammadot"] = p["U"] / p["Z0"]
    return p


def write_params(path, params):
    """Write ``key = value`` lines as LAMMPS ``print ... file`` would."""
    with open(path, "w", encoding="utf-8") as f:
        f.write("# GRANULAR-STRIBECK shear run parameters (cgs units)\n")
        for k, v in params.items():
            v = "inf" if isinstance(v, float) and math.isinf(v) else (
                f"{v:.15g}" if isinstance(v, float) else v)
            f.write(f"{k} = {v}\n")


def write_series(path, cols, fix_id="series", nevery=1000):
    """Write a scalar ``fix ave/time`` file (step, then `` %g`` per value)."""
    n = len(cols["v_strain"])
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"# Time-averaged data for fix {fix_id}\n")
        f.write("# TimeStep " + " ".join(COLUMNS) + "\n")
        for i in range(n):
            f.write(f"{(i + 1) * nevery}" + "".join(f" {cols[c][i]:g}" for c in COLUMNS)
                    + "\n")


def series(params, szz, sxz=None, Z=None, n_transient=0, rng=None, szz_split=0.0):
    """Columns of a run: the last ``len(szz) - n_transient`` samples form the window.

    ``szz``/``sxz`` are wall means; the bottom and top walls get ``-+szz_split`` around it.
    Strain is spaced so that sample ``n_transient`` sits exactly at strain_transient.
    """
    rng = rng or np.random.default_rng(0)
    szz = np.asarray(szz, float)
    n = len(szz)
    sxz = 0.15 * szz if sxz is None else np.asarray(sxz, float)
    Z = 5.0 + 0.01 * rng.standard_normal(n) if Z is None else np.asarray(Z, float)
    st, ss = params["strain_transient"], params["strain_sample"]
    nw = n - n_transient
    if n_transient:
        strain = np.concatenate([np.linspace(0, st, n_transient, endpoint=False),
                                 st + ss * np.arange(nw) / nw])
    else:
        strain = st + ss * np.arange(n) / n
    time = strain * params["Z0"] / params["U"]
    return dict(v_time=time, v_strain=strain, v_Z=Z, v_Zspread=0.3 + 0 * Z,
                v_rattlers=0.05 + 0 * Z, v_sxz_bot=sxz, v_szz_bot=szz - szz_split,
                v_sxz_top=sxz, v_szz_top=szz + szz_split, v_eel=1e-3 * szz,
                v_ke=1e-6 + 0 * Z)


def write_run(prefix, params, cols):
    """Write ``PREFIX.params`` and ``PREFIX.series``; return the prefix."""
    write_params(f"{prefix}.params", params)
    write_series(f"{prefix}.series", cols)
    return str(prefix)


def sawtooth(n, n_drops, low, high, phase=0.5):
    """``n`` samples rising linearly from ``low`` to ``high`` and dropping ``n_drops``
    times (the first drop after ``(1-phase)`` of a period)."""
    period = n / n_drops
    k = (np.arange(n) + phase * period) % period
    return low + (high - low) * np.floor(k) / np.floor(period)


def main():
    here = FIXTURES
    os.makedirs(here, exist_ok=True)
    rng = np.random.default_rng(2025)
    # CH run: transient (stress relaxing from 5e4 with one big drop), then steady 5000
    # dyn/cm^2 with correlated noise; sxz = 0.12 szz. 120 transient + 480 window samples.
    p = make_params(model="CH", mu0=0.2, phi=0.62, seed=3)
    e = np.zeros(480)
    for i in range(1, 480):
        e[i] = 0.8 * e[i - 1] + rng.normal(0, 6.0)
    tr = np.concatenate([np.linspace(5e4, 3e4, 60), np.linspace(1.2e4, 8e3, 60)])
    szz = np.concatenate([tr, 5000 + e])
    write_run(os.path.join(here, "ch_smooth"), p,
              series(p, szz, 0.12 * szz, n_transient=120, rng=rng, szz_split=40.0))
    # SH run at the same phi: saw-tooth 1000 -> 1400 dyn/cm^2 with 6 drops in the window
    # (period 80 samples, mean 1197.5), noise 2; the transient has 2 drops of its own.
    p = make_params(model="SH", Vc=0.06, phi=0.62, seed=3)
    win = sawtooth(480, 6, 1000.0, 1400.0) + rng.normal(0, 2.0, 480)
    tr = sawtooth(120, 2, 3000.0, 4000.0)
    szz = np.concatenate([tr, win])
    write_run(os.path.join(here, "sh_quake"), p,
              series(p, szz, 0.2 * szz, n_transient=120, rng=rng, szz_split=10.0))


if __name__ == "__main__":
    main()
