// The pole tides as changes of the geopotential's degree-2 order-1 coefficients, IERS
// Conventions 2010: the solid Earth pole tide (sec. 6.4, eq. 6.22) and the ocean pole tide's
// degree-2 part (sec. 6.5, eq. 6.24: about 90 % of its effect on an orbit; its higher degrees
// need the Desai (2002) coefficient file, which the data directory does not hold):
//   m1 = x_p - xbar_p,  m2 = -(y_p - ybar_p)   [arcsec],
//   solid:  dCbar_21 = -1.333e-9 (m1 + 0.0115 m2),    dSbar_21 = -1.333e-9 (m2 - 0.0115 m1),
//   ocean:  dCbar_21 = -2.1778e-10 (m1 - 0.01724 m2), dSbar_21 = -1.7232e-10 (m2 - 0.03365 m1),
// with the polar motion x_p, y_p of the instant and the mean pole xbar_p, ybar_p of one of two
// conventions (the secular pole by default, as IERS 2010's 2018 update and current GRACE
// processing use it), t in Julian years since J2000 (MJD 51544.5 TT):
//   iers2010 (IERS 2010 sec. 7.1.4, eq. 7.25, Table 7.7): cubic in t until 2010.0,
//     xbar = 55.974 + 1.8243 t + 0.18413 t^2 + 0.007024 t^3, ybar = 346.346 + 1.7896 t - 0.10729 t^2 - 0.000908 t^3 [mas],
//   then linear, xbar = 23.513 + 7.6141 t, ybar = 358.891 - 0.6287 t [mas];
//   secular (the 2018 update of sec. 7.1.4, the secular pole): xbar = 55.0 + 1.677 t,
//     ybar = 320.5 + 3.460 t [mas].
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "gravity/icgem.hpp"

namespace graceloop::tides {

enum class MeanPole { iers2010, secular };

/// The mean pole (xbar_p, ybar_p) [arcsec] at mjd_tt [d].
Eigen::Vector2d mean_pole_arcsec(MeanPole model, double mjd_tt);

struct PoleTideSettings {
  bool solid = true;                   ///< the solid Earth pole tide (eq. 6.22)
  bool ocean = true;                   ///< the ocean pole tide's degree-2 part (eq. 6.24)
  MeanPole mean_pole = MeanPole::secular;  ///< the conventions as updated in 2018 (GRACE-FO and ITSG processing)
};

/// dCbar, dSbar of degrees 0..2 (nonzero at (2,1) only) for the polar motion xp_rad, yp_rad
/// [rad] at mjd_tt [d], with GM and R as given (the field's).
gravity::Coefficients pole_tide(const PoleTideSettings& settings, double mjd_tt, double xp_rad, double yp_rad, double gm_m3_s2,
                                double radius_m);

}  // namespace graceloop::tides
