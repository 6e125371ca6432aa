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
import argparse
import csv
import datetime
import glob
import html
import io
import json
import os
import re
import sys
import tempfile

os.environ.setdefault("MPLCONFIGDIR", os.path.join(tempfile.gettempdir(), "graceloop-mpl"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import scipy.signal  # noqa: E402

import graceloop_layout as layout  # noqa: E402
import plot_gfr_degree_rms  # noqa: E402
import plot_lut  # noqa: E402
import plot_noise_asd  # noqa: E402

try:
    import yaml
except ImportError:  # the HDF5 files carry shape and c_D too
    yaml = None

STAGES = ("lut", "orbit", "noise", "gfr")
TABLE_DEGREES = (10, 30, 60, 90)
DEFAULT_SOLAR_FLUX_W_M2 = 1368.0  # default of forces.srp.flux_w_m2 (lib/dynamics/scenario.cpp; Leipner et al.'s W)
DEFAULT_EPOCH_UTC = "2008-01-08T00:00:00"  # default of epoch_utc (lib/dynamics/scenario.cpp)
SPEED_OF_LIGHT_M_S = 299792458.0
DAY_S = 86400.0
# Figures of every campaign; besides them one degree_rms_<family>.png per shape family
# (degree_rms_figures), all matched by FIGURE_PATTERNS when stale ones are removed.
FIGURES = ("srp_standard.png", "srp_differences.png", "altitude_standard.png", "altitude_differences.png",
           "distance.png", "area.png", "asd_sgrs.png", "asd_lri.png", "degree_rms_cd_study.png",
           "degree_rms_epochs.png", "ratio_to_reference.png", "stochastic_model.png")
FIGURE_PATTERNS = ("degree_rms_*.png",)
OTHER_SHAPES_FIGURE = "degree_rms_other_shapes.png"  # family names have no underscore: no clash
DECAY_METHOD = ("For each satellite, a straight line h(t) = a + b t is fitted by least squares to the mean "
                "geodetic height per revolution (/satellites/X/height_m averaged between /diagnostics/X/"
                "revolution_start_t_s and revolution_end_t_s of the orbit file, at the revolutions' mid "
                "times); the decay over the span is -b T, with T the scenario's span (span_days, else the "
                "orbit file's time span). The extra decay of a scenario is -b' T for the line through the "
                "difference of its mean heights and the reference scenario's (the campaign's first), both "
                "averaged over the reference's revolution windows (positive: it lost more height). The mean rather than the maximum "
                "per revolution: the height profile of a revolution has two nearly equal maxima, and the "
                "maximum jumps between them at slightly different revolutions in different scenarios (a "
                "30-40 m artefact in the differences); the maximum is still drawn for the reference scenario, "
                "as in Leipner et al. Orbit files without height_m fall back to the maximum per revolution.")


# ---------------------------------------------------------------- reading


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_yaml(path):
    """The file's mapping, or None when it is missing, unparsable or python3-yaml is absent."""
    if yaml is None or not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None
    return data if isinstance(data, dict) else None


def yaml_text_name(path):
    """`name:` of a YAML file by a plain line match (used when python3-yaml is absent)."""
    try:
        with open(path) as f:
            m = re.search(r"^name:\s*['\"]?([^'\"#\n]+?)['\"]?\s*(#.*)?$", f.read(), re.M)
    except OSError:
        return None
    return m.group(1) if m else None


def scalar(dataset):
    return float(np.asarray(dataset[()]).reshape(-1)[0])


def campaign_of(run_dir):
    """(campaign name, scenario names in campaign order) from RUN_DIR/campaign.yaml."""
    path = layout.run_path("campaign", run_dir)
    data = read_yaml(path)
    if data is None:
        return yaml_text_name(path), []
    names = [os.path.splitext(os.path.basename(str(s)))[0] for s in data.get("scenarios") or []]
    return data.get("name"), names


def scenario_dirs(run_dir, listed, out_dir):
    """Scenario names: the campaign's, then any other folder with scenario.yaml or a stage file."""
    names = list(listed)
    for entry in sorted(os.listdir(run_dir)):
        d = os.path.join(run_dir, entry)
        if entry in names or not os.path.isdir(d) or os.path.abspath(d) == os.path.abspath(out_dir):
            continue
        if any(os.path.exists(layout.run_path(k, run_dir, entry)) for k in ("scenario", "orbit", "noise", "gfr")) \
                or glob.glob(lut_table_pattern(run_dir, entry, "*")):
            names.append(entry)
    return names


def provenance(f, stage):
    """The provenance attributes of `stage`'s file (layout.every_file) and its wall time."""
    a = f.attrs
    out = {k: text(a.get(layout.every_file(k), "")) for k in ("graceloop_version", "git_commit", "config_sha256", "created_utc")}
    wall = layout.attribute(stage, "wall_time_s")[1]
    out["wall_time_s"] = float(a[wall]) if wall in a else None
    return out


def load_lut(path):
    t = plot_lut.load(path)
    return {"table": t}


def load_orbit(path):
    with h5py.File(path, "r") as f:
        def orbit(key, s=None):
            return layout.path("orbit", key, s)
        out = {"t_s": finite(f, orbit("t_tt_s")), "sat": {}}
        for s in ("A", "B"):
            area = finite(f, orbit("cross_section_area_m2", s))
            if orbit("r_gcrf_m", s) in f:
                finite(f, orbit("r_gcrf_m", s))
            mean = f[orbit("mean_cross_section_area_m2", s)]
            out["sat"][s] = {"max_height_m": f[orbit("max_height_m", s)][:], "max_height_t_s": f[orbit("max_height_t_s", s)][:],
                             **mean_height_per_revolution(f, s, out["t_s"]),
                             "area_m2": area, "mean_area_m2": scalar(mean) if mean.size else float(area.mean()),
                             "c_d": scalar(f[orbit("c_d", s)]) if orbit("c_d", s) in f else None}
        out["distance"] = {k: f[orbit("distance_" + k)][:] for k in ("revolution_start_t_s", "min_m", "max_m")}
        out["config"] = text(f.attrs.get(layout.every_file("config"), ""))
        epoch = layout.attribute("orbit", "epoch_utc")
        out["epoch_utc"] = text(f[epoch[0]].attrs[epoch[1]]) if epoch[1] in f[epoch[0]].attrs else None
    return out


def mean_height_per_revolution(f, s, t_s):
    """{"mean_height_m", "mean_height_t_s"} per revolution from the orbit's height_m of
    satellite s and its revolution bounds, or {} when the file lacks them."""
    names = tuple(layout.path("orbit", k, s) for k in ("height_m", "revolution_start_t_s", "revolution_end_t_s"))
    if not all(n in f for n in names):
        return {}
    h, start, end = (f[n][:] for n in names)
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (h[1:] + h[:-1]) * np.diff(t_s))])
    keep = (start >= t_s[0]) & (end <= t_s[-1]) & (end > start)
    windows = (start[keep], end[keep])
    return {"mean_height_m": window_means(t_s, integral, windows), "mean_height_t_s": 0.5 * (windows[0] + windows[1]),
            "height_t_s": t_s, "height_integral": integral, "windows": windows}


def window_means(t_s, integral, windows):
    """Time averages of the height over exactly [start, end] of each window: the trapezoid
    integral interpolated at the bounds (a plain mean of the samples inside would gain or lose a
    sample at the ends: ~10 m for a revolution whose height varies by +-10 km)."""
    start, end = windows
    return (np.interp(end, t_s, integral) - np.interp(start, t_s, integral)) / (end - start)


