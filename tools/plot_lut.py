#!/usr/bin/python3
"""Figures of graceloop force lookup tables (written by `graceloop lut build`).

For the tables given, writes PNG files into the output directory:
  srp_<name>.png          SRP force magnitude |F|/P [m^2] over (theta, phi) for each table
  srp_differences.png     |F|/P of each table minus that of the --standard table (force maps
                          as in Leipner et al.)
  area_<name>.png         shadow-aware projected area [m^2] over (theta, phi)
  mesh_<name>.png         rendering of the facet mesh in the SRF

Usage: /usr/bin/python3 tools/plot_lut.py -o DIR [--standard standard.h5] LUT.h5 ...
(Debian python3-matplotlib, python3-h5py; run with /usr/bin/python3.)
"""
import argparse
import os
import sys

import h5py
import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import graceloop_layout as layout  # noqa: E402

TITLES = {
    "standard": "standard (GRACE-FO body)",
    "single_top": "single panel, top (-Z)",
    "single_bottom": "single panel, bottom (+Z)",
    "double_top": "double panels, top (-Z)",
    "double_bottom": "double panels, bottom (+Z)",
}


def load(path):
    with h5py.File(path, "r") as f:
        name = f.attrs[layout.attribute("lut", "shape_name")[1]]
        name = name.decode() if isinstance(name, bytes) else str(name)
        return {
            "name": name,
            "theta": np.degrees(f[layout.path("lut", "theta_rad")][:]),
            "phi": np.degrees(f[layout.path("lut", "phi_rad")][:]),
            "srp": f[layout.path("lut", "srp_force")][:],
            "drag": f[layout.path("lut", "drag_force")][:],
            "area": f[layout.path("lut", "projected_area")][:],
            "tri": f[layout.path("lut", "triangles")][:],
            "tri_facet": f[layout.path("lut", "triangle_facet")][:],
            "facet_names": [s.decode() if isinstance(s, bytes) else str(s) for s in f[layout.path("lut", "facet_names")][:]],
        }


def periodic(t, values):
    """Appends phi = 360 deg (copy of phi = 0) so the map closes."""
    phi = np.append(t["phi"], 360.0)
    v = np.concatenate([values, values[:, :1]], axis=1)
    return phi, v


def axes_labels(ax):
    ax.set_xlabel(r"azimuth $\varphi$ [deg] (0: +X, 90: +Y)")
    ax.set_ylabel(r"polar angle $\theta$ [deg] (0: +Z nadir, 180: -Z zenith)")
    ax.set_xticks(range(0, 361, 45))
    ax.set_yticks(range(0, 181, 30))


def map_plot(t, values, label, title, path, cmap="viridis", vlim=None):
    phi, v = periodic(t, values)
    fig, ax = plt.subplots(figsize=(8.5, 4.6))
    kw = {"vmin": -vlim, "vmax": vlim} if vlim else {}
    m = ax.pcolormesh(phi, t["theta"], v, shading="gouraud", cmap=cmap, **kw)
    fig.colorbar(m, ax=ax, label=label)
    axes_labels(ax)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


ORDER = ["single_top", "single_bottom", "double_top", "double_bottom"]


def on_common_grid(t, std):
    """|F_SRP| of both tables on the coarser table's nodes (theta_i = i h, phi_j = j h: the grids
    nest when one step is a multiple of the other, e.g. 0.5 and 1 deg); returns (grid table,
    values of t, values of std)."""
    a, b = np.linalg.norm(t["srp"], axis=2), np.linalg.norm(std["srp"], axis=2)
    coarse = t if a.shape[0] <= b.shape[0] else std
    n = coarse["srp"].shape[0] - 1
    def sample(v):
        k = (v.shape[0] - 1) // n
        if k * n != v.shape[0] - 1:
            raise ValueError(f"grids do not nest: {v.shape} and {coarse['srp'].shape[:2]}")
        return v[::k, ::k]
    return coarse, sample(a), sample(b)


def differences(tables, std, path, scale=1.0, label=r"$\Delta |F_{SRP}|/P$ [m$^2$]",
                title="SRP force magnitude per unit pressure: modified shapes minus the standard shape"):
    """One panel per modified shape: |F_SRP| of the table minus that of `std`, times `scale`
    (1: per unit pressure in m^2; P = W/c: in N), labelled `label`."""
    mods = [t for t in tables if t["name"] != std["name"]]
    mods.sort(key=lambda t: ORDER.index(t["name"]) if t["name"] in ORDER else len(ORDER))
    if not mods:
        return
    cols = 2 if len(mods) > 1 else 1
    rows = (len(mods) + cols - 1) // cols
    fig, axs = plt.subplots(rows, cols, figsize=(7.2 * cols, 3.9 * rows), squeeze=False, layout="constrained")
    for ax, t in zip(axs.flat, mods):
        grid, mine, ref = on_common_grid(t, std)
        d = scale * (mine - ref)
        vlim = np.abs(d).max()
        phi, v = periodic(grid, d)
        m = ax.pcolormesh(phi, grid["theta"], v, shading="gouraud", cmap="RdBu_r", vmin=-vlim, vmax=vlim)
        ax.set_xlabel(r"azimuth $\varphi$ [deg] (0: +X, 90: +Y)")
        ax.set_ylabel(r"polar angle $\theta$ [deg] (0: +Z)")
        ax.set_xticks(range(0, 361, 45))
        ax.set_yticks(range(0, 181, 30))
        ax.set_title(TITLES.get(t["name"], t["name"]) + " minus " + std["name"], fontsize=10)
        fig.colorbar(m, ax=ax, label=label)
    for ax in list(axs.flat)[len(mods):]:
        ax.axis("off")
    fig.suptitle(title + "\n" + r"($\theta$ from +Z nadir, 180 deg = zenith; own colour scale per panel)")
    fig.savefig(path, dpi=130)
    plt.close(fig)


