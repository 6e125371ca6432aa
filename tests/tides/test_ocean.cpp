// The ocean tide (lib/tides/ocean, IERS Conventions 2010 sec. 6.3) read from FES2004 in the
// conventions' format: the reader against the file's own lines and against broken copies, the
// real form of eq. 6.15 against its complex form, and the model as a whole against an
// independent physical quantity: the secular acceleration of the Moon's mean motion that the
// ocean tide's degree-2 and 3 field exerts on the Moon, which lunar laser ranging measures.
#include <gtest/gtest.h>

#include <erfa.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "ephemeris/sun_moon.hpp"
#include "frames/earth_rotation.hpp"
#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "testing/testing.hpp"
#include "tides/ocean.hpp"

namespace graceloop::tides {
namespace {

using gravity::tri_index;

std::filesystem::path fes2004() { return graceloop::test::data().file("tides/fes2004_Cnm-Snm.dat"); }

const OceanWave& wave(const OceanTideModel& m, const std::string& darwin) {
  for (const OceanWave& w : m.waves())
    if (w.darwin == darwin) return w;
  throw std::runtime_error("no wave " + darwin);
}

// Guards the reader on the real file: 18 waves (10 main, 6 long-period, Om1, Om2), degree 100,
// the Doodson multipliers of M2 (255.555: 2 0 0 0 0 0) and Mf (75.555 read as 075.555: 0 2 0 0 0
// 0), values in units of 1e-11 at their (n, m) (M2's C20 line: 2 0 -0.00298 -15.54137 0 0), the
// degree-1 lines left out, and truncation to a lower degree.
TEST(OceanTide, ReadsFes2004AsTheFileStatesIt) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const OceanTideModel m = OceanTideModel::read(fes2004());
  EXPECT_EQ(m.degree(), 100);
  EXPECT_EQ(m.waves().size(), 18u);
  const OceanWave& m2 = wave(m, "M2");
  EXPECT_EQ(m2.doodson, "255.555");
  EXPECT_EQ(m2.multipliers, (std::array<int, 6>{2, 0, 0, 0, 0, 0}));
  EXPECT_EQ(wave(m, "Mf").multipliers, (std::array<int, 6>{0, 2, 0, 0, 0, 0}));
  EXPECT_EQ(wave(m, "Mf").doodson, "075.555");
  EXPECT_DOUBLE_EQ(m2.c_plus[tri_index(2, 0)], -0.00298e-11);
  EXPECT_DOUBLE_EQ(m2.s_plus[tri_index(2, 0)], -15.54137e-11);
  EXPECT_EQ(wave(m, "Sa").c_plus[tri_index(1, 0)], 0.0);
  const OceanTideModel low = OceanTideModel::read(fes2004(), 10);
  EXPECT_EQ(low.degree(), 10);
  EXPECT_EQ(wave(low, "M2").c_plus.size(), tri_index(10, 10) + 1);
  EXPECT_EQ(wave(low, "M2").s_plus[tri_index(2, 0)], m2.s_plus[tri_index(2, 0)]);
  // truncating the model read in full gives the model read to that degree (the orbit's way)
  const OceanTideModel cut = m.truncated(10);
  EXPECT_EQ(cut.degree(), 10);
  ASSERT_EQ(cut.waves().size(), low.waves().size());
  for (std::size_t i = 0; i < cut.waves().size(); ++i) EXPECT_EQ(cut.waves()[i].c_plus, low.waves()[i].c_plus) << i;
  const auto tt = time::TimeTT::from_mjd(54473.3);
  const TideArguments a = tide_arguments(tt, eraEra00(tt.jd1(), tt.jd2()));
  EXPECT_EQ(cut.at(a, 3.986004415e14, 6378136.3).c, low.at(a, 3.986004415e14, 6378136.3).c);
}

// Guards the refusals: a bad number, a short line and a degree above the file's each name the
// file, the line (where there is one) and what was expected.
TEST(OceanTide, RefusesBrokenFilesNamingTheLine) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const auto dir = graceloop::test::temp_dir("ocean_tide_bad");
  auto copy_with = [&](const std::string& name, int line, const std::string& text) {
    std::ifstream in(fes2004());
    std::ofstream out(dir / name);
    int no = 0;
    for (std::string l; std::getline(in, l);) out << (++no == line ? text : l) << "\n";
    return dir / name;
  };
  auto message = [](const std::filesystem::path& f, int degree) {
    try {
      OceanTideModel::read(f, degree);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string bad_number = message(copy_with("number.dat", 40, " 56.554 Sa   36   0  -0.0x029  -0.00002     0.00000   0.00000"), -1);
  EXPECT_NE(bad_number.find(":40"), std::string::npos) << bad_number;
  EXPECT_NE(bad_number.find("-0.0x029"), std::string::npos) << bad_number;
  const std::string short_line = message(copy_with("short.dat", 41, " 56.554 Sa   37   0  -0.00029"), -1);
  EXPECT_NE(short_line.find(":41"), std::string::npos) << short_line;
  EXPECT_NE(short_line.find("expected 8"), std::string::npos) << short_line;
  const std::string too_high = message(fes2004(), 120);
  EXPECT_NE(too_high.find("120"), std::string::npos) << too_high;
  EXPECT_NE(too_high.find("100"), std::string::npos) << too_high;
}

// Guards the real form of eq. 6.15 (signs of the prograde and retrograde parts) against the
// complex sum written out here, for all coefficients of degree <= 6 at an arbitrary instant.
TEST(OceanTide, RealFormIsEquation615) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const OceanTideModel m = OceanTideModel::read(fes2004(), 6);
  const auto tt = time::TimeTT::from_mjd(54473.3);
  const TideArguments a = tide_arguments(tt, eraEra00(tt.jd1(), tt.jd2()));
  const gravity::Coefficients d = m.at(a, 3.986004415e14, 6378136.3);
  const auto beta = a.doodson_variables();
  for (std::size_t k = tri_index(2, 0); k < d.c.size(); ++k) {
    std::complex<double> want = 0;  // dC - i dS
    for (const OceanWave& w : m.waves()) {
      double theta = 0;
      for (std::size_t i = 0; i < 6; ++i) theta += w.multipliers[i] * beta[i];
      want += std::complex<double>(w.c_plus[k], -w.s_plus[k]) * std::polar(1.0, theta) +
              std::complex<double>(w.c_minus[k], w.s_minus[k]) * std::polar(1.0, -theta);
    }
    EXPECT_NEAR(d.c[k], want.real(), 1e-24) << k;
    EXPECT_NEAR(d.s[k], -want.imag(), 1e-24) << k;
  }
}

// Guards the model as a whole (amplitudes, units, the phase convention of eq. 6.15 and the
// Doodson arguments, the Earth-fixed frame) by its best-known consequence: the ocean tide's
// field pulls the Moon ahead of it and so slows its mean motion. Over a year (2008, hourly),
// with ERFA's Moon in the Earth-fixed frame, the along-track part of the pull of degrees 2-4,
// f_t = (1 + M_m/M_e) d/ds U_ocean, gives dn/dt = -3 n a (v . f)/mu (Gauss' equation for a,
// n^2 a^3 = mu). Lunar laser ranging measures -25.82 +- 0.03 arcsec/cy^2 for the tides of the
// Earth as a whole (Williams & Boggs 2016, Celest. Mech. Dyn. Astron. 126:89), nearly all of it
// from the ocean (the solid Earth's anelastic lag adds about -0.3, Table 6.3's Im k2 of 0.00144
// at 28 deg/day of lag against the ocean's). FES2004's main waves give the value below; the
// required window, -25.8 +- 2.5, leaves room for the minor waves the file lacks (about 5 %).
TEST(OceanTide, SlowsTheMoonAsLunarLaserRangingMeasures) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const OceanTideModel m = OceanTideModel::read(fes2004(), 4);
  constexpr double gm = 3.986004415e14, radius = 6378136.3;  // the IERS values the file refers to
  const double mass_ratio = constants::gm_moon_m3_s2 / gm, mu = gm * (1 + mass_ratio);
  const double a_moon = 3.84399e8, n_moon = std::sqrt(mu / (a_moon * a_moon * a_moon));
  double sum = 0;
  int count = 0;
  for (double h = 0; h < 366 * 24; h += 1.0, ++count) {
    const auto tt = time::TimeTT::from_mjd(54466.0, h / 24.0);
    const auto e = frames::earth_rotation(tt, time::TimeUT1::from_mjd(54466.0, h / 24.0), frames::EopValues{});
    const auto moon = ephemeris::moon(tt);
    const gravity::SphericalHarmonicField field(m.at(tide_arguments(tt, e.era_rad), gm, radius),
                                                gravity::SphericalHarmonicField::Outputs::acceleration);
    const Eigen::Vector3d f = (1 + mass_ratio) * (e.R_itrf_gcrf.transpose() *
                                                  field.potential_acceleration(e.R_itrf_gcrf * moon.r_gcrf_m).acceleration_itrf_m_s2);
    sum += -3 * n_moon * a_moon * moon.v_gcrf_m_s.dot(f) / mu;
  }
  const double per_century2 = 36525.0 * 86400.0;
  const double ndot = sum / count * per_century2 * per_century2 * 180 / M_PI * 3600;
  std::printf("ocean tides (FES2004 main waves, degrees 2-4): dn/dt of the Moon %.2f arcsec/cy^2 (LLR: -25.82)\n", ndot);
  EXPECT_NEAR(ndot, -25.8, 2.5);
}

}  // namespace
}  // namespace graceloop::tides