def height_difference(own, ref):
    """(t, own - ref): mean heights per revolution of both runs over the reference run's
    revolution windows (the same time windows, so the boundary quantisation to the output step
    cancels), else the per-revolution maxima revolution by revolution."""
    if "windows" in own and "windows" in ref:
        w = ref["windows"]
        inside = (w[0] >= own["height_t_s"][0]) & (w[1] <= own["height_t_s"][-1])
        w = (w[0][inside], w[1][inside])
        d = window_means(own["height_t_s"], own["height_integral"], w) - window_means(
            ref["height_t_s"], ref["height_integral"], w)
        return 0.5 * (w[0] + w[1]), d
    n = min(len(own["max_height_m"]), len(ref["max_height_m"]))
    return ref["max_height_t_s"][:n], own["max_height_m"][:n] - ref["max_height_m"][:n]


def extra_decay_m(own, ref, span_s):
    """Height lost over the span beyond the reference run: minus the slope of the least-squares
    line through height_difference, times the span."""
    t, d = height_difference(own, ref)
    if len(t) < 2 or span_s is None:
        return None
    return float(-np.polyfit(t, d, 1)[0] * span_s)


def height_series(sat):
    """The series the decay is measured on: mean height per revolution, else the maximum."""
    if "mean_height_m" in sat:
        return sat["mean_height_t_s"], sat["mean_height_m"]
    return sat["max_height_t_s"], sat["max_height_m"]


