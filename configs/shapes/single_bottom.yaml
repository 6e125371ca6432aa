# Shape 'single_bottom' of graceloop, written by tools/make_shapes.py (edit the script, not this file).
# Satellite reference frame SRF: +X towards the ranging instrument (other satellite),
# +Z nadir, -Z zenith; origin at the centroid of the bare body. Lengths in m.
# Body: trapezoidal prism L = 3.1230, nadir width 1.944000, zenith width 0.757132, height 0.707227,
# side walls at 40 deg; see docs/geometry.md for how it matches the published panel areas.
# Panels: 3.12 x 2.00 x 0.03 m boxes (6.24 m^2, 7.8 kg each), gap 0.15 m to the body.
name: single_bottom
mass_kg: 609.014  # design table (paper)
center_of_mass_m: [0.0, 0.0, 0.0059788544]  # body centroid plus panels
inertia_kg_m2:  # design table (paper), about the centre of mass, SRF axes
  xx: 132.79
  yy: 587.56
  zz: 677.78
  xy: -1.02
  xz: 0.35
  yz: 0.04
drag_coefficient: 3.00  # c_D of Leipner et al. for this shape (used by the orbit stage)
closed: true
materials:
  front_rear: {specular: 0.40, diffuse: 0.26}  # front/rear panels of the GRACE-FO macro model
  gaas_cells: {specular: 0.05, diffuse: 0.30}  # GaAs cell side of a deployable panel: taken equal to the body's solar-cell faces
  nadir: {specular: 0.68, diffuse: 0.20}  # nadir panel of the GRACE-FO macro model
  outer_side: {specular: 0.05, diffuse: 0.30}  # outer side panels (solar cells) of the GRACE-FO macro model
  panel_back: {specular: 0.40, diffuse: 0.26}  # back and edges of a deployable panel: assumed like the front/rear panels
  zenith: {specular: 0.05, diffuse: 0.30}  # zenith panel (solar cells) of the GRACE-FO macro model
facets:
  - {name: front, material: front_rear, vertices_m: [1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, -0.9720000000, 0.3018212876]}
  - {name: rear, material: front_rear, vertices_m: [-1.5615000000, -0.9720000000, 0.3018212876, -1.5615000000, 0.9720000000, 0.3018212876, -1.5615000000, 0.3785661967, -0.4054055795, -1.5615000000, -0.3785661967, -0.4054055795]}
  - {name: nadir, material: nadir, vertices_m: [-1.5615000000, -0.9720000000, 0.3018212876, 1.5615000000, -0.9720000000, 0.3018212876, 1.5615000000, 0.9720000000, 0.3018212876, -1.5615000000, 0.9720000000, 0.3018212876]}
  - {name: zenith, material: zenith, vertices_m: [-1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, -0.3785661967, -0.4054055795, -1.5615000000, -0.3785661967, -0.4054055795]}
  - {name: outer_side_plus_y, material: outer_side, vertices_m: [-1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, 0.3785661967, -0.4054055795, -1.5615000000, 0.3785661967, -0.4054055795]}
  - {name: outer_side_minus_y, material: outer_side, vertices_m: [-1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, -0.9720000000, 0.3018212876, -1.5615000000, -0.9720000000, 0.3018212876]}
  - {name: panel_edge_+x, material: panel_back, vertices_m: [1.5600000000, -1.0000000000, 0.4518212876, 1.5600000000, 1.0000000000, 0.4518212876, 1.5600000000, 1.0000000000, 0.4818212876, 1.5600000000, -1.0000000000, 0.4818212876]}
  - {name: panel_edge_-x, material: panel_back, vertices_m: [-1.5600000000, -1.0000000000, 0.4818212876, -1.5600000000, 1.0000000000, 0.4818212876, -1.5600000000, 1.0000000000, 0.4518212876, -1.5600000000, -1.0000000000, 0.4518212876]}
  - {name: panel_edge_+y, material: panel_back, vertices_m: [-1.5600000000, 1.0000000000, 0.4818212876, 1.5600000000, 1.0000000000, 0.4818212876, 1.5600000000, 1.0000000000, 0.4518212876, -1.5600000000, 1.0000000000, 0.4518212876]}
  - {name: panel_edge_-y, material: panel_back, vertices_m: [-1.5600000000, -1.0000000000, 0.4518212876, 1.5600000000, -1.0000000000, 0.4518212876, 1.5600000000, -1.0000000000, 0.4818212876, -1.5600000000, -1.0000000000, 0.4818212876]}
  - {name: panel_cells, material: gaas_cells, vertices_m: [-1.5600000000, -1.0000000000, 0.4818212876, 1.5600000000, -1.0000000000, 0.4818212876, 1.5600000000, 1.0000000000, 0.4818212876, -1.5600000000, 1.0000000000, 0.4818212876]}
  - {name: panel_back, material: panel_back, vertices_m: [-1.5600000000, 1.0000000000, 0.4518212876, 1.5600000000, 1.0000000000, 0.4518212876, 1.5600000000, -1.0000000000, 0.4518212876, -1.5600000000, -1.0000000000, 0.4518212876]}
