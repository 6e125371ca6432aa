#!/usr/bin/python3
"""Writes configs/shapes/*.yaml: the GRACE-FO-like standard body and the four panel shapes.

The dimensions are derived here, once, so that the YAML files and docs/geometry.md agree:

- length L = 3.123 m along X, nadir (+Z) width W_b = 6.0711120 / L = 1.944 m, so the nadir
  face has exactly the published nadir area;
- side walls at 40 degrees, normals (0, +-cos 40, -sin 40) = (0, +-0.766044, -0.642787);
- cross-section height H chosen so that the trapezoid has exactly the published front area
  0.9551567 m^2: W_b H - H^2 tan(40 deg) = A_front;
- no separate "inner side" faces (see docs/geometry.md for the residual mismatch);
- origin of the SRF at the centroid of the (uniform) body = its centre of mass.

Panels: 3.12 m (X) x 2.00 m (Y) = 6.24 m^2, 0.03 m thick boxes (cell side facing away from the
body), 0.15 m gap between the body face and the panel's near face.

Also prints the inertia computed from this geometry (body inertia from the design table plus
thin-plate panels, parallel-axis theorem about the combined centre of mass) next to Leipner
et al.'s table (docs/geometry.md quotes it).

Usage: /usr/bin/python3 tools/make_shapes.py [configs/shapes]
"""
import math
import os
import sys

import numpy as np

L = 3.123
A_FRONT = 0.9551567
A_NADIR = 6.0711120
WALL_DEG = 40.0
T40 = math.tan(math.radians(WALL_DEG))
W_B = A_NADIR / L
# W_b H - H^2 tan40 = A_front, smaller root
H = (W_B - math.sqrt(W_B**2 - 4 * T40 * A_FRONT)) / (2 * T40)
W_T = W_B - 2 * H * T40
# centroid of the trapezoid above the nadir face
Z_FROM_BOTTOM = H * (W_B + 2 * W_T) / (3 * (W_B + W_T))
Z_B = Z_FROM_BOTTOM  # nadir face (+Z side)
Z_T = Z_B - H  # zenith face (-Z side)

PANEL_X = 3.12
PANEL_Y = 2.00
PANEL_MASS = 7.8
GAP = 0.15
PANEL_T = 0.03  # panel thickness (honeycomb deployable array)
DOUBLE_INNER_Y = 0.30  # inner edge of each wing of the double panels

# Paper's table (design.md): mass, Ixx, Iyy, Izz, Ixy, Ixz, Iyz, c_D
TABLE = {
    "standard": (601.214, 110.49, 580.67, 649.69, -1.02, 0.35, 0.04, 2.25),
    "single_top": (609.014, 120.76, 588.50, 664.81, -1.02, 0.35, 0.04, 3.0),
    "single_bottom": (609.014, 132.79, 587.56, 677.78, -1.02, 0.35, 0.04, 3.0),
    "double_top": (616.814, 155.92, 596.33, 704.84, -1.02, 0.35, 0.04, 3.0),
    "double_bottom": (616.814, 191.53, 594.46, 742.32, -1.02, 0.35, 0.04, 3.0),
}

MATERIALS = {
    # published GRACE-FO panel model (design.md): visible specular / diffuse
    "front_rear": (0.40, 0.26, "front/rear panels of the GRACE-FO macro model"),
    "outer_side": (0.05, 0.30, "outer side panels (solar cells) of the GRACE-FO macro model"),
    "zenith": (0.05, 0.30, "zenith panel (solar cells) of the GRACE-FO macro model"),
    "nadir": (0.68, 0.20, "nadir panel of the GRACE-FO macro model"),
    "gaas_cells": (0.05, 0.30, "GaAs cell side of a deployable panel: taken equal to the body's solar-cell faces"),
    "panel_back": (0.40, 0.26, "back and edges of a deployable panel: assumed like the front/rear panels"),
}


def normal(poly):
    p = [np.array(v) for v in poly]
    n = np.zeros(3)
    for i in range(len(p)):
        n += np.cross(p[i], p[(i + 1) % len(p)])
    return n / np.linalg.norm(n), 0.5 * np.linalg.norm(n)


