// Geocentric positions of the Sun and the Moon in GCRF, from ERFA (their GM values and the
// astronomical unit are in core/constants.hpp).
//
// Sun: minus the heliocentric Earth of eraEpv00 (VSOP2000-based; ERFA states a maximum error of
// the Earth's heliocentric position against DE405 of 4.6 km over 1900-2100, i.e. ~6 mas in the
// Sun's direction), geometric (no light time: the Sun's heliocentric motion over 8 min is
// ~6 km). Moon: eraMoon98 (Meeus 1998; ERFA states 2.9 arcsec RMS in direction and 6.1 km
// RMS in position against ELP/MPP02 over 1950-2100). TDB is taken equal to TT (< 2 ms).
// Leipner et al. use DE430 for both; the differences are far below what the force model resolves.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "time/time.hpp"

namespace graceloop::ephemeris {

struct PositionVelocity {
  Eigen::Vector3d r_gcrf_m;    ///< geocentric position, GCRF (m)
  Eigen::Vector3d v_gcrf_m_s;  ///< geocentric velocity, GCRF (m/s)
};

PositionVelocity sun(const time::TimeTT& t);
PositionVelocity moon(const time::TimeTT& t);
/// Barycentric velocity of the Earth (BCRS, m/s): for aberration in tests and reports.
Eigen::Vector3d earth_barycentric_velocity_m_s(const time::TimeTT& t);

}  // namespace graceloop::ephemeris

namespace graceloop::ephemeris {

/// Sun and Moon positions tabulated over a span at `step_s` nodes and interpolated with
/// 10-point Lagrange polynomials, for the orbit integrator: ~0.1 us per body instead of
/// 36 us (Sun) and 3 us (Moon); interpolation error below 1 m for the Sun and 1 mm for the
/// Moon at the default 1-hour step (tested). An instant outside the table is a
/// PreconditionError (the integrator must not run past the span it tabulated).
class SunMoonTable {
 public:
  SunMoonTable(const time::TimeTT& start, const time::TimeTT& end, double step_s = 3600.0);
  Eigen::Vector3d sun_gcrf_m(const time::TimeTT& t) const;
  Eigen::Vector3d moon_gcrf_m(const time::TimeTT& t) const;

 private:
  Eigen::Vector3d interpolate(const std::vector<Eigen::Vector3d>& nodes, const time::TimeTT& t) const;
  time::TimeTT start_;
  double step_s_;
  std::vector<Eigen::Vector3d> sun_, moon_;
};

}  // namespace graceloop::ephemeris
