#!/usr/bin/python3
"""The campaign report: the seed paper's figures and a per-scenario table from a run directory.

Usage: /usr/bin/python3 tools/report.py RUN_DIR -o OUT_DIR [--title T]

RUN_DIR is what `graceloop run` writes: campaign.yaml and one folder per scenario with
scenario.yaml, lut/<shape>.h5, orbit.h5, noise.h5 and gfr.h5. Writes into OUT_DIR the PNG
figures, summary.csv, summary.json and index.html (each to a temporary name, renamed when
complete). Missing or unreadable stage files skip the figures and columns that need them; the
HTML lists them. Figures, table and the decay computation: docs/report.md.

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

import plot_gfr_degree_rms  # noqa: E402
import plot_lut  # noqa: E402
import plot_noise_asd  # noqa: E402

try:
    import yaml
except ImportError:  # the HDF5 files carry shape and c_D too
    yaml = None

STAGES = ("lut", "orbit", "noise", "gfr")
TABLE_DEGREES = (10, 30, 60, 90)
SOLAR_FLUX_W_M2 = 1368.0  # the seed paper's constant W
SPEED_OF_LIGHT_M_S = 299792458.0
DAY_S = 86400.0
FIGURES = ("srp_standard.png", "srp_differences.png", "altitude_standard.png", "altitude_differences.png",
           "distance.png", "area.png", "asd_sgrs.png", "asd_lri.png", "degree_rms_single.png",
           "degree_rms_double.png", "degree_rms_cd_study.png", "stochastic_model.png")
DECAY_METHOD = ("For each satellite, a straight line h(t) = a + b t is fitted by least squares to the mean "
                "geodetic height per revolution (/satellites/X/height_m averaged between /diagnostics/X/"
                "revolution_start_t_s and revolution_end_t_s of the orbit file, at the revolutions' mid "
                "times); the decay over the span is -b T, with T the scenario's span (span_days, else the "
                "orbit file's time span). The extra decay of a scenario is -b' T for the line through the "
                "difference of its mean heights and the standard-shape scenario's, both averaged over the "
                "standard's revolution windows (positive: it lost more height). The mean rather than the maximum "
                "per revolution: the height profile of a revolution has two nearly equal maxima, and the "
                "maximum jumps between them at slightly different revolutions in different scenarios (a "
                "30-40 m artefact in the differences); the maximum is still drawn for the standard shape, as "
                "in the paper. Orbit files without height_m fall back to the maximum per revolution.")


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
    path = os.path.join(run_dir, "campaign.yaml")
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
        if any(os.path.exists(os.path.join(d, f)) for f in ("scenario.yaml", "orbit.h5", "noise.h5", "gfr.h5")) \
                or glob.glob(os.path.join(d, "lut", "*.h5")):
            names.append(entry)
    return names


def provenance(f):
    a = f.attrs
    return {"graceloop_version": text(a.get("graceloop_version", "")), "git_commit": text(a.get("git_commit", "")),
            "config_sha256": text(a.get("config_sha256", "")), "created_utc": text(a.get("created_utc", "")),
            "wall_time_s": float(a["wall_time_s"]) if "wall_time_s" in a else None}


def load_lut(path):
    t = plot_lut.load(path)
    return {"table": t}


def load_orbit(path):
    with h5py.File(path, "r") as f:
        out = {"t_s": finite(f, "/time/t_tt_s"), "sat": {}}
        for s in ("A", "B"):
            d = f"/diagnostics/{s}"
            area = finite(f, f"/satellites/{s}/cross_section_area_m2")
            if f"/satellites/{s}/r_gcrf_m" in f:
                finite(f, f"/satellites/{s}/r_gcrf_m")
            mean = f[d + "/mean_cross_section_area_m2"]
            out["sat"][s] = {"max_height_m": f[d + "/max_height_m"][:], "max_height_t_s": f[d + "/max_height_t_s"][:],
                             **mean_height_per_revolution(f, s, out["t_s"]),
                             "area_m2": area, "mean_area_m2": scalar(mean) if mean.size else float(area.mean()),
                             "c_d": scalar(f[f"/satellites/{s}/c_d"]) if f"/satellites/{s}/c_d" in f else None}
        out["distance"] = {k: f["/diagnostics/distance_" + k][:] for k in ("revolution_start_t_s", "min_m", "max_m")}
        out["config"] = text(f.attrs.get("config", ""))
    return out


def mean_height_per_revolution(f, s, t_s):
    """{"mean_height_m", "mean_height_t_s"} per revolution from /satellites/s/height_m and the
    revolution bounds of /diagnostics/s, or {} when the file lacks them."""
    d = f"/diagnostics/{s}"
    names = (f"/satellites/{s}/height_m", d + "/revolution_start_t_s", d + "/revolution_end_t_s")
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
        lri = f["/lri/range_acceleration_m_s2"]
        dt = float(lri.attrs["sampling_s"]) if "sampling_s" in lri.attrs else float(f.attrs["sampling_s"])
        out = {"frequency_hz": f["/targets/frequency_hz"][:], "sat": {},
               "lri_target": f["/targets/lri/range_acceleration_m_s2"][:], "lri_welch": welch_asd(lri[:], dt)}
        for s in ("A", "B"):
            key = f"/satellites/{s}/accelerometer/a_srf_m_s2"
            out["sat"][s] = {"target": f["/targets" + key][:], "welch_x": welch_asd(f[key][:, 0], dt)}
    return out


def finite(f, name):
    """The dataset's values; a ValueError naming it and the first bad index when one is NaN or infinite."""
    v = f[name][:]
    bad = np.flatnonzero(~np.isfinite(np.asarray(v, dtype=float)))
    if bad.size:
        raise ValueError(f"dataset {name} has a non-finite value at index {int(bad[0])}")
    return v


