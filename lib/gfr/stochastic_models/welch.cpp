// The default stochastic model "welch": Hann-tapered lagged products of the residuals per arc
// (Welch 1967; Percival & Walden 1993, sec. 6.17), re-estimated after each solution; from the
// third solution on corrected for the noise the solution absorbed (absorbed-noise draws,
// noise_model.hpp). With bias and drift per arc.
#include "gfr/stochastic_model.hpp"

namespace graceloop::gfr {

namespace {
std::vector<double> reestimate(const ResidualNoise& e) {
  if (e.draws.empty()) return tapered_autocovariance(e.residuals, e.arcs, e.max_lag);
  return redundancy_corrected_autocovariance(e.residuals, e.draws, e.weighting.filter(), e.sigma0_m_s2 * e.sigma0_m_s2, e.sampling_s,
                                             e.arcs, e.max_lag);
}
}  // namespace

StochasticKind welch_kind() {
  return {"welch", "Hann-tapered autocovariance of the residuals per arc (default)", nullptr, reestimate, false, true, 1};
}

}  // namespace graceloop::gfr
