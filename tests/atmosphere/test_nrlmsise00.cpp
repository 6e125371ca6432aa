// Tests of NRLMSISE-00 (lib/atmosphere/nrlmsise00): the 17 official test cases, gtd7d,
// switches, the coefficient loader's errors and input preconditions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/nrlmsise00.hpp"
#include "core/error.hpp"
#include "testing/testing.hpp"

namespace graceloop::atmosphere {
namespace {

const char* kCoefficients = "nrlmsise00/nrlmsise00_coefficients.txt";
const char* kTestCases = "nrlmsise00/testcases.txt";

struct OfficialCase {
  Nrlmsise00Input in;
  bool ap_history = false;
  std::vector<double> expected_cgs;  // He O N2 O2 Ar rho H N anomO Tinf Talt
};

/// Parses the INPUTS and EXPECTED OUTPUTS tables of testcases.txt.
std::vector<OfficialCase> read_cases(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<OfficialCase> cases;
  std::string line;
  int section = 0;
  while (std::getline(in, line)) {
    if (line.rfind("INPUTS", 0) == 0) { section = 1; continue; }
    if (line.rfind("EXPECTED OUTPUTS", 0) == 0) { section = 2; continue; }
    if (line.empty() || line[0] == '#' || section == 0) continue;
    std::istringstream w(line);
    int k = -1;
    w >> k;
    if (section == 1) {
      OfficialCase c;
      std::string ap_array;
      int sw9 = 1;
      w >> c.in.day_of_year >> c.in.ut_s >> c.in.alt_km >> c.in.lat_deg >> c.in.lon_deg >> c.in.lst_h >>
          c.in.f107a_sfu >> c.in.f107_sfu >> c.in.ap[0] >> ap_array >> sw9;
      EXPECT_TRUE(w) << line;
      if (ap_array == "7x100") c.in.ap = {100, 100, 100, 100, 100, 100, 100};
      c.ap_history = sw9 == -1;
      EXPECT_EQ(k, static_cast<int>(cases.size()));
      cases.push_back(c);
    } else {
      EXPECT_LT(k, static_cast<int>(cases.size()));
      std::vector<double> v(11);
      for (double& x : v) w >> x;
      EXPECT_TRUE(w) << line;
      cases.at(k).expected_cgs = v;
    }
  }
  return cases;
}

void expect_rel(double got, double expected, double tol, const std::string& what) {
  if (expected == 0.0) {
    EXPECT_EQ(got, 0.0) << what;
  } else {
    EXPECT_LE(std::abs(got / expected - 1.0), tol) << what << ": got " << got << " expected " << expected;
  }
}

// Guards the whole model (thermosphere, lower atmosphere, anomalous O, Ap history mode)
// against the 17 official test cases of the NRL distribution (expected outputs as printed
// by the reference implementation, 7 significant digits; converted here from cgs to SI).
TEST(Nrlmsise00, OfficialTestCasesAgreeTo2e6) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  GRACELOOP_REQUIRE_DATA(kTestCases);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  const auto cases = read_cases(test::data().file(kTestCases));
  ASSERT_EQ(cases.size(), 17u);
  double worst = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    ASSERT_EQ(c.expected_cgs.size(), 11u);
    Nrlmsise00Switches sw;
    if (c.ap_history) sw = sw.with(9, -1);
    const auto o = model.gtd7(c.in, sw);
    const double got[11] = {o.he_m3 * 1e-6, o.o_m3 * 1e-6, o.n2_m3 * 1e-6, o.o2_m3 * 1e-6,
                            o.ar_m3 * 1e-6, o.rho_kg_m3 * 1e-3, o.h_m3 * 1e-6, o.n_m3 * 1e-6,
                            o.anomalous_o_m3 * 1e-6, o.t_exo_k, o.t_alt_k};
    const char* names[11] = {"He", "O", "N2", "O2", "Ar", "rho", "H", "N", "anomO", "Tinf", "Talt"};
    for (int i = 0; i < 11; ++i) {
      expect_rel(got[i], c.expected_cgs[i], 2e-6, "case " + std::to_string(k) + " " + names[i]);
      if (c.expected_cgs[i] != 0) worst = std::max(worst, std::abs(got[i] / c.expected_cgs[i] - 1.0));
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
  std::printf("worst relative difference over 17 cases x 11 outputs: %.3g\n", worst);
}

/// One point of reference_high_ap.txt: inputs, switch 9 and the 11 outputs in SI.
struct HighApPoint {
  Nrlmsise00Input in;
  int sw9 = 1;
  std::array<double, 11> expected{};  // He O N2 O2 Ar rho H N anomO Tinf Talt
};

std::vector<HighApPoint> read_high_ap(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<HighApPoint> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find('|');
    EXPECT_NE(bar, std::string::npos) << line;
    std::istringstream w(line.substr(0, bar)), o(line.substr(bar + 1));
    HighApPoint p;
    long iyd = 0;
    w >> iyd >> p.in.ut_s >> p.in.alt_km >> p.in.lat_deg >> p.in.lon_deg >> p.in.lst_h >> p.in.f107a_sfu >> p.in.f107_sfu;
    for (double& a : p.in.ap) w >> a;
    w >> p.sw9;
    for (double& v : p.expected) o >> v;
    EXPECT_TRUE(w && o) << line;
    p.in.day_of_year = static_cast<int>(iyd % 1000);
    points.push_back(p);
  }
  return points;
}

/// Relative rounding error of the official Fortran (REAL*4, unit roundoff 2^-24) in the two
/// double-exponential factors whose arguments reach 40-100 e-folds, evaluated in float and in
/// double with the model's own constants (DATA tables: anomalous O, PDM(5,6,10;8), PDL(7,1);
/// H chemistry, PDM(4,7,8;6), PDL(19..21,2); gravity GLATF):
///   anomalous O  F = exp(-ZSHT/ZSHO (exp(-(z - ZMHO)/ZSHT) - 1))   (ZSHO = SCALH(ZMHO, 16, THO))
///   H chemistry  C = exp(RC / (1 + exp((z - ZCC)/HCC)))          (CCOR, below 320 km)
/// Emulating these two factors reproduces the differences to the reference to a few 1e-6
/// (e.g. 4.1e-2 for anomalous O at 108 km, where F = 1e-44 is a REAL*4 subnormal).
struct SinglePrecisionFactors {
  double anomalous_o = 0, hydrogen = 0;
};
template <typename R>
std::pair<R, R> dominant_factors(double alt_km, double lat_deg) {
  const R z = static_cast<R>(alt_km), c2 = std::cos(R(2) * R(1.74533e-2) * static_cast<R>(lat_deg));
  const R g = R(980.616) * (R(1) - R(0.0026373) * c2);
  const R re = R(2) * g / (R(3.085462e-6) + R(2.27e-9) * c2) * R(1e-5);
  const R zmho = R(550), zsht = R(76), tho = R(4000);
  const R gz = g / ((R(1) + zmho / re) * (R(1) + zmho / re));
  const R zsho = R(831.4) * tho / (gz * R(16));
  const R f = std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - R(1)));
  const R rc = R(-8) * R(172.783), zcc = R(90) * R(0.744294), hcc = R(2) * R(1.03604);
  const R e = (z - zcc) / hcc;
  const R c = alt_km > 320.0 || e > R(70) ? R(1) : std::exp(rc / (R(1) + std::exp(e)));
  return {f, c};
}
SinglePrecisionFactors single_precision_error(double alt_km, double lat_deg) {
  const auto [f32, c32] = dominant_factors<float>(alt_km, lat_deg);
  const auto [f64, c64] = dominant_factors<double>(alt_km, lat_deg);
  return {std::abs(static_cast<double>(f32) / f64 - 1.0), std::abs(static_cast<double>(c32) / c64 - 1.0)};
}

