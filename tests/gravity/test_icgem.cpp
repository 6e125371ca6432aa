// ICGEM .gfc reader: header keys, truncation, formal errors, time-variable terms at an epoch
// (checked against numbers typed in from the file and hand-evaluated formulas), and the
// rejection of malformed files with file, line and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "gravity/basis.hpp"
#include "gravity/icgem.hpp"
#include "gravity/signal.hpp"
#include "testing/testing.hpp"

namespace graceloop::gravity {
namespace {

// Guards header parsing and the static/time-variable association on the real EIGEN-6S file.
// Reference numbers: the file's own lines (gfct/trnd/acos/asin of C20, lines 79-84; gfc 240 240).
TEST(Icgem, ReadsEigen6sHeaderAndCoefficients) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto m = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"));
  EXPECT_EQ(m.header().model_name, "EIGEN-6S");
  EXPECT_EQ(m.header().gm_m3_s2, 0.3986004415E+15);
  EXPECT_EQ(m.header().radius_m, 0.6378136460E+07);
  EXPECT_EQ(m.header().max_degree, 240);
  EXPECT_EQ(m.header().tide_system, "tide_free");
  EXPECT_EQ(m.header().errors, "formal");
  EXPECT_EQ(m.degree(), 240);
  EXPECT_TRUE(m.time_variable());
  const auto st = m.static_part();
  EXPECT_EQ(st.cnm(2, 0), -4.84165299820e-04);
  EXPECT_EQ(st.sigma_c[tri_index(2, 0)], 1.9551e-13);
  EXPECT_EQ(st.cnm(240, 240), -4.92658116083e-11);
  EXPECT_EQ(st.snm(240, 240), -9.46453792820e-11);
  EXPECT_EQ(st.sigma_s[tri_index(240, 240)], 2.0102e-10);
  // C20 on 2008-01-08 (MJD 54473), t0 = 2005-01-01 (MJD 53371): dt = 1102 d / 365.25
  const double dt = (54473.0 - 53371.0) / 365.25, w = 2 * std::numbers::pi * dt;
  const double c20 = -4.84165299820e-04 - 1.26059939709e-11 * dt + 4.10019292536e-11 * std::cos(w) +
                     5.32367408468e-11 * std::sin(w) + 3.33920225943e-11 * std::cos(2 * w) -
                     2.44369818145e-11 * std::sin(2 * w);
  EXPECT_NEAR(m.at_epoch_mjd_tt(54473.0).cnm(2, 0), c20, 1e-24);
}

// Guards the time evaluation of ICGEM 1.0 terms of the real file at two epochs of a month
// and the exact time mean over it (the gravity recovery's reference). Reference: C21/S21 by
// the formula of the file's header (lines 55-56) with the numbers typed in from its lines
// 564-569 (t0 = 2005-01-01 = MJD 53371), and the mean by a 20,000-point midpoint rule.
TEST(Icgem, Eigen6sTermsAtTwoEpochsAndTheirMean) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto m = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 60);
  EXPECT_EQ(m.time_variable_degree(), 50);
  auto c21 = [](double mjd) {
    const double dt = (mjd - 53371.0) / 365.25, w = 2 * std::numbers::pi * dt;
    return -2.81659771626e-10 - 1.67484228102e-11 * dt - 3.25582782159e-12 * std::cos(w) - 1.03600699563e-11 * std::sin(w) +
           2.88077609582e-12 * std::cos(2 * w) + 1.28329661995e-12 * std::sin(2 * w);
  };
  auto s21 = [](double mjd) {
    const double dt = (mjd - 53371.0) / 365.25, w = 2 * std::numbers::pi * dt;
    return 1.44256587723e-09 + 1.20876400278e-11 * dt - 8.73783430976e-12 * std::cos(w) - 1.56306404108e-11 * std::sin(w) -
           8.42405495829e-12 * std::cos(2 * w) + 2.50783416330e-12 * std::sin(2 * w);
  };
  for (double mjd : {54473.0, 54503.0}) {  // 2008-01-08 and 2008-02-07
    EXPECT_NEAR(m.at_epoch_mjd_tt(mjd).cnm(2, 1), c21(mjd), 1e-24) << mjd;
    EXPECT_NEAR(m.at_epoch_mjd_tt(mjd).snm(2, 1), s21(mjd), 1e-24) << mjd;
  }
  // the change over the month is far above the tolerance (the check is not vacuous)
  EXPECT_GT(std::abs(c21(54503.0) - c21(54473.0)), 1e-12);
  const auto mean = m.mean_over_mjd_tt(54473.0, 54503.0);
  const int n = 20000;
  long double sum_c = 0, sum_s = 0, sum_c20 = 0;  // extended sums: rounding below 1e-21
  for (int i = 0; i < n; ++i) {
    const double t = 54473.0 + 30.0 * (i + 0.5) / n;
    sum_c += c21(t), sum_s += s21(t), sum_c20 += m.at_epoch_mjd_tt(t).cnm(2, 0);
  }
  // midpoint-rule error max|C''| L^2 / (24 n^2) < 1e-20; C20's values carry ulp(4.8e-4) = 5e-20
  EXPECT_NEAR(mean.cnm(2, 1), static_cast<double>(sum_c / n), 2e-21);
  EXPECT_NEAR(mean.snm(2, 1), static_cast<double>(sum_s / n), 2e-21);
  EXPECT_NEAR(mean.cnm(2, 0), static_cast<double>(sum_c20 / n), 2e-19);
  EXPECT_GT(std::abs(mean.cnm(2, 1) - c21(54473.0)), 1e-14);  // the mean is not an end value
  EXPECT_EQ(m.mean_over_mjd_tt(54473.0, 54473.0).cnm(2, 1), m.at_epoch_mjd_tt(54473.0).cnm(2, 1));
  EXPECT_EQ(mean.cnm(60, 60), m.static_part().cnm(60, 60));  // static above degree 50
}

