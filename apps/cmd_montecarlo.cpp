// `graceloop montecarlo MC.yaml -o DIR`: K noise realisations of one scenario recovered with
// each stochastic model, formal against true errors per degree (lib/stages/montecarlo.hpp).
#include <memory>

#include "command.hpp"
#include "core/config.hpp"
#include "stages/montecarlo.hpp"

namespace {

using namespace graceloop;

const int schema = (config::register_schema({"montecarlo", "A Monte Carlo run of `graceloop montecarlo` (orbit, realisations, models, noise and gfr sections)",
                                             [](const config::Node& n) { stages::read_montecarlo_settings(n); }}),
                    0);

struct Options {
  std::string settings, output;
};

app::Registration reg("montecarlo",
                      "Monte Carlo: K noise realisations of one scenario recovered with each stochastic model; "
                      "formal against true errors per degree",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  cmd.add_option("settings", o->settings, "YAML with orbit, realisations, models, noise and gfr (docs/gfr.md)")->required();
  cmd.add_option("-o,--output", o->output, "output directory (noise-K.h5, MODEL/gfr-K.h5, montecarlo.h5)")->required();
  return [o](const parallel::Comm& world) { return stages::run_montecarlo(o->settings, o->output, world); };
});

}  // namespace
