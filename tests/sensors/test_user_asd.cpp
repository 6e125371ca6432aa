// Noise terms of the user's own (sensors/user_asd.hpp): tables and expressions of f, the
// per-axis budget of the accelerometer, and the acceptance check that a table of the
// parametric budget gives a noise series of that budget's spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "sensors/lri.hpp"
#include "sensors/noise.hpp"
#include "sensors/sgrs.hpp"
#include "sensors/user_asd.hpp"
#include "testing/testing.hpp"
#include "lpsd_check.hpp"

namespace graceloop::sensors {
namespace {

const std::filesystem::path sgrs_yaml = std::filesystem::path(GRACELOOP_SOURCE_DIR) / "configs/instruments/sgrs.yaml";
const std::filesystem::path lri_yaml = std::filesystem::path(GRACELOOP_SOURCE_DIR) / "configs/instruments/lri_2033.yaml";

UserAsd read(const std::string& yaml, const std::string& name = "instrument.yaml") {
  const config::Node n = config::Node::from_string(yaml, name);
  UserAsd u = UserAsd::read(n, "m/s^2/sqrt(Hz)", "test term");
  n.finish();
  return u;
}

/// "[f, asd]" with every digit.
std::string fmt_point(double f, double asd) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", f, asd);
  return buf;
}

const Component& find(const SgrsBudget& b, const std::string& name) {
  for (const Component& c : b.components)
    if (c.name == name) return c;
  throw std::runtime_error("no component " + name);
}

// Guards the table's interpolation: linear in log f and log ASD, so a power law between two
// points is reproduced exactly (analytic: 1e-10 (1e-4/f) at 1e-3 Hz is 1e-11), the points
// themselves are exact, and beyond the ends the end values hold.
TEST(UserAsd, TableIsLogLogLinearAndHeldAtItsEnds) {
  const UserAsd u = read("points: [[1.0e-4, 1.0e-10], [1.0e-2, 1.0e-12], [1.0e-1, 1.0e-12]]\n");
  EXPECT_NEAR(u.at(1e-3) / 1e-11, 1.0, 1e-13);
  EXPECT_NEAR(u.at(3e-4) / (1e-10 * 1e-4 / 3e-4), 1.0, 1e-13);
  EXPECT_NEAR(u.at(1e-4) / 1e-10, 1.0, 1e-15);
  EXPECT_NEAR(u.at(5e-2) / 1e-12, 1.0, 1e-13);
  EXPECT_EQ(u.at(1e-6), u.at(1e-4));
  EXPECT_EQ(u.at(10.0), u.at(1e-1));
  EXPECT_NEAR(u.f_min_hz(), 1e-4, 1e-18);
  EXPECT_NEAR(u.f_max_hz(), 1e-1, 1e-15);
  EXPECT_TRUE(u.identity().empty());  // inline points are in the config's own text
}

// Guards the expression against the parametric power law it writes out: the thermal component
// of configs/instruments/sgrs.yaml, 1e-10 (1e-4/f)^2, evaluated both ways to round-off.
TEST(UserAsd, ExpressionEqualsThePowerLawItSpells) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  const Component& thermal = find(b, "thermal");
  const UserAsd u = read("expression: \"1e-10 * (1e-4 / f)^2\"\n");
  for (double f : log_axis(1e-6, 1.0, 25))
    EXPECT_NEAR(u.at(f) / component_asd(thermal, b.test_mass, b.orbit, f), 1.0, 1e-14) << f;
  const UserAsd nsf = read("expression: \"1e-12 * sqrt(1 + (3e-3 / f)^4)\"\n");
  EXPECT_NEAR(nsf.at(3e-3) / (1e-12 * std::sqrt(2.0)), 1.0, 1e-14);
}

