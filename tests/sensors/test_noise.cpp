// Noise series: counter-based streams, block independence, and the spectrum of a generated
// series against its target ASD (estimated with LPSD); the noise settings reader.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/config.hpp"
#include "sensors/noise.hpp"
#include "sensors/settings.hpp"
#include "sensors/sgrs.hpp"
#include "lpsd_check.hpp"

namespace graceloop::sensors {
namespace {

const std::filesystem::path sgrs_yaml = std::filesystem::path(GRACELOOP_SOURCE_DIR) / "configs/instruments/sgrs.yaml";
const StreamKey key{42, "standard", "A", "sgrs", "x"};

// Guards the counter-based generator: a sample depends only on (key, index), so any split of
// the index range gives the same bits; other axes/seeds give other numbers; N(0,1) moments
// within 5 sigma over 2^17 samples (sigma of the mean 1/sqrt(n), of the variance sqrt(2/n)).
TEST(GaussianStream, ReproducibleBySampleIndex) {
  const GaussianStream s(key);
  const std::vector<double> all = s.samples(-7, 40);
  const std::vector<double> part = s.samples(6, 13);
  for (int i = 0; i < 13; ++i) EXPECT_EQ(part[i], all[13 + i]);
  EXPECT_EQ(GaussianStream(key).samples(-7, 40), all);
  StreamKey other = key;
  other.axis = "y";
  EXPECT_NE(GaussianStream(other).samples(-7, 40), all);
  other = key;
  other.seed = 43;
  EXPECT_NE(GaussianStream(other).samples(-7, 40), all);
  const long n = 1 << 17;
  const std::vector<double> z = s.samples(0, n);
  const double mean = std::accumulate(z.begin(), z.end(), 0.0) / n;
  double var = 0;
  for (double v : z) var += (v - mean) * (v - mean);
  var /= n;
  EXPECT_LT(std::abs(mean), 5 / std::sqrt(double(n)));
  EXPECT_LT(std::abs(var - 1), 5 * std::sqrt(2.0 / n));
}

// Guards rank independence at the library level: blocks computed by separate generators in
// any order equal the series generated in one go, bit for bit; and a generator that reuses
// the previous block's white inputs (block k after k-1) gives the bits of one that draws all.
TEST(NoiseGenerator, BlocksIndependentOfOrder) {
  auto asd = [](double f) { return 1e-12 * std::sqrt(1 + std::pow(1e-3 / f, 4)); };
  auto filter = std::make_shared<const ShapingFilter>(design_filter(asd, 5.0, 1e-4));
  const long B = filter->taps, n = 3 * B + 17;
  const std::vector<double> y = generate(filter, key, n);
  NoiseGenerator g2(filter, key);
  const std::vector<double> b2 = g2.block(2);
  NoiseGenerator g0(filter, key);
  const std::vector<double> b0 = g0.block(0);
  for (long j = 0; j < B; ++j) {
    EXPECT_EQ(b0[j], y[j]);
    EXPECT_EQ(b2[j], y[2 * B + j]);
  }
  const std::vector<double> b3 = g2.block(3);  // after block 2: reuses its inputs
  for (long j = 0; j < 17; ++j) EXPECT_EQ(b3[j], y[3 * B + j]);
  const std::vector<double> b1 = g2.block(1);  // backwards: draws all its inputs
  const std::vector<double> b2_again = g2.block(2);
  for (long j = 0; j < B; ++j) {
    EXPECT_EQ(b1[j], y[B + j]);
    EXPECT_EQ(b2_again[j], y[2 * B + j]);
  }
}

// Guards the filter normalisation on a white target: the filter is then a scaled delta and
// the series is A/sqrt(2 dt) z, whose one-sided PSD 2 dt var = A^2 (analytic).
TEST(NoiseGenerator, WhiteTargetGivesScaledWhiteNoise) {
  const double A = 3e-12, dt = 5.0;
  auto filter = std::make_shared<const ShapingFilter>(design_filter([&](double) { return A; }, dt, 1e-3));
  const std::vector<double> y = generate(filter, key, 5000);
  const std::vector<double> z = GaussianStream(key).samples(-(filter->taps / 2), 5000);
  for (int i = 0; i < 5000; i += 499) EXPECT_NEAR(y[i], A / std::sqrt(2 * dt) * z[i], 1e-12 * A);
}

// Acceptance: a generated series' LPSD lies within 10% of its target ASD over 1e-4..0.1 Hz.
// Target: the SGRS total for the standard shape (1/f^2 thermal below 2 mHz, actuation plateau,
// readout rise). Series: 2^20 samples at 2 s (24 days); LPSD J = 60, K_des = 30. Each check
// averages the PSD ratio over 4 neighbouring frequencies to tame the estimator's scatter
// (~1/sqrt(K) per frequency); a shaping error of 10% in ASD would fail it.
TEST(NoiseGenerator, GeneratedSeriesMatchesTargetAsd) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  const OrbitConditions o = b.orbit;
  auto asd = [&](double f) { return total_asd(b, o, f, 0); };
  const double dt = 2.0;
  auto filter = std::make_shared<const ShapingFilter>(design_filter(asd, dt, 1e-5));
  const std::vector<double> y = generate(filter, key, 1L << 20);
  lpsd_check::expect_lpsd_follows(y, dt, asd);
}

// Bad input: the settings reader needs a seed, and says so with the file and the key.
TEST(NoiseSettings, SeedMissingIsClearError) {
  try {
    read_noise_settings(config::Node::from_string("scenario: standard\nsampling_s: 5\n", "noise.yaml"));
    FAIL() << "missing seed accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("seed"), std::string::npos) << m;
    EXPECT_NE(m.find("noise.yaml"), std::string::npos) << m;
  }
  EXPECT_THROW(read_noise_settings(config::Node::from_string("scenario: s\nseed: -4\n", "noise.yaml")), InputError);
  EXPECT_THROW(read_noise_settings(config::Node::from_string("scenario: s\nseed: 1\nf_floor_hz: 0.5\n", "noise.yaml")),
               InputError);
}

// Guards the defaults and relative-path resolution of the settings (documented in docs/sensors.md).
TEST(NoiseSettings, DefaultsAndRelativePaths) {
  const NoiseSettings s = read_noise_settings(config::Node::from_string("scenario: standard\nseed: 7\n", "noise.yaml"));
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.samples(), 518400);  // one month at 5 s
  EXPECT_EQ(s.satellites, (std::vector<std::string>{"A", "B"}));
  EXPECT_FALSE(s.orbit.has_value());
}

}  // namespace
}  // namespace graceloop::sensors
