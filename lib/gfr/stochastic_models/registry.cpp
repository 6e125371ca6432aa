// The registered stochastic models. Adding one: its file under lib/gfr/stochastic_models/
// defines `StochasticKind <name>_kind()`; declare it here and list it below (docs/README.md,
// "A new stochastic model").
#include "core/error.hpp"
#include "gfr/stochastic_model.hpp"

namespace graceloop::gfr {

StochasticKind welch_kind();
StochasticKind paper_kind();
StochasticKind budget_kind();
StochasticKind white_kind();

std::span<const StochasticKind> stochastic_kinds() {
  static const StochasticKind kinds[] = {welch_kind(), paper_kind(), budget_kind(), white_kind()};
  return kinds;
}

const StochasticKind& stochastic_kind(std::string_view name) {
  for (const StochasticKind& k : stochastic_kinds())
    if (k.name == name) return k;
  GRACELOOP_REQUIRE(false, "unknown stochastic model '" + std::string(name) + "'");
  return stochastic_kinds().front();
}

std::vector<std::string> stochastic_names() {
  std::vector<std::string> names;
  for (const StochasticKind& k : stochastic_kinds()) names.emplace_back(k.name);
  return names;
}

}  // namespace graceloop::gfr
