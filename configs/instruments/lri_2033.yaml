# Laser ranging interferometer as anticipated for 2033 (Leipner et al., Fig. of ASDs, after
# Kupriyanov et al. 2023a), for 200 km separation. Leipner et al. give no formula: this is a
# configurable physical model whose levels are our assumptions, documented in docs/sensors.md.
# Range noise terms (root sum of squares), range acceleration = (2 pi f)^2 x range noise.
name: LRI 2033 (model)
type: lri
separation_m: 200.0e3        # design point 200 km; `separation_m` in the noise settings overrides
wavelength_m: 1064.5e-9      # Nd:YAG, as GRACE-FO LRI
laser_frequency_noise:       # cavity-stabilised laser; x = L dnu / nu0
  level_hz_rthz: 0.1         # assumption: 2033 target (~3.5e-16 fractional); GRACE-FO requirement was 30 Hz/sqrt(Hz)
  corner_hz: 3.0e-3          # GRACE-FO noise shape function NSF(f) = sqrt(1 + (3 mHz/f)^4) (Sheard et al. 2012)
  corner_exponent: 4.0
  source: "frequency-noise coupling Sheard et al. 2012 J. Geod. 86:1083; NSF shape from the GRACE-FO LRI requirement; level assumed for 2033"
readout:
  level_m_rthz: 1.0e-11      # assumption: phasemeter/readout noise, picometre class
  corner_hz: 3.0e-3
  corner_exponent: 4.0
  source: "assumption: picometre-class phasemeter (LISA heritage), GRACE-FO NSF shape"
clock:
  level_rthz: 1.0e-13        # assumption: USO fractional frequency noise, flat
  range_rate_m_s: 1.0        # typical GRACE range rate amplitude
  source: "assumption: USO timing jitter y/(2 pi f) times the range rate"
tilt_to_length:
  jitter_rad_rthz: 1.0e-6    # assumption: pointing jitter with beam steering (on-axis LRI experiments reach < 10 urad/sqrt(Hz))
  coupling_m_rad: 1.0e-5     # assumption: 10 um/rad after calibration
  source: "assumption: TTL coupling after in-orbit calibration times pointing jitter"
