// Leipner et al.'s stochastic model "paper" (after Koch 2010): the biased, untapered
// autocovariance r_k = 1/N sum v_n v_{n+k} of the post-fit residuals pooled over arcs,
// re-estimated after each solution; no arc parameters. Its rectangular window leaks red noise
// into the gravity band (noise_model.hpp).
#include "gfr/stochastic_model.hpp"

namespace graceloop::gfr {

namespace {
std::vector<double> reestimate(const ResidualNoise& e) { return pooled_autocovariance(e.residuals, e.arcs, e.max_lag); }
}  // namespace

StochasticKind paper_kind() {
  return {"paper", "Leipner et al.'s biased untapered autocovariance (leaks red noise into the gravity band)", nullptr, reestimate,
          false, false, -1};
}

}  // namespace graceloop::gfr
