# SGRS optical accelerometer (simplified gravitational reference sensor) of Leipner et al.,
# sec. 2.3: parameters after Davila Alvarez et al. 2022 and Kupriyanov et al. 2023a, thermal
# noise like MicroSTAR, reference voltage 10 V at 0.6 ppm/sqrt(Hz) (Mance 2012, Halloin 2013).
# Every component: kind, name, source, parameters with units in their names; `assumption: true`
# where no source gives the value (see docs/sensors.md). Total = root sum of squares.
name: SGRS optical accelerometer (Leipner et al.)
type: accelerometer
test_mass:
  side_m: 0.040              # Leipner et al.: 40 mm Au-Pt cube
  density_kg_m3: 19810       # LISA Pathfinder Au-Pt: 1.928 kg / (46 mm)^3 -> m = 1.268 kg here
  gap_m: 0.001               # Leipner et al.: 1 mm
  electrode_area_m2: 8.0e-4  # assumption: two 20 mm x 20 mm actuation electrodes per axis
  reference_voltage_v: 10.0  # Leipner et al.
orbit:                       # default orbit conditions; `--orbit orbit.h5` replaces them
  density_kg_m3: 1.0e-12     # assumption until Harris-Priester (lib/atmosphere) or the orbit file
  height_m: 470.0e3          # GRACE in January 2008
  area_m2: 1.16              # Leipner et al.: monthly mean, standard GRACE-FO shape
  mass_kg: 601.214           # Leipner et al.: standard shape
  c_d: 2.25                  # Leipner et al.: standard shape
components:
  - kind: power_law
    name: thermal
    source: "Leipner et al. sec. 2.3: MicroSTAR-like thermal noise, ~1e-10 m/s^2/sqrt(Hz) at 0.1 mHz (Christophe et al. 2018; Dalin et al. 2020); 1/f^2 slope is our assumption"
    assumption: true
    level_m_s2_rthz: 1.0e-10
    f_ref_hz: 1.0e-4
    exponent: 2.0
  - kind: readout
    name: optical_readout
    source: "picometre interferometric TM readout (Davila Alvarez et al. 2022; level and 1/f corner assumed); dynamics as LISA Pathfinder, Armano et al. 2016"
    assumption: true
    displacement_m_rthz: 1.0e-12
    corner_hz: 1.0e-3
    corner_exponent: 2.0
    parasitic_stiffness_s2: 6.0e-5   # assumption: LPF-like 1e-6 s^-2 scaled by (4 mm / 1 mm)^3
    electrostatic_stiffness: true
  - kind: actuation
    name: actuation
    source: "Leipner et al. eqs. for a_non-grav and V: 2 a dV/V, dV/V = 0.6 ppm/sqrt(Hz) (Mance 2012; Halloin et al. 2013)"
    relative_voltage_noise_rthz: 0.6e-6
  - kind: brownian
    name: gas_damping
    source: "Cavalleri et al. 2009 PRL 103:140601 (cube in a gas); narrow-gap enhancement (Dolesi et al. 2011 PRD 84:063007) assumed x10 for 1 mm"
    assumption: true
    pressure_pa: 1.0e-6
    temperature_k: 293.0
    proximity_factor: 10.0
  - kind: power_law
    name: magnetic
    source: "assumption: order of the LISA Pathfinder magnetic budget (Armano et al. 2016), flat"
    assumption: true
    level_m_s2_rthz: 2.0e-15
  - kind: power_law
    name: charge
    source: "assumption: residual charge with continuous UV charge management (Kupriyanov et al. 2023a), flat"
    assumption: true
    level_m_s2_rthz: 1.0e-15
  - kind: power_law
    name: cross_coupling
    source: "assumption: attitude jitter times cross-axis/stiffness coupling, flat"
    assumption: true
    level_m_s2_rthz: 1.0e-14
