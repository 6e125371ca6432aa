#include "stages/gfr.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/datadir.hpp"
#include "core/hash.hpp"
#include "core/log.hpp"
#include "gfr/gfr_file.hpp"
#include "gfr/recovery.hpp"
#include "gravity/icgem.hpp"
#include "gravity/signal.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "parallel/blacs.hpp"
#include "parallel/gram.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

namespace fs = std::filesystem;

namespace {

/// `name` with "{variant}" replaced by `variant` (a campaign's variants: the pair of the same variant).
std::string with_variant(std::string name, const std::string& variant) {
  for (std::size_t i = name.find("{variant}"); i != std::string::npos; i = name.find("{variant}")) name.replace(i, 9, variant);
  return name;
}

}  // namespace

/// The keys of a gfr section, the section background among them.
GfrJob read_gfr_job(const config::Node& node) {
  GfrJob job{{gfr::Settings::read(node), {}, {}, {}}, ""};
  const config::Node section = node.child_or_empty(
      "background", "the background models the observations are reduced by (docs/gfr.md, \"Truth and background\"); "
                    "absent: the truth, the orbit's own models");
  job.spec.background = background::Settings::read(section);
  section.finish();
  job.spec.pairs = node.get<std::vector<std::string>>(
      "pairs", {}, "",
      "in a campaign: other scenarios of it (by name) whose pair joins this recovery, e.g. MAGIC's inclined pair beside the "
      "polar one; each pair's normal equations are weighted by its own stochastic model (docs/gfr.md, \"Several pairs\"); "
      "{variant} stands for this scenario's variant (the campaign's variants). "
      "graceloop gfr takes --orbit (and --noise) once per pair instead");
  job.spec.pairs_at = node.location("pairs");
  for (const std::string& name : job.spec.pairs)
    if (auto problem = config::plain_name(with_variant(name, "v"))) node.fail("pairs", "'" + name + "' " + *problem);
  return job;
}

GfrJob gfr_job(const config::Node& node, const std::string& identity_suffix) {
  GfrJob job = read_gfr_job(node);
  node.finish();
  job.resolved = node.resolved_yaml() + identity_suffix;
  return job;
}

namespace {

/// One pair's inputs: its orbit and line-of-sight noise.
struct PairInputs {
  PairFiles files;
  gfr::PairOrbit orbit;
  std::vector<double> noise;  ///< line-of-sight noise per epoch [m/s^2]; empty: noise-free
  gfr::NoisePsd noise_psd;    ///< the noise file's line-of-sight target PSD (empty: none)
};

/// The inputs of a recovery, read and checked on every rank before the heavy work.
struct GfrInputs {
  std::string reference_path;
  gfr::Coefficients reference;
  std::string reference_time;  ///< which time of the model the reference is (gfr::Reference::how)
  std::string reference_tide_system;  ///< the model's tide_system header key
  std::vector<PairInputs> pairs;      ///< one or more (the first sets the reference's time)
  std::vector<double> monthly_signal_m;  ///< signal reference by degree (gravity/signal.hpp); empty: none [m]
  int signal_year = 0;                   ///< the calendar year it is for
};

/// InputError unless `other` flies over the span of `first` (the reference's time is the
/// first pair's): the same epoch, epochs and way of following the field's time.
void check_same_span(const gfr::PairOrbit& first, const gfr::PairOrbit& other) {
  const bool same = other.epoch_mjd_tt == first.epoch_mjd_tt && other.t_tt_s.size() == first.t_tt_s.size() &&
                    other.t_tt_s.front() == first.t_tt_s.front() && other.t_tt_s.back() == first.t_tt_s.back() &&
                    other.gravity_time_variable == first.gravity_time_variable;
  if (!same)
    throw InputError({other.source}, fmt::format("a recovery over several pairs needs them over one span: this orbit has {} epochs over "
                                                 "{:g} .. {:g} s, {} has {} over {:g} .. {:g} s (and the same epoch and time_variable)",
                                                 other.size(), other.t_tt_s.front(), other.t_tt_s.back(), first.source, first.size(),
                                                 first.t_tt_s.front(), first.t_tt_s.back()));
}

GfrInputs read_inputs(const gfr::Settings& settings, const std::vector<PairFiles>& files, const parallel::Comm& world) {
  GfrInputs in;
  parallel::collective(world, [&] {
    if (settings.arc_field_degree > 0 && files.size() > 1)
      throw InputError(settings.arc_field_at, "per-arc fields are estimated for one pair only (" + std::to_string(files.size()) +
                                                  " pairs given): each arc's field would have to be shared by the pairs' observations");
    in.reference_path = data_file(settings.reference_field).string();
    for (const PairFiles& f : files) {
      PairInputs p{f, gfr::read_pair_orbit(f.orbit, settings.model == gfr::FunctionalModel::with_centrifugal), {}, {}};
      if (!in.pairs.empty()) check_same_span(in.pairs.front().orbit, p.orbit);
      in.pairs.push_back(std::move(p));
    }
    const gfr::PairOrbit& first = in.pairs.front().orbit;
    const gravity::IcgemModel model = gravity::IcgemModel::read(in.reference_path);
    gfr::Reference ref_field = gfr::reference_for_orbit(model, first);
    if (model.time_variable() && first.epoch_mjd_tt) {
      in.signal_year = gravity::calendar_year_of_mjd(*first.epoch_mjd_tt);
      in.monthly_signal_m = gravity::monthly_signal_degree_rms_m(model, in.signal_year, settings.max_degree);
    }
    in.reference = std::move(ref_field.field);
    in.reference_time = ref_field.how;
    in.reference_tide_system = model.header().tide_system;
    for (PairInputs& p : in.pairs) {
      gfr::check_inputs(settings, p.orbit, in.reference.max_degree, in.reference_path);
      if (!p.files.noise.empty()) {
        const gfr::NoiseSeries series = gfr::read_noise(p.files.noise);
        p.noise = gfr::line_of_sight_noise(p.orbit, series);
        p.noise_psd = series.target_psd;
      }
      if (settings.stochastic->needs_noise_psd && p.noise_psd.empty())
        throw InputError(settings.stochastic_at, "stochastic_model " + std::string(settings.stochastic->name) +
                                                     " needs a noise file with target spectra (/targets); " +
                                                     (p.files.noise.empty() ? std::string("none was given") : p.files.noise.string() + " has none"));
    }
    std::size_t epochs = 0;
    for (const PairInputs& p : in.pairs) epochs += p.orbit.size();
    gfr::check_memory(settings, epochs, world.size(), io::physical_memory_bytes());
  });
  return in;
}

}  // namespace