// Guards the daily-Ap terms (switch 9 = 1) and the Ap-history terms (switch 9 = -1) at high
// activity, where the official cases (Ap = 4 outside the Ap-array cases) see nothing: 240
// points 0-600 km, daily Ap 0-400, Ap arrays 0-300, computed with the official NRL Fortran
// (nrlmsise00_sub.for, GTD7, MASS = 48, SI; see the file's header). Every output above 1e-30
// within 1e-5 relative plus the reference's own single-precision rounding, which the test
// estimates instead of ignoring: 4 x 2^-24 per e-fold of the density below its value at
// 120 km (the hydrostatic exponents), and for anomalous O and H the emulated REAL*4 error of
// their double-exponential factors (single_precision_error; up to 4e-2 where the Fortran's
// factor is subnormal). Records the worst raw relative difference per mode (docs/atmosphere.md).
TEST(Nrlmsise00, HighApReferenceAgreesTo1e5PlusItsRounding) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  GRACELOOP_REQUIRE_DATA("nrlmsise00/reference_high_ap.txt");
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  const auto points = read_high_ap(test::data().file("nrlmsise00/reference_high_ap.txt"));
  ASSERT_EQ(points.size(), 240u);
  const char* names[11] = {"He", "O", "N2", "O2", "Ar", "rho", "H", "N", "anomO", "Tinf", "Talt"};
  auto values = [](const Nrlmsise00Output& o) {
    return std::array<double, 11>{o.he_m3, o.o_m3, o.n2_m3, o.o2_m3, o.ar_m3, o.rho_kg_m3, o.h_m3, o.n_m3, o.anomalous_o_m3,
                                  o.t_exo_k, o.t_alt_k};
  };
  const double u32 = std::ldexp(1.0, -24);
  double worst[2] = {0, 0}, worst_plain[2] = {0, 0};  // all outputs; outputs other than anomalous O and H
  double worst_beyond_rounding = 0;                    // max of the difference minus the reference's rounding
  int count[2] = {0, 0};
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const Nrlmsise00Switches sw = Nrlmsise00Switches().with(9, p.sw9);
    const auto got = values(model.gtd7(p.in, sw));
    Nrlmsise00Input at120 = p.in;
    at120.alt_km = 120.0;
    const auto base = values(model.gtd7(at120, sw));
    const SinglePrecisionFactors fp = single_precision_error(p.in.alt_km, p.in.lat_deg);
    const int mode = p.sw9 == -1 ? 1 : 0;
    ++count[mode];
    for (int i = 0; i < 11; ++i) {
      if (std::abs(p.expected[i]) <= 1e-30) continue;
      const double rel = std::abs(got[i] / p.expected[i] - 1.0);
      double tol = 1e-5;
      if (i < 9 && got[i] > 0 && base[i] > 0) tol += 4 * u32 * std::abs(std::log(got[i] / base[i]));
      if (i == 8) tol += fp.anomalous_o;
      if (i == 6) tol += fp.hydrogen;
      worst[mode] = std::max(worst[mode], rel);
      worst_beyond_rounding = std::max(worst_beyond_rounding, rel - (tol - 1e-5));
      if (i != 6 && i != 8) worst_plain[mode] = std::max(worst_plain[mode], rel);
      EXPECT_LE(rel, tol) << "point " << k << " (line " << k + 6 << ", alt " << p.in.alt_km << " km, Ap " << p.in.ap[0]
                          << ", sw9 " << p.sw9 << ") " << names[i] << ": got " << got[i] << " expected " << p.expected[i]
                          << ", tolerance " << tol;
    }
  }
  EXPECT_EQ(count[0], 120);
  EXPECT_EQ(count[1], 120);
  RecordProperty("worst_relative_daily_ap", std::to_string(worst[0]));
  RecordProperty("worst_relative_ap_history", std::to_string(worst[1]));
  RecordProperty("worst_beyond_reference_rounding", std::to_string(worst_beyond_rounding));
  std::printf("worst relative difference, daily Ap: %.3g (without anomalous O and H: %.3g); Ap history: %.3g (%.3g); "
              "worst beyond the reference's estimated rounding: %.3g\n",
              worst[0], worst_plain[0], worst[1], worst_plain[1], worst_beyond_rounding);
}

