// The solid Earth tide (lib/tides, IERS Conventions 2010 sec. 6.2) against references that do
// not share its formulas: the closed form of the tidal potential by the addition theorem of
// spherical harmonics, the conventions' permanent tide (eq. 6.14) as the long-term mean of
// Step 1 over a lunar nodal cycle, and the tabulated frequencies of every Step 2 constituent
// as the rate of its argument.
#include <gtest/gtest.h>

#include <erfa.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/constants.hpp"
#include "ephemeris/sun_moon.hpp"
#include "frames/earth_rotation.hpp"
#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "tides/solid_earth.hpp"

namespace graceloop::tides {
namespace {

constexpr double kGM = constants::gm_earth_egm2008_m3_s2;
constexpr double kR = constants::radius_earth_egm2008_m;

/// Legendre polynomials P_2, P_3 (unnormalised).
double legendre(int n, double x) { return n == 2 ? (3 * x * x - 1) / 2 : (5 * x * x * x - 3 * x) / 2; }

/// Sun and Moon at fixed, arbitrary Earth-fixed places (distances as in nature).
std::array<TideRaisingBody, 2> bodies() {
  return {TideRaisingBody{constants::gm_sun_m3_s2, 1.496e11 * Eigen::Vector3d(0.6, -0.7, 0.38).normalized()},
          TideRaisingBody{constants::gm_moon_m3_s2, 3.84e8 * Eigen::Vector3d(-0.2, 0.9, -0.41).normalized()}};
}

/// Step 1 with one real Love number per degree, without Step 2 and degree 4.
SolidEarthTide uniform_tide(double k2, double k3) {
  SolidEarthTideSettings s;
  s.frequency_dependence = false, s.degree_4 = false;
  s.love.k2 = {k2, k2, k2}, s.love.k3 = {k3, k3, k3, k3};
  return SolidEarthTide(s, kGM, kR);
}

/// The closed form: dU(r) = sum_j sum_n k_n GM_j/r_j (R/r_j)^n (R/r)^(n+1) P_n(cos psi_j)
/// (e.g. Lambeck 1988, Geophysical Geodesy, eq. 6.1.3 with the Love number k_n), which follows
/// from eq. 6.6 by the addition theorem sum_m Pbar_nm Pbar_nm cos(m dlambda) = (2n+1) P_n.
double closed_form(const Eigen::Vector3d& r, double k2, double k3) {
  double u = 0;
  for (const TideRaisingBody& b : bodies()) {
    const double rj = b.r_itrf_m.norm(), c = b.r_itrf_m.dot(r) / (rj * r.norm());
    for (int n : {2, 3})
      u += (n == 2 ? k2 : k3) * b.gm_m3_s2 / rj * std::pow(kR / rj, n) * std::pow(kR / r.norm(), n + 1) * legendre(n, c);
  }
  return u;
}

// Guards Step 1's normalisation, the sign of its e^(-i m lambda) and of dS, and the body sums:
// the field of its coefficients (gravity::SphericalHarmonicField) at satellite heights and at
// the surface equals the closed-form tidal potential to 1e-12 relative, and its acceleration
// the closed form's central differences to 1e-8.
TEST(SolidEarthTide, Step1IsTheTidalPotentialOfTheAdditionTheorem) {
  const double k2 = 0.3, k3 = 0.093;
  const auto b = bodies();
  const gravity::Coefficients d = uniform_tide(k2, k3).at(b, TideArguments{});
  EXPECT_EQ(d.degree, 3);
  const gravity::SphericalHarmonicField f(d);
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0.2, 0.3), Eigen::Vector3d(-0.3, 0.1, 0.95), Eigen::Vector3d(0.2, -0.8, -0.1),
                                    Eigen::Vector3d(0, 0, 1)}) {
    for (double height : {0.0, 490e3}) {
      const Eigen::Vector3d r = (kR + height) * dir.normalized();
      const auto got = f.potential_acceleration(r);
      const double want = closed_form(r, k2, k3);
      EXPECT_NEAR(got.potential_m2_s2, want, 1e-12 * std::abs(want)) << r.transpose();
      Eigen::Vector3d grad;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d h = 10.0 * Eigen::Vector3d::Unit(i);
        grad[i] = (closed_form(r + h, k2, k3) - closed_form(r - h, k2, k3)) / 20.0;
      }
      EXPECT_LT((got.acceleration_itrf_m_s2 - grad).norm(), 1e-8 * grad.norm()) << r.transpose();
    }
  }
  // the size: the Moon's degree-2 tide at a 490 km orbit is a few 1e-7 m/s^2
  EXPECT_GT(f.potential_acceleration(Eigen::Vector3d(kR + 490e3, 0, 0)).acceleration_itrf_m_s2.norm(), 1e-8);
}

