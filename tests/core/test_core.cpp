// Errors, data directory resolution and hashing.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/lagrange.hpp"

#include <cmath>
#include <vector>

using namespace graceloop;

TEST(Hash, Sha256OfKnownStrings) {
  // FIPS 180-2 appendix B.1 test vector, and the hash of the empty string.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

// Guards the piecewise hash (content checksums of files, io/content.hpp): the same digest as
// the whole bytes at once, however they are split.
TEST(Hash, Sha256PiecewiseEqualsWhole) {
  Sha256 h;
  h.update("a");
  h.update("");
  h.update("bc");
  EXPECT_EQ(h.hex(), sha256_hex("abc"));
}

// Guards the documented resolution order (core/datadir.hpp): --data-dir, GRACELOOP_DATA, the
// config's data_dir, then ../shared/data beside the source tree (the source tree as CMake
// passes it to this test, not the library's own copy of it), each naming where it came from.
TEST(DataDir, ResolutionOrder) {
  ::setenv("GRACELOOP_DATA", "/from/env", 1);
  EXPECT_EQ(DataDir::resolve(std::string("/from/option")).root(), "/from/option");
  EXPECT_EQ(DataDir::resolve(std::string("/from/option")).origin(), "--data-dir");
  EXPECT_EQ(DataDir::resolve(std::nullopt, std::string("/from/config")).root(), "/from/env");
  EXPECT_EQ(DataDir::resolve(std::nullopt, std::string("/from/config")).origin(), "GRACELOOP_DATA");
  ::unsetenv("GRACELOOP_DATA");
  EXPECT_EQ(DataDir::resolve(std::nullopt, std::string("/from/config")).root(), "/from/config");
  EXPECT_EQ(DataDir::resolve(std::nullopt, std::string("/from/config")).origin(), "config data_dir");
  const std::filesystem::path beside = std::filesystem::path(GRACELOOP_SOURCE_DIR).parent_path() / "shared" / "data";
  EXPECT_EQ(DataDir::resolve().root().lexically_normal(), beside.lexically_normal());
  EXPECT_EQ(DataDir::resolve(std::nullopt, std::string("")).root().lexically_normal(), beside.lexically_normal());
}

TEST(DataDir, MissingFileSaysWhereAndHow) {
  auto d = DataDir::resolve(std::string("/nonexistent-dir"));
  try {
    d.file("gravity/none.gfc");
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("gravity/none.gfc"), std::string::npos) << m;
    EXPECT_NE(m.find("/nonexistent-dir"), std::string::npos) << m;
    EXPECT_NE(m.find("tools/fetch-data"), std::string::npos) << m;
  }
}

TEST(Error, PreconditionNamesCheckAndFunction) {
  try {
    GRACELOOP_REQUIRE(1 + 1 == 3, "arithmetic");
    FAIL();
  } catch (const PreconditionError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("1 + 1 == 3"), std::string::npos) << m;
    EXPECT_NE(m.find("test_core.cpp"), std::string::npos) << m;
  }
}

TEST(Lagrange, ReproducesPolynomialsOfItsDegreeExactly) {
  // An N-point Lagrange polynomial is exact for polynomials of degree N-1 (and its weights sum
  // to 1): checked for a cubic with 4 points and a degree-7 polynomial with 8 points.
  auto cubic = [](double x) { return 2 - x + 0.5 * x * x - 0.25 * x * x * x; };
  auto w4 = lagrange_weights<4>(1.37);
  double f = 0;
  for (int a = 0; a < 4; ++a) f += w4[static_cast<std::size_t>(a)] * cubic(a);
  EXPECT_NEAR(f, cubic(1.37), 1e-13);
  auto p7 = [](double x) { return std::pow(x - 3.2, 7) / 100; };
  auto w8 = lagrange_weights<8>(3.71);
  double g = 0, sum = 0;
  for (int a = 0; a < 8; ++a) {
    g += w8[static_cast<std::size_t>(a)] * p7(a);
    sum += w8[static_cast<std::size_t>(a)];
  }
  EXPECT_NEAR(g, p7(3.71), 1e-12);
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

// Guards the derivative of a sampled series (the Level-1B export's range and angular
// accelerations): exact for a polynomial of degree 8 at every sample, the ends (one-sided)
// included; for a sinusoid of period 90 s at 5 s, the 8th-order central difference's error
// (omega h)^8 / 630 of the amplitude (analytic: 2.9e-7 of 2 pi / 90) inside.
TEST(Lagrange, DerivativeOfASampledSeries) {
  const double dt = 5.0;
  auto p8 = [](double t) { return std::pow(t / 100 - 0.7, 8) - 3 * t / 100; };
  auto dp8 = [](double t) { return 8 * std::pow(t / 100 - 0.7, 7) / 100 - 0.03; };
  std::vector<double> y;
  for (int i = 0; i < 40; ++i) y.push_back(p8(i * dt));
  const std::vector<double> d = lagrange_derivative<9>(y, dt);
  for (int i = 0; i < 40; ++i) EXPECT_NEAR(d[static_cast<std::size_t>(i)], dp8(i * dt), 1e-12) << i;
  const double w = 2 * M_PI / 90;
  std::vector<double> s;
  for (int i = 0; i < 100; ++i) s.push_back(std::sin(w * i * dt));
  const std::vector<double> ds = lagrange_derivative<9>(s, dt);
  const double bound = std::pow(w * dt, 8) / 630 * w;
  for (int i = 4; i < 96; ++i) EXPECT_LT(std::abs(ds[static_cast<std::size_t>(i)] - w * std::cos(w * i * dt)), 1.2 * bound) << i;
  EXPECT_GT(bound, 1e-9);  // the check is not vacuous: a 4th-order difference would miss it by far
}
