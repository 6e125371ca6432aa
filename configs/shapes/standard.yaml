# Shape 'standard' of graceloop, written by tools/make_shapes.py (edit the script, not this file).
# Satellite reference frame SRF: +X towards the ranging instrument (other satellite),
# +Z nadir, -Z zenith; origin at the centroid of the bare body. Lengths in m.
# Body: trapezoidal prism L = 3.1230, nadir width 1.944000, zenith width 0.757132, height 0.707227,
# side walls at 40 deg; see docs/geometry.md for how it matches the published panel areas.
name: standard
mass_kg: 601.214  # design table (paper)
center_of_mass_m: [0.0, 0.0, 0.0]  # body centroid plus panels
inertia_kg_m2:  # design table (paper), about the centre of mass, SRF axes
  xx: 110.49
  yy: 580.67
  zz: 649.69
  xy: -1.02
  xz: 0.35
  yz: 0.04
drag_coefficient: 2.25  # c_D of Leipner et al. for this shape (used by the orbit stage)
closed: true
materials:
  front_rear: {specular: 0.40, diffuse: 0.26}  # front/rear panels of the GRACE-FO macro model
  nadir: {specular: 0.68, diffuse: 0.20}  # nadir panel of the GRACE-FO macro model
  outer_side: {specular: 0.05, diffuse: 0.30}  # outer side panels (solar cells) of the GRACE-FO macro model
  zenith: {specular: 0.05, diffuse: 0.30}  # zenith panel (solar cells) of the GRACE-FO macro model
facets:
  - {name: front, material: front_rear, vertices_m: [1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, -0.9720000000, 0.3018212876]}
  - {name: rear, material: front_rear, vertices_m: [-1.5615000000, -0.9720000000, 0.3018212876, -1.5615000000, 0.9720000000, 0.3018212876, -1.5615000000, 0.3785661967, -0.4054055795, -1.5615000000, -0.3785661967, -0.4054055795]}
  - {name: nadir, material: nadir, vertices_m: [-1.5615000000, -0.9720000000, 0.3018212876, 1.5615000000, -0.9720000000, 0.3018212876, 1.5615000000, 0.9720000000, 0.3018212876, -1.5615000000, 0.9720000000, 0.3018212876]}
  - {name: zenith, material: zenith, vertices_m: [-1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, 0.3785661967, -0.4054055795, 1.5615000000, -0.3785661967, -0.4054055795, -1.5615000000, -0.3785661967, -0.4054055795]}
  - {name: outer_side_plus_y, material: outer_side, vertices_m: [-1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, 0.9720000000, 0.3018212876, 1.5615000000, 0.3785661967, -0.4054055795, -1.5615000000, 0.3785661967, -0.4054055795]}
  - {name: outer_side_minus_y, material: outer_side, vertices_m: [-1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, -0.3785661967, -0.4054055795, 1.5615000000, -0.9720000000, 0.3018212876, -1.5615000000, -0.9720000000, 0.3018212876]}
