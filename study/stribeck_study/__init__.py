"""The study of GRANULAR-STRIBECK: the paper of Lo and Tsai judged by the fixed rules of
``study/rules.md`` on the committed campaign tables.

Run from ``study/`` as ``/usr/bin/python3 -m stribeck_study COMMAND`` or through the
Snakefile there; it imports the package's library ``stribeck_analysis`` (readers, quake
detection, phi_c, plots) as ``study/stribeck_analysis``, a link to ``../analysis``'s, or
installed (pyproject.toml). Nothing in the package reads the study; this package reads both.

- :mod:`.campaign`: a campaign's definition, its runs, the one TSV reader, scene -> N;
- :mod:`.runs`: the jobs of a campaign (packing, run, rows, checkpoints, commits);
- :mod:`.data`: the committed tables (rows, quake verdicts, kept series, phi_c);
- :mod:`.paper`: the paper's values with their tex lines;
- :mod:`.rules`: the verdict engine, one function per rule id;
- :mod:`.tables`: ``study/tables/claims.tsv`` and the verdict columns of ``phic.tsv``;
- :mod:`.figures`: ``study/figures/*.png``;
- :mod:`.report`: the generated parts of ``study/results.md``;
- :mod:`.diagnostics`: tables results.md quotes, and the cost of campaigns;
- :mod:`.cli`: the commands.
"""
