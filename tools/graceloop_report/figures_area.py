"""Figure area.png: the cross-sectional area along the relative wind, one panel per shape."""
import matplotlib.pyplot as plt

from .labels import first_per_shape, label_of, with_data
from .load import DAY_S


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
            per_rev = "mean_area_per_revolution_m2" in sat
            ax.plot(o["t_s"][::step] / DAY_S, sat["area_m2"][::step], color=c, lw=0.3, alpha=0.25 if per_rev else 1.0,
                    rasterized=True, label=None if per_rev else f"{s}: mean {sat['mean_area_m2']:.3f} m$^2$")
            if per_rev:  # FALLBACK: an orbit file without revolution bounds shows the series alone
                ax.plot(sat["mean_height_t_s"] / DAY_S, sat["mean_area_per_revolution_m2"], color=c, lw=1.8,
                        label=f"{s}: mean per revolution; over the run {sat['mean_area_m2']:.3f} m$^2$")
            ax.axhline(sat["mean_area_m2"], color=c, ls="--", lw=1)
        ax.set_ylabel("area [m$^2$]")
        ax.set_title(label_of(sc), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axs[-1, 0].set_xlabel("time since epoch [d]")
    fig.suptitle("Cross-sectional area along the relative wind: per revolution (thick), every 5 s (faint), "
                 "mean over the run (dashed)", fontsize=10)
    fig.tight_layout()
    w.figure(fig, "area.png", "Cross-sectional area of both satellites over time, one panel per shape (the first "
             "scenario of each shape): its mean over each revolution (thick), the series at the output step (faint) and "
             "the mean over the run (dashed; the monthly mean for a month, in the legend).")
