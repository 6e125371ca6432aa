// Test series of the stochastic-model tests: AR(2) x_t = 1.2 x_{t-1} - 0.5 x_{t-2} + w_t plus
// white noise of 0.3, w and the white part standard normal from a fixed seed.
#pragma once

#include <random>
#include <vector>

namespace graceloop::gfr::fixture {

inline std::vector<double> coloured(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  double x1 = 0, x2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double v = 1.2 * x1 - 0.5 * x2 + g(rng);
    x2 = x1;
    x1 = v;
    x[i] = v + 0.3 * g(rng);
  }
  return x;
}

}  // namespace graceloop::gfr::fixture
