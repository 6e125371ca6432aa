// Settings of the gravity field recovery, read from a config section (keys declared in
// Settings::read; docs/gfr.md lists them).
#pragma once

#include <string>

#include "core/config.hpp"
#include "gfr/noise_model.hpp"
#include "gfr/stochastic_model.hpp"
#include "gfr/observations.hpp"

namespace graceloop::gfr {

/// The highest degree a setting may ask for (max_degree, model_degree; docs/faults.md).
inline constexpr int max_settable_degree = 2000;
/// Bounds of the counts of work (docs/faults.md, "Limits"); the key descriptions say why.
inline constexpr int max_iterations = 20;
inline constexpr int max_refinement_steps = 10;
inline constexpr int max_absorbed_noise_draws = 1000;

struct Settings {
  int max_degree = 90;             ///< highest estimated degree L [1]
  int min_degree = 2;              ///< lowest estimated degree (0, 1 or 2) [1]
  double sampling_s = 5.0;         ///< observation sampling; must equal the orbit's [s]
  double arc_length_s = 86400.0;   ///< arc length: the decorrelation restarts at each arc [s]
  int block_size = 128;            ///< block-cyclic block size of N [1]
  int batch_size = 1024;           ///< epochs per design-matrix batch [1]
  int filter_order = 100;          ///< order p of the prediction-error filter [1]
  int iterations = 4;              ///< solutions computed: iteration 0 with P = I, then re-weighted [1]
  int model_degree = 40;           ///< highest degree of the solutions before the last (capped at max_degree) [1]
  int refinement_steps = 2;        ///< most iterative refinement steps per solution (0: none) [1]
  double refinement_tolerance = 1e-12;  ///< refinement stops after a step with |dx|/|x| below it [1]
  FunctionalModel model = FunctionalModel::with_centrifugal;
  const StochasticKind* stochastic = &stochastic_kind("welch");  ///< where each iteration's filter comes from (stochastic_model.hpp)
  int absorbed_noise_draws = 8;    ///< Monte-Carlo draws of the noise the solution absorbed (welch; 0: none) [1]
  int arc_polynomial_degree = 1;   ///< per-arc empirical polynomial (-1 none, 0 bias, 1 bias + drift) [1]
  int arc_field_degree = 0;        ///< highest degree of a gravity field estimated per arc (0: none; gfr/arc_fields.hpp) [1]
  std::string reference_field = "gravity/eigen-6s.gfc";  ///< ICGEM file, relative to the data dir
  bool formal_errors = true;       ///< compute formal errors (PDPOTRI)
  bool write_normals = false;      ///< write N and w of the last iteration
  InputLocation max_degree_at, sampling_at, arc_length_at, stochastic_at, batch_size_at, absorbed_draws_at, arc_field_at;  ///< where the keys were (for errors)

  /// Reads the keys of the `gfr` section; checks every value on its own.
  static Settings read(const config::Node& node);
};

}  // namespace graceloop::gfr