def oriented(poly, want):
    """Orders the vertices so that the right-hand normal points along `want`."""
    n, _ = normal(poly)
    return poly if np.dot(n, want) > 0 else poly[::-1]


def body_facets():
    x0, x1 = -L / 2, L / 2
    yb, yt = W_B / 2, W_T / 2
    sec = [(-yb, Z_B), (yb, Z_B), (yt, Z_T), (-yt, Z_T)]  # y, z of the cross-section
    f = []
    front = [(x1, y, z) for y, z in sec]
    rear = [(x0, y, z) for y, z in sec]
    f.append(("front", "front_rear", oriented(front, (1, 0, 0))))
    f.append(("rear", "front_rear", oriented(rear, (-1, 0, 0))))
    nadir = [(x0, -yb, Z_B), (x1, -yb, Z_B), (x1, yb, Z_B), (x0, yb, Z_B)]
    f.append(("nadir", "nadir", oriented(nadir, (0, 0, 1))))
    zen = [(x0, -yt, Z_T), (x1, -yt, Z_T), (x1, yt, Z_T), (x0, yt, Z_T)]
    f.append(("zenith", "zenith", oriented(zen, (0, 0, -1))))
    for s, name in ((1, "outer_side_plus_y"), (-1, "outer_side_minus_y")):
        side = [(x0, s * yb, Z_B), (x1, s * yb, Z_B), (x1, s * yt, Z_T), (x0, s * yt, Z_T)]
        f.append((name, "outer_side", oriented(side, (0, s, -1))))
    return f


def panel_facets(tag, y0, y1, z_near, cells_dir):
    """A panel box: near face at z_near (towards the body), cells at z_near + cells_dir * t."""
    x0, x1 = -PANEL_X / 2, PANEL_X / 2
    z_far = z_near + cells_dir * PANEL_T
    za, zb = min(z_near, z_far), max(z_near, z_far)
    c = np.array([0.0, (y0 + y1) / 2, (za + zb) / 2])
    h = np.array([(x1 - x0) / 2, (y1 - y0) / 2, (zb - za) / 2])
    out = []
    for axis, label in ((0, "x"), (1, "y"), (2, "z")):
        for sgn in (1, -1):
            u, v = [k for k in range(3) if k != axis]
            centre = c.copy()
            centre[axis] += sgn * h[axis]
            poly = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = centre.copy()
                p[u] += a * h[u]
                p[v] += b * h[v]
                poly.append(tuple(p))
            want = np.zeros(3)
            want[axis] = sgn
            if axis == 2 and sgn == cells_dir:
                out.append((tag + "_cells", "gaas_cells", oriented(poly, want)))
            elif axis == 2:
                out.append((tag + "_back", "panel_back", oriented(poly, want)))
            else:
                out.append((tag + "_edge_%s%s" % ("+" if sgn > 0 else "-", label), "panel_back", oriented(poly, want)))
    return out


def panels(kind):
    if kind == "standard":
        return []
    top = kind.endswith("top")
    z = Z_T - GAP if top else Z_B + GAP
    d = -1 if top else 1  # cells face away from the body
    if kind.startswith("single"):
        return [("panel", -PANEL_Y / 2, PANEL_Y / 2, z, d)]  # z: the panel's face towards the body
    return [("panel_plus_y", DOUBLE_INNER_Y, DOUBLE_INNER_Y + PANEL_Y, z, d),
            ("panel_minus_y", -DOUBLE_INNER_Y - PANEL_Y, -DOUBLE_INNER_Y, z, d)]


def plate_inertia(m, a, b):
    """Thin plate a (X) x b (Y) in a z = const plane, about its centre."""
    return np.diag([m * b * b / 12, m * a * a / 12, m * (a * a + b * b) / 12])


def shift(m, r):
    """Parallel-axis term m (|r|^2 1 - r r^T) (Steiner)."""
    r = np.asarray(r, float)
    return m * (np.dot(r, r) * np.eye(3) - np.outer(r, r))


