#include "stages.hpp"

#include <chrono>
#include <cmath>

#include "io/hdf5.hpp"
#include "io/layout.hpp"

namespace graceloop::app {

namespace {
campaign::StageTable& table() {
  static campaign::StageTable t;
  return t;
}
}  // namespace

StageRegistration::StageRegistration(std::string name, campaign::StageFunction function, campaign::StageCheck check) {
  if (check) table().checks.emplace_back(name, std::move(check));
  table().stages.emplace_back(std::move(name), std::move(function));
}

const campaign::StageTable& stage_table() { return table(); }

config::Node section_with(const campaign::StageContext& context, const std::string& key, const YAML::Node& derived) {
  YAML::Node section = context.config.yaml()[key];
  if (section && !section.IsNull() && !section.IsMap())
    context.config.fail(key, "expected a mapping of the " + key + " stage's keys");
  YAML::Node out = section && section.IsMap() ? YAML::Clone(section) : YAML::Node(YAML::NodeType::Map);
  for (const auto& kv : derived)
    if (!out[kv.first.as<std::string>()]) out[kv.first.as<std::string>()] = kv.second;
  // The node's name is the scenario file: relative paths resolve from its folder.
  return config::Node::from_yaml(out, context.scenario.file.string() + " (section " + key + ")");
}

std::string input_identity(const std::vector<std::filesystem::path>& inputs) {
  std::string out;
  for (const auto& p : inputs) {
    io::Reader r(p);
    const layout::Attribute& config = layout::every_file::config_sha256;
    out += "# input " + p.filename().string() + " " + config.name + " " + r.attribute(config.object, config.name) + "\n";
  }
  return out;
}

PlannedEpochs planned_epochs(const campaign::StageContext& context) {
  const config::Node& n = context.config;
  PlannedEpochs e;
  e.step_s = n.get<double>("output_step_s", 5.0, "s", "output sampling step", config::positive);
  e.span_days = n.get<double>("span_days", 30.0, "d", "simulated span", config::positive);
  e.count = static_cast<std::size_t>(std::llround(e.span_days * 86400.0 / e.step_s)) + 1;
  return e;
}

campaign::StageOutcome on_first_rank(const campaign::StageContext& context,
                                     const std::function<campaign::StageOutcome()>& work) {
  campaign::StageOutcome out;
  parallel::collective(context.comm, [&] {
    if (context.comm.rank() == 0) out = work();
  });
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace graceloop::app