def load_gfr(path):
    with h5py.File(path, "r") as f:
        return {"degree": f["/degree_rms/degree"][:].astype(int), "rms_m": finite(f, "/degree_rms/geoid_height_m"),
                "min_degree": int(f.attrs["min_degree"]), "max_degree": int(f.attrs["max_degree"]),
                "sigma0": [float(v) for v in np.atleast_1d(finite(f, "/sigma0"))],
                "formal_m": f["/degree_rms/formal_geoid_height_m"][:] if "/degree_rms/formal_geoid_height_m" in f else None,
                "model": text(f.attrs.get("functional_model", "")),
                "stochastic_model": text(f.attrs.get("stochastic_model", "paper")),
                "stochastic": {k: f["/stochastic/" + k][:] for k in ("frequency_hz", "model_asd", "residual_asd",
                                                                      "target_asd") if "/stochastic/" + k in f}}


LOADERS = {"lut": load_lut, "orbit": load_orbit, "noise": load_noise, "gfr": load_gfr}


def stage_file(d, stage, shape):
    if stage != "lut":
        return os.path.join(d, stage + ".h5")
    preferred = os.path.join(d, "lut", f"{shape}.h5") if shape else None
    if preferred and os.path.exists(preferred):
        return preferred
    found = sorted(glob.glob(os.path.join(d, "lut", "*.h5")))
    return found[0] if found else (preferred or os.path.join(d, "lut", "<shape>.h5"))


def shape_and_cd(config):
    """(shape stem, c_D) of satellite A from a scenario mapping (shape file or LUT stem)."""
    sat = ((config or {}).get("satellites") or {}).get("A") or {}
    ref = sat.get("shape") or sat.get("lut") or ""
    shape = os.path.splitext(os.path.basename(str(ref)))[0] or None
    cd = sat.get("c_d")
    return shape, float(cd) if cd is not None else None


def load_scenario(run_dir, name):
    d = os.path.join(run_dir, name)
    sc = {"name": name, "missing": [], "problems": [], "provenance": {}, "data": {}, "files": {}}
    config = read_yaml(os.path.join(d, "scenario.yaml"))
    if not os.path.exists(os.path.join(d, "scenario.yaml")):
        sc["missing"].append(os.path.join(name, "scenario.yaml"))
    shape, cd = shape_and_cd(config)
    sc["span_s"] = float(config["span_days"]) * DAY_S if config and "span_days" in config else None
    for stage in STAGES:
        path = stage_file(d, stage, shape)
        rel = os.path.relpath(path, run_dir)
        sc["files"][stage] = rel
        if not os.path.exists(path):
            sc["missing"].append(rel)
            continue
        try:
            with h5py.File(path, "r") as f:
                if text(f.attrs.get("complete", "yes")) != "yes":
                    raise ValueError("not marked complete")
                sc["provenance"][stage] = provenance(f)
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


