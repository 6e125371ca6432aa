// `graceloop lut build|check|plot`: force lookup tables of satellite shapes.
//   build SHAPE.yaml... -o OUT   tables over (theta, phi); with several shapes OUT is a
//                                directory and MPI rank r builds shapes r, r + size, ...,
//                                each into its own file OUT/<name>.h5
//   check LUT.h5 SHAPE.yaml      interpolation error against direct ray tracing at random
//                                directions, and lookup time (JSON)
//   plot LUT.h5... -o DIR        figures (PNG) via tools/plot_lut.py (python3, matplotlib, h5py)
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "command.hpp"
#include "io/guard.hpp"
#include "geometry/lut.hpp"
#include "geometry/lut_check.hpp"
#include "campaign/lut_tables.hpp"
#include "core/install.hpp"
#include "stages/lut.hpp"

namespace {

using namespace graceloop;
namespace fs = std::filesystem;

struct BuildArgs {
  std::vector<std::string> shapes;
  std::string out;
  double resolution_deg = 1.0;
  double spacing_m = 0.05;
};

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
      stages::build_lut_table(command_job(a.shapes[k], a), outputs[k].path);
    }
  });
  return 0;
}

struct CheckArgs {
  std::string lut, shape;
  int samples = 1000;
  int seed = 1;
};

int run_check(const CheckArgs& a, const parallel::Comm& world) {
  const geometry::ForceTable table = geometry::ForceTable::load(a.lut);
  const geometry::RayTracedForces model(geometry::load_shape(a.shape), table.options().sample_spacing_m);
  nlohmann::json j = geometry::check_table(table, model, a.samples, static_cast<std::uint64_t>(a.seed));
  j["lut"] = a.lut;
  j["shape"] = a.shape;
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
  return run_python(tool_script("plot_lut.py", a.script), args);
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

}  // namespace
