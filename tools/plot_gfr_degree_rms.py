#!/usr/bin/python3
"""Degree-RMS figure of graceloop gfr outputs (as Leipner et al.'s GFR figures).

Usage: tools/plot_gfr_degree_rms.py OUT.png LABEL=gfr1.h5 [LABEL=gfr2.h5 ...]

For every file: the degree RMS of estimated minus reference coefficients in geoid height
(/degree_rms/geoid_height_m, solid) and of the formal errors
(/degree_rms/formal_geoid_height_m, dashed, when present); the reference signal of the first
file in grey; the time-variable signal proxy (/degree_rms/monthly_signal_geoid_height_m, gfr
files since it exists) black dash-dot over the degrees where it is positive, once per calendar
year among the files. Log scale, geoid height [m] against degree. Degrees not estimated are
skipped. draw_degree_rms(), draw_signal_proxy() and style_degree_rms_axes() are also used by
the report (tools/graceloop_report/figures_degree_rms.py).
"""
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import graceloop_layout as layout  # noqa: E402


def text_attr(value):
    return value.decode() if isinstance(value, bytes) else str(value)


MIN_DEGREE = layout.attribute("gfr", "min_degree")[1]
SIGNAL_DATASET = layout.path("gfr", "monthly_signal_geoid_height_m")
REFERENCE_FIELD = layout.attribute("gfr", "reference_field")[1]
SIGNAL_YEAR = layout.attribute("gfr", "signal_year")[1]
FUNCTIONAL_MODEL = layout.attribute("gfr", "functional_model")[1]
PROXY_COLOURS = ("black", "0.4", "0.65")  # one per calendar year drawn, in order


def signal_proxy(f):
    """(degrees, values [m], year, model name) of the file's time-variable signal proxy over the
    estimated degrees where it is positive, or None when the file has no proxy. The dataset has
    one value per degree 0..max_degree (gravity/signal.hpp); the model name is the stem of the
    root attribute reference_field (the .gfc file), upper case, as ICGEM names models."""
    if SIGNAL_DATASET not in f:
        return None
    d = f[SIGNAL_DATASET]
    values = d[:]
    deg = list(range(len(values)))
    keep = [n for n in deg if n >= int(f.attrs[MIN_DEGREE]) and values[n] > 0]
    ref = text_attr(f.attrs.get(REFERENCE_FIELD, ""))
    model = os.path.splitext(os.path.basename(ref))[0].upper() or "reference model"
    year = float(d.attrs[SIGNAL_YEAR]) if SIGNAL_YEAR in d.attrs else None
    return keep, [float(values[n]) for n in keep], year, model


def proxy_label(year, model):
    when = f", {year:.0f}" if year is not None else ""
    return f"time-variable signal proxy ({model} trend + seasonal, monthly{when})"


def draw_signal_proxy(ax, paths):
    """Draws the time-variable signal proxy of the first file of each calendar year that has one
    (dash-dot; black for the first year). Returns the years drawn (None for a file without the
    year attribute); empty when no file has a proxy."""
    years = []
    for path in paths:
        with h5py.File(path, "r") as f:
            proxy = signal_proxy(f)
        if proxy is None or proxy[2] in years or not proxy[0]:
            continue
        deg, values, year, model = proxy
        ax.semilogy(deg, values, "-.", lw=1.5, color=PROXY_COLOURS[min(len(years), len(PROXY_COLOURS) - 1)],
                    label=proxy_label(year, model))
        years.append(year)
    return years


def draw_degree_rms(ax, runs, signal=True, proxy=True):
    """Draws each run's true-error (solid) and formal-error (dashed) degree RMS on `ax`; runs
    are (label, path), (label, path, colour) or (label, path, colour, line keywords, e.g. width
    and marker, for both of its lines); with `signal`, the first file's reference signal in
    grey; with `proxy`, the time-variable signal proxy (draw_signal_proxy). Returns the
    functional model of the last file."""
    model = ""
    for i, run in enumerate(runs):
        label, path = run[0], run[1]
        colour = run[2] if len(run) > 2 else None
        style = run[3] if len(run) > 3 else {}
        with h5py.File(path, "r") as f:
            deg = f[layout.path("gfr", "degree")][:]
            keep = deg >= int(f.attrs[MIN_DEGREE])
            err = f[layout.path("gfr", "geoid_height_m")][:]
            line, = ax.semilogy(deg[keep], err[keep], "-", color=colour, label=f"{label}: true error", **style)
            if layout.path("gfr", "formal_geoid_height_m") in f:
                formal = f[layout.path("gfr", "formal_geoid_height_m")][:]
                ax.semilogy(deg[keep], formal[keep], "--", color=line.get_color(), label=f"{label}: formal",
                            **{k: v for k, v in style.items() if k != "marker"})
            if signal and i == 0:
                sig = f[layout.path("gfr", "reference_geoid_height_m")][:]
                ax.semilogy(deg[keep], sig[keep], "-", color="0.6", label="reference signal")
            model = text_attr(f.attrs.get(FUNCTIONAL_MODEL, ""))
    if proxy:
        draw_signal_proxy(ax, [run[1] for run in runs])
    return model


def style_degree_rms_axes(ax, title, xlabel=True):
    if xlabel:
        ax.set_xlabel("degree")
    ax.set_ylabel("degree RMS, geoid height [m]")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, runs = argv[1], [a.split("=", 1) if "=" in a else (a, a) for a in argv[2:]]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    model = draw_degree_rms(ax, runs)
    style_degree_rms_axes(ax, f"gravity field recovery ({model})")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
