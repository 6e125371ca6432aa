"""Figure stochastic_model.png: the gravity recovery's noise model per iteration, its residuals, the target."""
import matplotlib.pyplot as plt

from .labels import label_of, with_data


def stochastic_figure(w, scenarios):
    """Per scenario: the noise ASD each iteration's weighting assumed, the last residuals' Welch ASD, the target."""
    runs = [sc for sc in with_data(scenarios, "gfr") if "model_asd" in sc["data"]["gfr"]["stochastic"]]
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
