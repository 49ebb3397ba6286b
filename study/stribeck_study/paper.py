"""The paper's values, each with the line of ``../shared/reference/paper-lo-tsai-quaking.tex``
it is printed on and only the uncertainty printed beside it (rules.md R1.0: none is borrowed
from another sentence)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class Value:
    """A number of the paper: ``value +- se`` (se = 0 where it prints none) at ``line``."""

    value: float
    se: float
    line: str

    def text(self):
        """As the paper prints it: the value to the digits of its +-."""
        if not self.se:
            return f"{self.value:g}"
        nd = len(repr(self.se).split(".")[1]) if "." in repr(self.se) else 0
        return f"{self.value:.{nd}f} +- {self.se:g}"


@dataclass(frozen=True)
class Pair:
    """A CH/SH pair of the paper sharing phi_c (Figs. 4-7)."""

    name: str
    fig: str
    mu0: float
    vc: float
    phic: Value
    slope: Value


PAIRS = (Pair("0.630", "4a", 0.001, 6e-5, Value(0.630, 0.001, "180, 189"),
              Value(1.78, 0.08, "189")),
         Pair("0.585", "4b", 1.0, 6000.0, Value(0.585, 0.002, "180, 189"),
              Value(2.27, 0.15, "189")),
         Pair("0.607", "5a", 0.2, 0.06, Value(0.607, 0.003, "199, 210"),
              Value(1.90, 0.07, "199")),
         Pair("0.586", "5b", 0.5, 0.6, Value(0.586, 0.003, "199"),
              Value(2.04, 0.05, "199")))
PAIR = {p.name: p for p in PAIRS}

#: Fig. 2a (U = 0.1 cm/s, line 138): the two CH values line 143 prints, no +-
CH_FIG2A = {0.001: Value(0.632, 0.0, "143"), 1.0: Value(0.585, 0.0, "143")}
#: Table 1 (lines 157-163) and Fig. 3 (line 147): case -> (Vc, Kn, gamman, phi_c)
TABLE1 = {1: (0.6, 1.5e6, 1.5e5, Value(0.583, 0.0, "147")),
          2: (6.0, 1.5e7, 1.5e5, Value(0.583, 0.0, "147")),
          3: (0.06, 1.5e7, 1.5e5, Value(0.604, 0.0, "147")),
          4: (0.006, 1.5e8, 1.5e7, Value(0.604, 0.0, "147"))}
#: the nine panels of Fig. 1 (caption, line 122)
FIG1_PANELS = (("CH", 0.001, 0.1), ("CH", 0.2, 0.1), ("CH", 1.0, 0.1),
               ("SH", 6e-6, 0.01), ("SH", 0.06, 0.01), ("SH", 600.0, 0.01),
               ("SH", 6e-4, 1.0), ("SH", 0.06, 1.0), ("SH", 6e4, 1.0))
#: "about 0.64 while mu0 -> 0, about 0.55 while mu0 -> infinity" (line 141) as bounds
PHIC_LIMITS = (0.545, 0.645, "141")
#: Fig. 6 (line 208): the stable stress ratio of the 0.630 pair, no +-
PLATEAU_0630 = Value(0.125, 0.0, "208")
#: Fig. 6 caption (line 214) and Fig. 7a caption (line 230): phi and gammadot windows
WINDOW_0630 = dict(phi=(0.613, 0.641), gdot=(5.711e-4, 5.972), line="214")
WINDOW_0607 = dict(phi=(0.536, 0.613), gdot=(4.994e-4, 5.711), line="230")
#: line 210/230: the split below I = 2e-2
I_SPLIT = Value(2e-2, 0.0, "210, 230")
#: panel labels of Fig. 7 (lines 224, 226)
I_ALPHA_SH = Value(3.05e-5, 0.0, "224")
I_BETA_CH = Value(1.35e-5, 0.0, "226")
#: "almost five times" (line 235) read as the numbers that round to 5 (R1.0)
STRESS_RATIO = (4.5, 5.5, "235")