def inertia_tensor(ixx, iyy, izz, ixy, ixz, iyz):
    # products of inertia as in the table, used as off-diagonal entries of the tensor
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def geometric(kind):
    mb = TABLE["standard"][0]
    ib = inertia_tensor(*TABLE["standard"][1:7])
    ps = panels(kind)
    m = mb + PANEL_MASS * len(ps)
    centre = lambda p: np.array([0, (p[1] + p[2]) / 2, p[3] + p[4] * PANEL_T / 2])
    com = sum(PANEL_MASS * centre(p) for p in ps) / m if ps else np.zeros(3)
    i = ib + shift(mb, -com)
    for p in ps:
        c = centre(p)
        i = i + plate_inertia(PANEL_MASS, PANEL_X, p[2] - p[1]) + shift(PANEL_MASS, c - com)
    return m, com, i


def fmt(v):
    return "%.10f" % v if abs(v) >= 1e-12 else "0.0"


def write(kind, outdir):
    m, com, _ = geometric(kind)
    t = TABLE[kind]
    facets = body_facets() + [f for p in panels(kind) for f in panel_facets(*p)]
    lines = [
        "# Shape '%s' of graceloop, written by tools/make_shapes.py (edit the script, not this file)." % kind,
        "# Satellite reference frame SRF: +X towards the ranging instrument (other satellite),",
        "# +Z nadir, -Z zenith; origin at the centroid of the bare body. Lengths in m.",
        "# Body: trapezoidal prism L = %.4f, nadir width %.6f, zenith width %.6f, height %.6f," % (L, W_B, W_T, H),
        "# side walls at 40 deg; see docs/geometry.md for how it matches the published panel areas.",
    ]
    if kind != "standard":
        lines.append("# Panels: %.2f x %.2f x %.2f m boxes (6.24 m^2, 7.8 kg each), gap %.2f m to the body." %
                     (PANEL_X, PANEL_Y, PANEL_T, GAP))
    lines += [
        "name: %s" % kind,
        "mass_kg: %.3f  # design table (paper)" % t[0],
        "center_of_mass_m: [%s, %s, %s]  # body centroid plus panels" % tuple(fmt(c) for c in com),
        "inertia_kg_m2:  # design table (paper), about the centre of mass, SRF axes",
        "  xx: %.2f" % t[1], "  yy: %.2f" % t[2], "  zz: %.2f" % t[3],
        "  xy: %.2f" % t[4], "  xz: %.2f" % t[5], "  yz: %.2f" % t[6],
        "drag_coefficient: %.2f  # c_D of Leipner et al. for this shape (used by the orbit stage)" % t[7],
        "closed: true",
        "materials:",
    ]
    used = sorted({f[1] for f in facets})
    for name in used:
        s, d, what = MATERIALS[name]
        lines.append("  %s: {specular: %.2f, diffuse: %.2f}  # %s" % (name, s, d, what))
    lines.append("facets:")
    for name, mat, poly in facets:
        flat = ", ".join(fmt(c) for v in poly for c in v)
        lines.append("  - {name: %s, material: %s, vertices_m: [%s]}" % (name, mat, flat))
    path = os.path.join(outdir, kind + ".yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "configs", "shapes")
    os.makedirs(outdir, exist_ok=True)
    print("body: L=%.6f W_b=%.7f W_t=%.7f H=%.7f z_nadir=%.7f z_zenith=%.7f" % (L, W_B, W_T, H, Z_B, Z_T))
    for name, _, poly in body_facets():
        n, a = normal(poly)
        print("  %-20s area %.7f m^2 normal (%.6f, %.6f, %.6f)" % (name, a, *n))
    print("\nshape            mass     com_z    Ixx(geo/paper)   Iyy(geo/paper)   Izz(geo/paper)")
    for kind in TABLE:
        write(kind, outdir)
        m, com, i = geometric(kind)
        t = TABLE[kind]
        print("%-15s %8.3f %8.5f  %7.2f/%7.2f  %7.2f/%7.2f  %7.2f/%7.2f" %
              (kind, m, com[2], i[0, 0], t[1], i[1, 1], t[2], i[2, 2], t[3]))


if __name__ == "__main__":
    main()
