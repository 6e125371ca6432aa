// `graceloop lut build|check|plot`: force lookup tables of satellite shapes.
//   build SHAPE.yaml... -o OUT   tables over (theta, phi); with several shapes OUT is a
//                                directory and MPI rank r builds shapes r, r + size, ...,
//                                each into its own file OUT/<name>.h5
//   check LUT.h5 SHAPE.yaml      interpolation error against direct ray tracing at random
//                                directions, and lookup time (JSON)
//   plot LUT.h5... -o DIR        figures (PNG) via tools/plot_lut.py (python3, matplotlib, h5py)
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>

#include "command.hpp"
#include "io/guard.hpp"
#include "core/hash.hpp"
#include "geometry/lut.hpp"
#include "graceloop_version.hpp"
#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "io/signal_cleanup.hpp"
#include "campaign/lut_tables.hpp"
#include "stages.hpp"

namespace {

using namespace graceloop;
namespace fs = std::filesystem;

struct BuildArgs {
  std::vector<std::string> shapes;
  std::string out;
  double resolution_deg = 1.0;
  double spacing_m = 0.05;
};

/// Builds one job's table and writes it to `out` (temporary name until complete).
void build_table(const campaign::LutJob& job, const fs::path& out) {
  auto node = config::Node::load_file(job.shape_file.string());
  geometry::Shape shape = geometry::read_shape(node, job.shape_file.parent_path());
  geometry::RayTracedForces model(std::move(shape), job.options.sample_spacing_m);
  auto t0 = std::chrono::steady_clock::now();
  auto table = geometry::ForceTable::build_logged(model, job.options);
  double seconds = app::seconds_since(t0);
  table.write(out, io::make_provenance("lut", job.resolved));
  spdlog::info("lut {}: {} x {} directions, {} rays per direction at most, {:.1f} s -> {}", model.shape().name(),
               table.n_theta(), table.n_phi(), model.caster().sample_count(), seconds, out.string());
}

/// The job of `lut build`: the options from the command line.
campaign::LutJob command_job(const std::string& shape_file, const BuildArgs& a) {
  YAML::Node lut_cfg;
  lut_cfg["resolution_deg"] = a.resolution_deg;
  lut_cfg["sample_spacing_m"] = a.spacing_m;
  return campaign::lut_job(shape_file, config::Node::from_string(YAML::Dump(lut_cfg), "command line"));
}

/// The table file of each shape: -o itself for one shape (unless it is a folder), else
/// -o/<shape file stem>.h5.
std::vector<io::Output> build_outputs(const BuildArgs& a) {
  std::vector<io::Output> outputs;
  for (const auto& shape : a.shapes)
    outputs.push_back({a.shapes.size() > 1 || fs::is_directory(a.out) ? fs::path(a.out) / (fs::path(shape).stem().string() + ".h5")
                                                                       : fs::path(a.out)});
  return outputs;
}

int run_build(const BuildArgs& a, const parallel::Comm& world) {
  const std::vector<io::Output> outputs = build_outputs(a);
  const std::vector<fs::path> inputs(a.shapes.begin(), a.shapes.end());
  parallel::collective(world, [&] { io::check_outputs(outputs, inputs, "-o"); });
  parallel::collective(world, [&] {
    for (std::size_t k = static_cast<std::size_t>(world.rank()); k < a.shapes.size(); k += world.size()) {
      const io::OutputClaim claim({outputs[k]}, inputs, "-o", "graceloop lut build -o " + outputs[k].path.string());
      build_table(command_job(a.shapes[k], a), outputs[k].path);
    }
  });
  return 0;
}

struct CheckArgs {
  std::string lut, shape;
  int samples = 1000;
  int seed = 1;
};

/// Percentile of a sorted copy.
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

int run_check(const CheckArgs& a, const parallel::Comm& world) {
  auto table = geometry::ForceTable::load(a.lut);
  geometry::RayTracedForces model(geometry::load_shape(a.shape), table.options().sample_spacing_m);
  std::mt19937_64 rng(static_cast<std::uint64_t>(a.seed));
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> dirs;
  for (int k = 0; k < a.samples; ++k) dirs.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  nlohmann::json j;
  j["lut"] = a.lut;
  j["shape"] = a.shape;
  j["directions"] = a.samples;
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
  // lookup time: many calls over the same directions, results summed so they are not optimised away
  const int reps = std::max(1, 2000000 / a.samples);
  double sink = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
    for (const auto& d : dirs) sink += table.srp(d).force_srf_m2.x();
  double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
              (double(reps) * dirs.size());
  j["lookup_ns_per_call"] = ns;
  j["checksum"] = sink;
  if (world.rank() == 0) std::printf("%s\n", j.dump(2).c_str());
  return 0;
}

struct PlotArgs {
  std::vector<std::string> luts;
  std::string out = "figures";
  std::string standard;
  std::string script;
};

int run_plot(const PlotArgs& a, const parallel::Comm& world) {
  if (world.rank() != 0) return 0;
  const io::OutputClaim claim({{a.out, true}}, std::vector<fs::path>(a.luts.begin(), a.luts.end()), "-o",
                              "graceloop lut plot -o " + a.out);
  std::vector<std::string> args = {"-o", a.out};
  if (!a.standard.empty()) args.insert(args.end(), {"--standard", a.standard});
  args.insert(args.end(), a.luts.begin(), a.luts.end());
  return app::run_python(app::tool_script("plot_lut.py", a.script), args);
}

app::Registration reg("lut", "Force lookup tables: `lut build SHAPE.yaml... -o OUT`, `lut check`, `lut plot`",
                      [](CLI::App& cmd) -> app::Action {
  cmd.require_subcommand(1);
  auto b = std::make_shared<BuildArgs>();
  auto* build = cmd.add_subcommand("build", "Tabulate drag/SRP force and torque coefficients over (theta, phi) "
                                            "(one MPI rank per shape)");
  build->add_option("shapes", b->shapes, "Shape YAML files")->required();
  build->add_option("-o,--output", b->out, "Output file (one shape) or directory (several: <dir>/<stem>.h5)")
      ->required();
  build->add_option("--resolution-deg", b->resolution_deg, "Grid step in theta and phi [deg] (must divide 180)");
  build->add_option("--spacing-m", b->spacing_m, "Ray sample spacing on facets that can be shadowed [m]");
  auto c = std::make_shared<CheckArgs>();
  auto* check = cmd.add_subcommand("check", "Interpolation error of a table against direct ray tracing (JSON)");
  check->add_option("lut", c->lut, "Lookup table (HDF5)")->required();
  check->add_option("shape", c->shape, "Shape YAML the table was built from")->required();
  check->add_option("--samples", c->samples, "Number of random directions")->check(CLI::PositiveNumber);
  check->add_option("--seed", c->seed, "Seed of the random directions");
  auto p = std::make_shared<PlotArgs>();
  auto* plot = cmd.add_subcommand("plot", "PNG force maps and mesh renderings (runs tools/plot_lut.py)");
  plot->add_option("luts", p->luts, "Lookup tables (HDF5)")->required();
  plot->add_option("-o,--output", p->out, "Output directory for the PNG files");
  plot->add_option("--standard", p->standard, "Table of the reference shape for difference maps");
  plot->add_option("--script", p->script, "Plot script (default: tools/plot_lut.py of the source tree)");
  return [b, c, p, build, check, plot](const parallel::Comm& world) {
    if (build->parsed()) return run_build(*b, world);
    if (check->parsed()) return run_check(*c, world);
    return run_plot(*p, world);
  };
});

/// A complete table of this identity in another scenario folder of the run, if any.
std::optional<fs::path> complete_twin(const fs::path& run, const fs::path& name, const std::string& hash) {
  for (const auto& entry : fs::directory_iterator(run)) {
    const fs::path candidate = entry.path() / "lut" / name;
    if (entry.is_directory() && io::is_complete_output(candidate, hash)) return candidate;
  }
  return std::nullopt;
}

/// The lut stage: the table of each satellite's shape (once per distinct shape) with the
/// scenario's `lut` section, into RUN/<scenario>/lut/.
campaign::StageOutcome lut_stage(const campaign::StageContext& c) {
  campaign::StageOutcome outcome;
  outcome.skipped = true;
  std::vector<campaign::LutTable> tables;  // the statement for the orbit stage
  for (const auto& [sat, shape_file] : campaign::satellite_shapes(c.config)) {
    const campaign::LutJob job = campaign::lut_job(shape_file, c.config.child_or_empty("lut", "lookup-table settings"));
    const fs::path out = campaign::lut_output(c.directory, job);
    const std::string hash = sha256_hex(job.resolved);
    const bool built_already = std::any_of(tables.begin(), tables.end(), [&](const auto& t) { return t.table == out; });
    tables.push_back({sat, shape_file, out, hash});
    outcome.output = out;
    if (built_already || io::is_complete_output(out, hash)) continue;
    outcome.skipped = false;
    fs::create_directories(out.parent_path());
    if (auto twin = complete_twin(c.directory.parent_path(), out.filename(), hash)) {
      // The same shape and options in another scenario of the run: the same table.
      const fs::path tmp = out.string() + ".tmp";
      const io::RemovedOnSignal removal(tmp);
      fs::copy_file(*twin, tmp, fs::copy_options::overwrite_existing);
      fs::rename(tmp, out);
      spdlog::info("lut: {} is the table of {}, copied", out.string(), twin->string());
      continue;
    }
    build_table(job, out);
  }
  if (!tables.empty()) campaign::write_lut_statement(c.directory, tables);
  return outcome;
}

app::StageRegistration stage(
    "lut", [](const campaign::StageContext& c) { return app::on_first_rank(c, [&] { return lut_stage(c); }); },
    [](const campaign::StageContext& c) {
      for (const auto& [sat, shape_file] : campaign::satellite_shapes(c.config))
        campaign::lut_job(shape_file, c.config.child_or_empty("lut", "lookup-table settings"));
    });

}  // namespace
