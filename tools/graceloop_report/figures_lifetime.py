"""Figure lifetime.png: the mean height per revolution of each scenario's satellites until the floor."""
import matplotlib.pyplot as plt

from .labels import label_of, with_data

YEAR_S = 365.25 * 86400.0


def lifetime_figure(w, scenarios, col):
    """One line per scenario (satellite A, or B where only B was run; the nominal c_D) over years since its epoch, the
    lifetime and its c_D sensitivity range in the legend."""
    runs = with_data(scenarios, "lifetime")
    if not runs:
        w.not_applicable("lifetime.png", "no lifetime file (the campaign does not name the lifetime stage)")
        return
    fig, ax = plt.subplots(figsize=(12, 5.5))
    for sc in runs:
        life = sc["data"]["lifetime"]
        name, a = next(iter(life["sat"].items()))  # A, or B where only B was run
        years = life["years_all"]
        spread = f" ({min(years):.2f}-{max(years):.2f} with c$_D$ varied)" if len(years) > 1 else ""
        # a run that holds its height to max_years (drag compensation) dashed, so the decays stay visible
        ax.plot(a["revolution_t_s"] / YEAR_S, a["mean_height_m"] / 1e3, color=col.get(sc["name"]), lw=1.2,
                ls="--" if a["reason"] == "max_years" else "-",
                label=f"{label_of(sc)}{'' if name == 'A' else ' (' + name + ')'}: {a['years']:.2f} yr{spread}, {a['reason']}")
    ax.set_xlabel("years since the epoch")
    ax.set_ylabel("mean height per revolution [km]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    ax.set_title("Mission lifetime: satellite A until the floor (graceloop lifetime)", fontsize=10)
    fig.tight_layout()
    w.figure(fig, "lifetime.png", "Mean geodetic height per revolution of satellite A (or B, named, where only B was run) at the nominal c_D, from the "
             "scenario's epoch until the floor (graceloop lifetime: d/o 8, the force table at the nominal attitude, observed "
             "and predicted space weather), dashed where the run held its height to max_years (drag compensation); the legend "
             "gives the lifetime and its range over the satellites run and the c_D sensitivity runs.", scenarios=[sc["name"] for sc in runs])
