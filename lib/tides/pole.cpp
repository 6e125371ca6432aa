// The pole tides (see pole.hpp).
#include "tides/pole.hpp"

#include <cmath>

#include "gravity/basis.hpp"

namespace graceloop::tides {

Eigen::Vector2d mean_pole_arcsec(MeanPole model, double mjd_tt) {
  const double t = (mjd_tt - 51544.5) / 365.25;
  Eigen::Vector2d mas;
  if (model == MeanPole::secular) mas = {55.0 + 1.677 * t, 320.5 + 3.460 * t};
  else if (t < 10.0) mas = {55.974 + t * (1.8243 + t * (0.18413 + t * 0.007024)), 346.346 + t * (1.7896 + t * (-0.10729 + t * -0.000908))};
  else mas = {23.513 + 7.6141 * t, 358.891 - 0.6287 * t};
  return mas / 1000.0;
}

gravity::Coefficients pole_tide(const PoleTideSettings& s, double mjd_tt, double xp_rad, double yp_rad, double gm_m3_s2, double radius_m) {
  constexpr double arcsec = M_PI / (180.0 * 3600.0);
  const Eigen::Vector2d mean = mean_pole_arcsec(s.mean_pole, mjd_tt);
  const double m1 = xp_rad / arcsec - mean.x(), m2 = -(yp_rad / arcsec - mean.y());
  gravity::Coefficients d;
  d.gm_m3_s2 = gm_m3_s2, d.radius_m = radius_m, d.degree = 2;
  d.c.assign(gravity::tri_index(2, 2) + 1, 0.0), d.s.assign(d.c.size(), 0.0);
  const std::size_t k = gravity::tri_index(2, 1);
  if (s.solid) d.c[k] += -1.333e-9 * (m1 + 0.0115 * m2), d.s[k] += -1.333e-9 * (m2 - 0.0115 * m1);
  if (s.ocean) d.c[k] += -2.1778e-10 * (m1 - 0.01724 * m2), d.s[k] += -1.7232e-10 * (m2 - 0.03365 * m1);
  return d;
}

}  // namespace graceloop::tides
