#include "gfr/settings.hpp"

#include <algorithm>

namespace graceloop::gfr {

Settings Settings::read(const config::Node& n) {
  Settings s;
  auto degree_ok = [](const int& v) -> std::optional<std::string> {
    if (v < 0 || v > max_settable_degree) return "must be within 0.." + std::to_string(max_settable_degree);
    return std::nullopt;
  };
  s.max_degree = n.get<int>("max_degree", s.max_degree, "1", "highest estimated degree L", config::positive_int);
  s.max_degree_at = n.location("max_degree");
  s.min_degree = n.get<int>("min_degree", s.min_degree, "1", "lowest estimated degree (0, 1 or 2; lower degrees are taken from the reference as known)",
                            degree_ok);
  if (!n.documenting() && s.min_degree > s.max_degree)
    n.fail("min_degree", "value " + std::to_string(s.min_degree) + " above max_degree " + std::to_string(s.max_degree));
  if (!n.documenting() && s.min_degree > 2)
    n.fail("min_degree", "value " + std::to_string(s.min_degree) + " must be 0, 1 or 2");
  s.sampling_s = n.get<double>("sampling_s", s.sampling_s, "s", "observation sampling (must equal the orbit's)", config::positive);
  s.sampling_at = n.location("sampling_s");
  s.arc_length_s = n.get<double>("arc_length_s", s.arc_length_s, "s", "arc length: the unit of work; decorrelation restarts at each arc",
                                 config::positive);
  s.arc_length_at = n.location("arc_length_s");
  s.block_size = n.get<int>("block_size", s.block_size, "1", "block-cyclic block size of the normal matrix", config::positive_int);
  s.batch_size = n.get<int>("batch_size", s.batch_size, "1", "epochs per design-matrix batch (rank-k update size)", config::positive_int);
  s.batch_size_at = n.location("batch_size");
  s.filter_order = n.get<int>("filter_order", s.filter_order, "1", "order p of the Levinson-Durbin prediction-error filter",
                              config::non_negative_int);
  if (!n.documenting() && s.filter_order >= s.arc_length_s / s.sampling_s)
    n.fail("filter_order", "value " + std::to_string(s.filter_order) + " must be below the epochs per arc (arc_length_s / sampling_s = " +
                               std::to_string(s.arc_length_s / s.sampling_s) + ")");
  if (!n.documenting() && s.max_degree > max_settable_degree)
    n.fail("max_degree", "value " + std::to_string(s.max_degree) + " must be within 1.." + std::to_string(max_settable_degree));
  s.iterations = n.get<int>("iterations", s.iterations, "1",
                            "solutions computed: iteration 0 with P = I, then each re-weighted from the previous residuals (welch converges in 4; Leipner et al. used 3; budget computes one). "
                            "At most 20: each is a full assembly and solution (the recovery's cost), 5x what the re-weighting needs",
                            config::int_within(1, max_iterations, "each iteration is a full assembly and solution"));
  s.model_degree = n.get<int>(
      "model_degree", s.model_degree, "1",
      "highest degree of the solutions before the last, whose residuals only estimate the noise model (capped at "
      "max_degree; the last solution is always to max_degree). Closed-loop residuals hold no signal above it, and the "
      "redundancy correction is that of the truncated solution; docs/gfr.md",
      degree_ok);
  if (!n.documenting() && s.model_degree < s.min_degree)
    n.fail("model_degree", "value " + std::to_string(s.model_degree) + " below min_degree " + std::to_string(s.min_degree));
  s.refinement_steps = n.get<int>(
      "refinement_steps", s.refinement_steps, "1",
      "iterative refinement steps of each solution with residuals recomputed from the observations "
      "(corrected semi-normal equations, Bjorck 1996); 0: plain Cholesky solution. At most 10: each step is one or two "
      "passes over all design rows, and each multiplies the error by u kappa(N), so two reach the round-off floor",
      config::int_within(0, max_refinement_steps, "each step is a pass over all design rows"));
  s.refinement_tolerance = n.get<double>(
      "refinement_tolerance", s.refinement_tolerance, "1",
      "refinement stops after the step whose correction |dx|/|x| is below this: the solution was already that "
      "accurate, and the next step would change it by ~u kappa(N) times less. 0: always refinement_steps steps",
      config::within(0, 1e-3, "a relative change of the solution"));
  std::string model = n.get<std::string>("functional_model", "with_centrifugal", "",
                                         "with_centrifugal (rigorous) or gradient_only (Leipner et al.'s optimistic variant)",
                                         config::one_of({"with_centrifugal", "gradient_only"}));
  s.model = model == "gradient_only" ? FunctionalModel::gradient_only : FunctionalModel::with_centrifugal;
  std::string models;
  for (const StochasticKind& k : stochastic_kinds()) models += (models.empty() ? "" : "; ") + std::string(k.name) + ": " + std::string(k.description);
  const std::string stochastic = n.get<std::string>("stochastic_model", "welch", "", models + " (docs/gfr.md)", config::one_of(stochastic_names()));
  s.stochastic_at = n.location("stochastic_model");
  s.stochastic = &stochastic_kind(n.documenting() ? "welch" : stochastic);
  s.absorbed_noise_draws = n.get<int>(
      "absorbed_noise_draws", s.absorbed_noise_draws, "1",
      "welch model: Monte-Carlo draws of the noise absorbed by the solution (A delta, delta ~ N(0, sigma0^2 N^-1)), "
      "added to the residuals' autocovariance (the residuals lack it); 0: none. At most 1000: their mean is then "
      "within 1/sqrt(2000) = 2 % of the absorbed part; memory draws x (2 epochs + 2 unknowns) x 8 B on every rank",
      config::int_within(0, max_absorbed_noise_draws, "memory draws x (2 epochs + 2 unknowns) x 8 B per rank"));
  s.absorbed_draws_at = n.location("absorbed_noise_draws");
  const std::string arc = n.get<std::string>(
      "arc_parameters", "auto", "",
      "per-arc empirical parameters co-estimated and eliminated: none, bias, bias_drift (Legendre polynomial of "
      "degree 0/1 in time per arc); auto: none for the paper model, bias_drift otherwise",
      config::one_of({"auto", "none", "bias", "bias_drift"}));
  s.arc_polynomial_degree = arc == "none" ? -1 : arc == "bias" ? 0 : arc == "bias_drift" ? 1
                            : s.stochastic->auto_arc_polynomial_degree;
  s.arc_field_degree = n.get<int>(
      "arc_field_degree", s.arc_field_degree, "1",
      "highest degree of a low-degree gravity field estimated per arc beside the field of the whole span (Wiese et al. "
      "2011: daily fields with arc_length_s 86400), against the aliasing of a signal that varies within the span; "
      "degrees min_degree..arc_field_degree are then the arcs' own and the solution's low degrees their mean. 0: none. "
      "Below model_degree and max_degree; one pair only; one arc must determine its field (docs/gfr.md, \"Per-arc fields\")",
      config::non_negative_int);
  s.arc_field_at = n.location("arc_field_degree");
  if (!n.documenting() && s.arc_field_degree > 0 &&
      (s.arc_field_degree < s.min_degree || s.arc_field_degree >= std::min(s.model_degree, s.max_degree)))
    n.fail("arc_field_degree", "value " + std::to_string(s.arc_field_degree) + " must be 0 or within min_degree " +
                                   std::to_string(s.min_degree) + " .. " + std::to_string(std::min(s.model_degree, s.max_degree) - 1) +
                                   " (below model_degree and max_degree: the span's field keeps the degrees above it)");
  s.reference_field = n.get<std::string>("reference_field", s.reference_field, "",
                                         "reference gravity field (ICGEM .gfc), relative to the data directory or absolute");
  s.formal_errors = n.get<bool>("formal_errors", s.formal_errors, "", "compute formal errors (diagonal of N^-1, PDPOTRI)");
  s.write_normals = n.get<bool>("write_normals", s.write_normals, "", "write N (upper triangle) and w of the last iteration");
  return s;
}

}  // namespace graceloop::gfr
