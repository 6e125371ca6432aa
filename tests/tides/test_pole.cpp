// The pole tides (lib/tides/pole, IERS Conventions 2010 sec. 6.4, 6.5) against a second
// implementation: the monthly mean of the solid Earth pole tide that TU Graz publishes as a
// background model of ITSG-Grace2018 (model_poleTide_2015-12.gfc, "monthly mean of pole tide
// (IERS2010)", computed with GROOPS), from the data directory's IERS EOP; and the conventional
// mean pole's continuity where its cubic and linear parts meet.
#include <gtest/gtest.h>

#include <cstdio>

#include "frames/eop.hpp"
#include "gravity/basis.hpp"
#include "testing/testing.hpp"
#include "time/time.hpp"
#include "tides/pole.hpp"

namespace graceloop::tides {
namespace {

// Guards the transcription of IERS 2010 Table 7.7: the cubic model (to 2010.0) and the linear
// one (after) give the same mean pole at 2010.0, to 2e-3 mas (the rounding of the table's
// last digits: measured 1e-3 mas in y).
TEST(PoleTide, MeanPoleIsContinuousAt2010) {
  const double mjd_2010 = 51544.5 + 10 * 365.25;
  const Eigen::Vector2d before = mean_pole_arcsec(MeanPole::iers2010, mjd_2010 - 1e-9);
  const Eigen::Vector2d after = mean_pole_arcsec(MeanPole::iers2010, mjd_2010);
  EXPECT_NEAR(before.x(), after.x(), 2e-6);
  EXPECT_NEAR(before.y(), after.y(), 2e-6);
  EXPECT_NEAR(after.x(), 0.099654, 1e-6);  // 23.513 + 76.141 mas
  EXPECT_NEAR(after.y(), 0.352604, 1e-6);  // 358.891 - 6.287 mas
}

// Guards eq. 6.22 with the secular mean pole and the EOP as the orbit uses them: the mean of
// dCbar_21, dSbar_21 over December 2015 (hourly, finals2000A polar motion) against ITSG's
// monthly mean, -6.277524694764e-12 and -1.646169415216e-10. ITSG's "IERS2010" is the
// conventions as updated in 2018, with the secular pole: with the 2010 cubic/linear mean pole
// the month's m1, m2 differ by 64 and 26 mas (dS21 -1.30e-10, dC21 +8.0e-11), which is how
// the test found which pole ITSG used. Measured: dS21 to 0.13 %, dC21 -4.71e-12 against
// -6.28e-12. x_p falls by 60 mas over that month (y_p is flat), so a month's window shifted by
// 0.6 days, or one over the days with GRACE data only, moves the mean m1 by 1.2 mas and dC21 by
// 1.6e-12; required: dS21 to 0.5 %, dC21 to 3e-12 (a window uncertain by a day).
TEST(PoleTide, SolidEarthPoleTideMatchesItsgMonthlyMean) {
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  const auto eop = frames::EopSeries::read_finals2000a(graceloop::test::data().file("eop/finals2000A.all"));
  PoleTideSettings s;
  s.ocean = false;
  s.mean_pole = MeanPole::secular;
  double c = 0, sn = 0;
  int n = 0;
  for (double h = 0.5; h < 31 * 24; h += 1.0, ++n) {
    const auto utc = time::TimeUTC::from_mjd(57357.0, h / 24.0);  // 2015-12-01
    const frames::EopValues e = eop.at(utc);
    const gravity::Coefficients d = pole_tide(s, time::to_tt(utc).mjd(), e.xp_rad, e.yp_rad, 3.986004415e14, 6378136.3);
    c += d.c[gravity::tri_index(2, 1)], sn += d.s[gravity::tri_index(2, 1)];
  }
  c /= n, sn /= n;
  const double itsg_c = -6.277524694764e-12, itsg_s = -1.646169415216e-10;
  std::printf("December 2015 mean solid Earth pole tide: dC21 %.4e (ITSG %.4e), dS21 %.4e (ITSG %.4e)\n", c, itsg_c, sn, itsg_s);
  EXPECT_NEAR(sn, itsg_s, 0.005 * std::abs(itsg_s));
  EXPECT_NEAR(c, itsg_c, 3e-12);
}

// Guards the ocean part's coefficients and signs (eq. 6.24) and the switches: with the pole at
// the mean pole nothing changes; a 0.1 arcsec m1 gives the tabulated factors.
TEST(PoleTide, OceanPartIsEquation624) {
  const double mjd = 54473.0, arcsec = M_PI / 648000.0;
  PoleTideSettings ocean;
  ocean.solid = false;
  const Eigen::Vector2d mean = mean_pole_arcsec(ocean.mean_pole, mjd);
  const auto at_mean = pole_tide(ocean, mjd, mean.x() * arcsec, mean.y() * arcsec, 1, 1);
  EXPECT_NEAR(at_mean.c[gravity::tri_index(2, 1)], 0.0, 1e-22);
  const auto shifted = pole_tide(ocean, mjd, (mean.x() + 0.1) * arcsec, mean.y() * arcsec, 1, 1);
  EXPECT_NEAR(shifted.c[gravity::tri_index(2, 1)], -2.1778e-10 * 0.1, 1e-20);
  EXPECT_NEAR(shifted.s[gravity::tri_index(2, 1)], -1.7232e-10 * -0.03365 * 0.1, 1e-20);
}

}  // namespace
}  // namespace graceloop::tides
