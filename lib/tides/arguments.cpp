// The astronomical arguments of the tides (see arguments.hpp).
#include "tides/arguments.hpp"

#include <erfa.h>
#include <erfam.h>

#include <cmath>

namespace graceloop::tides {

double TideArguments::constituent(int m, const std::array<int, 5>& n) const {
  double a = m * (theta_g_rad + M_PI);
  for (int j = 0; j < 5; ++j) a -= n[static_cast<std::size_t>(j)] * delaunay_rad[static_cast<std::size_t>(j)];
  return a;
}

std::array<double, 6> TideArguments::doodson_variables() const {
  const auto& [l, lp, f, d, om] = delaunay_rad;
  const double s = f + om;
  return {theta_g_rad + M_PI - s, s, s - d, s - l, -om, s - d - lp};
}

TideArguments tide_arguments(const time::TimeTT& tt, double era_rad) {
  const double t = ((tt.jd1() - ERFA_DJ00) + tt.jd2()) / ERFA_DJC;  // Julian centuries TT since J2000
  TideArguments a;
  // eraGmst06 is ERA(UT1) plus a polynomial in TT: evaluated with UT1 = TT and the ERA
  // removed again, it gives the polynomial alone, added to the caller's ERA.
  const double poly = eraGmst06(tt.jd1(), tt.jd2(), tt.jd1(), tt.jd2()) - eraEra00(tt.jd1(), tt.jd2());
  a.theta_g_rad = era_rad + poly;
  a.delaunay_rad = {eraFal03(t), eraFalp03(t), eraFaf03(t), eraFad03(t), eraFaom03(t)};
  return a;
}

}  // namespace graceloop::tides
