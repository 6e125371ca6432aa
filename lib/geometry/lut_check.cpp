#include "geometry/lut_check.hpp"

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

namespace graceloop::geometry {

namespace {

/// Percentile of a sorted copy.
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace

nlohmann::json check_table(const ForceTable& table, const RayTracedForces& model, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> dirs;
  for (int k = 0; k < samples; ++k) dirs.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  nlohmann::json j;
  j["directions"] = samples;
  j["resolution_deg"] = table.resolution_deg();
  for (const char* which : {"drag", "srp"}) {
    const bool drag = std::string(which) == "drag";
    std::vector<double> rel, torque_rel;
    for (const auto& d : dirs) {
      auto direct = model.evaluate(d);
      const auto& ref = drag ? direct.drag : direct.srp;
      auto got = drag ? table.drag(d) : table.srp(d);
      const double f = ref.force_srf_m2.norm();
      rel.push_back((got.force_srf_m2 - ref.force_srf_m2).norm() / f);
      // torque error relative to force magnitude x the shape's size scale (1 m)
      torque_rel.push_back((got.torque_srf_m3 - ref.torque_srf_m3).norm() / f);
    }
    double mean = 0;
    for (double r : rel) mean += r / rel.size();
    j[which] = {{"force_rel_error_max", percentile(rel, 1.0)},
                {"force_rel_error_p99", percentile(rel, 0.99)},
                {"force_rel_error_median", percentile(rel, 0.5)},
                {"force_rel_error_mean", mean},
                {"fraction_within_0.5_percent",
                 double(std::count_if(rel.begin(), rel.end(), [](double r) { return r <= 0.005; })) / rel.size()},
                {"torque_error_per_force_m_max", percentile(torque_rel, 1.0)},
                {"torque_error_per_force_m_median", percentile(torque_rel, 0.5)}};
  }
  const int reps = std::max(1, 2000000 / samples);
  double sink = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
    for (const auto& d : dirs) sink += table.srp(d).force_srf_m2.x();
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                    (double(reps) * static_cast<double>(dirs.size()));
  j["lookup_ns_per_call"] = ns;
  j["checksum"] = sink;
  return j;
}

}  // namespace graceloop::geometry
