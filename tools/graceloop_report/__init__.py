"""The campaign report as a package: tools/report.py is its command line (cli.main).

Modules, in the order the report uses them (docs/report.md, "The code"):
  load                the run directory: campaign, scenario folders, stage files, scenario metadata
                      (shape, c_D, epoch, span, W); the fallbacks for what no file states (FALLBACK)
  load_stages         the readers of the stage files (lut, orbit, noise, gfr) into plain arrays
  decay               the decay and the extra decay against the reference from the heights
  labels              legend labels and colours per scenario, c_D as text, scenarios with a stage
  output              the Writer: files under temporary names, the figure lists, stale figures
  figures_srp         srp_standard.png, srp_differences.png
  figures_orbit       altitude_standard.png, altitude_differences.png, distance.png
  figures_area        area.png
  figures_asd         asd_sgrs.png, asd_lri.png
  figures_degree_rms  degree_rms_<family>.png, the c_D and epoch studies, ratio_to_reference.png
  figures_stochastic  stochastic_model.png
  figures_aliasing    degree_rms_aliasing.png
  table               the row per scenario, summary.csv and summary.json
  page                index.html
  cli                 the command line: load, draw, write summary.csv, summary.json, index.html

Importing the package puts tools/ on sys.path (graceloop_layout, plot_lut, plot_gfr_degree_rms,
plot_noise_asd live there) and selects matplotlib's Agg backend, so that the package works from
the source tree and from an installed prefix alike.
"""
import os
import sys
import tempfile

os.environ.setdefault("MPLCONFIGDIR", os.path.join(tempfile.gettempdir(), "graceloop-mpl"))
TOOLS_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if TOOLS_DIR not in sys.path:
    sys.path.insert(0, TOOLS_DIR)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