// Guards truncation and the rule that a degree above the model's is an error.
TEST(Icgem, TruncatesAndRejectsTooHighDegree) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto path = graceloop::test::data().file("gravity/eigen-6s.gfc");
  const auto m = IcgemModel::read(path, 90);
  EXPECT_EQ(m.degree(), 90);
  EXPECT_EQ(m.at_epoch_mjd_tt(54473.0).c.size(), tri_index(90, 90) + 1);
  EXPECT_THROW(IcgemModel::read(path, 241), InputError);
}

const char* kHead =
    "free text before the head: radius 1 is no key here\n"
    "begin_of_head ====\n"
    "product_type gravity_field\n"
    "modelname TEST\n"
    "earth_gravity_constant 3.986004415E+14\n"
    "radius 6378136.3\n"
    "max_degree 3\n"
    "norm fully_normalized\n"
    "tide_system zero_tide\n"
    "errors formal\n"
    "key L M C S sigmaC sigmaS\n"
    "end_of_head ====\n";
const char* kBody =
    "gfc 0 0 1.0 0.0 0.0 0.0\n"
    "gfct 2 0 -4.8e-4 0.0 1e-12 0.0 20000101.1200\n"
    "trnd 2 0 1.0e-11 0.0 1e-14 0.0\n"
    "acos 2 0 2.0e-11 0.0 1e-13 0.0 1.0\n"
    "asin 2 0 3.0e-11 0.0 1e-13 0.0 1.0\n"
    "gfc 2 1 1.0D-10 -2.0d-10 1e-12 1e-12\n"
    "gfc 2 2 2.4e-6 -1.4e-6 1e-12 1e-12\n"
    "gfc 3 0 9.5e-7 0 1e-12 0\n"
    "gfc 3 1 2.0e-6 2.5e-7 1e-12 1e-12\n"
    "gfc 3 2 9.0e-7 -6.2e-7 1e-12 1e-12\n"
    "gfc 3 3 7.2e-7 1.4e-6 1e-12 1e-12\n";

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = graceloop::test::temp_dir("icgem") / name;
  std::ofstream(path) << text;
  return path;
}

