// `graceloop gfr SETTINGS.yaml --orbit orbit.h5 [--noise noise.h5] -o gfr.h5`: gravity field
// recovery by the acceleration approach on all ranks (one BLACS grid). The YAML holds the
// keys of gfr::Settings at its top level (docs/gfr.md); in a campaign the same keys are the
// scenario's `gfr` section. The recovery itself is the gfr stage's (lib/stages/gfr.hpp).
#include <spdlog/spdlog.h>

#include <memory>

#include "command.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "io/guard.hpp"
#include "stages/gfr.hpp"

namespace {

using namespace graceloop;
namespace fs = std::filesystem;

const int schema = (config::register_schema({"scenario.gfr", "The gfr section of a scenario (or the top level of a `graceloop gfr` settings file); in a campaign sampling_s comes from the scenario's output_step_s",
                                             [](const config::Node& n) { stages::read_gfr_job(n); }}),
                    0);

struct Options {
  std::string settings, output;
  std::vector<std::string> orbit, noise;
};

app::Registration reg("gfr", "Gravity field recovery from the orbit and noise files (acceleration approach, ScaLAPACK)",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  cmd.add_option("settings", o->settings, "YAML with the gfr keys at its top level (docs/gfr.md)")->required();
  cmd.add_option("--orbit", o->orbit, "orbit file (HDF5, layout in docs/gfr.md); once per pair for a recovery over several pairs")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("--noise", o->noise, "noise file (HDF5), once per --orbit in the same order; without any the observations are noise-free")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("-o,--output", o->output, "output file (HDF5)")->required();
  return [o](const parallel::Comm& world) {
    stages::GfrJob job;
    std::vector<fs::path> inputs = {o->settings};
    std::vector<stages::PairFiles> files;
    for (std::size_t k = 0; k < o->orbit.size(); ++k) {
      files.push_back({o->orbit[k], k < o->noise.size() ? fs::path(o->noise[k]) : fs::path()});
      inputs.push_back(o->orbit[k]);
      if (k < o->noise.size()) inputs.push_back(o->noise[k]);
    }
    parallel::collective(world, [&] {
      if (!o->noise.empty() && o->noise.size() != o->orbit.size())
        throw InputError({"command line", 0, "--noise"}, fmt::format("{} noise files for {} orbit files: give one per --orbit, in the same "
                                                                     "order, or none", o->noise.size(), o->orbit.size()));
      io::check_outputs({{o->output}}, inputs, "-o");
      job = stages::gfr_job(config::Node::load_file(o->settings), "");
      if (!job.spec.pairs.empty())
        throw InputError(job.spec.pairs_at, "pairs names scenarios of a campaign; graceloop gfr takes --orbit (and --noise) once per pair instead");
    });
    io::OutputClaim claim;
    parallel::collective(world, [&] {
      if (world.rank() == 0) claim = io::OutputClaim({{o->output}}, inputs, "-o", "graceloop gfr -o " + o->output);
    });
    std::string problem = stages::run_recovery(job, files, o->output, world);
    if (problem.empty()) return 0;
    if (world.rank() == 0) spdlog::error("gfr: {}", problem);
    return 2;
  };
});

}  // namespace
