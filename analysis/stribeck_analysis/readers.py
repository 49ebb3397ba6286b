"""Readers for the outputs of the shear deck and for LAMMPS logs.

The file formats are fixed by ``doc/output-format.md``:

* ``PREFIX.params``: ``key = value`` lines written by LAMMPS ``print ... file``;
* ``PREFIX.series``: a ``fix ave/time`` file (two ``#`` header lines, then one line of
  numbers per sample);
* LAMMPS log files: thermo blocks found as in LAMMPS' ``python/lammps/formats.py``;
* LAMMPS data files (``write_data``): the box and the Atoms section (the packings of
  ``examples/prepare/in.prepare``).

Every reader raises :class:`FormatError` (a ``ValueError``) naming the file and the line
when the input is empty, truncated or not what it claims to be. A run's parameters come
from its ``.params`` file only, never from its file or folder name.
"""

import math
import os
import re
from dataclasses import dataclass, field

import numpy as np

#: keys of ``PREFIX.params`` the analysis needs
REQUIRED_PARAMS = ("model", "phi", "U", "gammadot", "d", "rho", "m", "Kn", "gamman", "mu0",
                   "Vc", "strain_transient")
#: columns of ``PREFIX.series`` the analysis needs
REQUIRED_COLUMNS = ("v_strain", "v_Z", "v_sxz_bot", "v_szz_bot", "v_sxz_top", "v_szz_top")

AVE_TIME_HEADER = "# Time-averaged data for fix"
_STEP_RE = re.compile(r"^\s*Step\s")


class FormatError(ValueError):
    """An input file is empty, truncated or of the wrong kind.

    Parameters
    ----------
    path : str
        The offending file.
    lineno : int or None
        1-based line number, or None when the problem is the file as a whole.
    msg : str
        What is wrong.
    """

    def __init__(self, path, lineno, msg):
        self.path, self.lineno, self.msg = str(path), lineno, msg
        where = f"{path}:{lineno}" if lineno else f"{path}"
        super().__init__(f"{where}: {msg}")


def parse_value(text):
    """Return ``text`` as int, float (``inf`` allowed) or stripped string."""
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def read_params(path):
    """Read a ``PREFIX.params`` file.

    Parameters
    ----------
    path : str or os.PathLike
        File of ``key = value`` lines; ``#`` starts a comment, blank lines are skipped.

    Returns
    -------
    dict
        Values converted to int or float where they parse (``inf`` -> ``math.inf``),
        strings otherwise.

    Raises
    ------
    FormatError
        On an empty file, a line without ``=``, an empty key or a repeated key.
    """
    params = {}
    with open(path, encoding="utf-8") as f:
        for lineno, line in enumerate(f, 1):
            text = line.split("#", 1)[0].strip()
            if not text:
                continue
            key, sep, value = text.partition("=")
            key, value = key.strip(), value.strip()
            if not sep or not key or not value or " " in key:
                raise FormatError(path, lineno, f"expected 'key = value', got {line.strip()!r}")
            if key in params:
                raise FormatError(path, lineno, f"key {key!r} given twice")
            params[key] = parse_value(value)
    if not params:
        raise FormatError(path, None, "empty params file (no 'key = value' lines)")
    return params


def read_fix_ave_time(path):
    """Read a scalar-mode ``fix ave/time`` output file.

    Parameters
    ----------
    path : str or os.PathLike
        File whose first line starts with ``# Time-averaged data for fix`` and whose
        second line is ``# TimeStep name1 name2 ...``.

    Returns
    -------
    dict of str to numpy.ndarray
        One float array per column, keyed by the header names (``TimeStep`` included).

    Raises
    ------
    FormatError
        If the file is empty, lacks the header (a foreign file), has no data, a line with
        the wrong number of fields (e.g. a truncated last line), a non-numeric or
        non-finite field, a repeated header with other columns, or a TimeStep that does
        not increase.
    """
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    if not lines or not "".join(lines).strip():
        raise FormatError(path, None, "empty file")
    if not lines[0].startswith(AVE_TIME_HEADER):
        raise FormatError(path, 1, f"not a fix ave/time file: first line is not "
                                   f"{AVE_TIME_HEADER!r}... but {lines[0][:60]!r}")
    if len(lines) < 2 or not lines[1].startswith("# TimeStep"):
        raise FormatError(path, 2, "not a scalar fix ave/time file: second line is not "
                                   "'# TimeStep name ...'")
    names = lines[1][1:].split()
    rows = []
    for lineno, line in enumerate(lines[2:], 3):
        if not line.strip():
            continue
        if line.startswith("#"):
            if line.startswith("# TimeStep") and line[1:].split() != names:
                raise FormatError(path, lineno, "repeated header with different columns")
            continue
        fields = line.split()
        last = lineno == len(lines)
        if len(fields) != len(names):
            what = "truncated last line" if last else "ragged line"
            raise FormatError(path, lineno, f"{what}: {len(fields)} fields, "
                                            f"expected {len(names)} ({' '.join(names)})")
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            raise FormatError(path, lineno, f"non-numeric field in {line.strip()[:60]!r}") \
                from None
        if not all(map(math.isfinite, rows[-1])):
            raise FormatError(path, lineno, "non-finite value (nan/inf): did the run blow up?")
        if len(rows) > 1 and rows[-1][0] <= rows[-2][0]:
            raise FormatError(path, lineno, f"TimeStep {fields[0]} does not increase "
                                            "(appended or restarted output?)")
    if not rows:
        raise FormatError(path, None, "fix ave/time header but no data lines")
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(names)}