// Guards the time formula of ICGEM 1.0 on a synthetic file: at t0 + 0.25 yr the annual cosine
// is 0 and the sine 1, so C20 = gfct + 0.25 trnd + asin; t0 with hours (yyyymmdd.hhmm);
// Fortran D exponents.
TEST(Icgem, EvaluatesTimeVariableTermsAtEpoch) {
  const auto m = IcgemModel::read(write("ok.gfc", std::string(kHead) + kBody));
  EXPECT_EQ(m.header().tide_system, "zero_tide");
  const double t0 = 51544.5;  // 2000-01-01 12:00
  EXPECT_NEAR(m.at_epoch_mjd_tt(t0).cnm(2, 0), -4.8e-4 + 2.0e-11, 1e-25);
  EXPECT_NEAR(m.at_epoch_mjd_tt(t0 + 0.25 * 365.25).cnm(2, 0), -4.8e-4 + 0.25e-11 + 3.0e-11, 1e-25);
  EXPECT_EQ(m.static_part().snm(2, 1), -2.0e-10);
}

// Each malformed input: an InputError naming the file and the line (and what was expected).
void expect_rejected(const std::string& name, const std::string& text, int line, const std::string& words) {
  const auto path = write(name, text);
  try {
    IcgemModel::read(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path.string()) << name;
    EXPECT_EQ(e.where().line, line) << name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << name << ": " << e.what();
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Guards ICGEM 2.0's time-variable lines (Ince et al. 2019) on a synthetic piecewise model in
// the layout of EIGEN-6S4 (v2): C20 with a gfct and a trend for 2000-2010 and another pair for
// 2010-2020, an annual cosine valid in 2005 only. Inside each interval the value is that
// interval's gfct + trend (t - t0) with its own t0, the cosine only within 2005 (referenced to
// its t0), the boundary belongs to the later interval, the static part is the earliest gfct,
// and the mean over a span across the 2010 break is the two pieces' exact time average, here
// against a numerical mean of at_epoch over 20,000 points. The 2.0 line lengths are checked.
TEST(Icgem, ReadsIcgem20IntervalsAndTheirMeans) {
  const std::string head = replace(std::string(kHead), "end_of_head ====\n", "format icgem2.0\nend_of_head ====\n");
  const std::string body =
      "gfc 0 0 1.0 0.0 0.0 0.0\n"
      "gfct 2 0 -4.8e-4 0.0 1e-12 0.0 20000101.0000 20100101.0000\n"
      "trnd 2 0 1.0e-11 0.0 1e-14 0.0 20000101.0000 20100101.0000\n"
      "gfct 2 0 -4.7e-4 0.0 1e-12 0.0 20100101.0000 20200101.0000\n"
      "trnd 2 0 -2.0e-11 0.0 1e-14 0.0 20100101.0000 20200101.0000\n"
      "acos 2 0 5.0e-11 0.0 1e-13 0.0 20050101.0000 20060101.0000 1.0\n"
      "gfc 2 1 1.0e-10 -2.0e-10 1e-12 1e-12\n"
      "gfc 2 2 2.4e-6 -1.4e-6 1e-12 1e-12\n"
      "gfc 3 0 9.5e-7 0 1e-12 0\n"
      "gfc 3 1 2.0e-6 2.5e-7 1e-12 1e-12\n"
      "gfc 3 2 9.0e-7 -6.2e-7 1e-12 1e-12\n"
      "gfc 3 3 7.2e-7 1.4e-6 1e-12 1e-12\n";
  const auto m = IcgemModel::read(write("v2.gfc", head + body));
  EXPECT_EQ(m.header().format, "icgem2.0");
  const double y2000 = 51544.0, y2005 = 53371.0, y2010 = 55197.0, y = 365.25;
  EXPECT_NEAR(m.at_epoch_mjd_tt(y2000 + 3 * y).cnm(2, 0), -4.8e-4 + 3e-11, 1e-24);
  EXPECT_NEAR(m.at_epoch_mjd_tt(y2005 + 0.5 * y).cnm(2, 0), -4.8e-4 + 1e-11 * (y2005 + 0.5 * y - y2000) / y + 5e-11 * std::cos(M_PI), 1e-24);
  EXPECT_NEAR(m.at_epoch_mjd_tt(y2010).cnm(2, 0), -4.7e-4, 1e-24);  // the boundary: the later interval
  EXPECT_NEAR(m.at_epoch_mjd_tt(y2010 + 2 * y).cnm(2, 0), -4.7e-4 - 4e-11, 1e-24);
  EXPECT_EQ(m.static_part().cnm(2, 0), -4.8e-4);
  EXPECT_EQ(m.time_variable_degree(), 2);
  const double b = y2010 - 200, e = y2010 + 300;
  double sum = 0;
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) sum += m.at_epoch_mjd_tt(b + (i + 0.5) * (e - b) / steps).cnm(2, 0);
  EXPECT_NEAR(m.mean_over_mjd_tt(b, e).cnm(2, 0), sum / steps, 1e-17);
  // 2.0 lines need their interval: a 1.0-style gfct line (t0 only) is refused at its line
  expect_rejected("v2_short.gfc", replace(head + body, "20000101.0000 20100101.0000\ntrnd", "20000101.0000\ntrnd"), 15,
                  "t0 t1");
  expect_rejected("v2_order.gfc", replace(head + body, "20100101.0000 20200101.0000\ntrnd", "20200101.0000 20100101.0000\ntrnd"), 17,
                  "t0 < t1");
}

TEST(Icgem, RejectsMalformedFiles) {
  const std::string ok = std::string(kHead) + kBody;
  // truncated: the file ends before (3,3)
  expect_rejected("truncated.gfc", ok.substr(0, ok.find("gfc 3 3")), 22, "(3,3) missing");
  expect_rejected("truncated_line.gfc", ok.substr(0, ok.find("1.4e-6 1e-12 1e-12\n", ok.find("gfc 3 3"))), 23,
                  "fields");
  expect_rejected("no_gm.gfc", replace(ok, "earth_gravity_constant 3.986004415E+14\n", ""), 11,
                  "earth_gravity_constant");
  expect_rejected("no_end.gfc", std::string(kHead).substr(0, std::string(kHead).find("end_of_head")), 11, "end_of_head");
  expect_rejected("not_a_number.gfc", replace(ok, "9.0e-7", "9.0e-7x"), 22, "not a number");
  expect_rejected("nan.gfc", replace(ok, "9.0e-7", "nan"), 22, "not finite");
  expect_rejected("bad_radius.gfc", replace(ok, "radius 6378136.3", "radius six"), 6, "radius");
  expect_rejected("degree_too_high.gfc", ok + "gfc 4 0 1e-7 0 0 0\n", 24, "exceeds the header's max_degree 3");
  // a header degree the file could not hold (found by fuzz_icgem: 222222222 asked for a 1e17-entry table)
  expect_rejected("degree_beyond_file.gfc", replace(ok, "max_degree 3", "max_degree 222222222"), 7, "more than the file's");
  expect_rejected("duplicate_key.gfc", replace(ok, "norm fully", "radius 6378136.3\nnorm fully"), 8, "duplicate header key");
  expect_rejected("duplicate_coefficient.gfc", ok + "gfc 3 1 2.0e-6 2.5e-7 1e-12 1e-12\n", 24, "duplicate coefficient (3,1)");
  expect_rejected("duplicate_term.gfc", ok + "acos 2 0 2.0e-11 0.0 1e-13 0.0 1.0\n", 24, "duplicate 'acos'");
  expect_rejected("order_above_degree.gfc", replace(ok, "gfc 3 3", "gfc 3 4"), 23, "0 <= M <= L");
  expect_rejected("term_without_t0.gfc", ok + "trnd 3 1 1e-12 0 0 0\n", 24, "without a gfct");
  expect_rejected("bad_norm.gfc", replace(ok, "norm fully_normalized", "norm schmidt"), 8, "fully_normalized");
}

// Guards finding 3 of issue 22: fields no Earth has were flown (C00 = 0 or C and S swapped
// reached 1.6e8 m with exit 0; C42 = 1e300 ended in an internal precondition). Refused at
// their line: C00 != 1 (beyond the printed digits), C00 missing, a coefficient above 1e-2,
// GM in km^3/s^2 and the radius in km; an unnormalized file is judged by its normalised values.
TEST(Icgem, RejectsFieldsNoEarthHas) {
  const std::string ok = std::string(kHead) + kBody;
  expect_rejected("c00_zero.gfc", replace(ok, "gfc 0 0 1.0 ", "gfc 0 0 0.0 "), 13, "C00 = 0.0: expected 1");
  expect_rejected("c00_digits.gfc", replace(ok, "gfc 0 0 1.0 ", "gfc 0 0 1.00001 "), 13, "expected 1 within");
  expect_rejected("c00_missing.gfc", replace(ok, "gfc 0 0 1.0 0.0 0.0 0.0\n", ""), 22, "(0,0) missing");
  expect_rejected("huge.gfc", replace(ok, "gfc 3 2 9.0e-7", "gfc 3 2 1e300"), 22, "coefficient (3,2)");
  expect_rejected("gm_km.gfc", replace(ok, "3.986004415E+14", "398600.4415"), 5, "not the Earth's");
  expect_rejected("radius_km.gfc", replace(ok, "radius 6378136.3", "radius 6378.1363"), 6, "not the Earth's");
  // C00 = 1 with no decimals is 1. Unnormalised C30 = 2e-2 is 2e-2 / sqrt(7) = 7.6e-3 fully
  // normalised (accepted), C22 = 8e-3 is 8e-3 / sqrt(10/24) = 1.24e-2 (refused).
  EXPECT_NO_THROW(IcgemModel::read(write("c00_short.gfc", replace(ok, "gfc 0 0 1.0 ", "gfc 0 0 1. "))));
  const std::string unnormalized = replace(ok, "norm fully_normalized", "norm unnormalized");
  EXPECT_NO_THROW(IcgemModel::read(write("unnormalized.gfc", replace(unnormalized, "gfc 3 0 9.5e-7", "gfc 3 0 2e-2"))));
  expect_rejected("unnormalized_c22.gfc", replace(unnormalized, "gfc 2 2 2.4e-6", "gfc 2 2 8e-3"), 19, "coefficient (2,2)");
}

// Guards the monthly-signal reference (gravity/signal.hpp) against its closed form: C20 with
// a trend and annual cosine and sine (the synthetic file above, t0 = 2000-01-01 12:00) has
// monthly means given by the integrals of t, cos and sin over each month of 2008 (month
// lengths of a leap year from MJD 54466 = 2008-01-01, written out here, not from ERFA);
// sigma_2 = R * RMS over months of (monthly mean - mean over the year). Degree 3 has no
// time-variable term: zero. Also the calendar year of an MJD.
TEST(Icgem, MonthlySignalMatchesTheClosedForm) {
  const auto m = IcgemModel::read(write("signal.gfc", std::string(kHead) + kBody));
  const double t0 = 51544.5, year_d = 365.25, two_pi = 2 * std::numbers::pi;
  auto mean = [&](double a, double b) {  // mean of C20(t) - gfct over [a, b] (MJD)
    const double ta = (a - t0) / year_d, tb = (b - t0) / year_d, span = tb - ta;
    return 1.0e-11 * 0.5 * (ta + tb) + 2.0e-11 * (std::sin(two_pi * tb) - std::sin(two_pi * ta)) / (two_pi * span) +
           3.0e-11 * (std::cos(two_pi * ta) - std::cos(two_pi * tb)) / (two_pi * span);
  };
  const int days[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  std::vector<double> starts{54466.0};
  for (int d : days) starts.push_back(starts.back() + d);
  const double annual = mean(starts.front(), starts.back());
  double sum = 0;
  for (int k = 0; k < 12; ++k) sum += std::pow(mean(starts[k], starts[k + 1]) - annual, 2);
  const double expected = 6378136.3 * std::sqrt(sum / 12.0);
  const std::vector<double> sigma = monthly_signal_degree_rms_m(m, 2008, 4);
  ASSERT_EQ(sigma.size(), 5u);
  // 1e-6: the differences of ~1e-11 are taken between totals of ~5e-4 (rounding ~1e-20).
  EXPECT_NEAR(sigma[2] / expected, 1.0, 1e-6) << sigma[2] << " vs " << expected;
  EXPECT_GT(expected, 1e-5);  // ~ R * 3.6e-11 * 0.7: the annual terms dominate the trend
  EXPECT_EQ(sigma[3], 0.0);
  EXPECT_EQ(sigma[4], 0.0);  // above the file's degree
  EXPECT_EQ(calendar_year_of_mjd(54473.0), 2008);
  EXPECT_EQ(calendar_year_of_mjd(54465.999), 2007);
}

}  // namespace
}  // namespace graceloop::gravity
