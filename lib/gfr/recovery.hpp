// The gravity field recovery: iterative weighted least squares of the spherical-harmonic
// coefficients from range accelerations, with the empirical stochastic model of Leipner
// et al. (sec. "Gravity field recovery"):
//
//   iteration 0:  P = I (stochastic model `budget`: the instrument budgets' correlation, and
//                 no further iteration)
//   iteration i:  P = R^-1, R the Toeplitz correlation of the autocovariance of the residuals
//                 of iteration i-1 (Hann-tapered per arc for `welch`, biased and untapered for
//                 `paper`; pooled over arcs), applied as the Levinson-Durbin prediction-error
//                 filter of order p; a per-arc polynomial (bias, drift) co-estimated and
//                 eliminated arc by arc (gfr/noise_model.hpp)
//   every one:    x = N^-1 w (PDPOTRF/PDPOTRS), refined `refinement_steps` times by the
//                 corrected semi-normal equations (x += N^-1 A^T P (l - A x), residuals from
//                 the observations; Bjorck 1996, sec. 2.5 and 6.6.5), v = l - A x,
//                 sigma0^2 = v^T P v / (s - r - arcs (d + 1))        (Leipner et al., eq. for sigma0,
//                 with the arc parameters counted)
//
// P is the inverse correlation (not covariance), so sigma0 stays in m/s^2 in every
// iteration; formal errors are sigma0 sqrt(diag N^-1) of the last iteration (PDPOTRI).
// A normal matrix that is not positive definite ends the recovery with a status naming the
// failing leading minor and the parameter there.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gfr/normals.hpp"
#include "gfr/settings.hpp"