// Guards eq. 6.7's order bookkeeping: the degree-4 changes are the degree-2 ones scaled by
// k(+)_2m / k_2m, order by order, in C and S (real Love numbers).
TEST(SolidEarthTide, DegreeFourFollowsDegreeTwoThroughKPlus) {
  SolidEarthTideSettings s;
  s.frequency_dependence = false;
  s.love.k2 = {0.30, 0.29, 0.31};
  const SolidEarthTide tide(s, kGM, kR);
  const gravity::Coefficients d = tide.at(bodies(), TideArguments{});
  ASSERT_EQ(d.degree, 4);
  using gravity::tri_index;
  for (int m = 0; m <= 2; ++m) {
    const double ratio = s.love.k2_plus[static_cast<std::size_t>(m)] / s.love.k2[static_cast<std::size_t>(m)].real();
    EXPECT_NEAR(d.c[tri_index(4, m)], ratio * d.c[tri_index(2, m)], 1e-15 * std::abs(d.c[tri_index(2, m)])) << m;
    EXPECT_NEAR(d.s[tri_index(4, m)], ratio * d.s[tri_index(2, m)], 1e-15 * std::abs(d.c[tri_index(2, m)])) << m;
  }
  EXPECT_EQ(d.c[tri_index(4, 3)], 0.0);
  EXPECT_EQ(d.c[tri_index(4, 4)], 0.0);
}

// Guards the permanent tide and the long-term behaviour of Step 1 with the real Sun and Moon
// (ERFA's ephemerides, rotated into the CIP frame of date): the mean of Step 1's dCbar_20 over
// one nodal cycle of the Moon (18.61 yr, 6-hourly) is the permanent part of eq. 6.14,
// A0 H0 k20 = 4.4228e-8 x (-0.31460 m) x 0.30190 = -4.2007e-9, whose H0 comes from the
// Cartwright-Tayler-Edden tide-generating potential; and with the permanent part removed
// (a zero-tide field) the mean is zero to the same tolerance. Step 2 is periodic and adds no
// mean. The tolerance, 0.2 %, is what the 0.9-day sampling, the partial final year of the
// Sun's semi-annual term and the 1e-4 ephemeris error leave.
TEST(SolidEarthTide, MeanOverANodalCycleIsThePermanentTide) {
  SolidEarthTideSettings keep;
  keep.frequency_dependence = false;
  const SolidEarthTide tide(keep, kGM, kR);
  EXPECT_NEAR(tide.permanent_c20(), 4.4228e-8 * -0.31460 * 0.30190, 1e-4 * 4.2e-9);
  const double start_mjd = 51544.5, days = 18.6134 * 365.25, step = 0.9;
  double sum = 0;
  long count = 0;
  for (double t = 0; t < days; t += step, ++count) {
    const auto tt = time::TimeTT::from_mjd(start_mjd, t);
    const auto e = frames::earth_rotation(tt, time::TimeUT1::from_mjd(start_mjd, t), frames::EopValues{});
    const std::array<TideRaisingBody, 2> b{TideRaisingBody{constants::gm_sun_m3_s2, e.R_itrf_gcrf * ephemeris::sun(tt).r_gcrf_m},
                                           TideRaisingBody{constants::gm_moon_m3_s2, e.R_itrf_gcrf * ephemeris::moon(tt).r_gcrf_m}};
    sum += tide.at(b, TideArguments{}).c[gravity::tri_index(2, 0)];
  }
  const double mean = sum / static_cast<double>(count);
  std::printf("mean Step 1 dC20 over the nodal cycle %.6e, permanent part %.6e: relative difference %.2e\n", mean,
              tide.permanent_c20(), mean / tide.permanent_c20() - 1);
  EXPECT_NEAR(mean, tide.permanent_c20(), 2e-3 * std::abs(tide.permanent_c20())) << "mean " << mean;
  SolidEarthTideSettings remove = keep;
  remove.remove_permanent = true;
  const double removed = SolidEarthTide(remove, kGM, kR).at(std::array<TideRaisingBody, 0>{}, TideArguments{}).c[gravity::tri_index(2, 0)];
  EXPECT_EQ(removed, -tide.permanent_c20());
  EXPECT_LT(std::abs(mean + removed), 2e-3 * std::abs(tide.permanent_c20()));
}

