// Benchmark (CTest label `bench`, also runnable directly): ns per evaluation of the synthesis
// at d/o 90 and 240 of EIGEN-6S, graceloop's potential+acceleration and
// potential+acceleration+tensor, GeographicLib's SphericalHarmonic potential+gradient, and the
// design-matrix kernel BasisGradient, in the same run on the same 2,000 random points
// (300-800 km altitude). Best of 5 passes over the points. Then U + a against its limits,
// measured in the same run (testing/limits.hpp): its flop rate against the 256-bit FMA peak of
// one core, the rate its weight tables stream at against a triad over the same footprint.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "reference.hpp"
#include "testing/limits.hpp"
#include "testing/testing.hpp"

namespace {

using namespace graceloop::gravity;

template <class F>
double best_ns_per_point(const std::vector<Eigen::Vector3d>& pts, F&& f) {
  double best = 1e300;
  volatile double sink = 0;
  for (int pass = 0; pass < 5; ++pass) {
    double s = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : pts) s += f(p);
    const auto t1 = std::chrono::steady_clock::now();
    sink = sink + s;
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(pts.size()));
  }
  return best;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

/// The work of one U + a evaluation to degree n in the kernel's main loop (lib/gravity/
/// kernels.cpp, rows_below_split): per lane (one order m of one row, rows 0..n+1 padded to 4
/// orders), 2 multiplies for the recursion factors, a multiply and an FMA for each of the two
/// recursed harmonics, and 2 FMAs for each of the 4 outputs (U, a_x, a_y, a_z): 24 flops; it
/// reads the row's a, b and the outputs' complex weights, 80 bytes per lane.
struct KernelWork {
  double lanes = 0, flops = 0, bytes = 0;
};
KernelWork acceleration_work(int n) {
  KernelWork w;
  for (int row = 0; row <= n + 1; ++row) w.lanes += 4.0 * ((row + 1 + 3) / 4);
  w.flops = 24.0 * w.lanes;
  w.bytes = 80.0 * w.lanes;
  return w;
}

}  // namespace

int main() {
  const auto& data = graceloop::test::data();
  if (!data.has("gravity/eigen-6s.gfc")) {
    std::printf("bench_gravity: gravity/eigen-6s.gfc not in %s\n", data.root().c_str());
    return 0;
  }
  std::printf("cpu: %s\n", cpu_model().c_str());
  const double r = 0.6378136460e7;
  const auto pts = test::random_points(2000, r + 300e3, r + 800e3, 1u);
  std::vector<std::pair<int, double>> results;  // d/o, U + a [ns]
  std::printf("%6s %14s %14s %14s %10s %14s\n", "d/o", "ours U+a [ns]", "ours U+a+T", "GeoLib U+grad", "ratio", "basis e.grad");
  for (int n : {90, 240}) {
    const auto cf = IcgemModel::read(data.file("gravity/eigen-6s.gfc"), n).at_epoch_mjd_tt(54473.0);
    const SphericalHarmonicField field(cf);
    const test::GeographicLibField ref(cf);
    const BasisGradient basis(cf.gm_m3_s2, cf.radius_m, n);
    std::vector<double> dc(basis.size()), ds(basis.size());
    const Eigen::Vector3d e(0.6, 0.0, 0.8);
    const double ours = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) {
      return field.potential_acceleration(p).acceleration_itrf_m_s2.x();
    });
    const double full = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) {
      return field.gravity_gradient(p).gradient_itrf_1_s2(0, 0);
    });
    const double geo = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) { return ref(p).acceleration_m_s2.x(); });
    const double bas = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) {
      basis.projected(p, e, dc, ds);
      return dc[3];
    });
    std::printf("%6d %14.0f %14.0f %14.0f %10.3f %14.0f\n", n, ours, full, geo, ours / geo, bas);
    results.push_back({n, ours});
  }
  // U + a against the limits of one core, measured now.
  const double peak = graceloop::test::fma256_peak_gflops();
  for (const auto& [n, ns] : results) {
    const KernelWork w = acceleration_work(n);
    const double gflops = w.flops / ns, gb_s = w.bytes / ns, triad = graceloop::test::triad_gb_s(static_cast<std::size_t>(w.bytes));
    std::printf("d/o %d U+a: %.0f lanes, %.3g flop per point: %.1f GFLOP/s = %.0f %% of the 256-bit FMA peak %.1f GFLOP/s; "
                "tables %.2f MB streamed at %.1f GB/s = %.0f %% of a triad over the same footprint (%.1f GB/s)\n",
                n, w.lanes, w.flops, gflops, 100.0 * gflops / peak, peak, w.bytes * 1e-6, gb_s, 100.0 * gb_s / triad, triad);
  }
  // The time-variable field (degrees 0..50 interpolated between daily nodes) against the
  // static one, d/o 90, U + a (the orbit's call).
  const auto model = IcgemModel::read(data.file("gravity/eigen-6s.gfc"), 90);
  const SphericalHarmonicField fixed(model.at_epoch_mjd_tt(54473.0), SphericalHarmonicField::Outputs::acceleration);
  const TimeVariableField tv(model, 54473.0, 86400.0, 0.0, 30 * 86400.0);
  double t = 0;
  const double st = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) { return fixed.potential_acceleration(p).acceleration_itrf_m_s2.x(); });
  const double tvn = best_ns_per_point(pts, [&](const Eigen::Vector3d& p) {
    t += 997.0;
    if (t > 29 * 86400.0) t = 0;
    return tv.potential_acceleration(t, p).acceleration_itrf_m_s2.x();
  });
  std::printf("d/o 90 U+a: static %.0f ns, time-variable (interpolated rows 0..51) %.0f ns, ratio %.3f\n", st, tvn, tvn / st);
  return 0;
}