/// Runs the recovery over the pairs and writes `output`; returns the problem (empty on success).
std::string run_recovery(const GfrJob& job, const std::vector<PairFiles>& files, const fs::path& output, const parallel::Comm& world) {
  const auto t0 = std::chrono::steady_clock::now();
  const gfr::Settings& settings = job.spec.settings;
  GfrInputs in = read_inputs(settings, files, world);
  gfr::Coefficients reference = in.reference.truncated(settings.max_degree);
  gfr::Parameters params(settings.min_degree, settings.max_degree);
  gfr::GradientBasis basis = gfr::gravity_basis(reference.gm_m3_s2, reference.radius_m, settings.max_degree);
  parallel::BlacsGrid grid = parallel::BlacsGrid::squarest(world);
  std::size_t epochs = 0;
  for (const PairInputs& p : in.pairs) epochs += p.orbit.size();
  if (world.rank() == 0)
    spdlog::info("gfr: {} unknowns (degrees {}..{}), {} observations of {} pair{}, {} ranks on a {}x{} grid, model {}", params.size(),
                 params.min_degree(), params.max_degree(), epochs, in.pairs.size(), in.pairs.size() > 1 ? "s" : "", world.size(),
                 grid.nprow(), grid.npcol(), gfr::to_string(settings.model));
  if (world.rank() == 0) spdlog::info("gfr: reference field {}: {}", in.reference_path, in.reference_time);
  if (world.rank() == 0)
    spdlog::info("gfr: memory estimate {} per rank (node: {})", io::bytes_text(gfr::estimate_memory(settings, epochs, world.size()).total()),
                 io::bytes_text(io::physical_memory_bytes()));
  std::vector<gfr::Observations> obs;
  for (const PairInputs& p : in.pairs) {
    const std::vector<double> mismatch =
        job.spec.background.is_truth() ? std::vector<double>{} : background::mismatch(job.spec.background, p.orbit, world);
    obs.push_back(gfr::synthesise(basis, params, reference, p.orbit, p.noise, settings.model, world, settings.model_degree, mismatch));
  }
  std::vector<gfr::PairData> pairs;
  for (std::size_t k = 0; k < in.pairs.size(); ++k) pairs.push_back({&in.pairs[k].orbit, &obs[k], in.pairs[k].noise_psd});
  gfr::Recovery result = gfr::recover(world, grid, settings, basis, params, pairs);
  if (!result.ok()) return result.problem;
  for (std::size_t i = 0; i < result.iterations.size() && world.rank() == 0; ++i) {
    // The unknowns of this solution: degrees min..its own max (model_degree before the last).
    const auto& it = result.iterations[i];
    const double unknowns = std::pow(it.max_degree + 1.0, 2) - std::pow(static_cast<double>(params.min_degree()), 2);
    spdlog::info("gfr: solution {} (degree {}): assembly {:.1f} GFLOP/s over the job (design {:.1f} s, exchange {:.1f} s, "
                 "whitening {:.1f} s, update {:.1f} s)",
                 i, it.max_degree, parallel::gram_flops(unknowns, static_cast<double>(epochs)) / it.assembly.total_s * 1e-9,
                 it.assembly.design_s, it.assembly.exchange_s, it.assembly.whiten_s, it.assembly.update_s);
  }
  gfr::InputRecord record{in.reference_path, in.reference_time, in.reference_tide_system, job.spec.background.summary(),
                          job.spec.background.label(), in.monthly_signal_m, in.signal_year, {}};
  for (std::size_t k = 0; k < in.pairs.size(); ++k)
    record.pairs.push_back({&in.pairs[k].orbit, &obs[k], in.pairs[k].files.orbit, in.pairs[k].files.noise});
  gfr::write_gfr_file(output, io::make_provenance("gfr", job.resolved), world, settings, params, reference, record, result, t0);
  if (world.rank() == 0) spdlog::info("gfr: wrote {} in {:.1f} s", output.string(), seconds_since(t0));
  return "";
}