// Guards the transcription of Tables 6.5a-c and the arguments theta_f = m (theta_g + pi) - N.F:
// (1) every constituent's argument, from ERFA's Delaunay arguments and sidereal time, advances
// at the speed its Doodson number gives (sum (digit - 5) x the speeds of tau, s, h, p, N', p_s:
// 14.4920521, 0.5490165, 0.0410686, 0.0046418, 0.0022064, 0.0000020 deg/h, the mean motions of
// the Moon, Sun, lunar perigee, node and solar perigee), to 1e-6 deg/h, so its Delaunay
// multipliers match its Doodson number (measured: 2e-7 deg/h); (2) it advances at its tabulated speed (5 decimals) to
// 1.5e-5 deg/h. One row misses (2): 185.355 is printed at 16.12989 deg/h, its Doodson number
// gives 16.12982, as do its multipliers; a misprint of the speed column (its amplitude, 0.1e-12,
// is what counts and is kept). (3) Each row's out-of-phase amplitude is its in-phase one times
// dk_I/dk_R, to the rounding of the printed amplitudes (0.05e-12 each) and of dk (half a unit
// of its last digit); (4) the row counts are 48, 21, 2.
TEST(SolidEarthTide, Step2ConstituentsMatchTheirDoodsonNumbersAndTabulatedSpeeds) {
  const auto rows = step2_constituents();
  int per_order[3] = {0, 0, 0};
  const auto tt = time::TimeTT::from_mjd(58849.0);  // 2020-01-01
  auto arguments = [&](double hours) {
    const auto t = tt.plus_seconds(hours * 3600.0);
    return tide_arguments(t, eraEra00(t.jd1(), t.jd2()));  // UT1 = TT: the rate is what counts
  };
  const TideArguments a0 = arguments(-1.0), a1 = arguments(1.0);
  constexpr double doodson_speeds[6] = {14.4920521, 0.5490165, 0.0410686, 0.0046418, 0.0022064, 0.0000020};
  double worst_doodson = 0, worst_table = 0, worst_ratio = 0;
  for (const Step2Constituent& f : rows) {
    ++per_order[f.m];
    double rate = (a1.constituent(f.m, f.delaunay) - a0.constituent(f.m, f.delaunay)) * 180 / std::numbers::pi / 2.0;
    rate -= std::round((rate - f.speed_deg_h) / 180.0) * 180.0;  // the two-hour difference may wrap by whole turns
    const std::string number = std::string(f.doodson).erase(3, 1);  // "165555"
    double from_number = 0;
    for (int i = 0; i < 6; ++i) from_number += (number[static_cast<std::size_t>(i)] - '0' - (i == 0 ? 0 : 5)) * doodson_speeds[i];
    EXPECT_EQ(number[0] - '0', f.m) << f.doodson;
    EXPECT_NEAR(rate, from_number, 1e-6) << f.doodson;
    worst_doodson = std::max(worst_doodson, std::abs(rate - from_number));
    const double printed = std::string(f.doodson) == "185.355" ? 16.12982 : f.speed_deg_h;  // the misprint above
    EXPECT_NEAR(rate, printed, 1.5e-5) << f.doodson;
    worst_table = std::max(worst_table, std::abs(rate - printed));
    if (f.m == 2) continue;  // Table 6.5c: real part only
    const double r = f.dk_i / f.dk_r;
    const double dk_unit = 0.5e-5;  // both tables print dk to 1e-5
    const double tol = 0.05e-12 * (1 + std::abs(r)) + std::abs(f.ip * r) * dk_unit * (1 / std::abs(f.dk_r) + 1 / std::abs(f.dk_i));
    EXPECT_NEAR(f.op, f.ip * r, tol) << f.doodson;
    worst_ratio = std::max(worst_ratio, std::abs(f.op - f.ip * r) / tol);
  }
  std::printf("speeds: worst |rate - Doodson number's| %.1e deg/h, |rate - tabulated| %.1e deg/h; amplitude ratios: worst at %.2f "
              "of the rounding tolerance\n",
              worst_doodson, worst_table, worst_ratio);
  EXPECT_EQ(per_order[1], 48);
  EXPECT_EQ(per_order[0], 21);
  EXPECT_EQ(per_order[2], 2);
}