@dataclass
class ThermoBlock:
    """One thermo block of a LAMMPS log.

    Attributes
    ----------
    columns : dict of str to numpy.ndarray
        Thermo keywords (``Step``, ``Temp``, ...) to values.
    complete : bool
        True when the block ended with ``Loop time of ...``; False for a run that died.
    """

    columns: dict
    complete: bool


def _numeric(fields):
    try:
        return [float(x) for x in fields]
    except ValueError:
        return None


def read_log(path):
    """Read the thermo blocks of a LAMMPS log (``thermo_style`` one-line format).

    A block starts at a line matching ``^\\s*Step``; its lines are kept only if they have
    as many fields as the header and all are numbers (warnings and other text inside a
    run are skipped); it ends at ``Loop time of``.

    Parameters
    ----------
    path : str or os.PathLike
        LAMMPS log file.

    Returns
    -------
    list of ThermoBlock
        In file order. A last block without ``Loop time`` is returned with
        ``complete=False``.

    Raises
    ------
    FormatError
        If the file is empty or has no thermo block with data.
    """
    blocks, keys, rows = [], None, []
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    if not text.strip():
        raise FormatError(path, None, "empty log file")
    for line in text.splitlines():
        if _STEP_RE.match(line):
            keys, rows = line.split(), []
        elif keys is not None and line.startswith("Loop time of"):
            blocks.append(ThermoBlock(_columns(keys, rows), True))
            keys = None
        elif keys is not None:
            fields = line.split()
            values = _numeric(fields) if len(fields) == len(keys) else None
            if values is not None:
                rows.append(values)
    if keys is not None and rows:
        blocks.append(ThermoBlock(_columns(keys, rows), False))
    blocks = [b for b in blocks if len(b.columns["Step"])]
    if not blocks:
        raise FormatError(path, None, "no thermo block (no 'Step ...' header followed by "
                                      "numeric lines): not a LAMMPS log?")
    return blocks


def _columns(keys, rows):
    data = np.array(rows, dtype=float).reshape(len(rows), len(keys))
    return {k: data[:, i] for i, k in enumerate(keys)}


_BOX_RE = re.compile(r"^\s*(\S+)\s+(\S+)\s+([xyz])lo\s+[xyz]hi\b")
_COUNT_RE = re.compile(r"^\s*(\d+)\s+atoms\s*$")


@dataclass
class DataFile:
    """The box and the atoms of a LAMMPS data file.

    Attributes
    ----------
    box : dict of str to tuple
        ``{"x": (xlo, xhi), "y": ..., "z": ...}``.
    style : str
        The atom style named in the ``Atoms # style`` line, "" if none.
    atoms : numpy.ndarray
        One row per atom, the columns of the Atoms section in file order (for ``sphere``:
        id type diameter density x y z, then the image flags if written).
    """

    box: dict
    style: str
    atoms: np.ndarray


