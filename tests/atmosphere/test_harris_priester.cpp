// Tests of Harris-Priester (lib/atmosphere/harris_priester): the table points of
// Montenbruck & Gill 2000 Table 3.8, the exponential interpolation, the exponent n, and the
// diurnal bulge following the Sun with a 30 degree lag.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "atmosphere/harris_priester.hpp"
#include "core/error.hpp"

namespace graceloop::atmosphere {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Table points typed again from Montenbruck & Gill 2000, Table 3.8 [g/km^3] (a sample over
// the whole range, independent of the table in the source file).
TEST(HarrisPriester, TableHeightsReproduceTabulatedValues) {
  const HarrisPriester hp;
  struct P { double h, lo, hi; };
  for (const P& p : {P{100, 497400.0, 497400.0}, P{130, 8377.0, 8710.0}, P{200, 255.7, 316.2},
                     P{300, 17.08, 35.26}, P{400, 2.249, 7.492}, P{480, 0.5474, 2.612},
                     P{500, 0.3916, 2.042}, P{700, 0.02043, 0.2185}, P{800, 0.007069, 0.08059},
                     P{1000, 0.001150, 0.01810}}) {
    EXPECT_NEAR(hp.rho_min_kg_m3(p.h), p.lo * 1e-12, 1e-12 * p.lo * 1e-12) << p.h;
    EXPECT_NEAR(hp.rho_max_kg_m3(p.h), p.hi * 1e-12, 1e-12 * p.hi * 1e-12) << p.h;
  }
}

// Between nodes the profile is exponential: the density halfway is the geometric mean.
TEST(HarrisPriester, ExponentialInterpolationBetweenNodes) {
  const HarrisPriester hp;
  EXPECT_NEAR(hp.rho_min_kg_m3(490), std::sqrt(0.5474 * 0.3916) * 1e-12, 1e-9 * 1e-12);
  EXPECT_NEAR(hp.rho_max_kg_m3(820), std::sqrt(0.08059 * 0.05741) * 1e-12, 1e-9 * 1e-12);
  EXPECT_EQ(hp.rho_min_kg_m3(1000.5), 0.0);  // above the table: 0 (M&G)
  EXPECT_THROW(hp.rho_min_kg_m3(99.0), PreconditionError);
}

// The bulge apex is the Sun turned 30 deg east; scanning the equator at 500 km the maximum
// sits at the Sun's right ascension + 30 deg, for several Sun positions, and the density
// there is rho_max; opposite it is rho_min.
TEST(HarrisPriester, BulgeFollowsTheSunWith30DegreeLag) {
  const HarrisPriester hp(2.0);
  const double r = 6378137.0 + 500e3;
  for (double sun_ra_deg : {0.0, 75.0, 190.0, 300.0}) {
    const Eigen::Vector3d sun(std::cos(sun_ra_deg * kDeg), std::sin(sun_ra_deg * kDeg), 0.0);
    double best_ra = -1, best = 0;
    for (int k = 0; k < 3600; ++k) {
      const double ra = k * 0.1;
      const Eigen::Vector3d pos(r * std::cos(ra * kDeg), r * std::sin(ra * kDeg), 0.0);
      const double rho = hp.density(pos, sun, 500.0).rho_kg_m3;
      if (rho > best) best = rho, best_ra = ra;
    }
    EXPECT_NEAR(std::remainder(best_ra - (sun_ra_deg + 30.0), 360.0), 0.0, 0.11) << sun_ra_deg;
    const Eigen::Vector3d apex = hp.bulge_direction(sun) * r;
    EXPECT_NEAR(hp.density(apex, sun, 500.0).rho_kg_m3, hp.rho_max_kg_m3(500), 1e-15 * hp.rho_max_kg_m3(500));
    EXPECT_NEAR(hp.density(-apex, sun, 500.0).rho_kg_m3, hp.rho_min_kg_m3(500), 1e-15 * hp.rho_max_kg_m3(500));
  }
  // The bulge keeps the Sun's declination.
  const Eigen::Vector3d sun(std::cos(20 * kDeg), 0.0, std::sin(20 * kDeg));
  EXPECT_NEAR(std::asin(hp.bulge_direction(sun).z()) / kDeg, 20.0, 1e-12);
}

// psi = 90 deg: cos^n(45 deg) = 2^(-n/2), for n = 2 and 6 (analytic).
TEST(HarrisPriester, ExponentN) {
  const Eigen::Vector3d sun(1, 0, 0);
  for (double n : {2.0, 6.0}) {
    const HarrisPriester hp(n, 0.0);
    const auto d = hp.density(Eigen::Vector3d(0, 7e6, 0), sun, 450.0);
    EXPECT_NEAR(d.cos_psi, 0.0, 1e-15);
    EXPECT_NEAR(d.rho_kg_m3, d.rho_min_kg_m3 + (d.rho_max_kg_m3 - d.rho_min_kg_m3) * std::pow(2.0, -n / 2), 1e-25);
  }
  EXPECT_THROW(HarrisPriester(0.0), InputError);
}

// Guards the overload without a height: it takes the geodetic height on GRS80, graceloop's one
// ellipsoid (frames/geodetic.hpp). Points 500 km above the pole (GRS80 polar radius
// b = 6356752.3141 m, Moritz 1980) and 480 km above the equator (a = 6378137 m) get the
// densities of those heights (the scale height there is about 60 km: 1 m off is 1.7e-5 in rho).
TEST(HarrisPriester, HeightOverloadUsesTheGrs80GeodeticHeight) {
  const HarrisPriester hp;
  const Eigen::Vector3d sun(1, 0, 0);
  for (const auto& [r, h_km] : {std::pair{Eigen::Vector3d(0, 0, 6356752.3141 + 500e3), 500.0},
                                std::pair{Eigen::Vector3d(0, 6378137.0 + 480e3, 0), 480.0}}) {
    const double rho = hp.density(r, sun).rho_kg_m3, expected = hp.density(r, sun, h_km).rho_kg_m3;
    EXPECT_NEAR(rho, expected, 1e-7 * expected) << h_km;  // 1e-7: 6 mm in height
  }
}

}  // namespace
}  // namespace graceloop::atmosphere
