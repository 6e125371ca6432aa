#!/usr/bin/python3
"""The campaign report: Leipner et al.'s figures and a per-scenario table from a run directory.

Usage: /usr/bin/python3 tools/report.py RUN_DIR -o OUT_DIR [--title T]

RUN_DIR is what `graceloop run` writes: campaign.yaml and one folder per scenario with
scenario.yaml, the lut stage's tables (lut/tables.yaml names them), orbit.h5, noise.h5 and
gfr.h5, as lib/io/layout.hpp declares the run directory (layout.run_path). Writes into OUT_DIR the PNG
figures, summary.csv, summary.json and index.html (each to a temporary name, renamed when
complete). Missing or unreadable stage files skip the figures and columns that need them; the
HTML lists them. The reference of every comparison is the campaign's first scenario; the
degree-RMS figures group the other shapes into families by the part of the shape name before
the first underscore (degree_rms_<family>.png), with a c_D study and an epoch study where the
campaign has them. Figures, table, the signal crossing and the decay computation: docs/report.md.

Exit codes: 0 report written (possibly of a partial run), 1 bad input (RUN_DIR not a directory,
no scenario in it), 2 bad command line. Debian python3 with matplotlib, h5py, numpy, scipy;
python3-yaml to read the YAML files (without it, shape and c_D come from the HDF5 files).
"""
# The code is the package graceloop_report next to this file (its __init__.py lists the
# modules; docs/report.md, "The code"); this script is its command line.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from graceloop_report import cli  # noqa: E402

if __name__ == "__main__":
    sys.exit(cli.main(description=__doc__))
