"""Figures asd_sgrs.png and asd_lri.png: the noise targets and the Welch ASD of the generated series."""
import matplotlib.pyplot as plt
import numpy as np

import plot_noise_asd

from .labels import label_of, with_data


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
        axes = n["sat"]["A"]["target_axes"]
        for k, (name, style) in enumerate((("y", "--"), ("z", "-."))):
            if axes is not None and not np.array_equal(axes[:, k + 1], axes[:, 0]):  # a budget of its own on y or z
                ax.loglog(n["frequency_hz"], axes[:, k + 1], color=col[sc["name"]], lw=1.2, ls=style, zorder=3,
                          label=f"SGRS target {name} axis, " + label_of(sc))
    n0 = runs[0]["data"]["noise"]
    nyquist = max(float(sc["data"]["noise"]["sat"]["A"]["welch_x"][0][-1]) for sc in runs)  # the series' last Welch bin
    ax.loglog(n0["frequency_hz"], n0["lri_target"], color="grey", ls=":", lw=2, label="LRI target (range acceleration)")
    plot_noise_asd.style_asd_axes(ax, "SGRS noise of satellite A: targets (thick), Welch ASD of the series' x axis (thin)",
                                  f_max_hz=nyquist)
    fig.tight_layout()
    w.figure(fig, "asd_sgrs.png", "Target ASD of the SGRS noise of satellite A per scenario (thick) and the Welch "
             "ASD of the generated x-axis series (thin, same colour), with the LRI target for comparison; the y and z "
             "axes' targets dashed where the instrument gives them a budget of their own; the axis ends at the series' "
             "Nyquist frequency.")
    fig, ax = plt.subplots(figsize=(8.5, 5.2))
    for sc in runs:
        n = sc["data"]["noise"]
        f, a = n["lri_welch"]
        ax.loglog(f, a, color=col[sc["name"]], lw=0.6, alpha=0.45, label="Welch ASD of the series, " + label_of(sc))
    ax.loglog(n0["frequency_hz"], n0["lri_target"], color="black", ls=":", lw=2.5, zorder=3, label="LRI target")
    plot_noise_asd.style_asd_axes(ax, "LRI range-acceleration noise: target and generated series", f_max_hz=nyquist)
    fig.tight_layout()
    w.figure(fig, "asd_lri.png", "Target ASD of the LRI range-acceleration noise and the Welch ASD of each "
             "scenario's generated series.")
