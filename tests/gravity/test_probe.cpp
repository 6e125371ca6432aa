// The probe command `graceloop gravity` (a contract other checks rely on), run as a program:
// --points output (10 numbers per line, %.17g, SI) and --itrf JSON against GeographicLib and
// the library at the same epoch; and its errors (degree above the model's, a bad points line).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "gravity/field.hpp"
#include "reference.hpp"
#include "testing/testing.hpp"

namespace graceloop::gravity {
namespace {

struct ProbeRun {
  int rc;
  std::string out;
};
ProbeRun run(const std::string& args) {
  // stderr joins stdout for the error messages; --log-level warn keeps the info lines (the
  // gravity kernels' path) out of the output parsed.
  const std::string cmd = std::string(GRACELOOP_EXE) + " --log-level warn --data-dir " +
                          graceloop::test::data().root().string() + " gravity " + args + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), f)) out += buf.data();
  const int status = pclose(f);
  return {WEXITSTATUS(status), out};
}

const std::string kModel = "--model gravity/eigen-6s.gfc --max-degree 90 --epoch 2008-01-08T00:00:00";
// 2008-01-08T00:00:00 UTC in TT: + 33 s (TAI-UTC) + 32.184 s
constexpr double kEpochMjdTt = 54473.0 + 65.184 / 86400.0;

// Guards the --points contract: one line of V ax ay az Txx Txy Txz Tyy Tyz Tzz per point in
// full precision; V and a equal GeographicLib's (independent) to 1e-13, T the library's.
TEST(Probe, PointsOutputMatchesReferences) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto pts = test::random_points(20, 6.7e6, 7.2e6, 4u);
  const auto file = graceloop::test::temp_dir("probe") / "points.txt";
  {
    std::ofstream o(file);
    o.precision(17);
    o << "# x y z [m]\n";
    for (const auto& p : pts) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  const ProbeRun r = run(kModel + " --points " + file.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto cf = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 90).at_epoch_mjd_tt(kEpochMjdTt);
  const SphericalHarmonicField field(cf);
  const test::GeographicLibField ref(cf);
  std::istringstream in(r.out);
  for (const auto& p : pts) {
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream ls(line);
    std::array<double, 10> v{};
    for (double& x : v) ASSERT_TRUE(ls >> x) << line;
    const auto want = ref(p);
    const auto g = field.gravity_gradient(p);
    EXPECT_NEAR(v[0], want.potential_m2_s2, 1e-13 * want.potential_m2_s2);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[1 + i], want.acceleration_m_s2(i), 1e-13 * want.acceleration_m_s2.norm());
    const double t[6] = {g.gradient_itrf_1_s2(0, 0), g.gradient_itrf_1_s2(0, 1), g.gradient_itrf_1_s2(0, 2),
                         g.gradient_itrf_1_s2(1, 1), g.gradient_itrf_1_s2(1, 2), g.gradient_itrf_1_s2(2, 2)};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(v[4 + i], t[i]);  // %.17g round-trips exactly
  }
}

// Guards the --itrf JSON contract (keys, units in names, 3x3 gradient) at the north pole.
TEST(Probe, ItrfPrintsJson) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const ProbeRun r = run(kModel + " --itrf 0,0,7000000");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto cf = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 90).at_epoch_mjd_tt(kEpochMjdTt);
  const auto want = test::GeographicLibField(cf)(Eigen::Vector3d(0, 0, 7e6));
  EXPECT_NEAR(j["potential_m2_s2"].template get<double>(), want.potential_m2_s2, 1e-13 * want.potential_m2_s2);
  EXPECT_NEAR(j["acceleration_m_s2"][2].template get<double>(), want.acceleration_m_s2.z(), 1e-13 * 8.2);
  ASSERT_EQ(j["gradient_1_s2"].size(), 3u);
  EXPECT_EQ(j["gradient_1_s2"][1].size(), 3u);
}

// Guards the errors of the contract: a degree above the model's and a malformed points line
// end with exit code 1 and a message naming the place.
TEST(Probe, RejectsBadInput) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const ProbeRun high = run("--model gravity/eigen-6s.gfc --max-degree 241 --epoch 2008-01-08T00:00:00 --itrf 0,0,7e6");
  EXPECT_EQ(high.rc, 1);
  EXPECT_NE(high.out.find("requested degree 241 exceeds the model's max_degree 240"), std::string::npos) << high.out;
  const auto file = graceloop::test::temp_dir("probe_bad") / "points.txt";
  std::ofstream(file) << "7e6 0 0\n7e6 0\n";
  const ProbeRun bad = run(kModel + " --points " + file.string());
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.out.find(file.string() + ":2"), std::string::npos) << bad.out;
  const ProbeRun epoch = run("--model gravity/eigen-6s.gfc --epoch 2008-13-08T00:00:00 --itrf 0,0,7e6");
  EXPECT_EQ(epoch.rc, 1);
  EXPECT_NE(epoch.out.find("--epoch"), std::string::npos) << epoch.out;
}

// Guards --tides and --tides-only: the field with the tides minus the field without them is the
// tidal part alone (to the round-off of the 6e7 m^2/s^2 potential), at the surface and at
// 490 km; the solid Earth tide's part at the surface is of its known size (0.1-10 m^2/s^2:
// k2 times a tide-generating potential of up to ~5 m^2/s^2); the ocean model is used to its
// full degree 100 even with --max-degree 30; an unknown tide is refused naming the option.
TEST(Probe, TidesAddToTheFieldAndAloneAreTheDifference) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  const std::string model = "--model gravity/eigen-6s.gfc --max-degree 30 --epoch 2008-01-08T06:00:00";
  auto potential = [&](const std::string& args, const std::string& point) {
    const ProbeRun r = run(model + " " + args + " --itrf " + point);
    EXPECT_EQ(r.rc, 0) << r.out;
    return nlohmann::json::parse(r.out);
  };
  for (const std::string point : {"6378137,0,0", "0,4000000,5574000", "-4000000,-3000000,-4416000"}) {
    const auto plain = potential("", point), with = potential("--tides solid_earth,ocean,pole", point);
    const auto only = potential("--tides solid_earth,ocean,pole --tides-only", point);
    const double u = plain["potential_m2_s2"].get<double>(), dt = only["potential_m2_s2"].get<double>();
    EXPECT_NEAR(with["potential_m2_s2"].get<double>() - u, dt, 1e-15 * u * 8) << point;
    EXPECT_GT(std::abs(dt), 1e-3) << point;
    EXPECT_EQ(with["max_degree"].get<int>(), 100);
    EXPECT_EQ(only["tides"].get<std::string>(), "solid_earth,ocean,pole (only)");
  }
  const double solid = potential("--tides solid_earth --tides-only", "6378137,0,0")["potential_m2_s2"].get<double>();
  EXPECT_GT(std::abs(solid), 0.1);
  EXPECT_LT(std::abs(solid), 10.0);
  const ProbeRun bogus = run(model + " --tides solid_earth,lunar --itrf 7e6,0,0");
  EXPECT_EQ(bogus.rc, 1);
  EXPECT_NE(bogus.out.find("--tides"), std::string::npos) << bogus.out;
  EXPECT_NE(bogus.out.find("lunar"), std::string::npos) << bogus.out;
}

}  // namespace
}  // namespace graceloop::gravity
