# Aliasing study (jobs/aliasing.yaml): the inclined pair of a Bender double pair (MAGIC-like: 70 deg, 420 km mean
# height, 220 km apart; docs/orbit.md "Orbit families"), shape standard, c_D 2.25, the same truth as aliasing/standard.yaml.
# Orbit-stage keys: docs/orbit.md; the lut, noise and gfr sections: docs/config.md (read by their stages).
name: standard_inclined
epoch_utc: "2008-01-08T00:00:00"
span_days: 30
output_step_s: 5
orbit: {height_m: 420000, inclination_deg: 70, raan_deg: 0, arg_latitude_deg: 0, separation_m: 220000}
satellites:
  A:
    shape: ../../shapes/standard.yaml
    c_d: 2.25
  B:
    shape: ../../shapes/standard.yaml
    c_d: 2.25
forces:
  gravity: {model: spherical_harmonics, file: gravity/eigen-6s.gfc, degree: 90}
  sun: {enabled: true}
  moon: {enabled: true}
  drag: {enabled: true, density: nrlmsise00}
  srp: {enabled: true, flux_w_m2: 1368, eclipse: conical}
  relativity: {enabled: true}
  solid_earth_tides: {enabled: true}
  ocean_tides: {enabled: true, file: tides/fes2004_Cnm-Snm.dat}
  pole_tides: {enabled: true}
earth_rotation: {model: iers}
attitude:
  enabled: true
  controller: {rate_hz: 1.0, bandwidth_rad_s: 0.05, torque_limit_N_m: 0.01, rate_limit_rad_s: 0.01}
  torques: {drag: true, srp: true, gravity_gradient: true}
integrator: {method: adams, step_s: 5, order: 12}
checkpoint: {interval_h: 24}
lut:
  resolution_deg: 1.0   # force LUT grid (docs/geometry.md: the bottom-panel shapes need 0.5 deg for 0.5 % interpolation error)
noise:
  accelerometer: ../../instruments/sgrs.yaml
  lri: ../../instruments/lri_2033.yaml
  seed: 20080108
  scenario: paper-2008-01-inclined   # the inclined pair's own streams (the polar pair's are paper-2008-01): independent noise
gfr:
  max_degree: 90
  iterations: 4
