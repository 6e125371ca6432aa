// Gaussian noise series with a prescribed one-sided ASD, reproducible and independent of how
// many ranks produce it.
//
// White noise: z_n ~ N(0,1) for every (signed) sample index n of a stream keyed by the seed
// and scenario/satellite/instrument/axis (core/random.hpp: Philox4x64-10, Box-Muller). Any
// sample can be drawn on its own, so a block of the output depends only on its index.
//
// Shaping: a linear-phase FIR filter h of L taps designed by frequency sampling,
// |H(f_k)| = A(max(f_k, f_floor)) / sqrt(2 dt) on f_k = k/(L dt) (so that unit white noise
// filtered by H has one-sided PSD 2 dt |H|^2 = A^2), inverse FFT, centred and Hann-tapered.
// L >= 4 / (f_floor dt), so the filter resolves the spectrum down to f_floor/4; below f_floor
// the target is held flat (the series is stationary, not a random walk). The convolution is
// done by overlap-save with FFTW in fixed global blocks of B = L output samples (FFT length 2L),
// so memory is O(L) whatever the series length, and block k is the same bits on any rank.
#pragma once

#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/random.hpp"

namespace graceloop::sensors {

// The white noise (StreamKey, GaussianStream) is core/random.hpp's.
using graceloop::GaussianStream;
using graceloop::StreamKey;

/// A shaping filter's spectrum, ready for overlap-save.
struct ShapingFilter {
  double sampling_s = 0;   ///< dt [s]
  double f_floor_hz = 0;   ///< target held flat below this [Hz]
  long taps = 0;           ///< L [samples]; also the output block length B
  std::vector<std::complex<double>> spectrum;  ///< r2c of h zero-padded to 2L (unscaled)
  std::vector<double> impulse;                 ///< h_m, output per unit-variance input sample [unit]
};

/// Most taps L a shaping filter may have: 2^24 (its overlap-save FFTs of 2L points take
/// 0.5 GB per series).
inline constexpr long max_filter_taps = 1L << 24;
/// The taps L of the shaping filter at sampling dt and floor f_floor: the power of two at or
/// above 4 / (f_floor dt), at least 64; 2 max_filter_taps stands for any count above the limit.
long filter_taps(double sampling_s, double f_floor_hz);
/// The shortest sampling whose filter fits max_filter_taps at f_floor: 4 / (f_floor_hz
/// max_filter_taps) [s] (0.024 s at the default 1e-5 Hz).
double shortest_sampling_s(double f_floor_hz);

/// Designs the filter for the one-sided ASD `asd(f)` [unit/sqrt(Hz)] at sampling dt (PreconditionError
/// unless dt > 0, 0 < f_floor < 1/(2 dt), filter_taps <= max_taps, and the ASD is finite and
/// >= 0 on the grid; read_noise_settings refuses settings that break them).
ShapingFilter design_filter(const std::function<double(double)>& asd, double sampling_s, double f_floor_hz,
                            long max_taps = max_filter_taps);

/// Produces blocks of one noise series.
class NoiseGenerator {
 public:
  NoiseGenerator(std::shared_ptr<const ShapingFilter> filter, const StreamKey& key);
  ~NoiseGenerator();
  NoiseGenerator(const NoiseGenerator&) = delete;
  NoiseGenerator& operator=(const NoiseGenerator&) = delete;
  /// Output samples [k B, (k+1) B) of the series, B = block_length() [unit]; the same bits in
  /// any order of calls (after block k-1 it draws only the L white samples block k adds).
  std::vector<double> block(long k);
  long block_length() const { return filter_->taps; }

 private:
  struct Fft;
  std::shared_ptr<const ShapingFilter> filter_;
  GaussianStream stream_;
  std::unique_ptr<Fft> fft_;
  std::vector<double> inputs_;  ///< the white inputs of block last_block_ (2L - 1) [1]
  long last_block_ = std::numeric_limits<long>::min();  ///< the block last made (min: none)
};

/// Samples [0, n) of a series, block by block (for tests and small series) [unit].
std::vector<double> generate(const std::shared_ptr<const ShapingFilter>& filter, const StreamKey& key, long n);

}  // namespace graceloop::sensors