namespace graceloop::gfr {

struct IterationSummary {
  double sigma0_m_s2 = 0;  ///< a-posteriori sigma0 [m/s^2]
  double vpv = 0;          ///< v^T P v [(m/s^2)^2]
  int filter_order = 0;    ///< order of the decorrelation filter used (0: P = I)
  AssemblyTiming assembly; ///< this rank's assembly time split [s]
  double solve_s = 0;      ///< PDPOTRF + PDPOTRS [s]
  std::vector<double> refinement_dx;  ///< |dx| of each refinement step [1]
  double refinement_s = 0;            ///< all refinement steps [s]
  long redundancy = 0;                ///< s - r - arc parameters [1]
  int max_degree = 0;                 ///< highest degree of this solution (model_degree before the last) [1]
  double absorbed_s = 0;              ///< the absorbed-noise draws after this solution [s]
  std::vector<double> model_psd;      ///< sigma0^2 times the model's correlation PSD on Recovery::spectrum_hz [(m/s^2)^2/Hz]
  std::vector<double> residual_psd;   ///< Welch PSD of the post-fit residuals (one Hann segment per arc) [(m/s^2)^2/Hz]
};

/// One pair's part of a recovery of several (recover over pairs): its share of the fit.
struct PairFit {
  std::vector<double> sigma0_m_s2;         ///< its own sigma0 per iteration (v_k^T P_k v_k over its share of the redundancy) [m/s^2]
  std::vector<double> weight;              ///< its weight per iteration, relative to the first pair's (sigma0_1^2 / sigma0_k^2 of the iteration before; 1 in iteration 0) [1]
  std::vector<double> residuals_m_s2;      ///< post-fit residuals of the last iteration, arc polynomials removed [m/s^2]
  std::vector<double> arc_parameters;      ///< their estimates of the last iteration, arcs x count row-major [m/s^2]
};

struct Recovery {
  int failing_minor = 0;        ///< 1-based leading minor of N that is not positive definite; 0: fine
  int failed_iteration = -1;    ///< iteration of that failure
  std::string problem;          ///< what failed, for the message; empty on success
  std::vector<double> x;        ///< estimated parameters, in Parameters order (with per-arc fields, their degrees the arcs' mean) [1]
  std::vector<double> formal;   ///< formal errors [1] (empty when not requested)
  std::vector<IterationSummary> iterations;
  std::vector<double> residuals_m_s2;      ///< post-fit residuals of the last iteration, arc polynomials removed [m/s^2]
  int arc_parameter_count = 0;             ///< empirical parameters per arc (0: none) [1]
  std::vector<double> arc_parameters;      ///< their estimates of the last iteration, arcs x count row-major [m/s^2]
  int arc_field_degree = 0;                ///< highest degree of the per-arc fields (0: none; Settings::arc_field_degree) [1]
  std::vector<double> arc_fields;          ///< the per-arc fields of the last iteration, arcs x (degrees min..arc_field_degree) row-major [1]
  std::vector<double> arc_field_variance;  ///< their diag (B_a^T P B_a)^-1, each arc alone, for unit sigma0 [1]
  std::vector<double> arc_starts_t_tt_s;   ///< the first epoch of each arc (the orbit's TT seconds) [s]
  std::vector<double> spectrum_hz;         ///< frequency axis of the iterations' PSDs [Hz]
  std::vector<double> target_psd;          ///< the a-priori noise PSD on that axis (empty when unknown) [(m/s^2)^2/Hz]
  std::optional<NormalEquations> normals;  ///< N and w of the last iteration (write_normals)
  double formal_s = 0;                     ///< PDPOTRI time [s]
  /// Per pair, with more than one (empty for one: the fields above are that pair's).
  std::vector<PairFit> pairs;
  bool ok() const { return problem.empty(); }
};

/// One pair's observations for a recovery of several: its orbit, observations and a-priori
/// noise PSD (budget model), each weighted by its own stochastic model.
struct PairData {
  const PairOrbit* orbit = nullptr;
  const Observations* observations = nullptr;
  NoisePsd budget;
};

/// The observations a recovery is asked for, before they exist (a campaign's scenario) or as
/// an orbit file holds them: how many epochs, at which sampling, and how messages name them.
struct ObservationPlan {
  std::size_t epochs = 0;     ///< observations (one per epoch) [1]
  double sampling_s = 0;      ///< their sampling [s]
  std::string sampling_name;  ///< e.g. "the orbit's sampling in orbit.h5", "the scenario's output_step_s"
  std::string epochs_name;    ///< e.g. "orbit.h5", "the scenario's span (0.5 d at 5 s, both ends)"
};

/// The checks of a recovery request that need no orbit or field data, each InputError naming
/// its key: the observations' sampling equals sampling_s; arc_length_s is a whole multiple
/// (>= 2) of it; max_degree is within the reference field's degree; and there are more
/// observations than unknowns ((max_degree + 1)^2 - min_degree^2: the normal equations of
/// fewer are singular), the message naming the highest degree the epochs support. The
/// campaign runs it on a scenario's planned epochs before any stage runs, check_inputs on the
/// orbit's.
void check_request(const Settings& settings, const ObservationPlan& observations, int reference_degree,
                   const std::string& reference_source);

/// The highest max_degree whose unknowns (from min_degree) are fewer than `epochs`; below
/// min_degree when none is.
int highest_supported_degree(std::size_t epochs, int min_degree);

/// Checks, before any heavy work, that the inputs can give a solution: the orbit's
/// sampling is even and check_request on its epochs (which bounds max_degree by the
/// reference field's degree, the degree of the gradient basis built from it). Throws
/// InputError naming the key or file.
void check_inputs(const Settings& settings, const PairOrbit& orbit, int reference_degree,
                  const std::string& reference_source);

/// The memory one rank needs for a recovery, estimated before it starts [bytes].
struct MemoryEstimate {
  double normals = 0;  ///< its share of N (factored and inverted in place) [B]
  double design = 0;   ///< the assembly's and the refinement's row buffers [B]
  double series = 0;   ///< orbit, observations, residuals, weights: 40 values per epoch x 8 B
  double draws = 0;    ///< absorbed-noise draws (welch, from iteration 2): draws x (2 epochs + 2 unknowns) x 8 B
  double total() const { return normals + design + series + draws; }
};
/// From the cost model (gfr/cost_model.hpp) on the busiest rank of the squarest grid.
MemoryEstimate estimate_memory(const Settings& settings, std::size_t epochs, int ranks);

/// InputError naming the key of the largest part (max_degree, batch_size or
/// absorbed_noise_draws) when the estimate exceeds `limit_bytes` (the node's physical memory:
/// what cannot fit even with one rank per node).
void check_memory(const Settings& settings, std::size_t epochs, int ranks, double limit_bytes);

/// The right-hand side of one refinement step, g = A^T P (l - A x): the residuals from the
/// observations (design rows recomputed batch by batch, shared round-robin over the ranks,
/// accumulated in long double), weighted arc by arc (P = W^T (I - Q) W: the filter with the
/// arc polynomial eliminated), multiplied by A^T. Collective over comm; the result on every
/// rank. [1/(m/s^2) units of N x]
Eigen::VectorXd refinement_rhs(const parallel::Comm& comm, DesignRows& design, const std::vector<double>& l,
                               const Eigen::VectorXd& x, const std::vector<std::size_t>& arcs,
                               const ArcWeighting& weighting, int batch_size);

/// Runs the iterations on all processes of grid (collective over comm, whose ranks form
/// the grid). Observations from synthesise(); `budget` is the a-priori PSD of the noise
/// (required by the `budget` model, drawn next to the others when known; may be empty).
Recovery recover(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const Settings& settings,
                 const GradientBasis& basis, const Parameters& params, const PairOrbit& orbit,
                 const Observations& observations, const NoisePsd& budget = {});

/// The same over several pairs (e.g. MAGIC's polar and inclined pairs; GROOPS's
/// NormalsAccumulate): N = sum_k w_k A_k^T P_k A_k, w = sum_k w_k A_k^T P_k l_k, each pair with
/// its own arcs, decorrelation filter (re-estimated from its own residuals) and arc
/// parameters, and its weight w_k = sigma0_1^2 / sigma0_k^2 from the iteration before (1 in
/// iteration 0): a variance-component estimate in units of the first pair's noise, whose
/// sigma0_k is v_k^T P_k v_k over its share n_k/n of the unknowns' redundancy. sigma0 of the
/// solution is sqrt(sum_k w_k v_k^T P_k v_k / (n - u - arc parameters)), formal errors
/// sigma0 sqrt(diag N^-1). One pair gives exactly recover() above.
Recovery recover(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const Settings& settings,
                 const GradientBasis& basis, const Parameters& params, std::span<const PairData> pairs);

/// Degree RMS in geoid height: R sqrt(sum_m (dC_nm^2 + dS_nm^2) / (2n + 1)) per degree
/// n = 0..params.max_degree() (zero for degrees not estimated). [m]
std::vector<double> degree_rms_geoid_m(const Parameters& params, const std::vector<double>& values, double radius_m);

}  // namespace graceloop::gfr
