#include "stages/montecarlo.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "gfr/settings.hpp"
#include "gfr/stochastic_model.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/settings.hpp"
#include "stages/gfr.hpp"
#include "stages/noise.hpp"

namespace graceloop::stages {

namespace fs = std::filesystem;

namespace {

/// Most realisations of one Monte Carlo run (docs/faults.md): the key's description says why.
constexpr int max_realisations = 1000;



/// Per model, what the realisations say.
struct ModelStatistics {
  std::vector<double> true_sq, formal_sq;  ///< per degree, sums over realisations of the squared degree RMS [m^2]
  double ratio_sq = 0;                      ///< sum over realisations and coefficients of (true/formal)^2 [1]
  long ratio_count = 0;
  std::vector<double> sigma0;               ///< last-iteration sigma0 per realisation [m/s^2]
};

/// Adds one recovery file to the statistics.
void add_recovery(ModelStatistics& st, const fs::path& file) {
  io::Reader r(file.string());
  r.require_complete();
  namespace G = layout::gfr;
  auto values = [&r](const layout::Dataset& d) { return r.read(layout::path(d)).values; };
  auto integers = [&r](const layout::Dataset& d) { return r.read_int(layout::path(d)); };
  const std::vector<double> dr = values(G::geoid_height_m);
  const std::vector<double> fr = values(G::formal_geoid_height_m);
  if (st.true_sq.empty()) st.true_sq.assign(dr.size(), 0.0), st.formal_sq.assign(dr.size(), 0.0);
  for (std::size_t n = 0; n < dr.size(); ++n) st.true_sq[n] += dr[n] * dr[n], st.formal_sq[n] += fr[n] * fr[n];
  const std::vector<double> x = values(G::solution_x), fx = values(G::formal_x);
  const std::vector<long> deg = integers(G::parameter_degree), ord = integers(G::parameter_order),
                          sine = integers(G::parameter_is_sine);
  const io::Dataset c = r.read(layout::path(G::reference_C)), s = r.read(layout::path(G::reference_S));
  const std::size_t l1 = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(c.values.size()))));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t at = static_cast<std::size_t>(deg[i]) * l1 + static_cast<std::size_t>(ord[i]);
    const double e = x[i] - (sine[i] ? s.values[at] : c.values[at]);
    st.ratio_sq += (e / fx[i]) * (e / fx[i]);
    ++st.ratio_count;
  }
  st.sigma0.push_back(values(G::sigma0).back());
}

/// The group of `model` in the summary (layout::montecarlo) from its statistics over `k` realisations.
void write_model(io::Writer& w, const std::string& model, const ModelStatistics& st, double k) {
  namespace M = layout::montecarlo;
  auto write = [&](const layout::Dataset& d, const std::vector<double>& v) { w.write(layout::at(d, model), v, d.units, d.description); };
  std::vector<double> degree, mc_true, formal, ratio;
  for (std::size_t n = 0; n < st.true_sq.size(); ++n) {
    degree.push_back(static_cast<double>(n));
    mc_true.push_back(std::sqrt(st.true_sq[n] / k));
    formal.push_back(std::sqrt(st.formal_sq[n] / k));
    ratio.push_back(mc_true.back() > 0 ? formal.back() / mc_true.back() : 0.0);
  }
  write(M::degree, degree);
  write(M::true_geoid_height_m, mc_true);
  write(M::formal_geoid_height_m, formal);
  write(M::formal_over_true, ratio);
  write(M::sigma0, st.sigma0);
  write(M::pooled_true_over_formal, {std::sqrt(st.ratio_sq / static_cast<double>(st.ratio_count))});
}

void write_summary(const fs::path& out, const MonteCarloSettings& s, const std::vector<ModelStatistics>& stats,
                   const std::string& resolved) {
  namespace M = layout::montecarlo;
  io::Writer w(out, io::make_provenance("montecarlo", resolved));
  w.write_strings(layout::path(M::models), s.models, M::models.description);
  const double k = s.realisations;
  for (std::size_t m = 0; m < s.models.size(); ++m) write_model(w, s.models[m], stats[m], k);
  w.attribute(M::realisations.object, M::realisations.name, k);
  w.attribute(M::orbit_file.object, M::orbit_file.name, s.orbit.string());
  w.commit();
}

void print_summary(const MonteCarloSettings& s, const std::vector<ModelStatistics>& stats) {
  for (std::size_t m = 0; m < s.models.size(); ++m) {
    const ModelStatistics& st = stats[m];
    double lo = 1e300, hi = 0;
    for (std::size_t n = 0; n < st.true_sq.size(); ++n) {
      if (st.true_sq[n] <= 0) continue;
      const double r = std::sqrt(st.formal_sq[n] / st.true_sq[n]);
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
    spdlog::info("montecarlo {}: formal / MC true degree RMS {:.3f} .. {:.3f}, pooled RMS(true/formal) {:.3f} ({} realisations)",
                 s.models[m], lo, hi, std::sqrt(st.ratio_sq / static_cast<double>(st.ratio_count)), s.realisations);
  }
}

}  // namespace