// The error model of the reference used above: the anomalous-O factor's REAL*4 error at the
// file's points 50 (108.0 km, 2.2 deg: 4.1e-2, subnormal) and 156 (214.7 km: 1.2e-5), as a
// float emulation with Python's struct rounding gave; none above the anomalous-O layer, and
// no H chemistry factor above 320 km.
TEST(Nrlmsise00, SinglePrecisionErrorModelOfTheReference) {
  EXPECT_GT(single_precision_error(108.039, 2.1609).anomalous_o, 1e-2);
  EXPECT_LT(single_precision_error(108.039, 2.1609).anomalous_o, 1e-1);
  EXPECT_GT(single_precision_error(214.684, 66.5686).anomalous_o, 5e-6);
  EXPECT_LT(single_precision_error(214.684, 66.5686).anomalous_o, 5e-5);
  EXPECT_LT(single_precision_error(500.0, 0.0).anomalous_o, 1e-6);
  EXPECT_EQ(single_precision_error(400.0, 0.0).hydrogen, 0.0);
}

// gtd7d differs from gtd7 only by the anomalous-O mass 16 amu * n(anomO) (analytic check).
TEST(Nrlmsise00, Gtd7dAddsAnomalousOxygenMass) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  Nrlmsise00Input in;
  in.day_of_year = 172, in.ut_s = 29000, in.alt_km = 1000, in.lat_deg = 60, in.lon_deg = -70, in.lst_h = 16;
  const auto a = model.gtd7(in), d = model.gtd7d(in);
  EXPECT_DOUBLE_EQ(a.he_m3, d.he_m3);
  EXPECT_NEAR(d.rho_kg_m3 - a.rho_kg_m3, 16.0 * 1.66e-27 * a.anomalous_o_m3, 1e-12 * d.rho_kg_m3);
  EXPECT_GT(d.rho_kg_m3 / a.rho_kg_m3, 1.05);  // anomalous O matters at 1000 km
}

