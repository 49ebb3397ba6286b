"""Detection of quaking: slow build-ups of stress (or Z, or elastic energy) and sudden drops.

The rule, for a series ``y`` sampled in time order:

1. *Noise.* ``d = diff(y)``; the step noise is ``sigma_d = 1.4826 * MAD(d)`` (median
   absolute deviation about the median, scaled to a Gaussian standard deviation). The
   median and MAD ignore the few large drop steps and the steady build-up slope.
2. *Drop steps.* A step is part of a drop when ``d - median(d) < -c*sigma_d`` with
   ``c = 3``: a Gaussian step does so with probability 1.3e-3.
3. *Drops.* Runs of drop steps separated by at most ``gap = 2`` other steps (none of
   which rises by more than ``c*sigma_d``) form one drop, from the sample before its first
   step (the peak) to the sample after its last (the trough).
4. *Events.* A drop is an event when its size ``y_peak - y_trough`` is at least
   ``k*sigma_d`` with ``k = 10`` **and** at least ``frac = 0.05`` of ``|y_peak|``. Ten
   step-noise units need at least three consecutive 3-sigma steps of Gaussian noise
   (probability ~1e-9 per sample), so white noise, random walks and AR(1) noise give no
   events; the 5 % floor ignores the small rearrangements of a smooth flow (the "occasional
   small drops" of the paper's CH series) however quiet the series is.
5. *Rises.* The same rule applied to ``-y`` counts the sudden *rises* (``n_rises``). A
   quake is slow build-up and sudden release: its series is asymmetric in time, with
   sudden drops and no sudden rises. A collisional flow (high inertial number) has a
   spiky stress, sudden rises (impact bursts) as many as sudden drops or more.
6. *Verdict.* A run quakes when it has at least ``min_events = 3`` events in its window
   **and** at least ``asym = 3`` times as many sudden drops as sudden rises: quaking is a
   *repeated* stick-slip (the paper's "quasi-periodic growths and sudden drops"), one or
   two drops can be a single rearrangement, and by point 4 three false events in one
   window are out of reach of noise. Measured on the campaigns (study/results.md): the SH
   run of the Fig. 7 pair (U = 0.1 cm/s, I = 1.4e-4) has 34 drops and 0 rises; SH runs at
   U = 100 cm/s have, below phi_c, 25-51 drops and 41-67 rises, and above it 0-7 drops
   and 5-19 rises (collisional bursts, which point 5 keeps from counting as quakes).

The event rate is events per unit strain of the analysed series.
"""

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.stats import median_abs_deviation

C_STEP = 3.0
K_NOISE = 10.0
FRAC = 0.05
GAP = 2
MIN_EVENTS = 3
ASYM = 3.0
MIN_RATE = 0.0

#: the three series a run's vote reads (study/rules.md R1.0, R2.0): the wall-mean normal
#: stress, the coordination number and the elastic energy of the contacts
VOTE_SIGNALS = ("szz", "Z", "eel")


def step_noise(y):
    """Robust standard deviation of the first differences, ``1.4826*MAD(diff(y))``
    (:func:`scipy.stats.median_abs_deviation` with ``scale="normal"``)."""
    return float(median_abs_deviation(np.diff(np.asarray(y, float)), scale="normal"))


@dataclass
class Event:
    """One drop: sample indices of its peak and trough, strain at the peak, sizes."""

    peak: int
    trough: int
    strain: float
    size: float
    rel_size: float


@dataclass
class QuakeResult:
    """Events of one series and the verdict.

    Attributes
    ----------
    events : list of Event
    noise : float
        ``sigma_d``.
    threshold : float
        Smallest event size in absolute units, ``k*sigma_d`` (the ``frac`` floor is
        relative to each peak).
    strain_span : float
        Strain covered by the series.
    rate : float
        Events per unit strain.
    quaking : bool
        ``len(events) >= min_events`` and ``len(events) >= asym * n_rises``.
    n_rises : int
        Sudden rises: events of ``-y`` by the same rule.
    """

    events: list = field(repr=False)
    noise: float
    threshold: float
    strain_span: float
    rate: float
    quaking: bool
    n_rises: int = 0

    @property
    def n_events(self):
        return len(self.events)

    @property
    def sizes(self):
        """Drop sizes (absolute units), in time order."""
        return np.array([e.size for e in self.events])

    @property
    def rel_sizes(self):
        """Drop sizes relative to the peak value."""
        return np.array([e.rel_size for e in self.events])


