// GCRF <-> ITRF, EOP reading and interpolation, geodetic coordinates.
#include <gtest/gtest.h>

#include <erfa.h>
#include <erfam.h>

#include <Eigen/Dense>
#include <fstream>

#include "core/error.hpp"
#include "frames/earth_rotation.hpp"
#include "frames/eop.hpp"
#include "frames/geodetic.hpp"
#include "frames/subdaily_eop.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
using namespace graceloop::frames;

namespace {
constexpr double arcsec = ERFA_DAS2R;

EopSeries january_2008() { return EopSeries::read_finals2000a(test::data().file("eop/finals2000A.all")); }
}  // namespace

TEST(EarthRotation, SofaCookbookExample) {
  // SOFA "Tools for Earth Attitude" (2007), example 5.6: IAU 2006/2000A, CIO based, X,Y series.
  // 2007-04-05 12:00 UTC, UT1-UTC = -0.072073685 s, xp = 0.0349282", yp = 0.4833163",
  // dX = 0.1750 mas, dY = -0.2259 mas. The published celestial-to-terrestrial matrix:
  const double expected[3][3] = {{+0.973104317697536, +0.230363826239128, -0.000703163481769},
                                 {-0.230363800456036, +0.973104570632801, +0.000118545368117},
                                 {+0.000711560162594, +0.000046626402444, +0.999999745754024}};
  time::TimeUTC utc = time::parse_utc("2007-04-05T12:00:00");
  EopValues eop;
  eop.ut1_minus_utc_s = -0.072073685;
  eop.xp_rad = 0.0349282 * arcsec;
  eop.yp_rad = 0.4833163 * arcsec;
  eop.dx_rad = 0.1750e-3 * arcsec;
  eop.dy_rad = -0.2259e-3 * arcsec;
  EarthRotation r = earth_rotation(time::to_tt(utc), time::to_ut1(utc, eop.ut1_minus_utc_s), eop);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.R_itrf_gcrf(i, j), expected[i][j], 1e-12) << i << "," << j;
  EXPECT_NEAR((r.R_itrf_gcrf * r.R_itrf_gcrf.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
}

TEST(EarthRotation, DerivativeMatchesDifferences) {
  // Guards dR: against central differences of R over +-0.5 s (truncation ~ (omega h)^2/6 ~ 1e-10
  // relative); a wrong sign or a missing slow term would show at 1e-7 relative.
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  EarthOrientation eo(january_2008());
  time::TimeUTC t = time::parse_utc("2008-01-10T06:30:00");
  EarthRotation r = eo.exact(t);
  Eigen::Matrix3d numeric = (eo.exact(t.plus_seconds(0.5)).R_itrf_gcrf - eo.exact(t.plus_seconds(-0.5)).R_itrf_gcrf);
  EXPECT_LT((r.dR_itrf_gcrf - numeric).norm() / r.dR_itrf_gcrf.norm(), 1e-8);
  // A point fixed on the Earth has zero ITRF velocity: v_gcrf = -R^T dR r_gcrf.
  Eigen::Vector3d r_itrf(6378137.0, 0, 0);
  Eigen::Vector3d r_gcrf = r.to_gcrf(r_itrf);
  Eigen::Vector3d v_gcrf = -r.R_itrf_gcrf.transpose() * r.dR_itrf_gcrf * r_gcrf;
  EXPECT_NEAR(v_gcrf.norm(), 465.1, 0.1);  // equatorial speed omega * a
  EXPECT_NEAR(r.velocity_to_itrf(r_gcrf, v_gcrf).norm(), 0.0, 1e-9);
}

TEST(EarthRotation, TableAgreesWithSeries) {
  // Guards the interpolated CIP table used by the orbit integrator: within 1e-12 rad of the
  // full series over January 2008, at instants between the nodes.
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  time::TimeUTC a = time::parse_utc("2008-01-08T00:00:00"), b = time::parse_utc("2008-02-08T00:00:00");
  EarthOrientation tab(january_2008(), a, b);
  double worst = 0, worst_rate = 0;
  for (int k = 0; k < 40; ++k) {
    time::TimeUTC t = a.plus_seconds(k * 66791.3);
    EarthRotation x = tab.exact(t), y = tab.at(t);
    worst = std::max(worst, (x.R_itrf_gcrf - y.R_itrf_gcrf).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, (x.dR_itrf_gcrf - y.dR_itrf_gcrf).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_rate, 1e-16);
}

TEST(Eop, NodesReproduceTheFile) {
  // finals2000A.all, line for MJD 54473 (2008-01-08): x = -0.094411", y = 0.270646",
  // UT1-UTC = -0.2782602 s, LOD = 0.5352 ms, dX = 0.051 mas, dY = -0.007 mas (Bulletin A).
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  EopValues v = january_2008().at(time::parse_utc("2008-01-08T00:00:00"));
  EXPECT_NEAR(v.xp_rad / arcsec, -0.094411, 1e-12);
  EXPECT_NEAR(v.yp_rad / arcsec, 0.270646, 1e-12);
  EXPECT_NEAR(v.ut1_minus_utc_s, -0.2782602, 1e-12);
  EXPECT_NEAR(v.lod_s, 0.5352e-3, 1e-15);
  EXPECT_NEAR(v.dx_rad / arcsec * 1e3, 0.051, 1e-9);
  EXPECT_NEAR(v.dy_rad / arcsec * 1e3, -0.007, 1e-9);
  auto b = EopSeries::read_finals2000a(test::data().file("eop/finals2000A.all"), Bulletin::B);
  EXPECT_NEAR(b.at(time::parse_utc("2008-01-08T00:00:00")).xp_rad / arcsec, -0.094440, 1e-12);
}

TEST(Eop, InterpolationAcrossALeapSecond) {
  // UT1-UTC jumps by +1 s at 2009-01-01 (leap second); interpolating UT1-TAI keeps it smooth:
  // an hour before midnight UT1-UTC is still close to the 2008-12-31 value (~ -0.59 s), an hour
  // after close to the 2009-01-01 value (~ +0.41 s).
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  auto eop = january_2008();
  double before = eop.at(time::parse_utc("2008-12-31T23:00:00")).ut1_minus_utc_s;
  double after = eop.at(time::parse_utc("2009-01-01T01:00:00")).ut1_minus_utc_s;
  EXPECT_NEAR(after - before, 1.0, 0.01);
  EXPECT_LT(before, -0.5);
}

TEST(Eop, OutsideSpanIsAnErrorUnlessZeroIsAsked) {
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  auto f = test::data().file("eop/finals2000A.all");
  try {
    EopSeries::read_finals2000a(f).at(time::parse_utc("1960-01-01"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finals2000A.all"), std::string::npos) << e.what();
  }
  auto z = EopSeries::read_finals2000a(f, Bulletin::A, OutsideSpan::zero_with_warning);
  EXPECT_EQ(z.at(time::parse_utc("2100-01-01")).xp_rad, 0.0);
}

TEST(Eop, MalformedLineNamesFileAndLine) {
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  auto dir = test::temp_dir("eop");
  std::ifstream in(test::data().file("eop/finals2000A.all"));
  std::ofstream out(dir / "finals.all");
  std::string line;
  for (int i = 1; i <= 10 && std::getline(in, line); ++i) {
    if (i == 7) line.replace(20, 5, "x.y.z");
    out << line << "\n";
  }
  out.close();
  try {
    EopSeries::read_finals2000a(dir / "finals.all");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finals.all:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("PM-x"), std::string::npos) << e.what();
  }
}

// The worked examples in the headers of the IERS Conventions 2010 routines (chapter 5 and 8
// software): the printed results, in microarcseconds / microseconds, at the printed MJD.
// The headers print 19 digits, beyond double precision. ORTHO_EOP is reproduced to 1e-9 uas
// (13 digits; measured 1e-13). PMSDNUT2 and UTLIBR to 1e-6 (8-9 digits; measured up to 4.9e-7,
// 5e-9 of the values; not explained by an offset of GMST + pi or of time, which would move x
// and y together; cause not identified, 1e-6 uas = 5e-18 rad is irrelevant physically). A wrong
// coefficient, sign or multiplier shows at 1e-2 or more.
TEST(SubdailyEop, OrthoEopPublishedCase) {
  // ORTHO_EOP (ocean tides, Ray et al. 1994 orthoweights), MJD 47100:
  // dx = -162.8386373279636530 uas, dy = 117.7907525842668974 uas, dUT1 = -23.39092370609808214 us.
  OceanTideEop e = ocean_tide_eop(47100.0);
  std::printf("ORTHO_EOP MJD 47100: dx %.13f dy %.13f dUT1 %.14f\n", e.dx_uas, e.dy_uas, e.dut1_us);
  EXPECT_NEAR(e.dx_uas, -162.8386373279636530, 1e-9);
  EXPECT_NEAR(e.dy_uas, 117.7907525842668974, 1e-9);
  EXPECT_NEAR(e.dut1_us, -23.39092370609808214, 1e-9);
}

TEST(SubdailyEop, Pmsdnut2PublishedCase) {
  // PMSDNUT2 (libration in polar motion, Table 5.1a quasi-diurnal terms), MJD 54335:
  // dx = 24.83144238273364834 uas, dy = -14.09240692041837661 uas.
  PolarMotionLibration p = polar_motion_libration(54335.0);
  std::printf("PMSDNUT2 MJD 54335: dx %.14f dy %.14f\n", p.dx_uas, p.dy_uas);
  EXPECT_NEAR(p.dx_uas, 24.83144238273364834, 1e-6);
  EXPECT_NEAR(p.dy_uas, -14.09240692041837661, 1e-6);
}

TEST(SubdailyEop, UtlibrPublishedCases) {
  // UTLIBR (libration in UT1 and LOD, Table 5.1b), test cases A (MJD 44239.1) and B (MJD 55227.4):
  // A: dUT1 = 2.441143834386761746 us, dLOD = -14.78971247349449492 us/day;
  // B: dUT1 = -2.655705844335680244 us, dLOD = 27.39445826599846967 us/day.
  Ut1Libration a = ut1_libration(44239.1), b = ut1_libration(55227.4);
  std::printf("UTLIBR A: dUT1 %.15f dLOD %.14f; B: dUT1 %.15f dLOD %.14f\n", a.dut1_us, a.dlod_us_per_day, b.dut1_us,
              b.dlod_us_per_day);
  EXPECT_NEAR(a.dut1_us, 2.441143834386761746, 1e-6);
  EXPECT_NEAR(a.dlod_us_per_day, -14.78971247349449492, 1e-6);
  EXPECT_NEAR(b.dut1_us, -2.655705844335680244, 1e-6);
  EXPECT_NEAR(b.dlod_us_per_day, 27.39445826599846967, 1e-6);
}

TEST(SubdailyEop, LodIsMinusTheRateOfUt1) {
  // Guards the sign convention LOD = -dUT1/dt that EarthOrientation uses for the sub-daily rate:
  // UTLIBR's own dLOD against the central difference of its dUT1 (+-60 s). Table 5.1b rounds
  // the two columns independently (0.01 us, 0.1 us/day), so they agree to ~1 %, 0.3 us/day here;
  // a wrong sign would miss by ~30 us/day.
  for (double mjd : {44239.1, 55227.4, 54475.3}) {
    const double h = 60.0 / 86400.0;
    const double rate = (ut1_libration(mjd + h).dut1_us - ut1_libration(mjd - h).dut1_us) / (2 * h);  // us/day
    EXPECT_NEAR(-rate, ut1_libration(mjd).dlod_us_per_day, 0.5) << mjd;
  }
}

TEST(SubdailyEop, SwitchAddsTheTermsToTheDailySeries) {
  // Guards eq. 5.11 as applied: with the switch on, the EOP the rotation uses are the daily
  // interpolated values plus ocean tides plus libration (tabulated at 15 min: equal to the direct
  // sum within 1e-7 uas); off, the daily values alone. The rotation then differs by the
  // sub-daily polar motion and UT1 (sizes: ~0.1-1 mas, ~10-100 us). Tabulation error: 1.3e-8 uas
  // measured (5e-20 rad).
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  time::TimeUTC a = time::parse_utc("2008-01-08T00:00:00"), b = time::parse_utc("2008-01-10T00:00:00");
  const EopSeries series = january_2008();
  EarthOrientation on(series, a, b), off(series, a, b, false);
  constexpr double uas = arcsec * 1e-6;
  double max_x = 0, max_ut1 = 0;
  for (int k = 0; k < 97; ++k) {
    time::TimeUTC t = a.plus_seconds(k * 1781.7);
    EopValues daily = series.at(t), with = on.eop_at(t), without = off.eop_at(t);
    double mjd_tt = time::to_tt(t).mjd();
    OceanTideEop o = ocean_tide_eop(mjd_tt);
    PolarMotionLibration p = polar_motion_libration(mjd_tt);
    Ut1Libration u = ut1_libration(mjd_tt);
    EXPECT_NEAR((with.xp_rad - daily.xp_rad) / uas, o.dx_uas + p.dx_uas, 1e-7);
    EXPECT_NEAR((with.yp_rad - daily.yp_rad) / uas, o.dy_uas + p.dy_uas, 1e-7);
    EXPECT_NEAR((with.ut1_minus_utc_s - daily.ut1_minus_utc_s) * 1e6, o.dut1_us + u.dut1_us, 1e-7);
    EXPECT_EQ(without.xp_rad, daily.xp_rad);
    EXPECT_EQ(without.ut1_minus_utc_s, daily.ut1_minus_utc_s);
    max_x = std::max(max_x, std::abs(with.xp_rad - daily.xp_rad) / uas);
    max_ut1 = std::max(max_ut1, std::abs(with.ut1_minus_utc_s - daily.ut1_minus_utc_s) * 1e6);
    // The rotation with the terms: |R_on - R_off| is the size of the sub-daily angles.
    double d = (on.at(t).R_itrf_gcrf - off.at(t).R_itrf_gcrf).cwiseAbs().maxCoeff();
    EXPECT_LT(d, 2e-8);
  }
  std::printf("sub-daily EOP over 2 days: max |dx| %.0f uas, max |dUT1| %.1f us\n", max_x, max_ut1);
  EXPECT_GT(max_x, 100.0);
  EXPECT_GT(max_ut1, 20.0);
}

TEST(Geodetic, KnownPointsOnGrs80) {
  // The equator at the reference meridian and the pole: a and b = a (1 - f) of GRS80.
  auto g = to_geodetic({6378137.0 + 500e3, 0, 0});
  EXPECT_NEAR(g.height_m, 500e3, 1e-6);
  EXPECT_NEAR(g.latitude_rad, 0, 1e-15);
  auto p = to_geodetic({0, 0, 6356752.314140347 + 400e3});
  EXPECT_NEAR(p.height_m, 400e3, 1e-6);
  EXPECT_NEAR(p.latitude_rad, M_PI / 2, 1e-15);
  Eigen::Vector3d x = from_geodetic({0.7, -2.0, 450e3});
  auto back = to_geodetic(x);
  EXPECT_NEAR(back.latitude_rad, 0.7, 1e-13);  // eraGc2gd (Fukushima 2006) is good to ~0.2 mm
  EXPECT_NEAR(back.longitude_rad, -2.0, 1e-14);
  EXPECT_NEAR(back.height_m, 450e3, 1e-6);
}