def welch_asd(x, dt_s):
    """One-sided ASD by Welch (Hann, 50 % overlap, mean removed); segments of the largest power
    of two <= N/4, at most 2^16 samples."""
    n = 2 ** int(np.floor(np.log2(max(len(x) // 4, 16))))
    f, p = scipy.signal.welch(x, fs=1.0 / dt_s, window="hann", nperseg=min(n, 2 ** 16), detrend="constant")
    return f[1:], np.sqrt(p[1:])


def load_noise(path):
    with h5py.File(path, "r") as f:
        lri = f[layout.path("noise", "lri")]
        sampling = layout.attribute("noise", "sampling_s")[1]
        dt = float(lri.attrs[sampling]) if sampling in lri.attrs else float(f.attrs[sampling])
        out = {"frequency_hz": f[layout.path("noise", "target_frequency_hz")][:], "sat": {},
               "lri_target": f[layout.path("noise", "target_lri")][:], "lri_welch": welch_asd(lri[:], dt)}
        for s in ("A", "B"):
            series = layout.path("noise", "accelerometer", s)
            out["sat"][s] = {"target": f[layout.path("noise", "target_accelerometer", s)][:],
                             "welch_x": welch_asd(f[series][:, 0], dt)}
    return out


def finite(f, name):
    """The dataset's values; a ValueError naming it and the first bad index when one is NaN or infinite."""
    v = f[name][:]
    bad = np.flatnonzero(~np.isfinite(np.asarray(v, dtype=float)))
    if bad.size:
        raise ValueError(f"dataset {name} has a non-finite value at index {int(bad[0])}")
    return v


SIGNAL = plot_gfr_degree_rms.SIGNAL_DATASET  # time-variable signal proxy, one value per degree 0..max


def load_gfr(path):
    with h5py.File(path, "r") as f:
        def gfr(key):
            return layout.path("gfr", key)

        def root(key):
            return layout.attribute("gfr", key)[1]
        year = layout.attribute("gfr", "signal_year")[1]
        formal = gfr("formal_geoid_height_m")
        stochastic = {"frequency_hz": "stochastic_frequency_hz", "model_asd": "model_asd", "residual_asd": "residual_asd",
                      "target_asd": "target_asd"}
        return {"degree": f[gfr("degree")][:].astype(int), "rms_m": finite(f, gfr("geoid_height_m")),
                "min_degree": int(f.attrs[root("min_degree")]), "max_degree": int(f.attrs[root("max_degree")]),
                "sigma0": [float(v) for v in np.atleast_1d(finite(f, gfr("sigma0")))],
                "formal_m": f[formal][:] if formal in f else None,
                "model": text(f.attrs.get(root("functional_model"), "")),
                "stochastic_model": text(f.attrs.get(root("stochastic_model"), "paper")),
                "signal_m": finite(f, SIGNAL) if SIGNAL in f else None,
                "signal_year": float(f[SIGNAL].attrs[year]) if SIGNAL in f and year in f[SIGNAL].attrs else None,
                "stochastic": {k: f[gfr(key)][:] for k, key in stochastic.items() if gfr(key) in f}}


LOADERS = {"lut": load_lut, "orbit": load_orbit, "noise": load_noise, "gfr": load_gfr}


def lut_table_pattern(run_dir, name, shape):
    """The glob of the lut stage's tables of `shape` in the scenario's folder (layout lut_table)."""
    return layout.run_path("lut_table", run_dir, name).replace("{shape}", shape).replace("{hash12}", "*")


def stated_lut_table(run_dir, name, satellite="A"):
    """The table the lut stage states for `satellite` (lut/tables.yaml), or None."""
    statement = read_yaml(layout.run_path("lut_tables", run_dir, name)) or {}
    entry = (statement.get("satellites") or {}).get(satellite) or {}
    return entry.get("table")


def stage_file(run_dir, name, stage, shape):
    """The scenario's file of `stage`; for lut the table the lut stage states for satellite A,
    else (a run directory from before the statement) the newest table of the scenario's shape."""
    if stage != "lut":
        return layout.run_path(stage, run_dir, name)
    stated = stated_lut_table(run_dir, name)
    if stated:
        return stated if os.path.isabs(stated) else os.path.join(run_dir, name, stated)
    found = sorted(glob.glob(lut_table_pattern(run_dir, name, shape or "*")), key=os.path.getmtime)
    return found[-1] if found else lut_table_pattern(run_dir, name, shape or "<shape>")


def shape_and_cd(config):
    """(shape stem, c_D) of satellite A from a scenario mapping (shape file or LUT stem)."""
    sat = ((config or {}).get("satellites") or {}).get("A") or {}
    ref = sat.get("shape") or sat.get("lut") or ""
    shape = os.path.splitext(os.path.basename(str(ref)))[0] or None
    cd = sat.get("c_d")
    return shape, float(cd) if cd is not None else None


def parse_epoch(value):
    """A naive UTC datetime from an ISO 8601 text (e.g. 2008-01-08T00:00:00, with or without
    fraction or Z) or a datetime (YAML reads an unquoted timestamp as one); None when unparsable."""
    if isinstance(value, datetime.datetime):
        return value.replace(tzinfo=None)
    if isinstance(value, datetime.date):
        return datetime.datetime(value.year, value.month, value.day)
    try:
        return datetime.datetime.fromisoformat(str(value).strip().rstrip("Z").replace(" ", "T")).replace(tzinfo=None)
    except ValueError:
        return None


def epoch_text(epoch):
    """2008-01-08 at midnight, else 2008-01-08 12:00:00 (UTC)."""
    if epoch.time() == datetime.time(0):
        return epoch.strftime("%Y-%m-%d")
    return epoch.strftime("%Y-%m-%d %H:%M:%S")


def epoch_of(sc, config, orbit):
    """The start epoch (UTC) of the scenario: epoch_utc of scenario.yaml, else the /time
    attribute epoch_utc of the orbit file, else the default of lib/dynamics/scenario.cpp when a
    scenario.yaml was read without the key; None when nothing says. A disagreement between the
    scenario and the orbit file, or an unparsable value, is listed as a problem."""
    own = config.get("epoch_utc") if config else None
    epoch = parse_epoch(own) if own is not None else None
    if own is not None and epoch is None:
        sc["problems"].append(f"{sc['name']}/scenario.yaml: epoch_utc '{own}' is not an ISO 8601 time")
    flown = parse_epoch(orbit["epoch_utc"]) if orbit and orbit.get("epoch_utc") else None
    if orbit and orbit.get("epoch_utc") and flown is None:
        sc["problems"].append(f"{sc['files']['orbit']}: /time epoch_utc '{orbit['epoch_utc']}' is not an ISO 8601 time")
    if epoch is not None and flown is not None and abs((epoch - flown).total_seconds()) > 1e-3:
        sc["problems"].append(f"{sc['name']}: epoch {epoch_text(epoch)} in scenario.yaml but {epoch_text(flown)} "
                              "in orbit.h5")
    if epoch is None and own is None:
        epoch = flown if flown is not None else parse_epoch(DEFAULT_EPOCH_UTC) if config else None
    return epoch


def load_scenario(run_dir, name):
    sc = {"name": name, "missing": [], "problems": [], "provenance": {}, "data": {}, "files": {}}
    config = read_yaml(layout.run_path("scenario", run_dir, name))
    sc["config"] = config
    if not os.path.exists(layout.run_path("scenario", run_dir, name)):
        sc["missing"].append(os.path.relpath(layout.run_path("scenario", run_dir, name), run_dir))
    shape, cd = shape_and_cd(config)
    sc["span_s"] = float(config["span_days"]) * DAY_S if config and "span_days" in config else None
    for stage in STAGES:
        path = stage_file(run_dir, name, stage, shape)
        rel = os.path.relpath(path, run_dir)
        sc["files"][stage] = rel
        if not os.path.exists(path):
            sc["missing"].append(rel)
            continue
        try:
            with h5py.File(path, "r") as f:
                if text(f.attrs.get(layout.every_file("complete"), layout.COMPLETE_YES)) != layout.COMPLETE_YES:
                    raise ValueError("not marked complete")
                # A file changed after it was written is not drawn; one without a checksum
                # (an older graceloop's, a tools/slim-gfr copy) is read as it is.
                content = layout.content_problem(f)
                if content not in (None, "no checksum"):
                    raise ValueError(content)
                sc["provenance"][stage] = provenance(f, stage)
            sc["data"][stage] = LOADERS[stage](path)
        except (OSError, KeyError, ValueError, IndexError) as e:  # a partial or foreign file: skip it
            sc["problems"].append(f"{rel}: unreadable ({e})")
            sc["unreadable"] = sc.get("unreadable", []) + [f"{rel}: {e}"]
            sc["provenance"].pop(stage, None)
    orbit = sc["data"].get("orbit")
    if shape is None and orbit and yaml is not None:
        shape, _ = shape_and_cd(yaml.safe_load(orbit["config"]) if orbit["config"] else None)
    if shape is None and "lut" in sc["data"]:
        shape = sc["data"]["lut"]["table"]["name"]
    if orbit and orbit["sat"]["A"]["c_d"] is not None:
        if cd is None:
            cd = orbit["sat"]["A"]["c_d"]
        elif abs(cd - orbit["sat"]["A"]["c_d"]) > 1e-12:
            sc["problems"].append(f"{name}: c_D {cd:g} in scenario.yaml but {orbit['sat']['A']['c_d']:g} in orbit.h5")
    sc["shape"], sc["c_d"] = shape, cd
    sc["epoch"] = epoch_of(sc, config, orbit)
    if sc["span_s"] is None and orbit:
        sc["span_s"] = float(orbit["t_s"][-1] - orbit["t_s"][0])
    return sc


# ---------------------------------------------------------------- numbers


def decay_m(sat, span_s):
    """Height lost over the span from the least-squares line through the per-revolution heights
    (DECAY_METHOD)."""
    t, h = height_series(sat)
    if len(t) < 2 or span_s is None:
        return None
    slope = np.polyfit(t, h, 1)[0]
    return float(-slope * span_s)


def degree_rms_at(gfr, n, key="rms_m"):
    if gfr is None or gfr.get(key) is None or n < gfr["min_degree"] or n > gfr["max_degree"]:
        return None
    idx = np.nonzero(gfr["degree"] == n)[0]
    return float(gfr[key][idx[0]]) if idx.size else None


def signal_crossing(gfr):
    """(degree, limit) of the true error against the time-variable signal proxy: the largest n
    such that the error is below the proxy at every estimated degree min_degree..n, and what
    ends the run of degrees: "error" (the error reaches the proxy at n + 1; degree None if it
    does already at min_degree), "proxy" (the proxy is zero from n + 1 on: the model has no
    time-variable terms there, so the real crossing is at n or above) or "max_degree" (the
    error is below the proxy up to the highest estimated degree). (None, None) without a proxy."""
    if gfr is None or gfr.get("signal_m") is None:
        return None, None
    signal = gfr["signal_m"]
    error = dict(zip(gfr["degree"].tolist(), gfr["rms_m"].tolist()))
    last = None
    for n in range(gfr["min_degree"], gfr["max_degree"] + 1):
        if n >= len(signal) or signal[n] <= 0:
            return last, "proxy"
        if n not in error or not error[n] < signal[n]:
            return last, "error"
        last = n
    return last, "max_degree"


def summary_row(sc, std):
    orbit, gfr = sc["data"].get("orbit"), sc["data"].get("gfr")
    row = {"scenario": sc["name"], "label": sc["label"], "shape": sc["shape"], "c_d": sc["c_d"],
           "epoch_utc": sc["epoch"].isoformat() if sc["epoch"] else None}
    for s in ("A", "B"):
        row[f"area_{s}_m2"] = orbit["sat"][s]["mean_area_m2"] if orbit else None
        row[f"decay_{s}_m"] = decay_m(orbit["sat"][s], sc["span_s"]) if orbit else None
    std_orbit = std["data"].get("orbit") if std else None
    for s in ("A", "B"):
        row[f"extra_decay_{s}_m"] = (extra_decay_m(orbit["sat"][s], std_orbit["sat"][s], sc["span_s"])
                                     if orbit and std_orbit and sc is not std else None)
    row["sigma0_m_s2"] = gfr["sigma0"] if gfr else None
    row["sigma0_last_m_s2"] = gfr["sigma0"][-1] if gfr and gfr["sigma0"] else None
    row["stochastic_model"] = gfr["stochastic_model"] if gfr else None
    for n in TABLE_DEGREES:
        row[f"degree_rms_{n}_m"] = degree_rms_at(gfr, n)
        row[f"formal_rms_{n}_m"] = degree_rms_at(gfr, n, "formal_m")
    crossing, limit = signal_crossing(gfr)
    row["signal_proxy_year"] = gfr["signal_year"] if gfr else None
    row["signal_crossing_degree"] = crossing
    row["signal_crossing_limit"] = limit
    row["signal_crossing_limited_by_proxy"] = (limit == "proxy") if limit else None
    walls = {st: sc["provenance"].get(st, {}).get("wall_time_s") for st in STAGES}
    for st in STAGES:
        row[f"wall_time_{st}_s"] = walls[st]
    known = [w for w in walls.values() if w is not None]
    row["wall_time_total_s"] = float(sum(known)) if known else None
    return row


# ---------------------------------------------------------------- figures


def cd_text(cd):
    """2.25, 3.0, 4.5: at least one decimal, as Leipner et al. write c_D."""
    t = f"{cd:.6f}".rstrip("0")
    return t + "0" if t.endswith(".") else t


def label_of(sc):
    return sc["label"]


def set_labels(scenarios):
    """Legend text of each scenario: shape and c_D; the epoch where two share those but differ in
    epoch; the scenario name where two still share the text."""
    for sc in scenarios:
        shape = plot_lut.TITLES.get(sc["shape"], sc["shape"] or "unknown shape")
        sc["label"] = shape + (f", $c_D$ {cd_text(sc['c_d'])}" if sc["c_d"] is not None else "")
    for sc in scenarios:
        same = [o for o in scenarios if o["label"] == sc["label"]]
        if len({o["epoch"] for o in same}) > 1:
            sc["epoch_label"] = True
    for sc in scenarios:
        if sc.pop("epoch_label", False):
            sc["label"] += ", epoch " + (epoch_text(sc["epoch"]) if sc["epoch"] else "unknown")
    for sc in scenarios:
        if sum(o["label"] == sc["label"] for o in scenarios) > 1:
            sc["label"] += f" [{sc['name']}]"


def colours(scenarios, ref):
    """Colour per scenario, fixed across figures: the reference black, the others tab10 in order."""
    palette = plt.get_cmap("tab10")
    out, k = {}, 0
    for sc in scenarios:
        if sc is ref:
            out[sc["name"]] = "black"
        else:
            out[sc["name"]] = palette(k % 10)
            k += 1
    return out


class Writer:
    """Writes figures and tables into OUT_DIR under temporary names, renamed when complete."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.figures, self.skipped, self.inapplicable = [], [], []

    def temp(self, name):
        return os.path.join(self.out_dir, ".partial-" + name)

    def commit(self, name):
        os.replace(self.temp(name), os.path.join(self.out_dir, name))

    def figure(self, fig, name, caption, **extra):
        """Saves and lists the figure; `extra` (e.g. scenarios drawn, title) goes into summary.json."""
        fig.savefig(self.temp(name), dpi=120)
        plt.close(fig)
        self.commit(name)
        self.figures.append({"file": name, "caption": caption, **extra})

    def remove_stale(self):
        """Removes figures of an earlier report that this one did not draw (FIGURES, FIGURE_PATTERNS)."""
        drawn = {f["file"] for f in self.figures}
        old = set(FIGURES) | {os.path.basename(p) for pat in FIGURE_PATTERNS
                              for p in glob.glob(os.path.join(self.out_dir, pat))}
        for name in sorted(old - drawn):
            self.remove(name)

    def text(self, name, content):
        with open(self.temp(name), "w", newline="") as f:
            f.write(content)
        self.commit(name)

    def skip(self, name, reason):
        """A figure the campaign should have but cannot be drawn (missing or failed stage files)."""
        self.skipped.append({"file": name, "reason": reason})
        self.remove(name)

    def not_applicable(self, name, reason):
        """A figure this campaign cannot have (e.g. a c_D study without two c_D values)."""
        self.inapplicable.append({"file": name, "reason": reason})
        self.remove(name)

    def remove(self, name):
        stale = os.path.join(self.out_dir, name)
        if os.path.exists(stale):
            os.remove(stale)


def with_data(scenarios, stage):
    return [sc for sc in scenarios if stage in sc["data"]]


def srp_flux(sc):
    """(W [W/m^2], where it came from) for the scenario: forces.srp.flux_w_m2 of its scenario.yaml,
    else of the orbit file's config attribute (the scenario the orbit stage ran), else the
    default of lib/dynamics/scenario.cpp."""
    orbit = sc["data"].get("orbit")
    sources = [(sc.get("config"), f"{sc['name']}/scenario.yaml")]
    if orbit and orbit["config"] and yaml is not None:
        try:
            sources.append((yaml.safe_load(orbit["config"]), f"the config attribute of {sc['files']['orbit']}"))
        except yaml.YAMLError:
            pass
    for config, where in sources:
        if not isinstance(config, dict):
            continue
        srp = (config.get("forces") or {}).get("srp") if isinstance(config.get("forces"), dict) else None
        if isinstance(srp, dict) and srp.get("flux_w_m2") is not None:
            return float(srp["flux_w_m2"]), f"forces.srp.flux_w_m2 of {where}"
        return DEFAULT_SOLAR_FLUX_W_M2, (f"the default of forces.srp.flux_w_m2 (lib/dynamics/scenario.cpp), "
                                         f"which {where} does not set")
    return DEFAULT_SOLAR_FLUX_W_M2, ("the default of forces.srp.flux_w_m2 (lib/dynamics/scenario.cpp): no "
                                     f"scenario file of {sc['name']} could be read")


def srp_figures(w, scenarios, ref):
    """The reference scenario's SRP force map and each other shape's difference from it, at the
    reference scenario's solar flux W."""
    tables = {}
    for sc in with_data(scenarios, "lut"):
        tables.setdefault(sc["data"]["lut"]["table"]["name"], sc["data"]["lut"]["table"])
    base = ref["data"]["lut"]["table"] if ref is not None and "lut" in ref["data"] else None
    if base is None:
        for name in ("srp_standard.png", "srp_differences.png"):
            w.skip(name, "no LUT of the reference scenario" + (f" {ref['name']}" if ref else ""))
        return
    flux, source = srp_flux(ref)
    srp_n_per_m2 = flux / SPEED_OF_LIGHT_M_S
    w_text = f"W = {flux:g} W/m$^2$"
    w_html = f"W = {flux:g} W/m<sup>2</sup> ({html.escape(source)})"
    shape = plot_lut.TITLES.get(base["name"], base["name"])
    title = f"SRP force magnitude, {shape} ({w_text}, 1 AU, full sunlight)"
    plot_lut.map_plot(base, srp_n_per_m2 * np.linalg.norm(base["srp"], axis=2), r"$|F_{SRP}|$ [N]", title,
                      w.temp("srp_standard.png"))
    w.commit("srp_standard.png")
    w.figures.append({"file": "srp_standard.png", "title": title, "solar_flux_w_m2": flux, "solar_flux_source": source,
                      "caption": f"SRP force magnitude of the reference scenario's shape ({html.escape(base['name'])}, "
                      "scenario " + html.escape(ref["name"]) + ") over the Sun direction in the SRF (theta from +Z "
                      f"nadir, phi from +X), from the LUT times P = W/c, {w_html}."})
    mods = [t for name, t in tables.items() if name != base["name"]]
    if not mods:
        if any(sc["shape"] not in (None, base["name"]) for sc in scenarios):
            w.skip("srp_differences.png", "no LUT of a shape other than the reference's")
        else:
            w.not_applicable("srp_differences.png", "the campaign has one shape only")
        return
    title = f"SRP force magnitude: other shapes minus {base['name']} ({w_text})"
    plot_lut.differences([base] + mods, base, w.temp("srp_differences.png"), scale=srp_n_per_m2,
                         label=r"$\Delta |F_{SRP}|$ [N]", title=title)
    w.commit("srp_differences.png")
    w.figures.append({"file": "srp_differences.png", "title": title, "solar_flux_w_m2": flux,
                      "solar_flux_source": source,
                      "caption": "SRP force magnitude of each other shape minus that of the reference scenario's shape "
                      f"{html.escape(base['name'])}, from the LUTs (own colour scale per panel), all at the reference "
                      f"scenario's {w_html}."})


def altitude_figures(w, scenarios, std, col):
    if std is None or "orbit" not in std["data"]:
        w.skip("altitude_standard.png", "no orbit file of the reference scenario")
        w.skip("altitude_differences.png", "no orbit file of the reference scenario")
        return
    so = std["data"]["orbit"]["sat"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for s, style in (("A", "-o"), ("B", "--s")):
        ax.plot(so[s]["max_height_t_s"] / DAY_S, so[s]["max_height_m"] / 1e3, style, ms=2.5, lw=1,
                label=f"satellite {s}")
    ax.set_xlabel("time since epoch [d]")
    ax.set_ylabel("maximum height per revolution [km]")
    ax.set_title("Altitude decay, " + label_of(std))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    w.figure(fig, "altitude_standard.png", "Maximum geodetic height per revolution (ascending node to ascending "
             "node) of the reference scenario " + html.escape(std["name"]) + ".")
    mods = [sc for sc in with_data(scenarios, "orbit") if sc is not std]
    if len(scenarios) < 2:
        w.not_applicable("altitude_differences.png", "the campaign has one scenario only")
        return
    if not mods:
        w.skip("altitude_differences.png", "no orbit file of a scenario other than the reference")
        return
    fig, axs = plt.subplots(1, 2, figsize=(13, 4.8), sharey=True)
    for ax, s in zip(axs, ("A", "B")):
        ref = so[s]
        for sc in mods:
            own = sc["data"]["orbit"]["sat"][s]
            t, d = height_difference(own, ref)
            extra = extra_decay_m(own, ref, sc["span_s"])
            tag = f" (extra decay {extra:.1f} m)" if extra is not None else ""
            ax.plot(t / DAY_S, d, "-", lw=1,
                    color=col[sc["name"]], label=label_of(sc) + tag)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xlabel("time since epoch [d]")
        ax.set_title(f"satellite {s}: each scenario minus {std['name']}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axs[0].set_ylabel(r"$\Delta$ mean height per revolution [m]")
    fig.tight_layout()
    w.figure(fig, "altitude_differences.png", "Difference of the mean height per revolution of each scenario "
             "against the reference scenario " + html.escape(std["name"]) + " over its revolution windows; the "
             "legend gives the extra decay of the table (how: below the table).")


def distance_figure(w, scenarios, std, col):
    runs = with_data(scenarios, "orbit")
    if not runs:
        w.skip("distance.png", "no orbit file")
        return
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    for sc in runs:
        d = sc["data"]["orbit"]["distance"]
        t = d["revolution_start_t_s"] / DAY_S
        top = {"zorder": 3, "lw": 1.6} if sc is std else {"zorder": 2, "lw": 1.0}  # the reference on top
        ax.plot(t, d["max_m"] / 1e3, "-", color=col[sc["name"]], label=label_of(sc), **top)
        ax.plot(t, d["min_m"] / 1e3, "--", color=col[sc["name"]], **top)
    ax.set_xlabel("time since epoch [d]")
    ax.set_ylabel("inter-satellite distance [km]")
    ax.set_title("Inter-satellite distance per revolution of A: maximum (solid), minimum (dashed)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    w.figure(fig, "distance.png", "Minimum and maximum inter-satellite distance per revolution of satellite A.")


def first_per_shape(scenarios):
    seen, out = set(), []
    for sc in scenarios:
        if sc["shape"] not in seen:
            seen.add(sc["shape"])
            out.append(sc)
    return out


def area_figure(w, scenarios):
    runs = first_per_shape(with_data(scenarios, "orbit"))
    if not runs:
        w.skip("area.png", "no orbit file")
        return
    fig, axs = plt.subplots(len(runs), 1, figsize=(9, 2.6 * len(runs) + 0.6), sharex=True, squeeze=False)
    for ax, sc in zip(axs[:, 0], runs):
        o = sc["data"]["orbit"]
        step = max(1, len(o["t_s"]) // 40000)
        for s, c in (("A", "tab:blue"), ("B", "tab:orange")):
            sat = o["sat"][s]
            ax.plot(o["t_s"][::step] / DAY_S, sat["area_m2"][::step], color=c, lw=0.4, rasterized=True,
                    label=f"{s}: mean {sat['mean_area_m2']:.3f} m$^2$")
            ax.axhline(sat["mean_area_m2"], color=c, ls="--", lw=1)
        ax.set_ylabel("area [m$^2$]")
        ax.set_title(label_of(sc), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axs[-1, 0].set_xlabel("time since epoch [d]")
    fig.suptitle("Cross-sectional area along the relative wind (dashed: mean over the run)")
    fig.tight_layout()
    w.figure(fig, "area.png", "Cross-sectional area of both satellites over time, one panel per shape (the first "
             "scenario of each shape); the legend gives the mean over the run (the monthly mean for a month).")


def asd_figures(w, scenarios, col):
    runs = with_data(scenarios, "noise")
    if not runs:
        w.skip("asd_sgrs.png", "no noise file")
        w.skip("asd_lri.png", "no noise file")
        return
    fig, ax = plt.subplots(figsize=(8.5, 5.2))
    for sc in runs:
        n = sc["data"]["noise"]
        f, a = n["sat"]["A"]["welch_x"]
        ax.loglog(f, a, color=col[sc["name"]], lw=0.6, alpha=0.45)
        ax.loglog(n["frequency_hz"], n["sat"]["A"]["target"], color=col[sc["name"]], lw=1.8, zorder=3,
                  label="SGRS target, " + label_of(sc))
    n0 = runs[0]["data"]["noise"]
    ax.loglog(n0["frequency_hz"], n0["lri_target"], color="grey", ls=":", lw=2, label="LRI target (range acceleration)")
    plot_noise_asd.style_asd_axes(ax, "SGRS noise of satellite A: targets (thick), Welch ASD of the series' x axis (thin)")
    fig.tight_layout()
    w.figure(fig, "asd_sgrs.png", "Target ASD of the SGRS noise of satellite A per scenario (thick) and the Welch "
             "ASD of the generated x-axis series (thin, same colour), with the LRI target for comparison.")
    fig, ax = plt.subplots(figsize=(8.5, 5.2))
    for sc in runs:
        n = sc["data"]["noise"]
        f, a = n["lri_welch"]
        ax.loglog(f, a, color=col[sc["name"]], lw=0.6, alpha=0.45, label="Welch ASD of the series, " + label_of(sc))
    ax.loglog(n0["frequency_hz"], n0["lri_target"], color="black", ls=":", lw=2.5, zorder=3, label="LRI target")
    plot_noise_asd.style_asd_axes(ax, "LRI range-acceleration noise: target and generated series")
    fig.tight_layout()
    w.figure(fig, "asd_lri.png", "Target ASD of the LRI range-acceleration noise and the Welch ASD of each "
             "scenario's generated series.")


DEGREE_RMS_NOTE = ("Degree RMS of estimated minus reference coefficients in geoid height (solid), formal errors "
                   "(dashed), reference signal (grey)")


def degree_rms_figure(w, name, panels, title, caption):
    """panels: (panel title, [scenario, ...], colours); one axis each. Draws the scenarios with a
    gfr file and the time-variable signal proxy where the files have one; False when no panel
    has a scenario with a gfr file."""
    panels = [(t, [sc for sc in runs if "gfr" in sc["data"]], c) for t, runs, c in panels]
    panels = [p for p in panels if p[1]]
    if not panels:
        return False
    fig, axs = plt.subplots(1, len(panels), figsize=(7.5 * len(panels), 5), squeeze=False)
    years = []
    for ax, (ptitle, runs, col) in zip(axs[0], panels):
        model = plot_gfr_degree_rms.draw_degree_rms(
            ax, [(label_of(sc), sc["gfr_path"], col[sc["name"]]) for sc in runs], proxy=False)
        years += [y for y in plot_gfr_degree_rms.draw_signal_proxy(ax, [sc["gfr_path"] for sc in runs])
                  if y not in years]
        plot_gfr_degree_rms.style_degree_rms_axes(ax, f"{ptitle} ({model})")
    if len(panels) > 1:
        fig.suptitle(title)
    fig.tight_layout()
    if years:
        caption += (" Dash-dot: the time-variable signal proxy of the gfr file (/degree_rms/monthly_signal_geoid_"
                    "height_m; the reference model's trend and seasonal terms, monthly means minus the year's "
                    "mean, for the year of the orbit's epoch; below the ESM's HIS signal, see below the table).")
    w.figure(fig, name, caption, scenarios=[sc["name"] for _, runs, _ in panels for sc in runs],
             signal_proxy_years=years)
    return True


def family_of(shape):
    """The part of a shape name before its first underscore (single_top -> single); None without one."""
    return shape.split("_", 1)[0] if shape and "_" in shape else None


def shape_families(scenarios, ref):
    """[(family, [shape, ...])] in campaign order for the shapes other than the reference's:
    families by family_of (one figure even for a family of one shape, so that a campaign of
    standard, single_top and double_top draws the single and the double figure), then
    (None, [...]) for the shapes without an underscore ("other shapes"), when there are any."""
    ref_shape = ref["shape"] if ref else None
    shapes = []
    for sc in scenarios:
        if sc["shape"] is not None and sc["shape"] != ref_shape and sc["shape"] not in shapes:
            shapes.append(sc["shape"])
    families = {}
    for shape in shapes:
        families.setdefault(family_of(shape), []).append(shape)
    out = [(f, v) for f, v in families.items() if f is not None]
    grouped = {shape for _, v in out for shape in v}
    other = [shape for shape in shapes if shape not in grouped]
    return out + ([(None, other)] if other else [])


def family_figure_name(family):
    return OTHER_SHAPES_FIGURE if family is None else "degree_rms_" + re.sub(r"[^A-Za-z0-9.-]", "-", family) + ".png"


def family_figures(w, scenarios, ref, col):
    """One figure per shape family: the reference and the first scenario (campaign order) of each shape."""
    families = shape_families(scenarios, ref)
    if not families:
        w.not_applicable("degree_rms_<family>.png", "the campaign has no shape other than the reference's")
    for family, shapes in families:
        name = family_figure_name(family)
        firsts = [next(sc for sc in scenarios if sc["shape"] == shape) for shape in shapes]
        what, each = (f"{family}_* shapes", f"{family}_* shape") if family else ("other shapes", "other shape")
        lacking = [sc["name"] for sc in firsts if "gfr" not in sc["data"]]
        if len(lacking) == len(firsts):
            w.skip(name, f"no gfr file of the first scenario of any of the {what} ({', '.join(lacking)})")
            continue
        note = (f"{DEGREE_RMS_NOTE}: the reference scenario {html.escape(ref['name'])} (the campaign's first) and the "
                f"first scenario of each {html.escape(each)} ({', '.join(html.escape(sc['name']) for sc in firsts)}).")
        if lacking:
            note += " Without a gfr file, not drawn: " + ", ".join(html.escape(n) for n in lacking) + "."
        degree_rms_figure(w, name, [(f"{ref['name']} vs {what}", [ref] + firsts, col)],
                          f"Gravity field recovery: {ref['name']} against the {what}", note)


def study_panels(groups, key, title_of):
    """Panels of a study: per group (title key, scenarios), its scenarios sorted by `key`, coloured
    along viridis."""
    panels = []
    for k, runs in groups:
        runs = sorted(runs, key=key)
        cmap = {sc["name"]: plt.get_cmap("viridis")(i / max(len(runs) - 1, 1) * 0.85) for i, sc in enumerate(runs)}
        panels.append((title_of(k, runs), runs, cmap))
    return panels


def cd_study_figure(w, scenarios):
    """Per shape (and epoch, where a shape is run at several) with two or more c_D: curves by c_D."""
    groups = {}
    for sc in scenarios:
        if sc["shape"] is not None:
            groups.setdefault((sc["shape"], sc["epoch"]), []).append(sc)
    epochs = {}
    for shape, epoch in groups:
        epochs.setdefault(shape, set()).add(epoch)
    study = [(k, v) for k, v in groups.items() if len({sc["c_d"] for sc in v}) > 1]
    name = "degree_rms_cd_study.png"
    if not study:
        w.not_applicable(name, "the campaign has no shape at two or more c_D values")
        return

    def title(k, runs):
        shape, epoch = k
        at = f", epoch {epoch_text(epoch)}" if len(epochs[shape]) > 1 and epoch else ""
        return plot_lut.TITLES.get(shape, shape) + at + ": $c_D$ study"
    panels = study_panels(study, lambda sc: sc["c_d"] or 0.0, title)
    with_two = [p for p in panels if len({sc["c_d"] for sc in p[1] if "gfr" in sc["data"]}) > 1]
    if not (with_two and degree_rms_figure(w, name, with_two, "Drag coefficient study",
                                           DEGREE_RMS_NOTE + ". One panel per shape with more than one c_D.")):
        w.skip(name, "no shape with gfr files at two or more c_D")


def epoch_study_figure(w, scenarios):
    """Per shape and c_D run at two or more epochs: curves by epoch."""
    groups = {}
    for sc in scenarios:
        if sc["shape"] is not None:
            groups.setdefault((sc["shape"], sc["c_d"]), []).append(sc)
    study = [(k, v) for k, v in groups.items() if len({sc["epoch"] for sc in v if sc["epoch"] is not None}) > 1]
    name = "degree_rms_epochs.png"
    if not study:
        w.not_applicable(name, "the campaign has no shape and c_D at two or more epochs")
        return

    def title(k, runs):
        shape, cd = k
        return plot_lut.TITLES.get(shape, shape) + (f", $c_D$ {cd_text(cd)}" if cd is not None else "") + ": epochs"
    far = datetime.datetime.max
    panels = study_panels(study, lambda sc: sc["epoch"] or far, title)
    with_two = [p for p in panels if len({sc["epoch"] for sc in p[1] if "gfr" in sc["data"]}) > 1]
    if not (with_two and degree_rms_figure(w, name, with_two, "Epoch study",
                                           DEGREE_RMS_NOTE + ". One panel per shape and c_D run at more than one "
                                           "epoch (scenario.yaml epoch_utc, else the orbit file's), curves by "
                                           "epoch; the signal proxy is drawn for each calendar year.")):
        w.skip(name, "no shape and c_D with gfr files at two or more epochs")


RATIO_SMOOTH_DEGREES = 9  # running mean of ratio_to_reference.png


def ratio_figure(w, scenarios, ref, col):
    """Every other scenario's true-error degree RMS divided by the reference's, degree by degree
    (thin) and as a centred running mean over RATIO_SMOOTH_DEGREES degrees (thick), on a linear
    axis: what the shape, c_D or epoch did to the recovery, which the log axes of the degree-RMS
    figures hide when it is a few per cent."""
    name = "ratio_to_reference.png"
    if ref is None or len(scenarios) < 2:
        w.not_applicable(name, "the campaign has one scenario only: nothing to divide by a reference")
        return
    others = [sc for sc in scenarios if sc is not ref and "gfr" in sc["data"]]
    if "gfr" not in ref["data"] or not others:
        w.skip(name, "no gfr file of the reference or of any other scenario")
        return
    base = ref["data"]["gfr"]
    fig, ax = plt.subplots(figsize=(9, 5))
    k = RATIO_SMOOTH_DEGREES
    drawn = []
    for sc in others:
        g = sc["data"]["gfr"]
        common, ia, ib = np.intersect1d(g["degree"], base["degree"], return_indices=True)
        keep = np.isfinite(g["rms_m"][ia]) & np.isfinite(base["rms_m"][ib]) & (base["rms_m"][ib] > 0)
        if keep.sum() < k:
            continue
        n, r = common[keep], g["rms_m"][ia][keep] / base["rms_m"][ib][keep]
        ax.plot(n, r, color=col[sc["name"]], lw=0.6, alpha=0.45)
        mean = np.convolve(r, np.ones(k) / k, mode="valid")
        ax.plot(n[k // 2:len(n) - k // 2], mean, color=col[sc["name"]], lw=2.0, label=label_of(sc))
        drawn.append(sc["name"])
    if not drawn:
        plt.close(fig)
        w.skip(name, f"fewer than {k} common degrees with the reference")
        return
    ax.axhline(1.0, color="black", lw=0.8)
    ax.set_xlabel("degree")
    ax.set_ylabel(f"true error / {ref['name']}'s")
    ax.set_title(f"Degree RMS of the true errors relative to {ref['name']}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    w.figure(fig, name, f"Each scenario's true-error degree RMS (geoid height) divided by that of the reference "
             f"scenario {html.escape(ref['name'])} (the campaign's first), per degree (thin) and as a running mean "
             f"over {k} degrees (thick). Every scenario of a campaign draws its noise from the same random "
             f"streams, so the ratio shows what the scenario's own budget and orbit did, not a different draw; "
             f"a single realisation still scatters by a few per cent per degree.", scenarios=drawn,
             reference=ref["name"], smoothing_degrees=k)


def degree_rms_figures(w, scenarios, ref, col):
    family_figures(w, scenarios, ref, col)
    ratio_figure(w, scenarios, ref, col)
    cd_study_figure(w, scenarios)
    epoch_study_figure(w, scenarios)
    stochastic_figure(w, with_data(scenarios, "gfr"), col)


def stochastic_figure(w, runs, col):
    """Per scenario: the noise ASD each iteration's weighting assumed, the last residuals' Welch ASD, the target."""
    runs = [sc for sc in runs if "model_asd" in sc["data"]["gfr"]["stochastic"]]
    if not runs:
        w.skip("stochastic_model.png", "no gfr file with /stochastic (written since the stochastic models exist)")
        return
    cols = min(3, len(runs))
    rows_ = (len(runs) + cols - 1) // cols
    fig, axs = plt.subplots(rows_, cols, figsize=(5.5 * cols, 4.2 * rows_), squeeze=False)
    for ax in axs.flat[len(runs):]:
        ax.set_visible(False)
    for ax, sc in zip(axs.flat, runs):
        g = sc["data"]["gfr"]
        st = g["stochastic"]
        f = st["frequency_hz"]
        its = st["model_asd"].shape[0]
        for i in range(its):
            ax.loglog(f, st["model_asd"][i], color=plt.get_cmap("viridis")(i / max(its - 1, 1) * 0.85), lw=1.2,
                      label=f"model, iteration {i}")
        ax.loglog(f, st["residual_asd"][-1], color="0.6", lw=0.8, label="residuals (last iteration)")
        if "target_asd" in st:
            ax.loglog(f, st["target_asd"], "k--", lw=1.2, label="noise target (LRI + 2 SGRS)")
        ax.set_title(f"{label_of(sc)}: {g['stochastic_model']}")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("ASD [m/s$^2$/$\\sqrt{Hz}$]")
        ax.grid(True, which="both", alpha=0.3)
    axs.flat[0].legend(fontsize=7)
    fig.tight_layout()
    w.figure(fig, "stochastic_model.png", "Stochastic model of the gravity recovery per scenario: the noise ASD that "
             "each iteration's weighting assumes (sigma0 times the AR model of its filter; iteration 0 white), the "
             "Welch ASD of the last iteration's post-fit residuals (one Hann segment per arc) and the noise target "
             "(/stochastic of the gfr file). A model that tells the truth lies on the target in the gravity band.")


# ---------------------------------------------------------------- tables and HTML

CSV_COLUMNS = ["scenario", "shape", "c_d", "epoch_utc", "area_A_m2", "area_B_m2", "decay_A_m", "decay_B_m", "extra_decay_A_m",
               "extra_decay_B_m", "stochastic_model", "sigma0_last_m_s2", "sigma0_m_s2"] \
    + [f"degree_rms_{n}_m" for n in TABLE_DEGREES] + [f"formal_rms_{n}_m" for n in TABLE_DEGREES] \
    + ["signal_proxy_year", "signal_crossing_degree", "signal_crossing_limit", "signal_crossing_limited_by_proxy"] \
    + [f"wall_time_{st}_s" for st in STAGES] + ["wall_time_total_s"]


def csv_text(rows):
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(CSV_COLUMNS)
    for r in rows:
        cells = []
        for c in CSV_COLUMNS:
            v = r[c]
            cells.append("" if v is None else ";".join(repr(x) for x in v) if isinstance(v, list)
                         else str(v).lower() if isinstance(v, bool) else repr(v) if isinstance(v, float) else v)
        out.writerow(cells)
    return buf.getvalue()


def fmt(v, spec):
    return "" if v is None else format(v, spec)


HTML_COLUMNS = [("scenario", "scenario", "s"), ("shape", "shape", "s"), ("c_d", "c<sub>D</sub>", "cd"),
                ("epoch_utc", "epoch (UTC)", "s"),
                ("area_A_m2", "mean area A [m<sup>2</sup>]", ".4f"), ("area_B_m2", "mean area B [m<sup>2</sup>]", ".4f"),
                ("decay_A_m", "decay A [m]", ".1f"), ("decay_B_m", "decay B [m]", ".1f"),
                ("extra_decay_A_m", "extra decay A vs reference [m]", ".1f"),
                ("extra_decay_B_m", "extra decay B vs reference [m]", ".1f"),
                ("stochastic_model", "stochastic model", "s"),
                ("sigma0_m_s2", "&sigma;<sub>0</sub> per iteration [m/s<sup>2</sup>] (last in bold)", None)] \
    + [(f"degree_rms_{n}_m", f"degree RMS n={n} [m]", ".3e") for n in TABLE_DEGREES] \
    + [(f"formal_rms_{n}_m", f"formal RMS n={n} [m]", ".3e") for n in TABLE_DEGREES] \
    + [("signal_crossing_degree", "true error below the signal proxy up to degree", "crossing")] \
    + [(f"wall_time_{st}_s", f"wall {st} [s]", ".1f") for st in STAGES] + [("wall_time_total_s", "wall total [s]", ".1f")]


def html_cell(row, key, spec, std_name):
    v = row[key]
    if key == "sigma0_m_s2":
        if not v:
            return ""
        return ", ".join(f"{x:.3e}" for x in v[:-1]) + (", " if len(v) > 1 else "") + f"<b>{v[-1]:.3e}</b>"
    if key.startswith("extra_decay") and row["scenario"] == std_name:
        return "reference"
    if spec == "cd":
        return cd_text(v) if v is not None else ""
    if spec == "crossing":
        return crossing_text(row)
    return html.escape(fmt(v, spec)) if spec != "s" else html.escape(v or "")


def crossing_text(row):
    """The crossing degree with what limits it (signal_crossing)."""
    n, limit = row["signal_crossing_degree"], row["signal_crossing_limit"]
    year = f" (proxy of {row['signal_proxy_year']:.0f})" if row["signal_proxy_year"] is not None else ""
    if limit is None:
        return ""
    if n is None:
        return "none: error above the proxy from the lowest degree" + year
    return {"error": f"{n}", "proxy": f"{n}, limited by the proxy (zero above {n})",
            "max_degree": f"{n}, the highest estimated degree"}[limit] + year


def html_page(title, campaign, run_name, rows, scenarios, std, w, generated):
    e = html.escape
    p = [f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{e(title)}</title><style>",
         "body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
         "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #999;padding:3px 6px}"
         "td{text-align:right}td:first-child,td:nth-child(2){text-align:left}th{background:#eee}"
         "img{max-width:100%;border:1px solid #ccc}.warn{color:#a00}</style></head><body>",
         f"<h1>{e(title)}</h1>",
         f"<p>Campaign: <b>{e(campaign or 'unknown (no readable campaign.yaml)')}</b><br>Run directory: "
         f"<code>{e(run_name)}</code><br>Reference scenario: <b>{e(std['name'] if std else 'none')}</b> (the "
         "campaign's first scenario in campaign.yaml; the differences, extra decays and degree-RMS comparisons are "
         f"against it)<br>Report generated: {e(generated)}</p>"]
    missing = [m for sc in scenarios for m in sc["missing"]]
    problems = [m for sc in scenarios for m in sc["problems"]]
    if yaml is None:
        problems.insert(0, "python3-yaml is not installed: scenario.yaml and campaign.yaml were not read (shape and "
                           "c_D from the HDF5 files, scenarios in alphabetical order)")
    if missing or problems or w.skipped:
        p.append("<h2 class=\"warn\">Incomplete run</h2>")
        if missing:
            p.append("<p>Missing files (figures and columns that need them are left out):</p><ul>"
                     + "".join(f"<li><code>{e(m)}</code></li>" for m in missing) + "</ul>")
        if problems:
            p.append("<p>Problems:</p><ul>" + "".join(f"<li>{e(m)}</li>" for m in problems) + "</ul>")
        if w.skipped:
            p.append("<p>Figures not drawn:</p><ul>"
                     + "".join(f"<li><code>{e(s['file'])}</code>: {e(s['reason'])}</li>" for s in w.skipped) + "</ul>")
    if w.inapplicable:
        p.append("<p>Not applicable for this campaign:</p><ul>"
                 + "".join(f"<li><code>{e(s['file'])}</code>: {e(s['reason'])}</li>" for s in w.inapplicable) + "</ul>")
    p.append("<h2>Summary per scenario</h2><table><tr>" + "".join(f"<th>{h}</th>" for _, h, _ in HTML_COLUMNS) + "</tr>")
    for r in rows:
        p.append("<tr>" + "".join(f"<td>{html_cell(r, k, s, std['name'] if std else None)}</td>"
                                  for k, _, s in HTML_COLUMNS) + "</tr>")
    p.append("</table>")
    p.append("<p><b>Mean area</b>: /diagnostics/X/mean_cross_section_area_m2 of the orbit file, the mean of the "
             "area projected along the relative wind over the run (the monthly mean for a one-month run). "
             f"<b>Decay</b>: {e(DECAY_METHOD)} <b>&sigma;<sub>0</sub></b>: /sigma0 of the gfr file, one value per "
             "iteration of the stochastic model. <b>Degree RMS</b>: /degree_rms/geoid_height_m at that degree "
             "(blank above the estimated maximum degree). <b>True error below the signal proxy up to degree</b>: "
             "the largest n such that the true error (/degree_rms/geoid_height_m) is below the time-variable signal "
             "proxy (/degree_rms/monthly_signal_geoid_height_m: degree RMS of the reference model's monthly means "
             "minus their mean over the year of the orbit's epoch; trend, annual and semi-annual terms only) at every "
             "estimated degree from min_degree to n. The proxy stands in for Leipner et al.'s mean monthly HIS "
             "signal of the ESA Earth System Model, which it underestimates: no sub-seasonal or interannual "
             "variability and nothing above the model's time-variable degree (50 for EIGEN-6S). Where the proxy "
             "limits the value, the real crossing lies at or above it. Blank: the gfr file has no proxy. "
             "<b>Wall time</b>: the root attribute wall_time_s of "
             "each stage's file (blank where absent); total = sum of the stages that have one. Also in "
             "<a href=\"summary.csv\">summary.csv</a> and <a href=\"summary.json\">summary.json</a>.</p>")
    p.append("<h2>Figures</h2>")
    for fig in w.figures:
        p.append(f"<figure><img src=\"{e(fig['file'])}\" alt=\"{e(fig['file'])}\">"
                 f"<figcaption><code>{e(fig['file'])}</code>: {fig['caption']}</figcaption></figure>")
    p.append("<h2>Provenance</h2><table><tr><th>scenario</th><th>stage</th><th>file</th><th>graceloop version</th>"
             "<th>git commit</th><th>config SHA-256</th><th>created (UTC)</th><th>wall time [s]</th></tr>")
    for sc in scenarios:
        for st in STAGES:
            pv = sc["provenance"].get(st)
            if pv is None:
                cells = [sc["name"], st, sc["files"][st], "missing", "", "", "", ""]
            else:
                cells = [sc["name"], st, sc["files"][st], pv["graceloop_version"], pv["git_commit"],
                         pv["config_sha256"], pv["created_utc"], fmt(pv["wall_time_s"], ".2f")]
            p.append("<tr>" + "".join(f"<td>{e(c)}</td>" for c in cells) + "</tr>")
    p.append("</table></body></html>\n")
    return "\n".join(p)


def reference_of(scenarios):
    """The reference scenario: the campaign's first (campaign.yaml's order; without a readable
    list, the first scenario folder in alphabetical order)."""
    return scenarios[0] if scenarios else None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="campaign run directory (graceloop run -o)")
    ap.add_argument("-o", "--output", required=True, help="report directory (created)")
    ap.add_argument("--title", help="page title (default: from the campaign name)")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.run_dir):
        print(f"report: run directory '{a.run_dir}' does not exist", file=sys.stderr)
        return 1
    campaign, listed = campaign_of(a.run_dir)
    names = scenario_dirs(a.run_dir, listed, a.output)
    if not names:
        print(f"report: '{a.run_dir}' has no campaign.yaml scenario list and no scenario folder "
              "(scenario.yaml, orbit.h5, noise.h5, gfr.h5 or lut/*.h5)", file=sys.stderr)
        return 1
    os.makedirs(a.output, exist_ok=True)
    scenarios = [load_scenario(a.run_dir, n) for n in names]
    for sc in scenarios:
        if "gfr" in sc["data"]:
            sc["gfr_path"] = os.path.join(a.run_dir, sc["files"]["gfr"])
    set_labels(scenarios)
    std = reference_of(scenarios)
    col = colours(scenarios, std)
    w = Writer(a.output)
    srp_figures(w, scenarios, std)
    altitude_figures(w, scenarios, std, col)
    distance_figure(w, scenarios, std, col)
    area_figure(w, scenarios)
    asd_figures(w, scenarios, col)
    degree_rms_figures(w, scenarios, std, col)
    w.remove_stale()
    rows = [summary_row(sc, std) for sc in scenarios]
    generated = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    # Only the run directory's base name: a report is committed and moved, the machine's path is not its business.
    run_name = os.path.basename(os.path.abspath(a.run_dir))
    title = a.title or f"graceloop campaign report: {campaign or run_name}"
    summary = {"title": title, "campaign": campaign, "run_dir": run_name, "generated_utc": generated,
               "reference_scenario": std["name"] if std else None,
               "standard_scenario": std["name"] if std else None, "decay_method": DECAY_METHOD,
               "scenarios": [dict(r, missing=sc["missing"], problems=sc["problems"], provenance=sc["provenance"])
                             for r, sc in zip(rows, scenarios)],
               "figures": w.figures, "skipped_figures": w.skipped, "not_applicable_figures": w.inapplicable,
               "missing_files": [m for sc in scenarios for m in sc["missing"]]}
    w.text("summary.csv", csv_text(rows))
    w.text("summary.json", json.dumps(summary, indent=1) + "\n")
    w.text("index.html", html_page(title, campaign, run_name, rows, scenarios, std, w, generated))
    print(f"report: {len(w.figures)} figures, {len(rows)} scenarios -> {os.path.join(a.output, 'index.html')}"
          + (f" ({len(summary['missing_files'])} files missing)" if summary["missing_files"] else ""))
    # A stage file that is there but cannot be read (truncated, not complete, non-finite values)
    # is an error: the report names it, and the exit code says the run is not sound.
    unreadable = [m for sc in scenarios for m in sc.get("unreadable", [])]
    for m in unreadable:
        print(f"report: error: {os.path.join(a.run_dir, m)}", file=sys.stderr)
    return 1 if unreadable else 0


if __name__ == "__main__":
    sys.exit(main())
