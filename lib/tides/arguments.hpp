// The astronomical arguments of the tides at one instant: Greenwich mean sidereal time theta_g
// and the five Delaunay arguments of the nutation theory F = (l, l', F, D, Omega), from which
// the argument of every tidal constituent follows (IERS Conventions 2010, sec. 6.2, after
// eq. 6.8):
//   theta_f = m (theta_g + pi) - sum_j N_j F_j,
// m the constituent's order (0 long-period, 1 diurnal, 2 semi-diurnal), N its Delaunay
// multipliers. Equivalently theta_f = sum_i n_i beta_i with the Doodson multipliers n and the
// Doodson variables beta = (tau, s, h, p, N', p_s) (IERS 2010 eq. 6.15's arguments):
//   s = F + Omega, h = s - D, p = s - l, N' = -Omega, p_s = s - D - l', tau = theta_g + pi - s.
// F from ERFA's eraFal03 ... eraFaom03 (IERS Conventions 2003/2010 eq. 5.43, TDB taken equal
// to TT), theta_g = ERA + the IAU 2006 polynomial of eraGmst06 (Capitaine et al. 2003).
#pragma once

#include <array>

#include "time/time.hpp"

namespace graceloop::tides {

struct TideArguments {
  double theta_g_rad = 0;                  ///< Greenwich mean sidereal time [rad]
  std::array<double, 5> delaunay_rad{};    ///< l, l', F, D, Omega [rad]

  /// m (theta_g + pi) - N . F [rad] (not reduced to a range).
  double constituent(int m, const std::array<int, 5>& n) const;
  /// The Doodson variables tau, s, h, p, N', p_s [rad].
  std::array<double, 6> doodson_variables() const;
};

/// The arguments at the TT instant tt with the Earth rotation angle era_rad [rad] (from UT1,
/// frames::EarthRotation::era_rad).
TideArguments tide_arguments(const time::TimeTT& tt, double era_rad);

}  // namespace graceloop::tides