def group_of(name):
    """Colour group of a facet: panels by side, body faces by kind."""
    if name.startswith("panel"):
        return "panel, cell side" if name.endswith("cells") else "panel, back"
    if name.startswith("outer_side"):
        return "outer sides"
    if name in ("front", "rear"):
        return "front / rear"
    return name


def mesh_plot(t, path):
    tri = t["tri"]
    names = t["facet_names"]
    groups = sorted({group_of(n) for n in names})  # legend: all groups, visible or not
    palette = plt.get_cmap("tab10")
    fixed = ["front / rear", "outer sides", "zenith", "nadir", "panel, cell side", "panel, back"]
    colour = {g: palette(fixed.index(g) if g in fixed else 6 + i % 4) for i, g in enumerate(groups)}
    light = np.array([-0.4, -0.6, -0.7])  # from the zenith side, towards the viewer
    light /= np.linalg.norm(light)
    elev, azim = 22.0, -55.0
    # displayed coordinates: (x, y, -z), so that zenith is up; back faces are culled
    flip = np.array([1.0, 1.0, -1.0])
    camera = np.array([np.cos(np.radians(elev)) * np.cos(np.radians(azim)),
                       np.cos(np.radians(elev)) * np.sin(np.radians(azim)), np.sin(np.radians(elev))])
    faces, colours = [], []
    edges = {}  # facet boundary edges: those not shared by two triangles of one facet
    for k, v in enumerate(tri):
        n = np.cross(v[1] - v[0], v[2] - v[0])
        n /= np.linalg.norm(n)
        fi = int(t["tri_facet"][k])
        g = group_of(names[fi])
        v = v * flip
        if np.dot(n * flip, camera) <= 0:
            continue
        shade = 0.55 + 0.45 * abs(np.dot(n, light))
        alpha = 0.55 if g.startswith("panel") else 1.0
        faces.append((g.startswith("panel"), v))
        colours.append((*(np.array(colour[g][:3]) * shade), alpha))
        for a, b in ((0, 1), (1, 2), (2, 0)):
            key = (g.startswith("panel"), tuple(sorted((tuple(np.round(v[a], 6)), tuple(np.round(v[b], 6))))))
            edges[key] = edges.get(key, 0) + 1
    fig = plt.figure(figsize=(8, 6))
    # body and panels as two layers drawn in the order seen from above (zenith side): panels
    # above the body (top) last, panels below it (bottom) first
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    body = [(v, c) for (p, v), c in zip(faces, colours) if not p]
    panel = [(v, c) for (p, v), c in zip(faces, colours) if p]
    top = bool(panel) and np.mean([v[:, 2].mean() for v, _ in panel]) > np.mean([v[:, 2].mean() for v, _ in body])
    layers = [body, panel] if top else [panel, body]
    for z, layer in enumerate(layers):
        if layer:
            ax.add_collection3d(Poly3DCollection([v for v, _ in layer], facecolors=[c for _, c in layer],
                                                 edgecolors="none", zorder=z))
    for (is_panel, (a, b)), count in edges.items():
        if count == 1:
            z = (int(top) if is_panel else 1 - int(top)) + 0.5
            ax.plot(*zip(a, b), color="k", linewidth=0.5, zorder=z)
    pts = tri.reshape(-1, 3) * flip
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    span = hi - lo
    ax.set_box_aspect((span[0], span[1], max(span[2], 0.3 * span.max())))
    ax.zaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax.set_xlabel("X SRF [m] (to other satellite)")
    ax.set_ylabel("Y SRF [m]")
    ax.set_zlabel("-Z SRF [m] (zenith up)")
    ax.view_init(elev=elev, azim=azim)
    handles = [plt.Rectangle((0, 0), 1, 1, color=colour[g]) for g in groups]
    ax.legend(handles, groups, loc="upper left", fontsize=8, frameon=False)
    ax.set_title(TITLES.get(t["name"], t["name"]) + ": %d facets, %d triangles" % (len(names), len(tri)))
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("luts", nargs="+", help="lookup tables (HDF5)")
    ap.add_argument("-o", "--output", default="figures", help="output directory")
    ap.add_argument("--standard", help="table of the reference shape (default: the one named 'standard')")
    a = ap.parse_args()
    os.makedirs(a.output, exist_ok=True)
    tables = [load(p) for p in a.luts]
    std = load(a.standard) if a.standard else next((t for t in tables if t["name"] == "standard"), None)
    for t in tables:
        title = TITLES.get(t["name"], t["name"])
        map_plot(t, np.linalg.norm(t["srp"], axis=2), r"$|F_{SRP}|/P$ [m$^2$]",
                 "SRP force magnitude per unit pressure, " + title, os.path.join(a.output, "srp_%s.png" % t["name"]))
        map_plot(t, t["area"], r"projected area [m$^2$]", "Shadow-aware projected area, " + title,
                 os.path.join(a.output, "area_%s.png" % t["name"]), cmap="magma")
        mesh_plot(t, os.path.join(a.output, "mesh_%s.png" % t["name"]))
    if std is not None:
        differences(tables, std, os.path.join(a.output, "srp_differences.png"))
    print("plot_lut: wrote figures for %d tables to %s" % (len(tables), a.output))


if __name__ == "__main__":
    main()
