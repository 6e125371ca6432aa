// The physical and geodetic constants of graceloop, each declared once with its unit and source,
// and the paper's standard satellite, the default of every stage that is given no shape.
// Values that look alike but are different constants (the gravity models' GM and the IERS GM,
// the gravity models' reference radius and the GRS80 semi-major axis) have their own names;
// docs/constants.md lists them all with where they are used.
//
// A full spherical-harmonic field never takes GM or R from here: it uses the
// earth_gravity_constant and radius of its ICGEM .gfc header (EIGEN-6S: 3.986004415e14 m^3/s^2,
// 6378136.46 m).
#pragma once

namespace graceloop::constants {

// --- SI and CODATA ---------------------------------------------------------------------------

/// Speed of light in vacuum c [m/s] (exact, SI defining constant).
inline constexpr double speed_of_light_m_s = 299792458.0;
/// Boltzmann constant k_B [J/K] (exact, SI defining constant since 2019).
inline constexpr double boltzmann_j_k = 1.380649e-23;
/// Vacuum electric permittivity eps0 [F/m] (CODATA 2018).
inline constexpr double epsilon0_f_m = 8.8541878128e-12;
/// Atomic mass constant m_u [kg] (CODATA 2018).
inline constexpr double atomic_mass_kg = 1.66053906660e-27;
/// Standard acceleration of gravity g0 [m/s^2] (exact, 3rd CGPM 1901): the specific impulse's
/// unit, mass flow = thrust / (Isp g0).
inline constexpr double standard_gravity_m_s2 = 9.80665;

// --- Astronomical ----------------------------------------------------------------------------

/// Astronomical unit [m] (exact, IAU 2012 Resolution B2).
inline constexpr double au_m = 149597870700.0;
/// Heliocentric gravitational constant GM_sun [m^3/s^2] (DE430, Folkner et al. 2014, Table 8; TDB-compatible).
inline constexpr double gm_sun_m3_s2 = 1.32712440041939400e20;
/// Lunar gravitational constant GM_moon [m^3/s^2] (DE430, Folkner et al. 2014, Table 8).
inline constexpr double gm_moon_m3_s2 = 4.902800066e12;
/// Nominal solar radius [m] (IAU 2015 Resolution B3).
inline constexpr double sun_radius_m = 695700000.0;

// --- Earth -----------------------------------------------------------------------------------

/// Geocentric gravitational constant of the gravity models GM [m^3/s^2]: the
/// earth_gravity_constant of the EGM2008 (Pavlis et al. 2012) and EIGEN-6S ICGEM headers; it is
/// also the TT-compatible value of IERS Conventions 2010, Table 1.1. Used by the point_mass and
/// low_degree models and wherever a two-body GM is needed next to them.
inline constexpr double gm_earth_egm2008_m3_s2 = 3.986004415e14;
/// Geocentric gravitational constant GM [m^3/s^2], TCG-compatible value of IERS Conventions
/// 2010, Table 1.1 (identical to the WGS84 GM, NIMA TR8350.2). Used by the instrument noise
/// models' orbit conditions (sensors::orbit_conditions), whose budgets were derived with it.
inline constexpr double gm_earth_iers2010_tcg_m3_s2 = 3.986004418e14;
/// Reference radius R of EGM2008 [m] (its ICGEM header): the low_degree model's default.
inline constexpr double radius_earth_egm2008_m = 6378136.3;
/// Unnormalised J2 = -C20 = -sqrt(5) * C20bar of EGM2008 (tide-free), with the fully normalised
/// C20bar = -0.484165143790815e-3 of its ICGEM file (Pavlis et al. 2012) [1].
/// Not IERS Conventions 2010 Table 1.1's J2 = 1.0826359e-3 (zero-tide, another realisation),
/// nor EGM96's 1.08262668e-3 (C20bar = -0.484165371736e-3).
inline constexpr double j2_earth_egm2008 = 1.0826261738522227e-3;
/// Semi-major axis a of the GRS80 ellipsoid [m] (Moritz 1980; the same in WGS84): the
/// equatorial radius of the eclipse models, the instrument orbit conditions and the
/// initial-state plausibility check.
inline constexpr double earth_equatorial_radius_grs80_m = 6378137.0;
/// Nominal mean angular velocity of the Earth [rad/s] as the rate of the Earth Rotation Angle:
/// 2 pi * 1.00273781191135448 / 86400 to 16 digits (IERS Conventions 2010, eq. 5.15).
inline constexpr double earth_rotation_rate_rad_s = 7.292115146706979e-5;

// --- The paper's standard satellite ----------------------------------------------------------

/// Leipner et al.'s standard (GRACE-FO-like) shape: the design table of the paper, as
/// configs/shapes/standard.yaml states it (tools/make_shapes.py writes that file). The
/// defaults of a satellite given no shape or table (dynamics/scenario.hpp) and of the noise
/// stage's orbit conditions (sensors/orbit_conditions.hpp).
namespace standard_shape {
/// Mass [kg].
inline constexpr double mass_kg = 601.214;
/// Drag coefficient c_D [1] (the paper: 2.25 for the standard shape, 3.0 with panels).
inline constexpr double c_d = 2.25;
/// Inertia tensor about the centre of mass, SRF axes, row-major [kg m^2].
inline constexpr double inertia_kg_m2[9] = {110.49, -1.02, 0.35, -1.02, 580.67, 0.04, 0.35, 0.04, 649.69};
}  // namespace standard_shape

}  // namespace graceloop::constants
