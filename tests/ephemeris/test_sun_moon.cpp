// Sun and Moon from ERFA against Meeus, Astronomical Algorithms (2nd ed., 1998), worked examples.
#include <gtest/gtest.h>

#include <erfa.h>
#include <erfam.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "ephemeris/sun_moon.hpp"

using namespace graceloop;
using namespace graceloop::ephemeris;
using constants::au_m;
using constants::speed_of_light_m_s;

namespace {
constexpr double deg = M_PI / 180;
constexpr double arcsec = ERFA_DAS2R;

Eigen::Matrix3d matrix(const double m[3][3]) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
}  // namespace

TEST(Moon, MeeusExample47a) {
  // Meeus example 47.a: 1992 April 12, 0h TD (JDE 2448724.5): geocentric longitude 133.162655 deg,
  // latitude -3.229126 deg (mean ecliptic and equinox of date), distance 368409.7 km.
  // eraMoon98 implements Meeus's series, so we expect agreement well inside ERFA's stated
  // accuracy against ELP/MPP02 (2.9" in direction, 6.1 km): tolerance 1" and 1 km.
  time::TimeTT t(2448724.5, 0.0);
  PositionVelocity m = moon(t);
  double rm[3][3];
  eraEcm06(t.jd1(), t.jd2(), rm);  // GCRS -> ecliptic of date (IAU 2006)
  Eigen::Vector3d e = matrix(rm) * m.r_gcrf_m;
  double lon = std::atan2(e.y(), e.x()), lat = std::asin(e.z() / e.norm());
  EXPECT_NEAR(lon / deg, 133.162655, 1.0 / 3600);
  EXPECT_NEAR(lat / deg, -3.229126, 1.0 / 3600);
  EXPECT_NEAR(e.norm() / 1e3, 368409.7, 1.0);
  std::printf("Moon vs Meeus 47.a: dlon %.3f\", dlat %.3f\", ddist %.3f km\n", (lon / deg - 133.162655) * 3600,
              (lat / deg + 3.229126) * 3600, e.norm() / 1e3 - 368409.7);
  // Velocity: about 1 km/s, consistent with the position's change over a minute.
  Eigen::Vector3d dr = (moon(t.plus_seconds(30)).r_gcrf_m - moon(t.plus_seconds(-30)).r_gcrf_m) / 60;
  EXPECT_NEAR((dr - m.v_gcrf_m_s).norm(), 0.0, 1e-3 * m.v_gcrf_m_s.norm());
}

TEST(Sun, MeeusExample25b) {
  // Meeus example 25.b (VSOP87): 1992 October 13, 0h TD: apparent right ascension
  // 13h13m30.749s, declination -7 deg 47' 01.74". We form the apparent place from ERFA's
  // geometric Sun: annual aberration (eraAb) and precession-nutation to the true equator and
  // equinox of date (eraPnm06a). Tolerance 0.1": ERFA's Earth is good to ~6 mas; FK5/ICRS
  // frame and IAU 1980/2000 nutation differences are tens of mas.
  time::TimeTT t(2448908.5, 0.0);
  PositionVelocity s = sun(t);
  Eigen::Vector3d v = earth_barycentric_velocity_m_s(t) / speed_of_light_m_s;
  double pnat[3] = {s.r_gcrf_m.x() / s.r_gcrf_m.norm(), s.r_gcrf_m.y() / s.r_gcrf_m.norm(),
                    s.r_gcrf_m.z() / s.r_gcrf_m.norm()};
  double vv[3] = {v.x(), v.y(), v.z()}, ppr[3];
  eraAb(pnat, vv, s.r_gcrf_m.norm() / au_m, std::sqrt(1 - v.squaredNorm()), ppr);
  double rbpn[3][3];
  eraPnm06a(t.jd1(), t.jd2(), rbpn);
  Eigen::Vector3d p = matrix(rbpn) * Eigen::Vector3d(ppr[0], ppr[1], ppr[2]);
  double ra = std::atan2(p.y(), p.x()), dec = std::asin(p.z());
  if (ra < 0) ra += 2 * M_PI;
  double ra_expected = (13 + 13 / 60.0 + 30.749 / 3600) * 15 * deg;
  double dec_expected = -(7 + 47 / 60.0 + 1.74 / 3600) * deg;
  EXPECT_NEAR((ra - ra_expected) * std::cos(dec) / arcsec, 0.0, 0.1);
  EXPECT_NEAR((dec - dec_expected) / arcsec, 0.0, 0.1);
  std::printf("Sun vs Meeus 25.b: dRA cos(dec) %.4f\", ddec %.4f\"\n", (ra - ra_expected) * std::cos(dec) / arcsec,
              (dec - dec_expected) / arcsec);
  // Distance: Meeus 25.b gives R = 0.99760853 au.
  EXPECT_NEAR(s.r_gcrf_m.norm() / au_m, 0.99760853, 2e-7);
}

TEST(SunMoonTable, InterpolationErrorWithinStatedBound) {
  // Guards the table the orbit integrator uses: against direct ERFA evaluation at 200 instants
  // off the nodes over a month: Sun within 1 m, Moon within 1 mm (the table's doc comment).
  time::TimeTT a(2454473.5, 0.0), b(2454504.5, 0.0);
  SunMoonTable table(a, b);
  double sun_err = 0, moon_err = 0;
  for (int k = 0; k < 200; ++k) {
    time::TimeTT t = a.plus_seconds(k * 13337.7);
    sun_err = std::max(sun_err, (table.sun_gcrf_m(t) - sun(t).r_gcrf_m).norm());
    moon_err = std::max(moon_err, (table.moon_gcrf_m(t) - moon(t).r_gcrf_m).norm());
  }
  EXPECT_LT(sun_err, 1.0);
  EXPECT_LT(moon_err, 1e-3);
  RecordProperty("sun_error_m", std::to_string(sun_err));
  RecordProperty("moon_error_m", std::to_string(moon_err));
  std::printf("table error: Sun %.3g m, Moon %.3g m\n", sun_err, moon_err);
}
