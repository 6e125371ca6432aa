// The stochastic model "white": P = I, ordinary least squares without arc parameters, one
// solution. The baseline against which the decorrelating models are judged; its formal errors
// are right for white noise only (for the SGRS's red noise they are far too small).
#include "gfr/stochastic_model.hpp"

namespace graceloop::gfr {

namespace {
std::vector<double> prior(const NoisePsd&, double, int) { return {}; }  // empty: P = I
}  // namespace

StochasticKind white_kind() {
  return {"white", "P = I, no arc parameters, one solution (ordinary least squares; formal errors right for white noise only)", prior,
          nullptr, false, false, -1};
}

}  // namespace graceloop::gfr