// Guards Step 2's sums and signs for the largest term, K1 (165.555, ip 470.9e-12, op -30.2e-12):
// with only Step 2 on (no bodies), dC21 - i dS21 = -i (ip + i op) e^(i theta_K1) to the other
// constituents' size, and the degree-2 zonal and sectorial changes are those of their tables.
TEST(SolidEarthTide, Step2AloneIsTheTabulatedSum) {
  SolidEarthTideSettings s;
  s.degree_4 = false;
  const SolidEarthTide tide(s, kGM, kR);
  const auto tt = time::TimeTT::from_mjd(58849.3);
  const TideArguments a = tide_arguments(tt, eraEra00(tt.jd1(), tt.jd2()));
  const gravity::Coefficients d = tide.at(std::array<TideRaisingBody, 0>{}, a);
  using gravity::tri_index;
  std::complex<double> c21 = 0, c22 = 0;
  double c20 = 0;
  for (const Step2Constituent& f : step2_constituents()) {
    const std::complex<double> e = std::polar(1.0, a.constituent(f.m, f.delaunay));
    if (f.m == 1) c21 += std::complex<double>(0, -1) * std::complex<double>(f.ip, f.op) * e;  // eq. 6.8b
    if (f.m == 2) c22 += f.ip * e;                                                           // eq. 6.8c
    if (f.m == 0) c20 += (std::complex<double>(f.ip, f.op) * e).real();                      // eq. 6.8a
  }
  EXPECT_NEAR(d.c[tri_index(2, 1)], c21.real(), 1e-22);
  EXPECT_NEAR(d.s[tri_index(2, 1)], -c21.imag(), 1e-22);
  EXPECT_NEAR(d.c[tri_index(2, 2)], c22.real(), 1e-22);
  EXPECT_NEAR(d.s[tri_index(2, 2)], -c22.imag(), 1e-22);
  EXPECT_NEAR(d.c[tri_index(2, 0)], c20, 1e-22);
  EXPECT_LT(std::abs(c21), 560e-12);
  EXPECT_GT(std::abs(c21), 380e-12);  // K1 dominates: 473e-12 give or take the others (~90e-12)
}

}  // namespace
}  // namespace graceloop::tides
