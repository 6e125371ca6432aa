// `graceloop run JOB.yaml -o DIR`: the closed loop for every scenario of a campaign, stage by
// stage, skipping stages whose complete output (same config hash) already exists.
#include <sstream>

#include "campaign/campaign.hpp"
#include "command.hpp"
#include "core/config.hpp"
#include "stages/stage.hpp"

namespace {

using namespace graceloop;

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

const int schema = (config::register_schema({"campaign", "A campaign file (jobs/*.yaml): scenarios, stages, overrides, Slurm resources",
                                             [](const config::Node& n) { campaign::read_campaign(n, "."); }}),
                    0);

app::Registration reg("run", "Run a campaign (jobs/*.yaml): lut, orbit, noise, gfr and report for each scenario",
                      [](CLI::App& cmd) -> app::Action {
  struct Options {
    std::string job, output, stages;
    long scenario_index = -1;
    bool check = false;
  };
  auto o = std::make_shared<Options>();
  cmd.add_option("job", o->job, "Campaign file (jobs/*.yaml)")->required();
  cmd.add_option("-o,--output", o->output, "Run directory (one folder per scenario inside)")->required();
  cmd.add_option("--stages", o->stages, "Only these stages, comma-separated (default: the campaign's)");
  cmd.add_option("--scenario-index", o->scenario_index, "Only the scenario with this 0-based index (Slurm arrays)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--check", o->check, "Only read and check every scenario for every selected stage (nothing is written or run)");
  return [o](const parallel::Comm& world) {
    campaign::Campaign c;
    parallel::collective(world, [&] { c = campaign::read_campaign(o->job); });
    campaign::RunOptions ro{o->output, split_list(o->stages), o->scenario_index, o->check};
    for (const auto& st : ro.stages)
      if (!c.runs(st))
        throw InputError({"command line", 0, "--stages"}, "stage '" + st + "' is not one of the campaign's stages");
    campaign::run(c, stages::table(), ro, world);
    return 0;
  };
});

}  // namespace