def summary_row(sc, std):
    orbit, gfr = sc["data"].get("orbit"), sc["data"].get("gfr")
    row = {"scenario": sc["name"], "shape": sc["shape"], "c_d": sc["c_d"]}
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
    walls = {st: sc["provenance"].get(st, {}).get("wall_time_s") for st in STAGES}
    for st in STAGES:
        row[f"wall_time_{st}_s"] = walls[st]
    known = [w for w in walls.values() if w is not None]
    row["wall_time_total_s"] = float(sum(known)) if known else None
    return row


# ---------------------------------------------------------------- figures


def cd_text(cd):
    """2.25, 3.0, 4.5: at least one decimal, as the paper writes c_D."""
    t = f"{cd:.6f}".rstrip("0")
    return t + "0" if t.endswith(".") else t


def label_of(sc):
    return sc["label"]


def set_labels(scenarios):
    """Legend text of each scenario: shape and c_D, plus the scenario name where two share them."""
    for sc in scenarios:
        shape = plot_lut.TITLES.get(sc["shape"], sc["shape"] or "unknown shape")
        sc["label"] = shape + (f", $c_D$ {cd_text(sc['c_d'])}" if sc["c_d"] is not None else "")
    for sc in scenarios:
        if sum(o["label"] == sc["label"] for o in scenarios) > 1:
            sc["label"] += f" [{sc['name']}]"


def colours(scenarios):
    palette = plt.get_cmap("tab10")
    out, k = {}, 0
    for sc in scenarios:
        if sc["shape"] == "standard" and "black" not in out.values():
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

    def figure(self, fig, name, caption):
        fig.savefig(self.temp(name), dpi=120)
        plt.close(fig)
        self.commit(name)
        self.figures.append({"file": name, "caption": caption})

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


def srp_figures(w, scenarios, std):
    srp_n_per_m2 = SOLAR_FLUX_W_M2 / SPEED_OF_LIGHT_M_S
    tables = {}
    for sc in with_data(scenarios, "lut"):
        tables.setdefault(sc["data"]["lut"]["table"]["name"], sc["data"]["lut"]["table"])
    ref = tables.get("standard")
    if ref is None:
        for name in ("srp_standard.png", "srp_differences.png"):
            w.skip(name, "no LUT of the standard shape")
        return
    plot_lut.map_plot(ref, srp_n_per_m2 * np.linalg.norm(ref["srp"], axis=2), r"$|F_{SRP}|$ [N]",
                      "SRP force magnitude, standard shape (W = 1368 W/m$^2$, 1 AU, full sunlight)",
                      w.temp("srp_standard.png"))
    w.commit("srp_standard.png")
    w.figures.append({"file": "srp_standard.png", "caption": "SRP force magnitude of the standard shape over the "
                      "Sun direction in the SRF (theta from +Z nadir, phi from +X), from the LUT times P = W/c."})
    if len(tables) < 2:
        w.skip("srp_differences.png", "no LUT of a modified shape")
        return
    plot_lut.differences(list(tables.values()), ref, w.temp("srp_differences.png"), scale=srp_n_per_m2,
                         label=r"$\Delta |F_{SRP}|$ [N]", title="SRP force magnitude: modified shapes minus the "
                         "standard shape (W = 1368 W/m$^2$)")
    w.commit("srp_differences.png")
    w.figures.append({"file": "srp_differences.png", "caption": "SRP force magnitude of each modified shape minus "
                      "that of the standard shape, from the LUTs (own colour scale per panel)."})


