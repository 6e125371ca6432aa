"""Degree-RMS figures: one per shape family, the c_D and epoch studies, the ratio to the reference.

Files: degree_rms_<family>.png (degree_rms_other_shapes.png for the shapes without an
underscore), degree_rms_cd_study.png, degree_rms_epochs.png, ratio_to_reference.png.
"""
import datetime
import html
import re

import matplotlib.pyplot as plt
import numpy as np

import plot_gfr_degree_rms
import plot_lut

from .labels import cd_text, label_of
from .load import epoch_text

OTHER_SHAPES_FIGURE = "degree_rms_other_shapes.png"  # family names have no underscore: no clash

DEGREE_RMS_NOTE = ("Degree RMS per coefficient, R sqrt(sum_m (dC^2 + dS^2) / (2n + 1)), of estimated minus reference "
                   "coefficients in geoid height (solid; degree amplitudes, gravity anomalies, water heights and "
                   "cumulative errors of every curve in degree_curves.csv), formal errors "
                   "(dashed), reference signal (grey)")


def degree_rms_figure(w, name, panels, title, caption):
    """panels: (panel title, [scenario, ...], colours); one column each: above, the errors alone
    on a scale that shows them (the first scenario of the panel, the reference, thick behind
    the others, which carry markers); below, the reference signal and the time-variable signal
    proxy with the first scenario's errors for scale. Draws the scenarios with a gfr file; False
    when no panel has one."""
    panels = [(t, [sc for sc in runs if "gfr" in sc["data"]], c) for t, runs, c in panels]
    panels = [p for p in panels if p[1]]
    if not panels:
        return False
    fig, axs = plt.subplots(2, len(panels), figsize=(7.5 * len(panels), 7.5), squeeze=False,
                            gridspec_kw={"height_ratios": [2.2, 1]}, sharex="col")
    years = []
    for col_i, (ptitle, runs, col) in enumerate(panels):
        top, bottom = axs[0, col_i], axs[1, col_i]
        styled = [(label_of(sc), sc["gfr_path"], col[sc["name"]],
                   {"lw": 2.6, "alpha": 0.8, "zorder": 1} if i == 0 else {"lw": 1.3, "marker": "o", "ms": 3, "zorder": 2})
                  for i, sc in enumerate(runs)]
        model = plot_gfr_degree_rms.draw_degree_rms(top, styled, signal=False, proxy=False)
        plot_gfr_degree_rms.style_degree_rms_axes(top, f"{ptitle} ({model}): errors", xlabel=False)
        plot_gfr_degree_rms.draw_degree_rms(bottom, styled[:1], signal=True, proxy=False)
        years += [y for y in plot_gfr_degree_rms.draw_signal_proxy(bottom, [sc["gfr_path"] for sc in runs])
                  if y not in years]
        plot_gfr_degree_rms.style_degree_rms_axes(bottom, "signal: reference field and time-variable proxy, with "
                                                  "the first scenario's errors")
        bottom.legend(fontsize=7, loc="center right")
    if len(panels) > 1:
        fig.suptitle(title)
    fig.tight_layout()
    if years:
        caption += (" Dash-dot (lower panel): the time-variable signal proxy of the gfr file (/degree_rms/monthly_signal_geoid_"
                    "height_m; the reference model's trend and seasonal terms, monthly means minus the year's "
                    "mean, for the year of the orbit's epoch; below the ESM's HIS signal, see below the table).")
    w.figure(fig, name, caption + " Upper panel: the errors alone (the panel's first scenario thick, the others with "
             "markers); lower panel: the signal, on its own scale.",
             scenarios=[sc["name"] for _, runs, _ in panels for sc in runs], signal_proxy_years=years)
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
    # The scatter of a ratio of two independent draws of the same noise: each degree RMS is the
    # RMS of 2n+1 normal coefficients (relative standard deviation 1/sqrt(2(2n+1))), so their
    # ratio scatters by 1/sqrt(2n+1), and its running mean over k degrees by
    # sqrt(sum 1/(2j+1))/k; the band is +-2 of that (95 %). Common random numbers make the
    # scenarios' draws far closer than independent ones: a ratio outside the band is the
    # scenario's, one inside may still be.
    nb = np.arange(max(int(base["min_degree"]), 1) + k // 2, int(base["degree"].max()) - k // 2 + 1)
    if len(nb):
        sd = np.array([np.sqrt(np.sum(1.0 / (2 * np.arange(n - k // 2, n + k // 2 + 1) + 1))) / k for n in nb])
        ax.fill_between(nb, 1 - 2 * sd, 1 + 2 * sd, color="0.85", zorder=0, label="95 % of independent draws (running mean)")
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
             f"a single realisation still scatters by a few per cent per degree. The grey band is where the running "
             f"mean of the ratio of two independent draws of one noise would fall (95 %): 1 +- 2 sqrt(sum 1/(2n+1))/{k}.", scenarios=drawn,
             reference=ref["name"], smoothing_degrees=k)


def degree_rms_figures(w, scenarios, ref, col):
    """The degree-RMS figures in the report's order: families, ratio, c_D study, epoch study."""
    family_figures(w, scenarios, ref, col)
    ratio_figure(w, scenarios, ref, col)
    cd_study_figure(w, scenarios)
    epoch_study_figure(w, scenarios)