// Above the tabulated test altitudes the model keeps working (diffusive profiles), density
// falls monotonically with height; guards against overflow/NaN at 2000 km.
TEST(Nrlmsise00, WorksAbove1000kmAndDecreases) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  Nrlmsise00Input in;
  in.day_of_year = 15, in.ut_s = 43200, in.lat_deg = 20, in.lon_deg = 10, in.lst_h = 12.7;
  double last = 1e300;
  for (double h : {0.0, 20.0, 50.0, 80.0, 120.0, 300.0, 500.0, 1000.0, 1500.0, 2000.0}) {
    in.alt_km = h;
    const double rho = model.gtd7d(in).rho_kg_m3;
    EXPECT_TRUE(std::isfinite(rho)) << h;
    EXPECT_LT(rho, last) << h;
    last = rho;
  }
}

// Switch 7 (diurnal) off removes the local-time dependence of Tinf at fixed UT (the only
// local-time terms are diurnal, semidiurnal, terdiurnal and the Ap local-time terms).
TEST(Nrlmsise00, SwitchesTurnOffTerms) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  Nrlmsise00Input in;
  in.day_of_year = 100, in.ut_s = 0, in.alt_km = 400, in.lat_deg = 30, in.lon_deg = 0;
  auto sw = Nrlmsise00Switches().with(7, 0).with(8, 0).with(14, 0).with(9, 0);
  in.lst_h = 3;
  const double t3 = model.gtd7(in, sw).t_exo_k;
  in.lst_h = 15;
  EXPECT_NEAR(model.gtd7(in, sw).t_exo_k, t3, 1e-9);
  EXPECT_GT(std::abs(model.gtd7(in).t_exo_k - t3), 10.0);  // with the switches on it varies
}

// Unknown switch values and indices are input errors naming the switch.
TEST(Nrlmsise00, RejectsUnknownSwitchValues) {
  Nrlmsise00Switches sw;
  EXPECT_THROW(sw.with(3, 5), InputError);
  EXPECT_THROW(sw.with(3, -1), InputError);
  EXPECT_THROW(sw.with(24, 1), InputError);
  EXPECT_NO_THROW(sw.with(9, -1));
  EXPECT_EQ(sw.with(9, -1).sw(9), -1.0);
  EXPECT_EQ(sw.with(4, 2).sw(4), 0.0);
  EXPECT_EQ(sw.with(4, 2).swc(4), 1.0);
  try {
    (void)sw.with(5, 7);
    FAIL() << "switch 5 = 7 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("switch 5"), std::string::npos) << e.what();
  }
}

