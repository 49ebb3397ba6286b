"""The study of GRANULAR-STRIBECK: the paper of Lo and Tsai judged by the fixed rules of
``study/rules.md`` on the committed campaign tables.

Run from ``study/`` as ``/usr/bin/python3 -m stribeck_study COMMAND``; it imports the
package's library ``stribeck_analysis`` from ``../analysis`` (readers, quake detection,
phi_c, plots). Nothing in the package reads the study; this package reads both.

- :mod:`.data`: the committed tables (rows, quake verdicts, kept series, phi_c);
- :mod:`.paper`: the paper's values with their tex lines;
- :mod:`.rules`: the verdict engine, one function per rule id;
- :mod:`.tables`: ``study/tables/claims.tsv`` and the verdict columns of ``phic.tsv``;
- :mod:`.figures`: ``study/figures/*.png``;
- :mod:`.report`: the generated parts of ``study/results.md``.
"""

import os
import sys

try:                      # the package's library, from ../analysis when not installed
    import stribeck_analysis  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                    "analysis"))
