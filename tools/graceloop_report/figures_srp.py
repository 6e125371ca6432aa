"""Figures srp_standard.png and srp_differences.png: the SRP force maps of the shapes' LUTs."""
import html

import numpy as np

import plot_lut

from .labels import with_data

SPEED_OF_LIGHT_M_S = 299792458.0


def srp_figures(w, scenarios, ref):
    """The reference scenario's SRP force map and each other shape's difference from it, at the
    reference scenario's solar flux W (load.srp_flux)."""
    tables = {}
    for sc in with_data(scenarios, "lut"):
        tables.setdefault(sc["data"]["lut"]["table"]["name"], sc["data"]["lut"]["table"])
    base = ref["data"]["lut"]["table"] if ref is not None and "lut" in ref["data"] else None
    if base is None:
        for name in ("srp_standard.png", "srp_differences.png"):
            w.skip(name, "no LUT of the reference scenario" + (f" {ref['name']}" if ref else ""))
        return
    flux, source = ref["solar_flux"]
    srp_n_per_m2 = flux / SPEED_OF_LIGHT_M_S
    w_text = f"W = {flux:g} W/m$^2$"
    w_html = f"W = {flux:g} W/m<sup>2</sup> ({html.escape(source)})"
    shape = plot_lut.TITLES.get(base["name"], base["name"])
    title = f"SRP force magnitude, {shape} ({w_text}, 1 AU, full sunlight)"
    plot_lut.map_plot(base, srp_n_per_m2 * np.linalg.norm(base["srp"], axis=2), r"$|F_{SRP}|$ [N]", title,
                      w.temp("srp_standard.png"))
    w.commit("srp_standard.png")
    w.figures.append({"file": "srp_standard.png", "title": title, "solar_flux_w_m2": flux, "solar_flux_source": source,
                      "caption": f"SRP force magnitude of the reference scenario's shape ({html.escape(base['name'])}, "
                      "scenario " + html.escape(ref["name"]) + ") over the Sun direction in the SRF (theta from +Z "
                      f"nadir, phi from +X), from the LUT times P = W/c, {w_html}."})
    mods = [t for name, t in tables.items() if name != base["name"]]
    if not mods:
        if any(sc["shape"] not in (None, base["name"]) for sc in scenarios):
            w.skip("srp_differences.png", "no LUT of a shape other than the reference's")
        else:
            w.not_applicable("srp_differences.png", "the campaign has one shape only")
        return
    title = f"SRP force magnitude: other shapes minus {base['name']} ({w_text})"
    plot_lut.differences([base] + mods, base, w.temp("srp_differences.png"), scale=srp_n_per_m2,
                         label=r"$\Delta |F_{SRP}|$ [N]", title=title)
    w.commit("srp_differences.png")
    w.figures.append({"file": "srp_differences.png", "title": title, "solar_flux_w_m2": flux,
                      "solar_flux_source": source,
                      "caption": "SRP force magnitude of each other shape minus that of the reference scenario's shape "
                      f"{html.escape(base['name'])}, from the LUTs (own colour scale per panel), all at the reference "
                      f"scenario's {w_html}."})
