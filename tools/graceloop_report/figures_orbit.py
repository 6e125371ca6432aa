"""Figures altitude_standard.png, altitude_differences.png, distance.png: heights and distance per revolution."""
import html

import matplotlib.pyplot as plt

from .decay import extra_decay_m, height_difference
from .labels import label_of, with_data
from .load import DAY_S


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
