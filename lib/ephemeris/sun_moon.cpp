#include "ephemeris/sun_moon.hpp"

#include <erfa.h>

#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/lagrange.hpp"

namespace graceloop::ephemeris {

namespace {
using constants::au_m;
constexpr double au_per_day_to_m_s = au_m / 86400.0;
}

PositionVelocity sun(const time::TimeTT& t) {
  double pvh[2][3], pvb[2][3];
  eraEpv00(t.jd1(), t.jd2(), pvh, pvb);  // status 1 only warns of dates outside 1900-2100
  PositionVelocity out;
  out.r_gcrf_m = -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]) * au_m;
  out.v_gcrf_m_s = -Eigen::Vector3d(pvh[1][0], pvh[1][1], pvh[1][2]) * au_per_day_to_m_s;
  return out;
}

PositionVelocity moon(const time::TimeTT& t) {
  double pv[2][3];
  eraMoon98(t.jd1(), t.jd2(), pv);
  PositionVelocity out;
  out.r_gcrf_m = Eigen::Vector3d(pv[0][0], pv[0][1], pv[0][2]) * au_m;
  out.v_gcrf_m_s = Eigen::Vector3d(pv[1][0], pv[1][1], pv[1][2]) * au_per_day_to_m_s;
  return out;
}

Eigen::Vector3d earth_barycentric_velocity_m_s(const time::TimeTT& t) {
  double pvh[2][3], pvb[2][3];
  eraEpv00(t.jd1(), t.jd2(), pvh, pvb);
  return Eigen::Vector3d(pvb[1][0], pvb[1][1], pvb[1][2]) * au_per_day_to_m_s;
}

}  // namespace graceloop::ephemeris

namespace graceloop::ephemeris {

namespace {
constexpr int order = 10;  // Lagrange points
}

SunMoonTable::SunMoonTable(const time::TimeTT& start, const time::TimeTT& end, double step_s)
    : start_(start.plus_seconds(-order * step_s)), step_s_(step_s) {
  auto n = static_cast<std::size_t>(end.seconds_since(start_) / step_s) + 2 * order;
  sun_.reserve(n);
  moon_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    time::TimeTT t = start_.plus_seconds(static_cast<double>(k) * step_s);
    sun_.push_back(sun(t).r_gcrf_m);
    moon_.push_back(moon(t).r_gcrf_m);
  }
}

Eigen::Vector3d SunMoonTable::interpolate(const std::vector<Eigen::Vector3d>& nodes, const time::TimeTT& t) const {
  double u = t.seconds_since(start_) / step_s_;
  long i0 = static_cast<long>(std::floor(u)) - order / 2 + 1;
  GRACELOOP_REQUIRE(i0 >= 0 && static_cast<std::size_t>(i0 + order) <= nodes.size(),
                    "TT instant " + std::to_string(t.mjd()) + " (MJD) outside the Sun/Moon table");
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  const auto w = lagrange_weights<order>(u - static_cast<double>(i0));
  for (int a = 0; a < order; ++a) r += w[static_cast<std::size_t>(a)] * nodes[static_cast<std::size_t>(i0 + a)];
  return r;
}

Eigen::Vector3d SunMoonTable::sun_gcrf_m(const time::TimeTT& t) const { return interpolate(sun_, t); }
Eigen::Vector3d SunMoonTable::moon_gcrf_m(const time::TimeTT& t) const { return interpolate(moon_, t); }

}  // namespace graceloop::ephemeris