def read_data(path):
    """Read the header box and the Atoms section of a LAMMPS data file.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    DataFile

    Raises
    ------
    FormatError
        If the header lacks the atom count or a box line, there is no Atoms section, a line
        of it is not numeric or has another number of fields, or the section holds another
        number of atoms than the header says.
    """
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    box, natoms, start = {}, None, None
    for i, ln in enumerate(lines[1:], 2):
        text = ln.split("#", 1)[0]
        if text.strip() == "Atoms":
            start = i
            break
        m = _BOX_RE.match(text)
        if m:
            box[m.group(3)] = (float(m.group(1)), float(m.group(2)))
        m = _COUNT_RE.match(text)
        if m:
            natoms = int(m.group(1))
    if natoms is None or set(box) != {"x", "y", "z"}:
        raise FormatError(path, None, "no 'N atoms' line or box lines in the header: not a "
                                      "LAMMPS data file?")
    if start is None:
        raise FormatError(path, None, "no Atoms section")
    style = lines[start - 1].split("#", 1)[1].strip() if "#" in lines[start - 1] else ""
    rows, width = [], None
    for lineno in range(start + 2, len(lines) + 1):
        text = lines[lineno - 1].split("#", 1)[0]
        if not text.strip():
            break
        values = _numeric(text.split())
        if values is None or (width is not None and len(values) != width):
            raise FormatError(path, lineno, f"bad Atoms line {lines[lineno - 1].strip()!r}")
        width = len(values)
        rows.append(values)
    if len(rows) != natoms:
        raise FormatError(path, None, f"header says {natoms} atoms, Atoms section has "
                                      f"{len(rows)}")
    return DataFile(box, style, np.array(rows, float))


@dataclass
class Run:
    """One shear run: its parameters and its time series.

    Attributes
    ----------
    prefix : str
        Output prefix (path without ``.params`` / ``.series``); a label only.
    params : dict
        Contents of ``PREFIX.params``.
    series : dict of str to numpy.ndarray
        Columns of ``PREFIX.series``.
    """

    prefix: str
    params: dict
    series: dict = field(repr=False)

    def __getitem__(self, key):
        return self.params[key]

    @property
    def window(self):
        """Boolean mask of the sampling window (``v_strain >= strain_transient``)."""
        return self.series["v_strain"] >= self.params["strain_transient"]

    def wall_mean(self, name):
        """Wall-averaged stress series, ``name`` = ``"sxz"`` or ``"szz"``."""
        return 0.5 * (self.series[f"v_{name}_bot"] + self.series[f"v_{name}_top"])

    def signal(self, name):
        """A named series: ``szz``/``sxz`` (wall means) or a column without ``v_``."""
        if name in ("szz", "sxz"):
            return self.wall_mean(name)
        col = name if name.startswith("v_") else f"v_{name}"
        if col not in self.series:
            raise ValueError(f"{self.prefix}.series has no column {col!r}; it has "
                             f"{', '.join(self.series)}")
        return self.series[col]


def prefix_of(path):
    """Strip a ``.params`` or ``.series`` suffix from ``path``."""
    path = os.fspath(path)
    for ext in (".params", ".series"):
        if path.endswith(ext):
            return path[: -len(ext)]
    return path


def load_run(path):
    """Load a run from its prefix (or its ``.params`` / ``.series`` path).

    Parameters
    ----------
    path : str or os.PathLike
        ``PREFIX``, ``PREFIX.params`` or ``PREFIX.series``.

    Returns
    -------
    Run

    Raises
    ------
    FormatError
        If a file is malformed, a required key or column is missing, the model is not
        CH/SH, or no sample lies in the sampling window.
    FileNotFoundError
        If one of the two files does not exist.
    """
    prefix = prefix_of(path)
    ppath, spath = prefix + ".params", prefix + ".series"
    params = read_params(ppath)
    missing = [k for k in REQUIRED_PARAMS if k not in params]
    if missing:
        raise FormatError(ppath, None, f"missing key(s): {', '.join(missing)}")
    if params["model"] not in ("CH", "SH"):
        raise FormatError(ppath, None, f"model must be CH or SH, not {params['model']!r}")
    for k in REQUIRED_PARAMS:
        if k != "model" and not isinstance(params[k], (int, float)):
            raise FormatError(ppath, None, f"key {k!r} is not a number: {params[k]!r}")
    series = read_fix_ave_time(spath)
    missing = [c for c in REQUIRED_COLUMNS if c not in series]
    if missing:
        raise FormatError(spath, 2, f"missing column(s): {', '.join(missing)}")
    run = Run(prefix, params, series)
    if not run.window.any():
        raise FormatError(spath, None, f"no sample with v_strain >= strain_transient = "
                                       f"{params['strain_transient']}")
    return run

