// Benchmark: the noise series of a month (3-axis SGRS noise for A and B plus the LRI, the
// configs/instruments budgets) made in this process, against its limits measured in the same
// run (docs/performance.md, "Benchmarks and their limits"):
//  - its primitives: per block of B = L outputs and per column, L new Philox draws (2L - 1 for
//    the first) and one r2c + c2r pair of FFTW of 2L points (sensors/noise.hpp's overlap-save)
//    timed alone;
//  - FFTW's best plan for that transform (FFTW_MEASURE) against the generator's FFTW_ESTIMATE;
//  - the FFT pair's flop rate (5 N log2 N, the conventional count for a real transform pair)
//    against the 256-bit FMA peak of the core (testing/limits.hpp);
//  - the file: write_noise's whole time against the generation, a plain write of the same bytes
//    to the same folder and the file's content checksum (io/content.hpp: read back, SHA-256).
// Usage: bench_noise [--sampling S] [--days D] [--dir FOLDER]   (one rank; prints a table)
#include <fftw3.h>
#include <hdf5.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/log.hpp"
#include "core/random.hpp"
#include "io/content.hpp"
#include "parallel/mpi.hpp"
#include "sensors/noise.hpp"
#include "sensors/noise_file.hpp"
#include "testing/limits.hpp"

using namespace graceloop;

namespace {

using Clock = std::chrono::steady_clock;

/// Best of `passes` wall times of f() [s].
double best_of(int passes, const std::function<void()>& f) {
  double best = 1e300;
  for (int p = 0; p < passes; ++p) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

/// Time of `reps` r2c + c2r pairs of n points with plans made by `flags` [s] (best of 3).
double fft_pairs_s(long n, long reps, unsigned flags) {
  std::unique_ptr<double, FftwFree> real(fftw_alloc_real(n));
  std::unique_ptr<fftw_complex, FftwFree> spec(fftw_alloc_complex(n / 2 + 1));
  fftw_plan fwd = fftw_plan_dft_r2c_1d(static_cast<int>(n), real.get(), spec.get(), flags);
  fftw_plan bwd = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec.get(), real.get(), flags);
  for (long i = 0; i < n; ++i) real.get()[i] = std::sin(0.001 * static_cast<double>(i));
  const double t = best_of(3, [&] {
    for (long r = 0; r < reps; ++r) {
      fftw_execute(fwd);
      fftw_execute(bwd);
      for (long i = 0; i < n; ++i) real.get()[i] *= 1.0 / static_cast<double>(n);
    }
  });
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(bwd);
  return t;
}

std::string settings_text(double sampling_s, double days) {
  const std::string instruments = std::string(GRACELOOP_SOURCE_DIR) + "/configs/instruments/";
  return "scenario: bench\nseed: 1\nsampling_s: " + std::to_string(sampling_s) + "\nduration_s: " + std::to_string(days * 86400.0) +
         "\nf_floor_hz: 1.0e-5\naccelerometer: " + instruments + "sgrs.yaml\nlri: " + instruments + "lri_2033.yaml\n";
}

}  // namespace

