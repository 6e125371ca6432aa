// `graceloop lifetime SCENARIO.yaml [-o OUT.h5]`: how long each satellite of a scenario stays up
// (lib/lifetime/lifetime.hpp), with the sensitivity to c_D; the runs shared over the MPI ranks
// and resumed from their part files (lib/lifetime/runs.hpp) when the command is run again.

#include <cstdio>
#include <optional>

#include "command.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "dynamics/scenario.hpp"
#include "io/guard.hpp"
#include "lifetime/lifetime.hpp"
#include "lifetime/runs.hpp"
#include "stages/lifetime.hpp"

namespace {

using namespace graceloop;

const int schema = (config::register_schema({"scenario.lifetime", "The lifetime section of a scenario (graceloop lifetime; lifetime/lifetime.hpp)",
                                             [](const config::Node& n) { lifetime::Settings::read(n); }}),
                    0);

app::Registration reg("lifetime", "Mission lifetime of each satellite of a scenario, with its sensitivity to c_D (runs shared over the ranks)",
                      [](CLI::App& cmd) -> app::Action {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto stop_after = std::make_shared<int>(-1);
  cmd.add_option("scenario", *file, "Scenario YAML file (its section lifetime: docs/config.md, scenario.lifetime)")->required()->check(CLI::ExistingFile);
  cmd.add_option("-o,--output", *out, "Output .h5 file (default: <name>.lifetime.h5 here)");
  cmd.add_option("--stop-after-runs", *stop_after, "Stop (exit 3) once each rank has finished this many runs, their parts kept (testing resume)");
  return [file, out, stop_after](const parallel::Comm& world) {
    dynamics::Scenario sc;
    lifetime::Settings settings;
    std::filesystem::path output;
    double span_s = 0;
    parallel::collective(world, [&] {
      sc = dynamics::read_scenario(*file);
      settings = stages::lifetime_settings(config::Node::load_file(*file));
      output = out->empty() ? std::filesystem::path(sc.name + ".lifetime.h5") : std::filesystem::path(*out);
      if (output.extension() != ".h5") throw InputError({*out, 0, "-o"}, "expected a .h5 file name");
      io::check_outputs({{output}}, {*file}, "-o");
      span_s = lifetime::span_limit_s(sc, settings);
    });
    std::optional<io::OutputClaim> claim;
    parallel::collective(world, [&] {
      if (world.rank() == 0) claim.emplace(std::vector<io::Output>{{output}}, std::vector<std::filesystem::path>{*file}, "-o",
                                           "graceloop lifetime -o " + output.string());
    });
    const auto lines = lifetime::run_all(world, sc, settings, span_s, output, *stop_after);
    if (!lines) return 3;
    for (const std::string& l : *lines) std::printf("%s\n", l.c_str());
    std::fflush(stdout);
    return 0;
  };
});

}  // namespace
