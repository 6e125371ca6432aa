#include "testing/limits.hpp"

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace graceloop::test {

namespace {

constexpr int kChains = 12;   // enough independent chains to cover the FMA latency (4 cycles) on two pipes
constexpr long kSteps = 20'000'000;

/// kSteps FMAs on each of kChains 4-wide chains; returns their sum so that nothing is dropped.
__attribute__((target("avx2,fma"))) double fma_chains() {
  __m256d acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm256_set1_pd(1.0 + 1e-3 * k);
  const __m256d x = _mm256_set1_pd(0.999999), y = _mm256_set1_pd(1e-7);
  for (long i = 0; i < kSteps; ++i)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm256_fmadd_pd(acc[k], x, y);
  __m256d s = acc[0];
  for (int k = 1; k < kChains; ++k) s = _mm256_add_pd(s, acc[k]);
  alignas(32) double out[4];
  _mm256_store_pd(out, s);
  return out[0] + out[1] + out[2] + out[3];
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

double fma256_peak_gflops() {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return 0.0;
  double best = 1e300;
  volatile double sink = 0;
  for (int pass = 0; pass < 5; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    sink = sink + fma_chains();
    best = std::min(best, seconds(t0));
  }
  return static_cast<double>(kSteps) * kChains * 4 * 2 / best * 1e-9;
}

double triad_gb_s(std::size_t bytes, int passes) {
  const std::size_t n = std::max<std::size_t>(bytes / (3 * sizeof(double)), 64);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  // Enough repetitions per pass that a cache-sized triad takes a few milliseconds.
  const int reps = static_cast<int>(std::max<std::size_t>(1, (std::size_t{1} << 25) / n));
  double best = 1e300;
  const double s = 0.5;
  for (int pass = 0; pass < passes; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) {
      double* __restrict pa = a.data();
      const double* __restrict pb = b.data();
      const double* __restrict pc = c.data();
      for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
      b[r % n] = a[(r * 7) % n];  // a dependence between repetitions, so none is skipped
    }
    best = std::min(best, seconds(t0));
  }
  return static_cast<double>(n) * 3 * sizeof(double) * reps / best * 1e-9;
}

}  // namespace graceloop::test