int main(int argc, char** argv) {
  parallel::Environment env(argc, argv);
  const parallel::Comm world = parallel::Comm::world();
  double sampling_s = 5, days = 30;
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--sampling") sampling_s = std::stod(v);
    else if (a == "--days") days = std::stod(v);
    else if (a == "--dir") dir = v;
  }
  const sensors::NoiseJob job = sensors::noise_job(config::Node::from_string(settings_text(sampling_s, days), "bench.yaml"), "");
  const long n = job.spec.settings.samples();
  const long L = sensors::filter_taps(sampling_s, job.spec.settings.f_floor_hz), n2 = 2 * L;
  const long blocks = (n + L - 1) / L, columns = 3 * static_cast<long>(job.spec.settings.satellites.size()) + 1;
  const double bytes = static_cast<double>(n) * static_cast<double>(columns) * 8.0;

  double sink = 0;
  // The file as the stage writes it (design, generation, targets, attributes, checksum, rename).
  const std::filesystem::path out = dir / ("bench_noise_" + std::to_string(::getpid()) + ".h5");
  const double t_file = best_of(3, [&] {
    std::filesystem::remove(out);
    sensors::write_noise(job, out, world);
  });
  // What sealing it costs: its content read back and hashed (io/content.hpp).
  const double t_content = best_of(3, [&] {
    const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    sink += static_cast<double>(io::content_sha256(f, out).size());
    H5Fclose(f);
  });
  std::filesystem::remove(out);

  // The filters, and the generation alone: every column's blocks, as write_series makes them.
  const auto asd = [&b = job.spec.sgrs](double f) { return sensors::total_asd(b, b.orbit, f, 0); };
  const long filters = static_cast<long>(job.spec.settings.satellites.size()) * (job.spec.sgrs.axes_alike() ? 1 : 3) + 1;
  std::shared_ptr<const sensors::ShapingFilter> filter;
  const double t_design = best_of(3, [&] {
    filter = std::make_shared<const sensors::ShapingFilter>(sensors::design_filter(asd, sampling_s, job.spec.settings.f_floor_hz));
  });
  std::vector<double> series(static_cast<std::size_t>(n * columns));
  const double t_gen = best_of(3, [&] {
    for (long c = 0; c < columns; ++c) {
      sensors::NoiseGenerator g(filter, StreamKey{1, "bench", "A", "sgrs", std::to_string(c)});
      for (long k = 0; k < blocks; ++k) {
        const std::vector<double> y = g.block(k);
        for (long j = 0; j < L && k * L + j < n; ++j) series[static_cast<std::size_t>(c * n + k * L + j)] = y[j];
      }
    }
  });

  // Its primitives alone.
  const GaussianStream stream(StreamKey{1, "bench", "A", "sgrs", "x"});
  const double t_draw = best_of(3, [&] {  // per column 2L - 1 inputs for block 0, then L per block
    for (long c = 0; c < columns; ++c) {
      sink += stream.samples(-(L - 1), n2 - 1)[0];
      for (long k = 1; k < blocks; ++k) sink += stream.samples(k * L, L)[0];
    }
  });
  const double t_fft_est = fft_pairs_s(n2, blocks * columns, FFTW_ESTIMATE);
  const double t_fft_meas = fft_pairs_s(n2, blocks * columns, FFTW_MEASURE);
  const double fft_flops = 5.0 * static_cast<double>(n2) * std::log2(static_cast<double>(n2)) * static_cast<double>(blocks * columns);
  const double peak = test::fma256_peak_gflops();

  // The bytes written plainly.
  const std::filesystem::path raw = dir / ("bench_noise_" + std::to_string(::getpid()) + ".raw");
  const double t_write = best_of(3, [&] {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(series.data()), static_cast<std::streamsize>(bytes));
  });
  std::filesystem::remove(raw);
  if (sink == 0.123456) std::printf(" ");

  if (world.rank() != 0) return 0;
  std::printf("noise series: %.0f days at %.3g s, %ld samples x %ld columns (%.1f MB), filter L = %ld taps, %ld blocks per column\n",
              days, sampling_s, n, columns, bytes / 1e6, L, blocks);
  std::printf("| part | time [s] | limit measured in this run | ratio |\n|---|---|---|---|\n");
  std::printf("| generation (all columns' blocks) | %.3f | draws %.3f + FFTW pairs %.3f = %.3f s | %.2f |\n", t_gen, t_draw, t_fft_est,
              t_draw + t_fft_est, t_gen / (t_draw + t_fft_est));
  std::printf("| FFTW pairs, FFTW_ESTIMATE (the generator's plans) | %.3f | FFTW_MEASURE plans: %.3f s | %.2f |\n", t_fft_est, t_fft_meas,
              t_fft_est / t_fft_meas);
  std::printf("| FFTW pairs' rate | %.2f GFLOP/s | 256-bit FMA peak %.1f GFLOP/s | %.1f %% |\n", fft_flops / t_fft_est / 1e9, peak,
              peak > 0 ? 100.0 * fft_flops / t_fft_est / 1e9 / peak : 0.0);
  const double parts = t_gen + t_write + t_content + static_cast<double>(filters) * t_design;
  std::printf("| the file (write_noise) | %.3f | generation %.3f + plain write %.3f + content read back and SHA-256 %.3f + %ld filters x %.3f "
              "= %.3f s | %.2f |\n",
              t_file, t_gen, t_write, t_content, filters, t_design, parts, t_file / parts);
  return 0;
}