// Guards the table file: comments, a header line, commas or blanks; its identity is its
// contents' hash (another table, another identity), and a bad line is named with its number.
TEST(UserAsd, TableFileWithHeaderAndComments) {
  const auto dir = test::temp_dir("user-asd-table-file");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / "instrument.yaml").string();
  };
  const std::string yaml = write("asd.csv", "# requirement\nfrequency_hz, asd\n1e-4, 1e-10  # low end\n\n1e-2 1e-12\n");
  const UserAsd u = read("file: asd.csv\n", yaml);
  EXPECT_NEAR(u.at(1e-3) / 1e-11, 1.0, 1e-13);
  EXPECT_NE(u.identity().find("sha256"), std::string::npos);
  write("asd.csv", "frequency_hz, asd\n1e-4, 1e-10\n1e-2, 2e-12\n");
  EXPECT_NE(read("file: asd.csv\n", yaml).identity(), u.identity());
  write("bad.csv", "1e-4, 1e-10\n1e-2, 1e-12, 7\n");
  const std::string m = test::input_error_of([&] { read("file: bad.csv\n", yaml); });
  EXPECT_NE(m.find("bad.csv:2"), std::string::npos) << m;
  EXPECT_NE(m.find("3 columns"), std::string::npos) << m;
  write("down.csv", "1e-2, 1e-12\n1e-4, 1e-10\n");
  EXPECT_NE(test::input_error_of([&] { read("file: down.csv\n", yaml); }).find("down.csv:2"), std::string::npos);
}

// Bad input: each names the key and the bad value, and what was expected.
TEST(UserAsd, BadInputIsNamed) {
  auto has = [](const std::string& yaml, const std::string& want) {
    const std::string m = test::input_error_of([&] { read(yaml); });
    EXPECT_NE(m.find(want), std::string::npos) << "for " << yaml << " got: " << m;
  };
  has("points: [[1e-3, 1e-12]]\n", "at least two");
  has("points: [[1e-3, 1e-12], [1e-4, 1e-12]]\n", "strictly increasing");
  has("points: [[1e-3, 1e-12], [1e-2, 0]]\n", "ASD 0");
  has("points: [[1e-3, 1e-12, 5], [1e-2, 1e-12]]\n", "expected [f_hz, asd]");
  has("expression: \"1e-12 * (1 + \"\n", "'1e-12 * (1 + ': ");
  has("expression: \"1e-12 * g\"\n", "'1e-12 * g': ");
  has("expression: \"1e-12 * g\"\n", "at character");
  has("expression: \"1e-12 * log10(f)\"\n", "expected a finite ASD >= 0");
  has("{}\n", "needs one of points, file or expression");
  has("points: [[1e-3, 1e-12], [1e-2, 1e-12]]\nexpression: \"1e-12\"\n", "alternatives");
}

// Guards the per-axis budget: a component on y only enters y's total, not x's or z's
// (root sum of squares per axis, analytic), and the axes are no longer alike; an unknown or
// repeated axis is refused, and so is an axis no component acts on.
TEST(SgrsBudget, ComponentsActOnTheirAxes) {
  const std::string base = "components:\n  - {kind: power_law, name: flat, source: s, level_m_s2_rthz: 3.0e-12}\n";
  const SgrsBudget alike = read_sgrs(config::Node::from_string(base, "acc.yaml"));
  EXPECT_TRUE(alike.axes_alike());
  const SgrsBudget b = read_sgrs(config::Node::from_string(
      base + "  - {kind: user_asd, name: y_only, source: s, axes: [y], points: [[1e-5, 4.0e-12], [1.0, 4.0e-12]]}\n", "acc.yaml"));
  EXPECT_FALSE(b.axes_alike());
  EXPECT_NEAR(total_asd(b, b.orbit, 1e-3, 0), 3e-12, 1e-24);
  EXPECT_NEAR(total_asd(b, b.orbit, 1e-3, 1), 5e-12, 1e-24);
  EXPECT_NEAR(total_asd(b, b.orbit, 1e-3, 2), 3e-12, 1e-24);
  const BudgetCurves c = evaluate(b, b.orbit, {1e-3});
  EXPECT_NEAR(c.total[1][0], 5e-12, 1e-24);
  auto refused = [&](const std::string& yaml, const std::string& want) {
    const std::string m = test::input_error_of([&] { read_sgrs(config::Node::from_string(yaml, "acc.yaml")); });
    EXPECT_NE(m.find(want), std::string::npos) << m;
    EXPECT_NE(m.find("acc.yaml"), std::string::npos) << m;
  };
  refused(base + "  - {kind: power_law, name: w, source: s, axes: [w], level_m_s2_rthz: 1e-12}\n", "'w' is not an axis");
  refused(base + "  - {kind: power_law, name: yy, source: s, axes: [y, y], level_m_s2_rthz: 1e-12}\n", "named twice");
  refused("components:\n  - {kind: power_law, name: xy, source: s, axes: [x, y], level_m_s2_rthz: 1e-12}\n", "axis z");
}