namespace graceloop::tides {
namespace {

/// The RMS of a wave's C+-, S+- of degree n (S of order 0 left out), as with_error defines it.
double degree_rms(const OceanWave& w, int n) {
  double sum = 0;
  int count = 0;
  for (int m = 0; m <= n; ++m)
    for (const auto* v : {&w.c_plus, &w.s_plus, &w.c_minus, &w.s_minus}) {
      if (m == 0 && (v == &w.s_plus || v == &w.s_minus)) continue;
      sum += std::pow((*v)[tri_index(n, m)], 2), ++count;
    }
  return std::sqrt(sum / count);
}

// Guards the seeded error of the model (the background's stand-in for a second tide model):
// its degree RMS is `relative` times the wave's (statistically: over FES2004's 2.4e5
// coefficients, the RMS ratio is sqrt of the mean of 2.4e5 chi-square(1) variables, 0.1 to
// 0.14 % at 1 sigma; required 0.5 %, 3.5 sigma), the order-0 sines stay what they were,
// the same seed gives the same model bit for bit, another seed another one, and 0 the file's.
TEST(OceanTide, SeededErrorHasTheStatedDegreeRms) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const OceanTideModel m = OceanTideModel::read(fes2004());
  const OceanTideModel e = m.with_error(0.1, 7);
  double ratio2 = 0;
  long terms = 0;
  for (std::size_t f = 0; f < m.waves().size(); ++f) {
    const OceanWave& w = m.waves()[f];
    const OceanWave& we = e.waves()[f];
    OceanWave diff = we;
    for (std::size_t k = 0; k < diff.c_plus.size(); ++k) {
      diff.c_plus[k] -= w.c_plus[k], diff.s_plus[k] -= w.s_plus[k];
      diff.c_minus[k] -= w.c_minus[k], diff.s_minus[k] -= w.s_minus[k];
    }
    for (int n = 2; n <= w.degree; ++n) {
      const double sigma = degree_rms(w, n);
      if (sigma == 0) continue;
      const int count = 4 * (n + 1) - 2;
      ratio2 += std::pow(degree_rms(diff, n) / sigma, 2) * count;
      terms += count;
      EXPECT_EQ(we.s_plus[tri_index(n, 0)], w.s_plus[tri_index(n, 0)]);
    }
  }
  ASSERT_GT(terms, 200000);
  EXPECT_NEAR(std::sqrt(ratio2 / static_cast<double>(terms)), 0.1, 0.1 * 0.005);
  EXPECT_EQ(m.with_error(0.1, 7).waves()[0].c_plus, e.waves()[0].c_plus);
  EXPECT_NE(m.with_error(0.1, 8).waves()[0].c_plus, e.waves()[0].c_plus);
  EXPECT_EQ(m.with_error(0.0, 7).waves()[0].c_plus, m.waves()[0].c_plus);
  // truncating first draws the same numbers for the coefficients kept (the orbit truncates to its field's degree)
  EXPECT_EQ(m.truncated(30).with_error(0.1, 7).waves()[3].c_plus, e.truncated(30).waves()[3].c_plus);
}

}  // namespace
}  // namespace graceloop::tides
