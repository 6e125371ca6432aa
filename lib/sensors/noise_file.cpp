#include "sensors/noise_file.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <variant>

#include "core/log.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/noise.hpp"
#include "sensors/orbit_conditions.hpp"

namespace graceloop::sensors {

namespace {

/// A series: its dataset, and per column its random stream and shaping filter.
struct SeriesPlan {
  std::string dataset, units, description;
  std::vector<StreamKey> keys;                                 // one per column
  std::vector<std::shared_ptr<const ShapingFilter>> filters;  // one per column (all of one length)
};

/// A target ASD written beside the series: its dataset and one function per column.
struct TargetPlan {
  std::string dataset, units, description;
  std::vector<std::function<double(double)>> asd;  // one-sided ASD per column [units/sqrt(Hz)]
};

/// Writes the plan's dataset: blocks are shared out contiguously among the ranks; every rank
/// makes the same number of (collective) slab writes.
void write_series(io::Writer& w, const SeriesPlan& p, long n, const parallel::Comm& world) {
  const long cols = static_cast<long>(p.keys.size());
  std::vector<hsize_t> dims = {static_cast<hsize_t>(n)};
  if (cols > 1) dims.push_back(static_cast<hsize_t>(cols));
  w.create(p.dataset, dims, p.units, p.description);
  w.attribute(p.dataset, layout::noise::sampling_s.name, p.filters.front()->sampling_s);
  const long B = p.filters.front()->taps;
  const long blocks = (n + B - 1) / B;
  const long per = (blocks + world.size() - 1) / world.size();
  std::vector<std::unique_ptr<NoiseGenerator>> gens;
  for (std::size_t c = 0; c < p.keys.size(); ++c) gens.push_back(std::make_unique<NoiseGenerator>(p.filters[c], p.keys[c]));
  for (long i = 0; i < per; ++i) {
    const long k = world.rank() * per + i;
    const long first = k * B;
    const long count = k < blocks ? std::min(B, n - first) : 0;
    std::vector<double> rows(static_cast<std::size_t>(std::max(0L, count) * cols));
    for (long c = 0; c < cols && count > 0; ++c) {
      const std::vector<double> y = gens[c]->block(k);
      for (long j = 0; j < count; ++j) rows[j * cols + c] = y[j];
    }
    std::vector<hsize_t> offset = {static_cast<hsize_t>(count > 0 ? first : 0)};
    std::vector<hsize_t> cnt = {static_cast<hsize_t>(std::max(0L, count))};
    if (cols > 1) {
      offset.push_back(0);
      cnt.push_back(static_cast<hsize_t>(cols));
    }
    w.write_slab(p.dataset, offset, cnt, rows.data());
  }
}

/// Writes a target ASD on the frequency axis: F values, or F x columns.
void write_target(io::Writer& w, const TargetPlan& t, const std::vector<double>& f_axis) {
  const std::size_t cols = t.asd.size();
  std::vector<double> v(f_axis.size() * cols);
  for (std::size_t i = 0; i < f_axis.size(); ++i)
    for (std::size_t c = 0; c < cols; ++c) v[i * cols + c] = t.asd[c](f_axis[i]);
  if (cols == 1) w.write(t.dataset, v, t.units, t.description);
  else w.write(t.dataset, v, {f_axis.size(), cols}, t.units, t.description);
}

/// The instruments' tables of the user's own must cover the series' band, f_floor to Nyquist:
/// a table held flat beyond its end would shape noise nobody gave.
void check_user_terms(const NoiseJob& job) {
  const double lo = job.spec.settings.f_floor_hz, hi = 0.5 / job.spec.settings.sampling_s;
  for (const Component& c : job.spec.sgrs.components)
    if (const auto* u = std::get_if<UserAsd>(&c.model)) u->check_covers(lo, hi, job.spec.sgrs.components_location, "component " + c.name);
  for (const UserTerm& t : job.spec.lri.terms) t.asd.check_covers(lo, hi, job.spec.lri.terms_location, "LRI term " + t.name);
}

}  // namespace

NoiseJob noise_job(const config::Node& node, const std::string& identity_suffix) {
  NoiseJob job{{read_noise_settings(node), {}, {}}, ""};
  node.finish();
  const config::Node acc_node = config::Node::load_file(job.spec.settings.accelerometer.string());
  job.spec.sgrs = read_sgrs(acc_node);
  acc_node.finish();
  const config::Node lri_node = config::Node::load_file(job.spec.settings.lri.string());
  job.spec.lri = read_lri(lri_node);
  lri_node.finish();
  check_user_terms(job);
  job.resolved = node.resolved_yaml() + "\n---\n" + acc_node.resolved_yaml() + "\n---\n" + lri_node.resolved_yaml() +
                 job.spec.sgrs.table_identities() + job.spec.lri.table_identities() + identity_suffix;
  return job;
}

/// Writes the job's series to `output` on all ranks of `world` (each rank its blocks).
void write_noise(const NoiseJob& job, const std::filesystem::path& output, const parallel::Comm& world) {
  const NoiseSettings& s = job.spec.settings;
  const double separation = s.separation_m > 0 ? s.separation_m : job.spec.lri.separation_m;
  const long n = s.samples();
  namespace N = layout::noise;
  std::vector<SeriesPlan> plans;
  std::vector<TargetPlan> targets;
  const std::string target_units = std::string(N::accelerometer.units) + "/sqrt(Hz)";
  for (const std::string& sat : s.satellites) {
    const OrbitConditions oc = s.orbit ? read_orbit_file(*s.orbit, sat, job.spec.sgrs.orbit.c_d) : job.spec.sgrs.orbit;
    SeriesPlan p{layout::at(N::accelerometer, sat), N::accelerometer.units, N::accelerometer.description, {}, {}};
    TargetPlan axes{layout::at(N::target_accelerometer_axes, sat), target_units, N::target_accelerometer_axes.description, {}};
    for (int axis = 0; axis < 3; ++axis) {
      auto asd = [&sgrs = job.spec.sgrs, oc, axis](double f) { return total_asd(sgrs, oc, f, axis); };
      p.keys.push_back({s.seed, s.scenario, sat, "sgrs", axis_names[axis]});
      // Axes of one budget share one filter (the same bits as before budgets could differ).
      p.filters.push_back(axis > 0 && job.spec.sgrs.axes_alike()
                              ? p.filters.front()
                              : std::make_shared<const ShapingFilter>(design_filter(asd, s.sampling_s, s.f_floor_hz)));
      axes.asd.push_back(asd);
    }
    targets.push_back({layout::at(N::target_accelerometer, sat), target_units, "target one-sided ASD of " + p.dataset, {axes.asd[0]}});
    targets.push_back(std::move(axes));
    plans.push_back(std::move(p));
    if (world.rank() == 0)
      spdlog::info("noise {} {}: A_SC {:.3f} m^2, c_D {:.2f}, rho {:.3e} kg/m^3, SGRS ASD at 1 mHz {:.3e} m/s^2/sqrt(Hz) (x{})",
                   s.scenario, sat, oc.area_m2, oc.c_d, oc.density_kg_m3, total_asd(job.spec.sgrs, oc, 1e-3, 0),
                   job.spec.sgrs.axes_alike() ? ", y and z alike" : fmt::format(", y {:.3e}, z {:.3e}", total_asd(job.spec.sgrs, oc, 1e-3, 1),
                                                                           total_asd(job.spec.sgrs, oc, 1e-3, 2)));
  }
  auto lri_asd = [&lri = job.spec.lri, separation](double f) { return lri_acceleration_asd(lri, separation, f); };
  plans.push_back({layout::path(N::lri), N::lri.units, N::lri.description, {StreamKey{s.seed, s.scenario, "pair", "lri", "range"}},
                   {std::make_shared<const ShapingFilter>(design_filter(lri_asd, s.sampling_s, s.f_floor_hz))}});
  targets.push_back({layout::path(N::target_lri), std::string(N::lri.units) + "/sqrt(Hz)", "target one-sided ASD of " + plans.back().dataset,
                     {lri_asd}});

  const auto t0 = std::chrono::steady_clock::now();
  parallel::collective(world, [&] {
    const double columns = 3.0 * static_cast<double>(s.satellites.size()) + 1.0;
    io::require_free_space(output, static_cast<double>(n) * columns * 8.0,
                           "the noise series (" + std::to_string(n) + " samples x " + std::to_string(int(columns)) + " columns)");
  });
  io::Writer w(output, io::make_provenance("noise-series", job.resolved), world);
  const std::vector<double> f_axis = log_axis(1e-5, 0.5 / s.sampling_s, 300);
  w.write(layout::path(N::target_frequency_hz), f_axis, N::target_frequency_hz.units, N::target_frequency_hz.description);
  w.attribute(N::f_floor_hz.object, N::f_floor_hz.name, s.f_floor_hz);
  for (const SeriesPlan& p : plans) {
    write_series(w, p, n, world);
    spdlog::debug("wrote {}", p.dataset);
  }
  for (const TargetPlan& t : targets) write_target(w, t, f_axis);
  w.attribute(N::sampling_s.object, N::sampling_s.name, s.sampling_s);
  w.attribute(N::samples.object, N::samples.name, static_cast<double>(n));
  w.attribute(N::scenario.object, N::scenario.name, s.scenario);
  if (s.orbit) {  // the orbit the series belongs to: gfr refuses it with another orbit
    const io::Reader orbit(*s.orbit);
    const layout::Attribute& config = layout::every_file::config_sha256;
    if (orbit.has_attribute(config.object, config.name))
      w.attribute(N::orbit_config_sha256.object, N::orbit_config_sha256.name, orbit.attribute(config.object, config.name));
    const layout::Attribute& epoch = layout::orbit::epoch_utc;
    if (orbit.has_attribute(epoch.object, epoch.name)) w.attribute(N::orbit_epoch_utc.object, N::orbit_epoch_utc.name, orbit.attribute(epoch.object, epoch.name));
  }
  w.attribute(N::wall_time_s.object, N::wall_time_s.name, seconds_since(t0));
  w.commit();
  if (world.rank() == 0)
    spdlog::info("noise: wrote {}: {} samples at {} s for {} satellites + LRI ({} ranks)", output.string(), n,
                 s.sampling_s, s.satellites.size(), world.size());
}

}  // namespace graceloop::sensors