namespace {

/// The gfr stage: the scenario's `gfr` section with the orbit's sampling (sampling_of: the
/// orbit file's once written), from the scenario's orbit.h5 and (when the noise stage wrote
/// it) noise.h5, on all ranks of the context.
config::Node gfr_section(const campaign::StageContext& c) {
  YAML::Node derived;
  derived["sampling_s"] = sampling_of(c, c.directory / layout::run::orbit.path).step_s;
  return section_with(c, "gfr", derived);
}

campaign::StageOutcome run_gfr_stage(const campaign::StageContext& c) {
  const fs::path out = c.directory / layout::run::gfr.path, orbit = c.directory / layout::run::orbit.path,
                 noise = c.directory / layout::run::noise.path;
  if (!fs::exists(orbit))
    throw InputError({orbit.string()}, "the gfr stage needs the orbit stage's output (run the orbit stage first)");
  const bool with_noise = fs::exists(noise);
  const bool noise_stage = std::find(c.campaign_stages.begin(), c.campaign_stages.end(), "noise") != c.campaign_stages.end();
  if (!with_noise && noise_stage)
    throw InputError({noise.string()}, "the gfr stage needs the noise stage's output (the campaign lists the noise stage: run it first)");
  if (!with_noise && c.comm.rank() == 0)
    spdlog::warn("gfr {}: noise-free recovery (the campaign has no noise stage)", c.scenario.name);
  std::vector<PairFiles> files{{orbit, with_noise ? noise : fs::path()}};
  const GfrJob keys = read_gfr_job(gfr_section(c));
  for (const std::string& given : keys.spec.pairs) {
    const std::string name = with_variant(given, c.scenario.variant);
    if (name == c.scenario.name) throw InputError(keys.spec.pairs_at, "'" + name + "' is this scenario itself; name the other pairs' scenarios");
    const fs::path dir = c.directory.parent_path() / name;
    const PairFiles other{dir / layout::run::orbit.path, with_noise ? dir / layout::run::noise.path : fs::path()};
    for (const fs::path& f : {other.orbit, other.noise})
      if (!f.empty() && !fs::exists(f))
        throw InputError({f.string()}, "gfr.pairs of scenario " + c.scenario.name + " names " + name +
                                           ", whose orbit and noise stages have not written this (is " + name + " a scenario of the campaign?)");
    files.push_back(other);
  }
  std::vector<fs::path> inputs;
  for (const PairFiles& f : files)
    for (const fs::path& p : {f.orbit, f.noise})
      if (!p.empty()) inputs.push_back(p);
  const GfrJob job = gfr_job(gfr_section(c), input_identity(inputs));
  if (io::is_complete_output(out, job.identity(), c.comm)) return {out, true};
  std::string problem = run_recovery(job, files, out, c.comm);
  if (!problem.empty()) throw Error("gfr " + c.scenario.name + ": " + problem);
  return {out, false};
}

/// The up-front check of the gfr stage (before lut, orbit and noise run): its keys, and
/// gfr::check_request (the stage's own checks of sampling, arcs, degree against the reference
/// field's header and unknowns against observations) on the epochs the orbit stage will write.
void check_gfr_stage(const campaign::StageContext& c) {
  const GfrJob job = gfr_job(gfr_section(c), "");
  const fs::path ref = data_file(job.spec.settings.reference_field);
  const int degree = gravity::read_icgem_header(ref).max_degree;
  const PlannedEpochs epochs = planned_epochs(c);
  const gfr::ObservationPlan plan{epochs.count, epochs.step_s, "the scenario's output_step_s",
                                  fmt::format("the scenario's span of {:g} d at {:g} s, both ends included", epochs.span_days,
                                              epochs.step_s)};
  gfr::check_request(job.spec.settings, plan, degree, ref.string());
  gfr::check_memory(job.spec.settings, static_cast<std::size_t>(epochs.count), c.comm.size(), io::physical_memory_bytes());
}

}  // namespace

Stage gfr_stage() { return {"gfr", run_gfr_stage, check_gfr_stage}; }

std::string recovery_to_file(const config::Node& settings, const fs::path& orbit, const fs::path& noise, const fs::path& output,
                             const parallel::Comm& world) {
  GfrJob job;
  parallel::collective(world, [&] { job = gfr_job(settings, input_identity({orbit, noise})); });
  if (io::is_complete_output(output, job.identity(), world)) return "";
  return run_recovery(job, {{orbit, noise}}, output, world);
}

}  // namespace graceloop::stages
