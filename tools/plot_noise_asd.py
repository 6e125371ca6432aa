#!/usr/bin/python3
"""Leipner et al.'s ASD figure from graceloop's noise budgets: total SGRS ASD for the standard,
single-panel and double-panel shapes (monthly mean areas 1.16, 1.32, 1.47 m^2, c_D 2.25/3.0/3.0,
masses of the shapes) with the LRI 2033 range-acceleration curve; and the components of the
standard budget. Optionally a generated series' LPSD over its target.

Usage: tools/plot_noise_asd.py GRACELOOP OUT.png [--series noise.h5 --lpsd lpsd.h5]
(Debian python3 with matplotlib and h5py.) style_asd_axes() is also used by the report (tools/graceloop_report/figures_asd.py)."""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import graceloop_layout as layout  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sgrs = os.path.join(root, "configs/instruments/sgrs.yaml")
lri = os.path.join(root, "configs/instruments/lri_2033.yaml")
cases = [("standard (1.16 m$^2$, $c_D$ 2.25)", "black", ["--area", "1.16", "--cd", "2.25", "--mass", "601.214"]),
         ("single panel (1.32 m$^2$, $c_D$ 3.0)", "red", ["--area", "1.32", "--cd", "3.0", "--mass", "609.014"]),
         ("double panel (1.47 m$^2$, $c_D$ 3.0)", "blue", ["--area", "1.47", "--cd", "3.0", "--mass", "616.814"])]
ASD_UNIT = "ASD [m/s$^2$/$\\sqrt{Hz}$]"


def style_asd_axes(ax, title, ylabel=True, f_max_hz=1.0):
    """Log-log ASD axes as in Leipner et al.'s ASD figure: 1e-5 Hz to f_max_hz (the series'
    Nyquist frequency where a sampled series is drawn, else the budget's last frequency), grid,
    legend."""
    ax.set_xlabel("frequency [Hz]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.set_xlim(1e-5, f_max_hz)
    if ylabel:
        ax.set_ylabel(ASD_UNIT)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("graceloop")
    ap.add_argument("output")
    ap.add_argument("--lpsd", help="LPSD HDF5 of a generated SGRS series (graceloop spectrum)")
    ap.add_argument("--target", help="budget HDF5 the series was generated from")
    args = ap.parse_args()

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.2), sharey=True)
    with tempfile.TemporaryDirectory() as tmp:
        for i, (label, colour, opts) in enumerate(cases):
            out = os.path.join(tmp, f"b{i}.h5")
            subprocess.run([args.graceloop, "noise", "budget", sgrs, "--lri", lri, "-o", out] + opts, check=True,
                           stdout=subprocess.DEVNULL)
            with h5py.File(out) as f:
                def budget(key, at=None):
                    return f[layout.path("noise_budget", key, at)][...]
                fr = budget("frequency_hz")
                ax1.loglog(fr, budget("sgrs_total_asd"), color=colour, label="SGRS " + label)
                if i == 0:
                    ax1.loglog(fr, budget("lri_range_acceleration_asd"), color="grey", ls=":", lw=2,
                               label="LRI 2033, 200 km (range acceleration)")
                    names = [n.decode() if isinstance(n, bytes) else n for n in budget("sgrs_component_names")]
                    for n in names:
                        ax2.loglog(fr, budget("sgrs_component", n), label=n)
                    ax2.loglog(fr, budget("sgrs_total_asd"), color="black", lw=2, label="total (RSS)")
        if args.lpsd:
            with h5py.File(args.lpsd) as f:
                a = f[layout.path("spectrum", "asd")][...]
                ax2.loglog(f[layout.path("spectrum", "frequency_hz")][...], a[:, 0] if a.ndim > 1 else a, color="0.5", lw=0.8,
                           label="LPSD of a generated series (x axis)")
    style_asd_axes(ax1, "SGRS total noise for three shapes and LRI", f_max_hz=fr[-1])
    style_asd_axes(ax2, "SGRS budget components, standard shape", ylabel=False, f_max_hz=fr[-1])
    ax1.set_ylim(1e-16, 1e-7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
