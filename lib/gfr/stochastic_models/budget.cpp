// The stochastic model "budget": the instrument budgets' PSD (the noise file's line-of-sight
// target: LRI plus both accelerometers) as the a-priori covariance, the optimal reference;
// fixed, so one solution. Its autocovariance by an inverse FFT of the PSD (noise_model.hpp).
#include "gfr/stochastic_model.hpp"

namespace graceloop::gfr {

namespace {
std::vector<double> prior(const NoisePsd& psd, double sampling_s, int max_lag) { return autocovariance_from_psd(psd, sampling_s, max_lag); }
}  // namespace

StochasticKind budget_kind() {
  return {"budget", "the noise file's target PSDs as a-priori covariance (fixed: one solution)", prior, nullptr, true, false, 1};
}

}  // namespace graceloop::gfr