MonteCarloSettings read_montecarlo_settings(const config::Node& n) {
  MonteCarloSettings s;
  s.file = n.file();
  const std::string orbit = n.require<std::string>("orbit", "", "orbit file (HDF5) of the scenario, relative to this file");
  s.orbit = fs::path(orbit).is_absolute() || n.file().empty() ? fs::path(orbit) : fs::path(n.file()).parent_path() / orbit;
  s.realisations = n.get<int>("realisations", 8, "1",
                              "number K of noise realisations (seeds noise.seed .. noise.seed + K - 1). At most 1000: each is "
                              "a noise series and one recovery per model, and the Monte-Carlo RMS of K is uncertain by "
                              "1/sqrt(2K), 2 % at 1000; the K noise files must fit on the disk",
                              config::int_within(1, max_realisations, "each realisation is a noise series and a recovery per model"));
  s.models = n.get<std::vector<std::string>>("models", {"welch", "budget"}, "",
                                             "stochastic models to recover each realisation with (gfr.stochastic_model values)");
  const std::vector<std::string> known = gfr::stochastic_names();
  for (const std::string& m : s.models)
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      n.fail("models", "value '" + m + "' is not one of " + list);
    }
  if (!n.documenting() && s.models.empty()) n.fail("models", "needs at least one model");
  n.child("noise", "the `noise series` settings of the scenario (docs/config.md, scenario.noise); seed is the first realisation's");
  n.child("gfr", "the gfr settings (docs/config.md, scenario.gfr); stochastic_model is set by `models`");
  s.noise = YAML::Clone(n.yaml()["noise"]);
  s.gfr = YAML::Clone(n.yaml()["gfr"]);
  return s;
}

int run_montecarlo(const std::string& settings_file, const fs::path& dir, const parallel::Comm& world) {
  const auto t0 = std::chrono::steady_clock::now();
  MonteCarloSettings s;
  std::string resolved;
  parallel::collective(world, [&] {
    const config::Node node = config::Node::load_file(settings_file);
    s = read_montecarlo_settings(node);
    node.finish();
    resolved = node.resolved_yaml();
    if (!fs::exists(s.orbit)) throw InputError({settings_file, 0, "orbit"}, "file " + s.orbit.string() + " does not exist");
    // Every key of both sections is checked before the first realisation runs.
    const config::Node noise = config::Node::from_yaml(s.noise, settings_file);
    const sensors::NoiseSettings series = sensors::read_noise_settings(noise);
    const double columns = 3.0 * static_cast<double>(series.satellites.size()) + 1.0;
    io::require_free_space(dir / "noise-0.h5", s.realisations * static_cast<double>(series.samples()) * columns * 8.0,
                           "the Monte Carlo's " + std::to_string(s.realisations) + " noise files (" +
                               std::to_string(series.samples()) + " samples x " + std::to_string(int(columns)) + " columns each)");
    const config::Node gfr = config::Node::from_yaml(s.gfr, settings_file);
    gfr::Settings::read(gfr);
    noise.finish();
    gfr.finish();
    io::check_outputs({{dir, true}}, {settings_file, s.orbit}, "-o");
  });
  io::OutputClaim claim;
  parallel::collective(world, [&] {
    if (world.rank() == 0)
      claim = io::OutputClaim({{dir, true}}, {settings_file, s.orbit}, "-o", "graceloop montecarlo -o " + dir.string());
  });
  world.barrier();  // the folder exists on every rank from here
  const long first_seed = s.noise["seed"] ? s.noise["seed"].as<long>() : 0;
  std::vector<ModelStatistics> stats(s.models.size());
  for (int k = 0; k < s.realisations; ++k) {
    YAML::Node noise = YAML::Clone(s.noise);
    noise["seed"] = first_seed + k;
    if (!noise["orbit"]) noise["orbit"] = fs::absolute(s.orbit).string();
    const fs::path noise_file = dir / ("noise-" + std::to_string(k) + ".h5");
    noise_to_file(config::Node::from_yaml(noise, s.file), noise_file, world);
    for (std::size_t m = 0; m < s.models.size(); ++m) {
      YAML::Node gfr = YAML::Clone(s.gfr);
      gfr["stochastic_model"] = s.models[m];
      const fs::path out = dir / s.models[m] / ("gfr-" + std::to_string(k) + ".h5");
      if (world.rank() == 0) fs::create_directories(out.parent_path());
      world.barrier();
      const std::string problem = recovery_to_file(config::Node::from_yaml(gfr, s.file), s.orbit, noise_file, out, world);
      if (!problem.empty()) throw Error("montecarlo realisation " + std::to_string(k) + ", model " + s.models[m] + ": " + problem);
      add_recovery(stats[m], out);
    }
    const double elapsed = seconds_since(t0);
    if (world.rank() == 0)
      spdlog::info("montecarlo: realisation {}/{} done, elapsed {:.0f} s, about {:.0f} s to go", k + 1, s.realisations,
                   elapsed, elapsed / (k + 1) * (s.realisations - k - 1));
  }
  if (world.rank() == 0) {
    write_summary(dir / "montecarlo.h5", s, stats, resolved);
    print_summary(s, stats);
  }
  world.barrier();
  return 0;
}

}  // namespace graceloop::stages