// Altitude < 0 and a bad day are precondition errors, not NaN.
TEST(Nrlmsise00, RejectsNegativeAltitude) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  Nrlmsise00Input in;
  in.alt_km = -1;
  EXPECT_THROW(model.gtd7(in), PreconditionError);
  in.alt_km = 100, in.day_of_year = 0;
  EXPECT_THROW(model.gtd7(in), PreconditionError);
}

/// Writes a copy of the coefficient file with one edit applied.
std::filesystem::path edited_copy(const std::string& name, const std::function<std::string(std::string)>& edit) {
  std::ifstream in(test::data().file(kCoefficients));
  std::stringstream ss;
  ss << in.rdbuf();
  auto path = test::temp_dir("nrlmsise00_" + name) / "coefficients.txt";
  std::ofstream(path) << edit(ss.str());
  return path;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    Nrlmsise00::load(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A missing, short or non-numeric table is an InputError naming the table (and line).
TEST(Nrlmsise00, LoaderNamesBadTable) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  auto missing = edited_copy("missing", [](std::string s) {
    auto a = s.find("PAVGM 10");
    return s.substr(0, a);
  });
  EXPECT_NE(error_of(missing).find("PAVGM"), std::string::npos) << error_of(missing);
  auto garbage = edited_copy("garbage", [](std::string s) {
    auto a = s.find("PB2 50");
    auto b = s.find('\n', a) + 1;
    return s.replace(b, 12, " 1.2x45E+00 ");
  });
  const auto e = error_of(garbage);
  EXPECT_NE(e.find("table PB2"), std::string::npos) << e;
  EXPECT_NE(e.find(":86"), std::string::npos) << e;  // the line of the bad number
  auto short_table = edited_copy("short", [](std::string s) {
    auto a = s.find("PTM 10");
    auto b = s.find('\n', a) + 1;
    auto c = s.find('\n', b) + 1;
    return s.erase(b, c - b);
  });
  EXPECT_NE(error_of(short_table).find("table PTM"), std::string::npos) << error_of(short_table);
  EXPECT_NE(error_of("/nonexistent/coefficients.txt").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace graceloop::atmosphere

namespace graceloop::atmosphere {
namespace {

// The model is continuous where the lower atmosphere's pieces join: the end of the mixing
// transition at 62.5 km and the two spline layers at 32.5 km (model property; guards the
// splices of gtd7, which the official cases do not straddle). At za = 123.435 km (Tinf
// variations are dropped below, "not important below ZA" in the original) and at 72.5 km (the
// gradient G0 variations are dropped at and below) the original model has small steps; we
// reproduce them (the official cases below 72.5 km agree) and bound them here.
TEST(Nrlmsise00, ContinuousAtTheJoins) {
  GRACELOOP_REQUIRE_DATA(kCoefficients);
  const auto model = Nrlmsise00::load(test::data().file(kCoefficients));
  Nrlmsise00Input in;
  in.day_of_year = 15, in.ut_s = 40000, in.lat_deg = -35, in.lon_deg = 120, in.lst_h = 19.1;
  in.f107a_sfu = 75, in.f107_sfu = 78, in.ap = {12, 12, 12, 12, 12, 12, 12};
  struct Join { double h, rho_tol, t_tol_k; };
  for (const Join& j : {Join{62.5, 1e-6, 1e-4}, Join{32.5, 1e-6, 1e-4}, Join{72.5, 1e-2, 1e-4}, Join{123.435, 1e-3, 0.5}}) {
    in.alt_km = j.h - 1e-7;
    const auto below = model.gtd7d(in);
    in.alt_km = j.h + 1e-7;
    const auto above = model.gtd7d(in);
    EXPECT_NEAR(below.rho_kg_m3 / above.rho_kg_m3, 1.0, j.rho_tol) << j.h;
    EXPECT_NEAR(below.n2_m3 / above.n2_m3, 1.0, j.rho_tol) << j.h;
    EXPECT_NEAR(below.he_m3 / above.he_m3, 1.0, j.rho_tol) << j.h;
    EXPECT_NEAR(below.t_alt_k, above.t_alt_k, j.t_tol_k) << j.h;
  }
}

}  // namespace
}  // namespace graceloop::atmosphere