def _drops(d, noise, c, gap):
    """(first, last) step indices of merged runs of drop steps."""
    big_down = d < -c * noise
    big_up = d > c * noise
    runs, i, n = [], 0, len(d)
    while i < n:
        if not big_down[i]:
            i += 1
            continue
        first = last = i
        j = i + 1
        while j < n and j - last <= gap + 1 and not big_up[j]:
            if big_down[j]:
                last = j
            j += 1
        runs.append((first, last))
        i = last + 1
    return runs


def _events(y, strain, noise, c, k, frac, gap):
    d = np.diff(y)
    events = []
    for first, last in _drops(d - np.median(d), noise, c, gap):
        peak, trough = first, last + 1
        size = y[peak] - y[trough]
        rel = size / abs(y[peak]) if y[peak] != 0 else math.inf
        if size >= k * noise and rel >= frac:
            events.append(Event(peak, trough, float(strain[peak]), float(size), float(rel)))
    return events


def detect_quakes(y, strain=None, c=C_STEP, k=K_NOISE, frac=FRAC, gap=GAP,
                  min_events=MIN_EVENTS, asym=ASYM, min_rate=MIN_RATE):
    """Find quake events in a series (rule in the module doc).

    Parameters
    ----------
    y : array_like
        sigma_zz, Z or elastic energy in time order (the sampling window only).
    strain : array_like, optional
        Strain of each sample (for the rate and event positions); default: the index.
    c, k, frac, gap, min_events, asym : float, float, float, int, int, float
        Thresholds of the rule.
    min_rate : float
        Events per unit strain a verdict needs besides ``min_events``: the count needed is
        ``max(min_events, ceil(min_rate * strain span))``, so that windows of different
        length are held to the same rate.

    Returns
    -------
    QuakeResult
    """
    y = np.asarray(y, float)
    strain = np.arange(len(y), dtype=float) if strain is None else np.asarray(strain, float)
    if len(y) < 3:
        raise ValueError(f"need >= 3 samples for quake detection, got {len(y)}")
    noise = step_noise(y)
    scale = np.max(np.abs(y)) if np.any(y) else 1.0
    noise = max(noise, 1e-12 * scale)      # exact ramps have MAD 0
    events = _events(y, strain, noise, c, k, frac, gap)
    rises = len(_events(-y, strain, noise, c, k, frac, gap))
    span = float(strain[-1] - strain[0])
    rate = len(events) / span if span > 0 else math.nan
    need = max(min_events, math.ceil(min_rate * span - 1e-9) if span > 0 else 0)
    quaking = len(events) >= need and len(events) >= asym * rises
    return QuakeResult(events, noise, k * noise, span, rate, quaking, rises)


def run_quakes(run, signal="szz", **kw):
    """:func:`detect_quakes` on a run's sampling window; ``signal`` as in ``Run.signal``."""
    w = run.window
    return detect_quakes(run.signal(signal)[w], run.series["v_strain"][w], **kw)


def ccdf(sizes):
    """Complementary cumulative distribution ``(sorted sizes, P(size >= s))``."""
    s = np.sort(np.asarray(sizes, float))
    return s, 1.0 - np.arange(len(s)) / max(len(s), 1)


@dataclass
class Vote:
    """Two-of-three verdict of one run: ``quaking`` is None when a series is missing (a
    stock CH run tallies no elastic energy: its ``eel`` is 0 throughout)."""

    quaking: object
    by: dict
    missing: tuple

    @property
    def detail(self):
        return ", ".join(f"{s} {'yes' if q.quaking else 'no'} ({q.n_events})"
                         for s, q in self.by.items()) + \
            "".join(f", {s} missing" for s in self.missing)


def vote(run, signals=VOTE_SIGNALS, **kw):
    """:func:`run_quakes` on each of ``signals``; quaking when at least two of the three
    say so, None (not judged) when one of them is missing or identically zero."""
    by, missing = {}, []
    for s in signals:
        try:
            y = run.signal(s)[run.window]
        except ValueError:
            missing.append(s)
            continue
        if not np.any(y):
            missing.append(s)
            continue
        by[s] = run_quakes(run, s, **kw)
    n = sum(q.quaking for q in by.values())
    return Vote(None if missing else n >= 2, by, tuple(missing))
