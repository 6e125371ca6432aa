// The seam of the recovery's stochastic models (docs/gfr.md, "Stochastic models"): where each
// iteration's decorrelation filter comes from. One model is one StochasticKind in its own file
// under lib/gfr/stochastic_models/, listed once in stochastic_models/registry.cpp; the key
// `stochastic_model` takes the registered names, and the recovery (recovery.cpp) asks the
// kind only what this header declares.
//
// A model is either fixed (its a-priori autocovariance gives the filter of the one solution)
// or re-estimated (after each solution, from its post-fit residuals: the next iteration's
// autocovariance), never both.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gfr/noise_model.hpp"

namespace graceloop::gfr {

/// What a re-estimating model sees after one solution.
struct ResidualNoise {
  std::span<const double> residuals;              ///< post-fit residuals, after the arc polynomials [m/s^2]
  const std::vector<std::size_t>& arcs;           ///< arc starts
  int max_lag;                                    ///< the filter order: r_0..r_max_lag wanted
  const std::vector<std::vector<double>>& draws;  ///< absorbed-noise draws (empty unless the kind asks for them)
  const ArcWeighting& weighting;                  ///< the weighting the solution used
  double sigma0_m_s2;                             ///< its a-posteriori sigma0 [m/s^2]
  double sampling_s;                              ///< [s]
};

struct StochasticKind {
  std::string_view name;          ///< the value of stochastic_model
  std::string_view description;   ///< for docs/config.md
  /// Fixed models: the a-priori autocovariance r_0..max_lag from the noise file's target PSD
  /// (needs_noise_psd) [(m/s^2)^2]; an empty result is P = I. Null for re-estimating models.
  std::vector<double> (*prior)(const NoisePsd& psd, double sampling_s, int max_lag);
  /// Re-estimating models: the noise's autocovariance r_0..max_lag. Null for fixed models.
  std::vector<double> (*reestimate)(const ResidualNoise& noise);
  bool needs_noise_psd;           ///< a noise file with target spectra (/targets) is required
  bool uses_absorbed_draws;       ///< draws of the absorbed noise from the third solution on
  int auto_arc_polynomial_degree; ///< arc_parameters: auto (-1 none, 0 bias, 1 bias and drift)
  bool fixed() const { return prior != nullptr; }
};

/// The registered models (stochastic_models/registry.cpp).
std::span<const StochasticKind> stochastic_kinds();
/// The kind of a registered name (PreconditionError otherwise: the config check comes first).
const StochasticKind& stochastic_kind(std::string_view name);
/// The registered names, for the config check.
std::vector<std::string> stochastic_names();

}  // namespace graceloop::gfr