// Guards the LRI's terms of the user's own: added in root sum of squares to the model's range
// noise (analytic), listed after its four terms, and a name that is taken is refused.
TEST(LriModel, UserTermsAddToTheRangeNoise) {
  std::ifstream in(lri_yaml);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const LriModel plain = read_lri(config::Node::from_string(text, "lri.yaml"));
  const LriModel m = read_lri(config::Node::from_string(
      text + "terms:\n  - {name: extra, source: s, expression: \"2e-11\"}\n", "lri.yaml"));
  const double f = 2e-2, x0 = lri_range_asd(plain, 2e5, f);
  EXPECT_NEAR(lri_range_asd(m, 2e5, f) / std::sqrt(x0 * x0 + 4e-22), 1.0, 1e-14);
  const LriCurves c = evaluate_lri(m, 2e5, {f});
  ASSERT_EQ(c.names.size(), 5u);
  EXPECT_EQ(c.names[4], "extra");
  EXPECT_NEAR(c.range_m_rthz[4][0], 2e-11, 1e-25);
  const std::string err = test::input_error_of([&] {
    read_lri(config::Node::from_string(text + "terms:\n  - {name: clock, source: s, expression: \"2e-11\"}\n", "lri.yaml"));
  });
  EXPECT_NE(err.find("'clock' is taken"), std::string::npos) << err;
}

// Acceptance (issue 23): a user ASD table that reproduces the parametric budget gives a noise
// series of the budget's spectrum. The table: the SGRS total of configs/instruments/sgrs.yaml
// (standard shape) at 400 log-spaced points, 1e-6 to 1 Hz; its log-log interpolation is within
// 1e-3 of the budget between them. The series: 2^20 samples at 2 s from the table's filter,
// with a stream of its own (not the parametric series' numbers); its LPSD (J = 60, K_des = 30)
// averaged over 4 neighbouring frequencies lies within 10 % of the parametric budget's ASD
// over 1e-4..0.1 Hz, as tests/sensors/test_noise.cpp asks of the parametric series itself
// (the estimate's scatter, ~1/sqrt(K) per frequency, is ~5 % in ASD after the averaging).
TEST(NoiseGenerator, UserTableOfTheBudgetGivesTheBudgetsSpectrum) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  std::string points = "points: [";
  for (double f : log_axis(1e-6, 1.0, 400)) points += fmt_point(f, total_asd(b, b.orbit, f, 0)) + ", ";
  points.replace(points.size() - 2, 2, "]\n");
  const UserAsd table = read(points);
  for (double f : log_axis(1e-5, 0.25, 333)) EXPECT_NEAR(table.at(f) / total_asd(b, b.orbit, f, 0), 1.0, 1e-3) << f;

  const double dt = 2.0;
  auto filter = std::make_shared<const ShapingFilter>(design_filter([&](double f) { return table.at(f); }, dt, 1e-5));
  const std::vector<double> y = generate(filter, StreamKey{7, "user-table", "A", "sgrs", "x"}, 1L << 20);
  lpsd_check::expect_lpsd_follows(y, dt, [&](double f) { return total_asd(b, b.orbit, f, 0); });
}

}  // namespace
}  // namespace graceloop::sensors
