// The solid Earth tide as time-variable changes of the geopotential's coefficients, IERS
// Conventions 2010 (IERS Technical Note 36), sec. 6.2:
//
// Step 1 (eq. 6.6, 6.7), with the nominal anelastic Love numbers of Table 6.3, for the Sun and
// the Moon (j) at Earth-fixed positions r_j:
//   dCbar_nm - i dSbar_nm = k_nm/(2n+1) sum_j GM_j/GM (R/r_j)^(n+1) Pbar_nm(sin phi_j) e^(-i m lambda_j),  n = 2, 3,
//   dCbar_4m - i dSbar_4m = k(+)_2m/5   sum_j GM_j/GM (R/r_j)^3     Pbar_2m(sin phi_j) e^(-i m lambda_j),  m = 0, 1, 2,
// written with the solid harmonics Ebar_nm(r_j) = (R/r_j)^(n+1) Pbar_nm e^(i m lambda_j)
// (gravity::solid_harmonics) as k conj(Ebar_nm(r_j)).
// Step 2 (eq. 6.8a-c), the frequency dependence of k_2m, as sums over the constituents of
// Tables 6.5a-c (amplitudes ip = A_m dk_R H_f, op = A_m dk_I H_f, units 1e-12) with
// theta_f = m (theta_g + pi) - N . F (tides/arguments.hpp):
//   dCbar_20 += sum ip cos theta_f - op sin theta_f,
//   dCbar_21 += sum ip sin theta_f + op cos theta_f,   dSbar_21 += sum ip cos theta_f - op sin theta_f,
//   dCbar_22 += sum ip cos theta_f,                    dSbar_22 -= sum ip sin theta_f.
// The permanent tide (sec. 6.2.2): Step 1 contains the time average of the tide, which a
// tide-free field lacks and a zero-tide field already holds; for a zero-tide field the
// permanent part dCbar_20^perm = A0 H0 k20 (eq. 6.14 with A0 = 1/(R sqrt(4 pi)) = 4.4228e-8 /m,
// H0 = -0.31460 m, k20 = 0.30190: -4.2007e-9) is removed.
// Accuracy: that of the conventions' model (Step 2 keeps the terms of Tables 6.5 down to
// 0.1e-12); the Sun and Moon positions are the caller's (ephemeris::SunMoonTable: km-level,
// a relative 1e-7 of the tide).
#pragma once

#include <Eigen/Core>

#include <array>
#include <complex>
#include <span>

#include "gravity/icgem.hpp"
#include "tides/arguments.hpp"

namespace graceloop::tides {

/// The nominal Love numbers of Step 1 (IERS 2010 Table 6.3, anelastic Earth). Tables 6.5a-c
/// are corrections relative to these values.
struct LoveNumbers {
  std::array<std::complex<double>, 3> k2{{{0.30190, 0.0}, {0.29830, -0.00144}, {0.30102, -0.00130}}};  ///< k_20, k_21, k_22
  std::array<double, 4> k3{0.093, 0.093, 0.093, 0.094};    ///< k_30 .. k_33
  std::array<double, 3> k2_plus{-0.00089, -0.00080, -0.00057};  ///< k(+)_20 .. k(+)_22
};

/// One constituent of Step 2 (a row of IERS 2010 Table 6.5a, b or c).
struct Step2Constituent {
  const char* doodson;              ///< Doodson number, e.g. "165.555" (K1)
  int m;                            ///< order: 0 (Table 6.5b), 1 (6.5a), 2 (6.5c)
  double speed_deg_h;               ///< frequency, as tabulated [deg/h]
  std::array<int, 5> delaunay;      ///< N: multipliers of l, l', F, D, Omega
  double dk_r, dk_i;                ///< the Love number's correction, real and imaginary [1]
  double ip, op;                    ///< in-phase and out-of-phase amplitudes [1]
};

/// The rows of Tables 6.5a (48), 6.5b (21) and 6.5c (2), in that order.
std::span<const Step2Constituent> step2_constituents();

/// A body that raises the tide: its GM [m^3/s^2] and Earth-fixed position [m].
struct TideRaisingBody {
  double gm_m3_s2;
  Eigen::Vector3d r_itrf_m;
};

struct SolidEarthTideSettings {
  bool frequency_dependence = true;  ///< Step 2
  bool degree_4 = true;              ///< the k(+) terms of eq. 6.7
  bool remove_permanent = false;     ///< remove dCbar_20^perm (a zero-tide field)
  LoveNumbers love;                  ///< Step 1's Love numbers (tests change them)
};

class SolidEarthTide {
 public:
  /// gm_m3_s2, radius_m: the field's GM and reference radius, to which the changes refer.
  SolidEarthTide(SolidEarthTideSettings settings, double gm_m3_s2, double radius_m);
  /// dCbar, dSbar of degrees 0..4 (nonzero from degree 2; degree 3 without degree_4), GM and
  /// R the field's.
  gravity::Coefficients at(std::span<const TideRaisingBody> bodies, const TideArguments& arguments) const;
  /// dCbar_20^perm = A0 H0 k20 (eq. 6.14), A0 = 1/(R sqrt(4 pi)) with the field's R [1].
  double permanent_c20() const;
  const SolidEarthTideSettings& settings() const { return s_; }

 private:
  SolidEarthTideSettings s_;
  double gm_m3_s2_, radius_m_;
};

}  // namespace graceloop::tides
