// `graceloop orbit SCENARIO.yaml... -o OUT`: the orbit and attitude simulation of the pair,
// one HDF5 file per scenario; under mpirun the scenarios are dealt out to the ranks
// (scenario i on rank i mod size). Every scenario file is read and checked on every rank
// before any computation starts, so a bad file ends the run at once with its key and reason.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

#include "command.hpp"
#include "core/hash.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "platform/platform.hpp"
#include "stages/orbit.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "dynamics/scenario.hpp"
#include "dynamics/simulation.hpp"

namespace {

using namespace graceloop;

/// The output file of each scenario: -o itself for one scenario and a name ending in .h5,
/// else -o/<name>.orbit.h5 (names are plain: config::plain_name). Several scenarios need a
/// folder; a .h5 name for them is refused rather than made a folder.
std::vector<io::Output> outputs_for(const std::string& out, const std::vector<dynamics::Scenario>& scenarios) {
  const std::filesystem::path o(out);
  if (scenarios.size() == 1 && o.extension() == ".h5") return {{o}};
  if (o.extension() == ".h5")
    throw InputError({out, 0, "-o"}, "names a .h5 file, but the " + std::to_string(scenarios.size()) +
                                         " scenarios write one file each: give a folder");
  std::vector<io::Output> files;
  for (const auto& sc : scenarios) files.push_back({o / (sc.name + ".orbit.h5")});
  return files;
}

const int thruster_schema = (config::register_schema({"thruster", "A drag-compensation thruster (configs/thrusters/*.yaml; satellites.<S>.platform.thruster of a scenario)",
                                                       [](const config::Node& n) { platform::read_thruster(n); }}),
                             0);
const int schema = (config::register_schema({"scenario", "A scenario file (configs/scenarios/*.yaml): the orbit stage's keys; its lut, noise and gfr sections are scenario.lut, scenario.noise and scenario.gfr",
                                             [](const config::Node& n) { dynamics::read_scenario(n); }}),
                    0);

app::Registration reg("orbit", "Orbit and attitude simulation of the satellite pair (one scenario per rank)",
                      [](CLI::App& cmd) -> app::Action {
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto stop_after_h = std::make_shared<double>(-1.0);
  auto keys = std::make_shared<bool>(false);
  cmd.add_option("scenarios", *files, "Scenario YAML files (configs/scenarios/*.yaml)")->check(CLI::ExistingFile);
  cmd.add_option("-o,--output", *out, "Output .h5 file (one scenario) or directory (<name>.orbit.h5 per scenario)");
  cmd.add_flag("--keys", *keys, "Print the scenario keys of the orbit stage (Markdown table) and exit");
  cmd.add_flag("--resume", *resume, "Continue from the checkpoint next to the output (<output>.ckpt)");
  cmd.add_option("--stop-after-h", *stop_after_h, "Stop at the first checkpoint after this many simulated hours (testing resume)");
  return [files, out, resume, stop_after_h, keys](const parallel::Comm& world) {
    if (*keys) {
      std::vector<config::KeyDoc> docs;
      dynamics::read_scenario(config::Node::documentation(&docs));
      if (world.rank() == 0) std::printf("%s", config::markdown(docs).c_str());
      return 0;
    }
    if (files->empty() || out->empty()) throw InputError({"command line"}, "give scenario files and -o OUTPUT (or --keys)");
    std::vector<dynamics::Scenario> scenarios;
    std::vector<io::Output> outputs;
    const std::vector<std::filesystem::path> inputs(files->begin(), files->end());
    parallel::collective(world, [&] {
      for (const auto& f : *files) scenarios.push_back(dynamics::read_scenario(f));
      outputs = outputs_for(*out, scenarios);
      io::check_outputs(outputs, inputs, "-o");
    });
    int status = 0;
    parallel::collective(world, [&] {
      for (std::size_t i = 0; i < scenarios.size(); ++i) {
        if (static_cast<int>(i % world.size()) != world.rank()) continue;
        const auto& sc = scenarios[i];
        dynamics::RunOptions opt;
        opt.output = outputs[i].path;
        const io::OutputClaim claim({outputs[i]}, inputs, "-o", "graceloop orbit -o " + opt.output.string());
        opt.resume = *resume;
        if (*stop_after_h >= 0) opt.stop_after_s = *stop_after_h * 3600.0;
        dynamics::ForceModel forces = dynamics::prepare_models(sc);
        spdlog::info("orbit {}: {} days from {}, output every {} s -> {}", sc.name, sc.span_s / 86400.0,
                     time::iso(sc.epoch_utc, 0), sc.output_step_s, opt.output.string());
        auto sum = dynamics::run_simulation(sc, forces, opt);
        if (!sum.completed) {
          spdlog::warn("orbit {}: stopped at the checkpoint as asked ({} rows)", sc.name, sum.rows);
          status = 3;
          continue;
        }
        stages::log_orbit_summary(sc, sum);
      }
    });
    return status;
  };
});

}  // namespace
