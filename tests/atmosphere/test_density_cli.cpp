// End-to-end tests of `graceloop density` (apps/cmd_density.cpp): the batch output against
// the official NRLMSISE-00 test cases, the JSON probe, the space-weather path, and the
// errors for bad input (they must name the bad value and exit 1).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/nrlmsise00.hpp"
#include "testing/testing.hpp"

namespace {

using graceloop::test::data;

struct CliRun {
  int code = -1;
  std::string out;
};

/// Runs graceloop with arguments, stdout and stderr together.
CliRun graceloop(const std::string& args) {
  const std::string cmd = std::string(GRACELOOP_EXE) + " --data-dir " + data().root().string() + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Only the JSON object of an output (logging lines, if any, are dropped).
nlohmann::json json_of(const std::string& out) { return nlohmann::json::parse(out.substr(out.find('{'))); }

// Official cases 0-14 (daily Ap) through --batch: every column in SI against the reference
// listing of testcases.txt (cgs there), 2e-6 relative. Guards the batch column order/units.
TEST(DensityCli, BatchReproducesOfficialCases) {
  GRACELOOP_REQUIRE_DATA("nrlmsise00/testcases.txt");
  std::ifstream in(data().file("nrlmsise00/testcases.txt"));
  std::string line;
  int section = 0;
  std::ostringstream batch;
  std::vector<std::vector<double>> expected;
  while (std::getline(in, line)) {
    if (line.rfind("INPUTS", 0) == 0) { section = 1; continue; }
    if (line.rfind("EXPECTED", 0) == 0) { section = 2; continue; }
    if (line.empty() || line[0] == '#' || section == 0) continue;
    std::istringstream w(line);
    int k;
    w >> k;
    if (k > 14) continue;  // 15, 16 need the Ap array (covered by test_atmosphere)
    if (section == 1) {
      double v[9];
      for (double& x : v) w >> x;
      batch << 2008000 + static_cast<long>(v[0]);
      for (int i = 1; i < 9; ++i) batch << " " << v[i];
      batch << "\n";
    } else {
      std::vector<double> e(11);
      for (double& x : e) w >> x;
      for (int i = 0; i < 9; ++i) e[i] *= (i == 5 ? 1e3 : 1e6);  // cgs -> SI
      expected.push_back(e);
    }
  }
  const auto file = graceloop::test::temp_dir("density_batch") / "cases.txt";
  std::ofstream(file) << batch.str();
  const CliRun r = graceloop("density --model nrlmsise00 --batch " + file.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream out(r.out);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    for (int i = 0; i < 11; ++i) {
      double v = 0;
      ASSERT_TRUE(out >> v) << "case " << k;
      if (expected[k][i] == 0) EXPECT_EQ(v, 0.0) << k << " " << i;
      else EXPECT_LE(std::abs(v / expected[k][i] - 1), 2e-6) << "case " << k << " column " << i;
    }
  }
}

/// The lines of reference_high_ap.txt (inputs before '|', 11 SI outputs after it).
std::vector<std::string> high_ap_lines() {
  std::ifstream in(data().file("nrlmsise00/reference_high_ap.txt"));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

/// The library's gtd7 for a line's 16 inputs (the test of the values against the official
/// Fortran is Nrlmsise00.HighApReferenceAgreesTo1e5PlusItsRounding).
std::array<double, 11> library_values(const graceloop::atmosphere::Nrlmsise00& model, const std::string& line) {
  std::istringstream w(line.substr(0, line.find('|')));
  double v[16];
  for (double& x : v) w >> x;
  graceloop::atmosphere::Nrlmsise00Input in;
  in.day_of_year = static_cast<int>(static_cast<long>(v[0]) % 1000);
  in.ut_s = v[1], in.alt_km = v[2], in.lat_deg = v[3], in.lon_deg = v[4], in.lst_h = v[5], in.f107a_sfu = v[6], in.f107_sfu = v[7];
  for (int i = 0; i < 7; ++i) in.ap[static_cast<std::size_t>(i)] = v[8 + i];
  const auto o = model.gtd7(in, graceloop::atmosphere::Nrlmsise00Switches().with(9, static_cast<int>(v[15])));
  return {o.he_m3, o.o_m3, o.n2_m3, o.o2_m3, o.ar_m3, o.rho_kg_m3, o.h_m3, o.n_m3, o.anomalous_o_m3, o.t_exo_k, o.t_alt_k};
}

// The 240 high-Ap points (reference_high_ap.txt; daily Ap and 7-element Ap arrays, switch 9
// per line) through --batch, which reads the file as it is (16 inputs, '|' ends them), and
// three of them through the single-point paths --ap (daily) and --ap-array: every output
// equal to the library's (printed with 17 digits), so the command adds nothing to the
// library's agreement with the official Fortran. Guards the 16-field batch format.
TEST(DensityCli, HighApReferenceThroughBatchAndApArray) {
  GRACELOOP_REQUIRE_DATA("nrlmsise00/nrlmsise00_coefficients.txt");
  GRACELOOP_REQUIRE_DATA("nrlmsise00/reference_high_ap.txt");
  const auto model = graceloop::atmosphere::Nrlmsise00::load(data().file("nrlmsise00/nrlmsise00_coefficients.txt"));
  const auto lines = high_ap_lines();
  ASSERT_EQ(lines.size(), 240u);
  const CliRun r = graceloop("density --batch " + data().file("nrlmsise00/reference_high_ap.txt").string());
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 2000);
  std::istringstream out(r.out);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto want = library_values(model, lines[k]);
    for (int i = 0; i < 11; ++i) {
      double v = 0;
      ASSERT_TRUE(out >> v) << "point " << k;
      EXPECT_EQ(v, want[static_cast<std::size_t>(i)]) << "point " << k << " column " << i;
    }
  }
  const char* keys[11] = {"He", "O", "N2", "O2", "Ar", "rho", "H", "N", "anomO", "Tinf", "Talt"};
  for (std::size_t k : {0u, 1u, 3u}) {  // first daily point (Ap 377, 120 km), first two Ap-array points
    std::istringstream w(lines[k].substr(0, lines[k].find('|')));
    double v[16];
    for (double& x : v) w >> x;
    std::ostringstream args;
    args.precision(17);
    args << "density --iyd " << static_cast<long>(v[0]) << " --sec " << v[1] << " --alt-km " << v[2] << " --lat-deg " << v[3]
         << " --lon-deg " << v[4] << " --lst-h " << v[5] << " --f107a " << v[6] << " --f107 " << v[7];
    if (v[15] == -1) {
      args << " --ap-array " << v[8];
      for (int i = 9; i < 15; ++i) args << "," << v[i];
    } else {
      args << " --ap " << v[8];
    }
    const CliRun p = graceloop(args.str());
    ASSERT_EQ(p.code, 0) << args.str() << "\n" << p.out;
    const auto j = json_of(p.out);
    const auto want = library_values(model, lines[k]);
    for (int i = 0; i < 11; ++i) EXPECT_EQ(j[keys[i]].get<double>(), want[static_cast<std::size_t>(i)]) << "point " << k << " " << keys[i];
  }
  // a bad sw9 in a 16-field line names the file, line and value
  const auto bad = graceloop::test::temp_dir("density_bad_sw9") / "sw9.txt";
  std::ofstream(bad) << lines[0].substr(0, lines[0].find('|') - 1) << "3\n";
  const CliRun e = graceloop("density --batch " + bad.string());
  EXPECT_EQ(e.code, 1) << e.out;
  EXPECT_NE(e.out.find("sw9.txt:1"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("sw9 3"), std::string::npos) << e.out;
}

// The JSON probe: case 0 of the official set, keys and SI values (He 6.665177e5 cm^-3).
TEST(DensityCli, JsonProbe) {
  GRACELOOP_REQUIRE_DATA("nrlmsise00/nrlmsise00_coefficients.txt");
  const CliRun r = graceloop("density --model nrlmsise00 --iyd 2008172 --sec 29000 --alt-km 400 --lat-deg 60 "
                          "--lon-deg -70 --lst-h 16 --f107a 150 --f107 150 --ap 4");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = json_of(r.out);
  EXPECT_NEAR(j["He"].get<double>(), 6.665177e11, 1e-6 * 6.665177e11);
  EXPECT_NEAR(j["rho"].get<double>(), 4.074714e-12, 2e-6 * 4.074714e-12);
  EXPECT_NEAR(j["Tinf"].get<double>(), 1250.540, 2e-6 * 1250.54);
  for (const char* k : {"O", "N2", "O2", "Ar", "H", "N", "anomO", "Talt", "rho_gtd7d"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["rho_gtd7d"].get<double>(), j["rho"].get<double>());
  // Ap history array (official case 15)
  const CliRun h = graceloop("density --iyd 172 --sec 29000 --alt-km 400 --lat-deg 60 --lon-deg -70 --lst-h 16 "
                          "--f107a 150 --f107 150 --ap-array 100,100,100,100,100,100,100");
  ASSERT_EQ(h.code, 0) << h.out;
  EXPECT_NEAR(json_of(h.out)["He"].get<double>(), 5.196477e11, 1e-6 * 5.196477e11);
}

// --date takes the indices from the space-weather file (2008-01-05: F10.7 of 01-04 = 79.0,
// 81-day average 75.2, daily Ap 19, read by hand from the file).
TEST(DensityCli, DateUsesSpaceWeather) {
  GRACELOOP_REQUIRE_DATA("spaceweather/SpaceWeather-All-v1.2.txt");
  GRACELOOP_REQUIRE_DATA("nrlmsise00/nrlmsise00_coefficients.txt");
  const CliRun r = graceloop("density --date 2008-01-05T12:00:00 --lat-deg 0 --lon-deg 15 --alt-km 480");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto in = json_of(r.out)["input"];
  EXPECT_EQ(in["f107"].get<double>(), 79.0);
  EXPECT_EQ(in["f107a"].get<double>(), 75.2);
  EXPECT_EQ(in["ap"][0].get<double>(), 19.0);
  EXPECT_EQ(in["day_of_year"].get<int>(), 5);
  EXPECT_NEAR(in["lst_h"].get<double>(), 13.0, 1e-12);
}

// Bad input: exit code 1 and a message naming the problem (each run costs ~0.5 s of MPI
// start-up, so only the command-level checks; the library tests cover the rest).
TEST(DensityCli, BadInputIsAClearError) {
  GRACELOOP_REQUIRE_DATA("nrlmsise00/nrlmsise00_coefficients.txt");
  GRACELOOP_REQUIRE_DATA("spaceweather/SpaceWeather-All-v1.2.txt");
  const std::string point = "density --iyd 2008041 --sec 0 --lat-deg 0 --lon-deg 0 --f107a 150 --f107 150 --ap 4 ";
  struct Case {
    std::string args, needle;
  };
  const auto batch = graceloop::test::temp_dir("density_bad") / "bad.txt";
  std::ofstream(batch) << "2008041 0 400 0 0 0 150 150 4\n2008041 0 4OO 0 0 0 150 150 4\n";
  const auto sw = graceloop::test::temp_dir("density_badsw") / "sw.txt";
  std::ofstream(sw) << "BEGIN OBSERVED\n2008 01 01 2380 13 17 17  7 10  7  7  7 10  80   6   6   3   4   3\nEND OBSERVED\n";
  for (const Case& c : {Case{point + "--alt-km -5", "altitude -5"},
                        Case{point + "--alt-km 400 --switch 3=7", "unknown switch value 7"},
                        Case{"density --batch " + batch.string(), "bad.txt:2"},
                        Case{"density --date 1950-01-01T00:00 --lat-deg 0 --lon-deg 0 --alt-km 400", "outside the space weather file"},
                        Case{"density --date 2008-01-05 --lat-deg 0 --lon-deg 0 --alt-km 400 --space-weather " + sw.string(), "sw.txt:2"},
                        Case{"density --model harris-priester --alt-km 50", "needs >= 100 km"}}) {
    const CliRun r = graceloop(c.args);
    EXPECT_EQ(r.code, 1) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.args << "\n" << r.out;
  }
  // outside the file with explicit constants: works and says so
  const CliRun r = graceloop("density --date 2051-01-01T00:00 --lat-deg 0 --lon-deg 0 --alt-km 400 --outside-f107 140 --outside-ap 9");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(json_of(r.out)["input"]["space_weather"]["source"], "constant");
}

// Harris-Priester on the same command: table values at 480 km (M&G Table 3.8) and a bulge
// density between them; with the Sun in the point's direction turned by -30 deg: rho_max.
TEST(DensityCli, HarrisPriester) {
  const CliRun r = graceloop("density --model harris-priester --alt-km 480 --date 2008-01-15T12:00 --lat-deg 0 --lon-deg 30");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = json_of(r.out);
  EXPECT_DOUBLE_EQ(j["rho_min"].get<double>(), 0.5474e-12);
  EXPECT_DOUBLE_EQ(j["rho_max"].get<double>(), 2.612e-12);
  EXPECT_GT(j["rho"].get<double>(), j["rho_min"].get<double>());
  EXPECT_LT(j["rho"].get<double>(), j["rho_max"].get<double>());
  const CliRun a = graceloop("density --model harris-priester --alt-km 480 --lat-deg 0 --ra-deg 100 --sun-ra-deg 70 --sun-dec-deg 0");
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NEAR(json_of(a.out)["rho"].get<double>(), 2.612e-12, 1e-20);
}

}  // namespace
