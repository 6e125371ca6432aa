#include "sensors/noise.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace graceloop::sensors {

namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

}  // namespace

long filter_taps(double dt, double f_floor) {
  const double need = 4.0 / (f_floor * dt);
  long n = 64;
  while (static_cast<double>(n) < need && n <= max_filter_taps) n *= 2;
  return n;
}

double shortest_sampling_s(double f_floor) { return 4.0 / (f_floor * static_cast<double>(max_filter_taps)); }

ShapingFilter design_filter(const std::function<double(double)>& asd, double dt, double f_floor, long max_taps) {
  GRACELOOP_REQUIRE(dt > 0, "sampling interval must be positive");
  GRACELOOP_REQUIRE(f_floor > 0 && f_floor < 0.5 / dt, "f_floor must be in (0, Nyquist)");
  ShapingFilter f;
  f.sampling_s = dt;
  f.f_floor_hz = f_floor;
  f.taps = filter_taps(dt, f_floor);
  GRACELOOP_REQUIRE(f.taps <= max_taps, "shaping filter would need more than max_taps taps: raise f_floor");
  const long L = f.taps, bins = L / 2 + 1;

  // Zero-phase frequency samples -> real even impulse response (c2r), then centre and taper.
  std::unique_ptr<fftw_complex, FftwFree> H(fftw_alloc_complex(bins));
  std::unique_ptr<double, FftwFree> h(fftw_alloc_real(L));
  for (long k = 0; k < bins; ++k) {
    const double fk = static_cast<double>(k) / (static_cast<double>(L) * dt);
    const double a = asd(std::max(fk, f_floor));
    GRACELOOP_REQUIRE(std::isfinite(a) && a >= 0, "target ASD must be finite and >= 0");
    H.get()[k][0] = a / std::sqrt(2.0 * dt);
    H.get()[k][1] = 0;
  }
  fftw_plan p = fftw_plan_dft_c2r_1d(static_cast<int>(L), H.get(), h.get(), FFTW_ESTIMATE);
  fftw_execute(p);
  fftw_destroy_plan(p);
  f.impulse.resize(L);
  for (long m = 0; m < L; ++m) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(L)));
    f.impulse[m] = h.get()[(m + L / 2) % L] / static_cast<double>(L) * w;
  }

  // Spectrum of h zero-padded to 2L for overlap-save.
  const long n2 = 2 * L, bins2 = L + 1;
  std::unique_ptr<double, FftwFree> in(fftw_alloc_real(n2));
  std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(bins2));
  for (long m = 0; m < n2; ++m) in.get()[m] = m < L ? f.impulse[m] : 0.0;
  fftw_plan q = fftw_plan_dft_r2c_1d(static_cast<int>(n2), in.get(), out.get(), FFTW_ESTIMATE);
  fftw_execute(q);
  fftw_destroy_plan(q);
  f.spectrum.resize(bins2);
  for (long k = 0; k < bins2; ++k) f.spectrum[k] = {out.get()[k][0], out.get()[k][1]};
  return f;
}

/// FFTW buffers and plans of one generator (2L real, L+1 complex).
struct NoiseGenerator::Fft {
  explicit Fft(long n2) : n(n2), real(fftw_alloc_real(n2)), spec(fftw_alloc_complex(n2 / 2 + 1)) {
    forward = fftw_plan_dft_r2c_1d(static_cast<int>(n), real.get(), spec.get(), FFTW_ESTIMATE);
    backward = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec.get(), real.get(), FFTW_ESTIMATE);
  }
  ~Fft() {
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
  }
  long n;
  std::unique_ptr<double, FftwFree> real;
  std::unique_ptr<fftw_complex, FftwFree> spec;
  fftw_plan forward, backward;
};

NoiseGenerator::NoiseGenerator(std::shared_ptr<const ShapingFilter> filter, const StreamKey& key)
    : filter_(std::move(filter)), stream_(key), fft_(std::make_unique<Fft>(2 * filter_->taps)) {}

NoiseGenerator::~NoiseGenerator() = default;

std::vector<double> NoiseGenerator::block(long k) {
  const long L = filter_->taps, n2 = 2 * L;
  // Overlap-save: inputs z[kB-(L-1) .. kB+L-1] (2L-1 samples), outputs at circular indices L-1 .. 2L-2.
  // After block k-1 the first L-1 of them are its last L-1: only the L new ones are drawn.
  std::vector<double>& z = inputs_;
  if (k == last_block_ + 1) {
    std::copy(z.begin() + L, z.end(), z.begin());
    const std::vector<double> fresh = stream_.samples(static_cast<std::int64_t>(k) * L, L);
    std::copy(fresh.begin(), fresh.end(), z.begin() + (L - 1));
  } else {
    z = stream_.samples(static_cast<std::int64_t>(k) * L - (L - 1), 2 * L - 1);
  }
  last_block_ = k;
  double* r = fft_->real.get();
  for (long i = 0; i < 2 * L - 1; ++i) r[i] = z[i];
  r[n2 - 1] = 0.0;
  fftw_execute(fft_->forward);
  fftw_complex* s = fft_->spec.get();
  for (long i = 0; i <= L; ++i) {
    const std::complex<double> v = std::complex<double>(s[i][0], s[i][1]) * filter_->spectrum[i];
    s[i][0] = v.real();
    s[i][1] = v.imag();
  }
  fftw_execute(fft_->backward);
  std::vector<double> y(static_cast<std::size_t>(L));
  const double scale = 1.0 / static_cast<double>(n2);
  for (long j = 0; j < L; ++j) y[j] = r[L - 1 + j] * scale;
  return y;
}

std::vector<double> generate(const std::shared_ptr<const ShapingFilter>& filter, const StreamKey& key, long n) {
  NoiseGenerator g(filter, key);
  std::vector<double> y;
  y.reserve(static_cast<std::size_t>(n));
  for (long k = 0; static_cast<long>(y.size()) < n; ++k) {
    const std::vector<double> b = g.block(k);
    const long take = std::min<long>(static_cast<long>(b.size()), n - static_cast<long>(y.size()));
    y.insert(y.end(), b.begin(), b.begin() + take);
  }
  return y;
}

}  // namespace graceloop::sensors
