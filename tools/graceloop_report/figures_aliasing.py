"""Figure degree_rms_aliasing.png: what the background gets wrong and what a second pair wins back."""
import matplotlib.pyplot as plt

from .labels import with_data


def aliasing_figure(w, scenarios, std):
    """For the reference scenario's shape: one panel per aliasing value (gfr attribute `aliasing`),
    in each the true (solid) and formal (dashed) degree RMS of every recovery of that shape,
    drawn when the campaign has more than one aliasing value or a recovery over several pairs."""
    runs = with_data(scenarios, "gfr")
    kinds = sorted({sc["data"]["gfr"]["aliasing"] for sc in runs})
    if len(kinds) < 2 and all(sc["data"]["gfr"]["pairs"] == 1 for sc in runs):
        w.not_applicable("degree_rms_aliasing.png", "every recovery of the campaign has the background of the truth and one pair")
        return
    shape = std["shape"] if std else None
    kinds = sorted(kinds, key=lambda k: (k != "none", len(k), k))
    fig, axs = plt.subplots(1, len(kinds), figsize=(5.2 * len(kinds), 4.6), squeeze=False, sharey=True)
    palette = plt.get_cmap("tab10")
    for ax, kind in zip(axs.flat, kinds):
        mine = [sc for sc in runs if sc["data"]["gfr"]["aliasing"] == kind and (shape is None or sc["shape"] == shape)]
        for i, sc in enumerate(mine):
            g = sc["data"]["gfr"]
            n = g["degree"][g["min_degree"]:]
            name = sc["name"].rsplit("-", 1)[0] if "-" in sc["name"] else sc["name"]
            text = f"{name} ({g['pairs']} pair{'s' if g['pairs'] > 1 else ''})"
            c = palette(i % 10)
            ax.semilogy(n, g["rms_m"][g["min_degree"]:], color=c, lw=2.0 if g["pairs"] > 1 else 1.2, label=f"{text}: true")
            if g["formal_m"] is not None:
                ax.semilogy(n, g["formal_m"][g["min_degree"]:], color=c, lw=1.0, ls="--", label=f"{text}: formal")
        ax.set_title(f"aliasing: {kind}" + (f" ({shape})" if shape else ""))
        ax.set_xlabel("degree")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6.5)
    axs.flat[0].set_ylabel("degree RMS of the errors, geoid height [m]")
    fig.tight_layout()
    w.figure(fig, "degree_rms_aliasing.png", "True (solid) and formal (dashed) errors per degree of the reference shape's "
             "recoveries, one panel per background (gfr attribute aliasing: none is the truth; docs/gfr.md, \"Truth and "
             "background\"), with one pair and with several (docs/gfr.md, \"Several pairs\").")
