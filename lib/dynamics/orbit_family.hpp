// A pair's initial states from mean orbital elements (scenario section `orbit`): a mean height
// and inclination, the node and the leading satellite's argument of latitude, and the
// along-track separation of the trailing one, so that altitude and inclination sweeps are a
// list of scenarios instead of hand-made state vectors.
//
// "Mean" is defined numerically, without a perturbation theory's conventions: the time
// average of the osculating elements over one draconic revolution (ascending node to
// ascending node) in the field of GM and J2 about the z axis of the true equator of date,
// integrated with RK4 at 5 s. The mean semi-major axis is the height plus the equatorial
// radius (GRS80, 6378137 m); the mean eccentricity vector is zero (the orbit is as circular
// as J2 allows: its osculating eccentricity then oscillates with 1e-3 at 490 km); the node and
// argument of latitude are the osculating ones at the epoch (phases; their short-period terms
// are ~0.01 deg). The osculating state is found by fixed-point iteration on the osculating
// a, i, e cos(omega), e sin(omega) until the mean ones are the requested ones to 1 mm and
// 1e-10 rad (3-5 iterations). Checked against Kozai 1959 (AJ 64, 367), the first-order
// short-period term of a circular orbit, a - a_mean = 3/2 J2 R^2/a sin^2(i) cos(2u), in
// tests/dynamics/test_orbit_family.cpp.
//
// The elements refer to the Celestial Intermediate Reference System of the epoch (the true
// equator of date, node measured from the CIO; ERFA eraC2i06a, IAU 2006/2000A, without the
// EOP's small dX, dY), in which J2 acts about z; the states are rotated to GCRF. Degrees above
// 2 (J3's frozen eccentricity, resonances) are left out of the averaging: they change the
// mean height by metres, not the family.
#pragma once

#include <Eigen/Core>

#include <array>

#include "core/constants.hpp"
#include "time/time.hpp"

namespace graceloop::dynamics {

/// The section `orbit`.
struct MeanOrbit {
  double height_m = 490e3;          ///< mean semi-major axis minus the equatorial radius (GRS80) [m]
  double inclination_deg = 89.0;    ///< mean inclination to the true equator of date [deg]
  double raan_deg = 0;              ///< right ascension of the ascending node from the CIO, at the epoch [deg]
  double arg_latitude_deg = 0;      ///< argument of latitude of the leading satellite A at the epoch [deg]
  double separation_m = 220e3;      ///< along-track arc from A back to the trailing B, at the mean radius [m]
};

/// Position and velocity [m], [m/s].
struct OrbitState {
  Eigen::Vector3d r_m, v_m_s;
};

/// Mean elements of a state (the time average over one draconic revolution, above).
struct MeanElements {
  double a_m = 0;            ///< semi-major axis [m]
  double inclination_rad = 0;
  double ex = 0, ey = 0;     ///< eccentricity vector in the node frame: e cos(omega), e sin(omega) [1]
  double period_s = 0;       ///< the draconic period [s]
};

/// The field the mean elements are defined in.
struct ZonalField {
  double gm_m3_s2 = constants::gm_earth_egm2008_m3_s2;
  double radius_m = constants::radius_earth_egm2008_m;
  double j2 = constants::j2_earth_egm2008;
};

/// The mean elements of a state given in the frame whose z axis J2 acts about.
MeanElements mean_elements(const OrbitState& s, const ZonalField& field = {});

/// The osculating state with the mean elements asked for, in that frame; u_rad the argument
/// of latitude at the epoch.
OrbitState state_for_mean(double a_m, double inclination_rad, double raan_rad, double u_rad, const ZonalField& field = {});

/// The pair's initial states in GCRF at the epoch (A leading, B trailing by separation_m).
std::array<OrbitState, 2> pair_states_gcrf(const MeanOrbit& orbit, const time::TimeTT& epoch, const ZonalField& field = {});

/// The GCRF -> CIRS rotation at the epoch (ERFA eraC2i06a).
Eigen::Matrix3d gcrf_to_cirs(const time::TimeTT& epoch);

}  // namespace graceloop::dynamics