def altitude_figures(w, scenarios, std, col):
    if std is None or "orbit" not in std["data"]:
        w.skip("altitude_standard.png", "no orbit file of a standard-shape scenario")
        w.skip("altitude_differences.png", "no orbit file of a standard-shape scenario")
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
             "node) of the standard-shape scenario " + html.escape(std["name"]) + ".")
    mods = [sc for sc in with_data(scenarios, "orbit") if sc is not std]
    if not mods:
        w.skip("altitude_differences.png", "no orbit file of a modified scenario")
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
        ax.set_title(f"satellite {s}: modified minus {std['name']}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axs[0].set_ylabel(r"$\Delta$ mean height per revolution [m]")
    fig.tight_layout()
    w.figure(fig, "altitude_differences.png", "Difference of the mean height per revolution of each scenario "
             "against the standard-shape scenario over the standard's revolution windows; the "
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


def degree_rms_figure(w, name, panels, title, caption):
    """panels: (panel title, [scenario, ...], colours); one axis each."""
    panels = [p for p in panels if p[1]]
    if not panels:
        return False
    fig, axs = plt.subplots(1, len(panels), figsize=(7.5 * len(panels), 5), squeeze=False)
    for ax, (ptitle, runs, col) in zip(axs[0], panels):
        model = plot_gfr_degree_rms.draw_degree_rms(ax, [(label_of(sc), sc["gfr_path"], col[sc["name"]]) for sc in runs])
        plot_gfr_degree_rms.style_degree_rms_axes(ax, f"{ptitle} ({model})")
    if len(panels) > 1:
        fig.suptitle(title)
    fig.tight_layout()
    w.figure(fig, name, caption)
    return True


def degree_rms_figures(w, scenarios, std, col):
    runs = with_data(scenarios, "gfr")
    ref = [std] if std is not None and std in runs else []
    single = [sc for sc in runs if (sc["shape"] or "").startswith("single")]
    double = [sc for sc in runs if (sc["shape"] or "").startswith("double")]
    has_single = any((sc["shape"] or "").startswith("single") for sc in scenarios)
    has_double = any((sc["shape"] or "").startswith("double") for sc in scenarios)
    cd_values = {}
    for sc in scenarios:
        if (sc["shape"] or "").startswith("double"):
            cd_values.setdefault(sc["shape"], set()).add(sc["c_d"])
    note = "Degree RMS of estimated minus reference coefficients in geoid height (solid), formal errors (dashed), "\
        "reference signal (grey)."
    if not has_single:
        w.not_applicable("degree_rms_single.png", "the campaign has no single-panel scenario")
    elif not (single and degree_rms_figure(w, "degree_rms_single.png", [("standard vs single panels", ref + single, col)],
                                           "Gravity field recovery: standard shape against single panels", note)):
        w.skip("degree_rms_single.png", "no gfr file of a single-panel scenario")
    at3 = [sc for sc in double if sc["c_d"] is not None and abs(sc["c_d"] - 3.0) < 1e-9] or double
    if not has_double:
        w.not_applicable("degree_rms_double.png", "the campaign has no double-panel scenario")
    elif not (double and degree_rms_figure(w, "degree_rms_double.png", [("standard vs double panels", ref + at3, col)],
                                           "Gravity field recovery: standard shape against double panels",
                                           note + " Double-panel scenarios with c_D 3.0 where there are any.")):
        w.skip("degree_rms_double.png", "no gfr file of a double-panel scenario")
    by_shape = {}
    for sc in double:
        by_shape.setdefault(sc["shape"], []).append(sc)
    study = [(plot_lut.TITLES.get(s, s) + ": $c_D$ study", sorted(v, key=lambda sc: sc["c_d"] or 0.0),
              {sc["name"]: plt.get_cmap("viridis")(i / max(len(v) - 1, 1) * 0.85) for i, sc in
               enumerate(sorted(v, key=lambda sc: sc["c_d"] or 0.0))})
             for s, v in by_shape.items() if len({sc["c_d"] for sc in v}) > 1]
    if not any(len(v) > 1 for v in cd_values.values()):
        w.not_applicable("degree_rms_cd_study.png", "the campaign has no double-panel shape at two or more c_D values")
    elif not degree_rms_figure(w, "degree_rms_cd_study.png", study, "Double-panel shapes: drag coefficient study",
                               note + " One panel per double-panel shape with more than one c_D."):
        w.skip("degree_rms_cd_study.png", "no double-panel shape with gfr files at two or more c_D")
    stochastic_figure(w, runs, col)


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

CSV_COLUMNS = ["scenario", "shape", "c_d", "area_A_m2", "area_B_m2", "decay_A_m", "decay_B_m", "extra_decay_A_m",
               "extra_decay_B_m", "stochastic_model", "sigma0_last_m_s2", "sigma0_m_s2"] \
    + [f"degree_rms_{n}_m" for n in TABLE_DEGREES] + [f"formal_rms_{n}_m" for n in TABLE_DEGREES] \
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
                         else repr(v) if isinstance(v, float) else v)
        out.writerow(cells)
    return buf.getvalue()


def fmt(v, spec):
    return "" if v is None else format(v, spec)


HTML_COLUMNS = [("scenario", "scenario", "s"), ("shape", "shape", "s"), ("c_d", "c<sub>D</sub>", "cd"),
                ("area_A_m2", "mean area A [m<sup>2</sup>]", ".4f"), ("area_B_m2", "mean area B [m<sup>2</sup>]", ".4f"),
                ("decay_A_m", "decay A [m]", ".1f"), ("decay_B_m", "decay B [m]", ".1f"),
                ("extra_decay_A_m", "extra decay A vs standard [m]", ".1f"),
                ("extra_decay_B_m", "extra decay B vs standard [m]", ".1f"),
                ("stochastic_model", "stochastic model", "s"),
                ("sigma0_m_s2", "&sigma;<sub>0</sub> per iteration [m/s<sup>2</sup>] (last in bold)", None)] \
    + [(f"degree_rms_{n}_m", f"degree RMS n={n} [m]", ".3e") for n in TABLE_DEGREES] \
    + [(f"formal_rms_{n}_m", f"formal RMS n={n} [m]", ".3e") for n in TABLE_DEGREES] \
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
    return html.escape(fmt(v, spec)) if spec != "s" else html.escape(v or "")


def html_page(title, campaign, run_dir, rows, scenarios, std, w, generated):
    e = html.escape
    p = [f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{e(title)}</title><style>",
         "body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
         "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #999;padding:3px 6px}"
         "td{text-align:right}td:first-child,td:nth-child(2){text-align:left}th{background:#eee}"
         "img{max-width:100%;border:1px solid #ccc}.warn{color:#a00}</style></head><body>",
         f"<h1>{e(title)}</h1>",
         f"<p>Campaign: <b>{e(campaign or 'unknown (no readable campaign.yaml)')}</b><br>Run directory: "
         f"<code>{e(os.path.abspath(run_dir))}</code><br>Report generated: {e(generated)}</p>"]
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
             "(blank above the estimated maximum degree). <b>Wall time</b>: the root attribute wall_time_s of "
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


def standard_of(scenarios):
    cands = [sc for sc in scenarios if sc["shape"] == "standard"]
    named = [sc for sc in cands if sc["name"] == "standard"]
    return (named or cands or [None])[0]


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
    std = standard_of(scenarios)
    col = colours(scenarios)
    w = Writer(a.output)
    srp_figures(w, scenarios, std)
    altitude_figures(w, scenarios, std, col)
    distance_figure(w, scenarios, std, col)
    area_figure(w, scenarios)
    asd_figures(w, scenarios, col)
    degree_rms_figures(w, scenarios, std, col)
    rows = [summary_row(sc, std) for sc in scenarios]
    generated = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    title = a.title or f"graceloop campaign report: {campaign or os.path.basename(os.path.abspath(a.run_dir))}"
    summary = {"title": title, "campaign": campaign, "run_dir": os.path.abspath(a.run_dir), "generated_utc": generated,
               "standard_scenario": std["name"] if std else None, "decay_method": DECAY_METHOD,
               "scenarios": [dict(r, missing=sc["missing"], problems=sc["problems"], provenance=sc["provenance"])
                             for r, sc in zip(rows, scenarios)],
               "figures": w.figures, "skipped_figures": w.skipped, "not_applicable_figures": w.inapplicable,
               "missing_files": [m for sc in scenarios for m in sc["missing"]]}
    w.text("summary.csv", csv_text(rows))
    w.text("summary.json", json.dumps(summary, indent=1) + "\n")
    w.text("index.html", html_page(title, campaign, a.run_dir, rows, scenarios, std, w, generated))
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
