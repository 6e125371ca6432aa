#include "gfr/recovery.hpp"

#include "gfr/arc_fields.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <functional>
#include <cmath>

#include "core/log.hpp"
#include "gfr/cost_model.hpp"
#include "io/guard.hpp"
#include "io/layout.hpp"
#include "parallel/gram.hpp"
#include "parallel/scalapack.hpp"
#include "sensors/noise.hpp"

// BLAS (Fortran interface): the matrix-vector products with the design rows.
extern "C" void dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
                       const int* lda, const double* x, const int* incx, const double* beta, double* y,
                       const int* incy);

namespace graceloop::gfr {


namespace {

/// The Euclidean norm (a plain loop: GCC 12 warns inside Eigen's AVX-512 reductions).
double norm(const Eigen::VectorXd& v) {
  double sum = 0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum);
}

/// y = beta y + op(A) x for the leading `cols` columns of a (op: "N" or "T"), by DGEMV.
void gemv(const char* op, const Eigen::MatrixXd& a, Eigen::Index cols, const double* x, double beta, double* y) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(cols), lda = std::max(1, m), inc = 1;
  const double one = 1.0;
  dgemv_(op, &m, &n, &one, a.data(), &lda, x, &inc, &beta, y, &inc);
}

using Clock = std::chrono::steady_clock;

/// Calls f(first, A_b) for this rank's share of the observation batches (round-robin over
/// the ranks), A_b the raw design rows [first, first + count) computed by `design` exactly as
/// in the assembly. Every epoch belongs to exactly one rank.
template <class F>
void for_my_batches(const parallel::Comm& comm, DesignRows& design, std::size_t epochs, int batch_size, F&& f) {
  const std::size_t batch = static_cast<std::size_t>(batch_size), ranks = static_cast<std::size_t>(comm.size());
  for (std::size_t b = 0, first = 0; first < epochs; ++b, first += batch) {
    if (b % ranks != static_cast<std::size_t>(comm.rank())) continue;
    f(first, design.compute(first, std::min(batch, epochs - first)));
  }
}

/// l_b - A_b x for one batch (l_b: its observations). Accumulated in extended precision
/// (x87 long double, 64-bit significand) and rounded once, as in Bjorck's iterative
/// refinement (Bjorck 1967, BIT 7, 257-278): in double, the rounding of A x (~u |A| |x|)
/// limits the refined solution to ~u kappa(A) (0.5-2.3e-10 relative in the noise-free d/o 20
/// one-day case); in long double it does not (9e-12, limited by the rounding of l).
std::vector<double> batch_residuals(const Eigen::MatrixXd& a, const double* l_b, const Eigen::VectorXd& x) {
  const std::size_t rows = static_cast<std::size_t>(a.rows());
  std::vector<long double> acc(l_b, l_b + rows);
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const long double xj = x(j);
    const double* col = a.col(j).data();
    for (std::size_t i = 0; i < rows; ++i) acc[i] -= col[i] * xj;
  }
  return std::vector<double>(acc.begin(), acc.end());
}

/// The post-fit residuals v = l - A x over all epochs, on every rank.
std::vector<double> residuals(const parallel::Comm& comm, DesignRows& design, const std::vector<double>& l,
                              const Eigen::VectorXd& x, int batch_size) {
  std::vector<double> v(l.size(), 0.0);
  for_my_batches(comm, design, l.size(), batch_size, [&](std::size_t first, const Eigen::MatrixXd& a) {
    std::vector<double> vb = batch_residuals(a, l.data() + first, x);
    std::copy(vb.begin(), vb.end(), v.begin() + static_cast<std::ptrdiff_t>(first));
  });
  comm.sum_in_place(v);
  return v;
}

/// g = A^T (l - A x) / E_0 in one pass over the batches: the refinement right-hand side for
/// an order-0 filter (P = I / E_0, e.g. iteration 0), where P needs no neighbouring batches.
Eigen::VectorXd white_refinement_rhs(const parallel::Comm& comm, DesignRows& design, const std::vector<double>& l,
                                     const Eigen::VectorXd& x, double e0, int batch_size) {
  std::vector<double> g(static_cast<std::size_t>(x.size()), 0.0);
  for_my_batches(comm, design, l.size(), batch_size, [&](std::size_t first, const Eigen::MatrixXd& a) {
    std::vector<double> vb = batch_residuals(a, l.data() + first, x);
    for (double& v : vb) v /= e0;
    gemv("T", a, x.size(), vb.data(), 1.0, g.data());
  });
  comm.sum_in_place(g);
  return Eigen::Map<const Eigen::VectorXd>(g.data(), x.size());
}

/// g = A^T u over all epochs, on every rank (u: one value per epoch).
Eigen::VectorXd transposed_product(const parallel::Comm& comm, DesignRows& design, const Eigen::VectorXd& u,
                                   int batch_size, Eigen::Index unknowns) {
  std::vector<double> g(static_cast<std::size_t>(unknowns), 0.0);
  for_my_batches(comm, design, static_cast<std::size_t>(u.size()), batch_size,
                 [&](std::size_t first, const Eigen::MatrixXd& a) {
                   gemv("T", a, unknowns, u.data() + first, 1.0, g.data());
                 });
  comm.sum_in_place(g);
  return Eigen::Map<const Eigen::VectorXd>(g.data(), unknowns);
}

/// P v arc by arc (the arcs are uncorrelated): W^T (I - Q) W v with the arc's weighting.
Eigen::VectorXd weighted(const std::vector<double>& v, const std::vector<std::size_t>& arcs,
                         const ArcWeighting& weighting) {
  Eigen::VectorXd u(static_cast<Eigen::Index>(v.size()));
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    std::size_t lo = arcs[a], hi = a + 1 < arcs.size() ? arcs[a + 1] : v.size();
    u.segment(static_cast<Eigen::Index>(lo), static_cast<Eigen::Index>(hi - lo)) =
        weighting.weight(std::span<const double>(v).subspan(lo, hi - lo), lo);
  }
  return u;
}

}  // namespace

Eigen::VectorXd refinement_rhs(const parallel::Comm& comm, DesignRows& design, const std::vector<double>& l,
                               const Eigen::VectorXd& x, const std::vector<std::size_t>& arcs,
                               const ArcWeighting& weighting, int batch_size) {
  const PredictionErrorFilter& filter = weighting.filter();
  if (filter.order() == 0 && weighting.arc_parameters() == 0)
    return white_refinement_rhs(comm, design, l, x, filter.error_variance(0), batch_size);
  return transposed_product(comm, design, weighted(residuals(comm, design, l, x, batch_size), arcs, weighting),
                            batch_size, x.size());
}

namespace {

/// Iterative refinement of x = N^-1 w by the corrected semi-normal equations (Bjorck,
/// Numerical Methods for Least Squares Problems, SIAM 1996, sec. 2.5 and 6.6.5): with the
/// Cholesky factor R of the computed N = A^T P A,
///
///   v_k = l - A x_k          (residuals recomputed from the observations, design rows anew)
///   g_k = A^T P v_k          (P v by the arc's prediction-error filter, W^T W v)
///   R^T R dx_k = g_k,  x_{k+1} = x_k + dx_k.
///
/// The error of x_0 comes from forming and factoring N (relative error ~ u kappa(N)); each
/// step multiplies it by at most ~ u kappa(N) (convergent while u kappa(N) < 1), down to the
/// accuracy of the computed residuals: ~ u kappa(A) with double residuals (that of a QR
/// solution), below the rounding of the data with the long double ones used here. Cost per
/// step: the design rows of all epochs, shared over the ranks, once for P = I (residuals and
/// A^T v in one pass) or twice with a filter (P v needs the neighbouring batches), and one
/// PDPOTRS: no update of N.
struct Refined {
  Eigen::VectorXd x;              ///< the refined solution [1]
  std::vector<double> dx_norms;   ///< |dx| per step [1]
};

/// rhs(x): the refinement's right-hand side A^T P (l - A x) at x (summed over the pairs).
Refined refine(const parallel::Comm& comm, const parallel::BlacsGrid& grid,
               const parallel::BlockCyclicMatrix<parallel::Structure::upper_triangular>& factor, const Settings& s, Eigen::VectorXd x,
               const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& rhs) {
  std::vector<double> norms;
  for (int k = 0; k < s.refinement_steps; ++k) {
    Eigen::VectorXd g = rhs(x);
    Eigen::VectorXd dx = parallel::solve(factor, parallel::distribute(grid, g, factor.layout().nb)).gather(comm).col(0);
    x += dx;
    norms.push_back(norm(dx));
    const double relative = norms.back() / norm(x);
    spdlog::info("gfr refinement step {}: |dx| {:.3e} (|dx|/|x| {:.3e})", k + 1, norms.back(), relative);
    // The same decision on every rank: dx and x are gathered, identical everywhere.
    if (relative < s.refinement_tolerance) break;
  }
  return {std::move(x), std::move(norms)};
}

/// What the post-fit residuals v = l - A x of an iteration say, arc by arc under its weighting.
struct PostFit {
  double vpv = 0;                    ///< v^T P v = sum |(I - Q) W v|^2 [(m/s^2)^2 / unit of P]
  std::vector<double> v;             ///< v - B y: the residuals after the arcs' own parameters [m/s^2]
  std::vector<double> arc_params;    ///< the polynomial coefficients per arc, row-major [m/s^2]
  std::vector<double> field_params;  ///< the per-arc fields' coefficients, row-major (empty: none) [1]
  std::vector<double> field_variance;  ///< their diag (B^T P B)^-1, arc by arc alone, row-major [1]
};

PostFit post_fit(const std::vector<double>& v, const std::vector<std::size_t>& arcs, const ArcWeighting& weighting) {
  PostFit out;
  out.v = v;
  const Eigen::Index kp = weighting.polynomial_parameters(), kf = weighting.field_parameters();
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    std::size_t lo = arcs[a], hi = a + 1 < arcs.size() ? arcs[a + 1] : v.size();
    ArcWeighting::ArcFit fit = weighting.fit(std::span<const double>(v).subspan(lo, hi - lo), lo);
    out.vpv += fit.whitened.squaredNorm();
    for (std::size_t i = lo; i < hi; ++i) out.v[i] -= fit.fitted(static_cast<Eigen::Index>(i - lo));
    if (kp + kf == 0) continue;
    out.arc_params.insert(out.arc_params.end(), fit.parameters.data(), fit.parameters.data() + kp);
    if (kf == 0) continue;
    out.field_params.insert(out.field_params.end(), fit.parameters.data() + kp, fit.parameters.data() + kp + kf);
    out.field_variance.insert(out.field_variance.end(), fit.variance.data() + kp, fit.variance.data() + kp + kf);
  }
  return out;
}

/// Levinson-Durbin on r_i / r_0 (so that P is an inverse correlation).
std::optional<PredictionErrorFilter> correlation_filter(std::vector<double> r, int order) {
  if (!(r[0] > 0)) return std::nullopt;
  const double r0 = r[0];
  for (double& x : r) x /= r0;
  return PredictionErrorFilter::from_autocovariance(r, order);
}

/// Draws of the noise that the solution absorbed: A delta_j with delta_j = sigma0 R^-1 xi_j
/// (N = R^T R, PDTRTRS; covariance sigma0^2 N^-1), xi_j standard normal from Philox streams keyed
/// by iteration and draw (the same on every rank), from one pass of design rows, the arc
/// polynomial removed as from the residuals. Post-fit residuals v = (I - H) e lack this part of
/// the noise e: E[v v^T] = C - A N^-1 A^T sigma0^2 for the right P (Koch, Parameter Estimation
/// and Hypothesis Testing in Linear Models, 1999, sec. 3.3), concentrated in the gravity band
/// (at 4 days and d/o 30 about a quarter of the residuals' degrees of freedom there).
std::vector<std::vector<double>> absorbed_draws(const parallel::Comm& comm, const parallel::BlacsGrid& grid,
                                                const parallel::BlockCyclicMatrix<parallel::Structure::upper_triangular>& factor,
                                                DesignRows& design, std::size_t epochs, const std::vector<std::size_t>& arcs,
                                                const ArcWeighting& weighting, double sigma0, int draws, int iteration,
                                                int batch_size) {
  const Eigen::Index u = factor.layout().rows;
  Eigen::MatrixXd xi(u, draws);
  for (int j = 0; j < draws; ++j) {
    sensors::GaussianStream stream({static_cast<std::uint64_t>(iteration), "gfr", "absorbed-noise", "draw", std::to_string(j)});
    const std::vector<double> z = stream.samples(0, static_cast<long>(u));
    xi.col(j) = Eigen::Map<const Eigen::VectorXd>(z.data(), u);
  }
  const Eigen::MatrixXd delta =
      sigma0 * parallel::triangular_solve(factor, parallel::distribute(grid, xi, factor.layout().nb)).gather(comm);
  std::vector<double> predicted(epochs * static_cast<std::size_t>(draws), 0.0);  // [j][epoch]
  for_my_batches(comm, design, epochs, batch_size, [&](std::size_t first, const Eigen::MatrixXd& a) {
    const Eigen::MatrixXd ad = a.leftCols(u) * delta;
    for (int j = 0; j < draws; ++j)
      for (Eigen::Index i = 0; i < ad.rows(); ++i)
        predicted[static_cast<std::size_t>(j) * epochs + first + static_cast<std::size_t>(i)] = ad(i, j);
  });
  comm.sum_in_place(predicted);
  std::vector<std::vector<double>> out;
  for (int j = 0; j < draws; ++j) {
    const std::vector<double> col(predicted.begin() + static_cast<std::ptrdiff_t>(j * epochs),
                                  predicted.begin() + static_cast<std::ptrdiff_t>((j + 1) * epochs));
    out.push_back(post_fit(col, arcs, weighting).v);
  }
  return out;
}

/// A fixed model's filter: its a-priori autocovariance's (InputError without the noise PSD it
/// needs, or when that autocovariance is not positive definite); P = I for an empty one.
PredictionErrorFilter prior_filter(const Settings& s, const NoisePsd& psd, int order) {
  if (s.stochastic->needs_noise_psd && psd.empty())
    throw InputError(s.stochastic_at, "stochastic_model " + std::string(s.stochastic->name) +
                                          " needs the noise PSD: a noise file with /targets (written by `graceloop noise series`)");
  const std::vector<double> r = s.stochastic->prior(psd, s.sampling_s, order);
  if (r.empty()) return PredictionErrorFilter();
  auto f = correlation_filter(r, order);
  if (!f) throw InputError(s.stochastic_at, "the " + std::string(s.stochastic->name) + " model's autocovariance is not positive definite at order " +
                                                std::to_string(order) + " (lower filter_order)");
  return std::move(*f);
}

}  // namespace

int highest_supported_degree(std::size_t epochs, int min_degree) {
  int degree = min_degree - 1;
  while (degree < max_settable_degree && static_cast<std::size_t>(parameter_count(min_degree, degree + 1)) < epochs) ++degree;
  return degree;
}

void check_request(const Settings& s, const ObservationPlan& obs, int reference_degree, const std::string& reference_source) {
  if (std::abs(obs.sampling_s - s.sampling_s) > 1e-9 * s.sampling_s)
    throw InputError(s.sampling_at,
                     fmt::format("sampling {:g} s differs from {} ({:g} s)", s.sampling_s, obs.sampling_name, obs.sampling_s));
  const double arc_epochs = s.arc_length_s / s.sampling_s;
  if (std::abs(arc_epochs - std::round(arc_epochs)) > 1e-9 || arc_epochs < 2)
    throw InputError(s.arc_length_at, fmt::format("arc length {:g} s is not a multiple (>= 2) of the sampling {:g} s",
                                                  s.arc_length_s, s.sampling_s));
  if (s.max_degree > reference_degree)
    throw InputError(s.max_degree_at, fmt::format("max_degree {} is above the reference field's degree {} ({})", s.max_degree,
                                                  reference_degree, reference_source));
  const long unknowns = parameter_count(s.min_degree, s.max_degree);
  if (static_cast<long>(obs.epochs) <= unknowns)
    throw InputError(s.max_degree_at,
                     fmt::format("max_degree {}: {} observations ({}) for {} unknowns (degrees {}..{}): more observations "
                                 "than unknowns are needed; these support max_degree {} at most",
                                 s.max_degree, obs.epochs, obs.epochs_name, unknowns, s.min_degree, s.max_degree,
                                 highest_supported_degree(obs.epochs, s.min_degree)));
}

void check_inputs(const Settings& s, const PairOrbit& orbit, int reference_degree, const std::string& reference_source) {
  const double dt = uniform_sampling_s(orbit.t_tt_s, orbit.source);
  check_request(s, {orbit.size(), dt, "the orbit's sampling in " + orbit.source, orbit.source}, reference_degree,
                reference_source);
}

MemoryEstimate estimate_memory(const Settings& s, std::size_t epochs, int ranks) {
  const double model_unknowns = parameter_count(s.min_degree, std::min(s.model_degree, s.max_degree));
  const double n = static_cast<double>(epochs);
  // The filter's buffers count for every model: the iterative ones whiten after the first
  // solution, the fixed ones with their prior filter from the start.
  cost::Problem problem{s.min_degree, s.max_degree, n, std::max(ranks, 1), s.block_size, s.batch_size, s.filter_order};
  const cost::Cost c = cost::predict(problem, cost::Machine{});
  MemoryEstimate m;
  m.normals = c.normals_bytes;
  m.design = c.batch_bytes;
  m.series = c.series_bytes;
  const bool drawn = s.stochastic->uses_absorbed_draws && s.iterations >= 3;
  m.draws = drawn ? s.absorbed_noise_draws * (2.0 * n + 2.0 * model_unknowns) * 8.0 : 0.0;
  return m;
}

void check_memory(const Settings& s, std::size_t epochs, int ranks, double limit_bytes) {
  const MemoryEstimate m = estimate_memory(s, epochs, ranks);
  if (!(limit_bytes > 0) || m.total() <= limit_bytes) return;
  const InputLocation& key = m.draws >= std::max(m.normals, m.design) ? s.absorbed_draws_at
                             : m.design > m.normals                   ? s.batch_size_at
                                                                      : s.max_degree_at;
  throw InputError(key, "the recovery needs about " + io::bytes_text(m.total()) + " of memory per rank (normal matrix " +
                            io::bytes_text(m.normals) + " on each of " + std::to_string(ranks) + " ranks, row buffers " +
                            io::bytes_text(m.design) + ", series of " + std::to_string(epochs) + " epochs " +
                            io::bytes_text(m.series) + ", absorbed-noise draws " + io::bytes_text(m.draws) +
                            "), more than the node's " + io::bytes_text(limit_bytes) + " (docs/faults.md)");
}

namespace {

/// One pair through the iterations: its arcs, weighting, design rows and weight.
struct PairRun {
  const PairOrbit& orbit;
  const Observations& obs;
  std::vector<std::size_t> arcs;
  int order = 0;                  ///< its filter order (bounded by its shortest arc)
  ArcWeighting weighting;         ///< its filter, arc polynomial and per-arc fields (weighting.fields())
  DesignRows design, model_design;  ///< buffers reused over the iterations
  double weight = 1;              ///< relative to the first pair's [1]
  PairFit fit;

  /// `params`, `model_params`: the span's unknowns (above arc_field_degree with per-arc fields);
  /// `field_basis`: a basis of at least arc_field_degree for the per-arc fields' columns.
  PairRun(const Settings& s, const PairData& d, const GradientBasis& basis, const Parameters& params, const GradientBasis& model_basis,
          const Parameters& model_params, const GradientBasis& field_basis)
      : orbit(*d.orbit),
        obs(*d.observations),
        arcs(arc_starts(orbit.size(), static_cast<std::size_t>(std::llround(s.arc_length_s / s.sampling_s)))),
        weighting(PredictionErrorFilter(), s.arc_polynomial_degree,
                  s.arc_field_degree > 0
                      ? std::make_shared<const ArcFieldDesign>(field_basis, Parameters(s.min_degree, s.arc_field_degree), orbit)
                      : nullptr),
        design(basis, params, orbit),
        model_design(model_basis, model_params, orbit) {
    std::size_t shortest = orbit.size();
    for (std::size_t a = 0; a < arcs.size(); ++a) shortest = std::min(shortest, (a + 1 < arcs.size() ? arcs[a + 1] : orbit.size()) - arcs[a]);
    order = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(s.filter_order), shortest - 1));
    if (s.stochastic->fixed()) weighting = ArcWeighting(prior_filter(s, d.budget, order), s.arc_polynomial_degree, weighting.fields());
  }
  long arc_parameters() const { return static_cast<long>(arcs.size()) * weighting.arc_parameters(); }
};

/// Adds w times b's N, w and l^T P l into a (the same layout).
void accumulate(NormalEquations& a, const NormalEquations& b, double w) {
  a.n.local() += w * b.n.local();
  a.w.local() += w * b.w.local();
  a.lpl += w * b.lpl;
  a.observations += b.observations;
}

void add(AssemblyTiming& a, const AssemblyTiming& b) {
  a.setup_s += b.setup_s, a.design_s += b.design_s, a.exchange_s += b.exchange_s, a.whiten_s += b.whiten_s, a.update_s += b.update_s, a.total_s += b.total_s;
  a.received_values += b.received_values;
}

/// The solution and formal errors of all of `params` from those of the span's unknowns
/// (`span`, the degrees above arc_field_degree) and the per-arc fields: degrees
/// min..arc_field_degree are the mean of the arcs' fields, with the formal error of that mean
/// for arcs taken alone, sigma0 sqrt(sum_a diag D_a^-1) / A (D_a = B_a^T P B_a: conditional on
/// the span's field, so a lower bound; docs/gfr.md, "Per-arc fields").
void expand_arc_fields(Recovery& r, const Parameters& params, const Parameters& span) {
  const std::size_t k = static_cast<std::size_t>(params.size() - span.size());
  const std::size_t arcs = r.arc_fields.size() / k;
  GRACELOOP_REQUIRE(arcs > 0 && arcs * k == r.arc_fields.size(), "one field per arc expected");
  std::vector<double> x(k, 0.0), variance(k, 0.0);
  for (std::size_t a = 0; a < arcs; ++a)
    for (std::size_t j = 0; j < k; ++j) x[j] += r.arc_fields[a * k + j] / static_cast<double>(arcs), variance[j] += r.arc_field_variance[a * k + j];
  r.x.insert(r.x.begin(), x.begin(), x.end());
  if (r.formal.empty()) return;
  const double sigma0 = r.iterations.back().sigma0_m_s2;
  std::vector<double> formal(k);
  for (std::size_t j = 0; j < k; ++j) formal[j] = sigma0 * std::sqrt(variance[j]) / static_cast<double>(arcs);
  r.formal.insert(r.formal.begin(), formal.begin(), formal.end());
}

}  // namespace

Recovery recover(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const Settings& s, const GradientBasis& basis,
                 const Parameters& params, const PairOrbit& orbit, const Observations& obs, const NoisePsd& budget) {
  const PairData one{&orbit, &obs, budget};
  return recover(comm, grid, s, basis, params, std::span<const PairData>(&one, 1));
}

Recovery recover(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const Settings& s, const GradientBasis& basis,
                 const Parameters& params, std::span<const PairData> pairs) {
  GRACELOOP_REQUIRE(!pairs.empty(), "a recovery needs the observations of at least one pair");
  Recovery out;
  const bool fixed = s.stochastic->fixed();
  const int iterations = fixed ? 1 : s.iterations;
  if (fixed && s.iterations > 1 && comm.rank() == 0)
    spdlog::info("gfr: stochastic model {} is fixed: one solution ({} iterations requested)", s.stochastic->name, s.iterations);
  // With per-arc fields the span's unknowns are the degrees above arc_field_degree; the arcs
  // hold min_degree..arc_field_degree (gfr/arc_fields.hpp), and the solution's low degrees are
  // the mean of the arcs' fields (expand_arc_fields).
  const int field_degree = s.arc_field_degree;
  GRACELOOP_REQUIRE(field_degree == 0 || (field_degree >= params.min_degree() && field_degree < std::min(s.model_degree, params.max_degree())),
                    "arc_field_degree must lie in min_degree .. min(model_degree, max_degree) - 1");
  GRACELOOP_REQUIRE(field_degree == 0 || pairs.size() == 1, "per-arc fields are estimated for one pair only");
  const Parameters span_params = field_degree > 0 ? Parameters(field_degree + 1, params.max_degree()) : params;
  const GradientBasis field_basis = field_degree > 0 && basis.truncated ? basis.truncated(field_degree) : basis;
  // The solutions before the last only estimate the noise model: they may stop at a lower degree.
  const Parameters model_params(span_params.min_degree(), std::min(s.model_degree, params.max_degree()));
  const bool lower = model_params.max_degree() < params.max_degree();
  const GradientBasis model_basis = lower && basis.truncated ? basis.truncated(model_params.max_degree()) : basis;
  std::vector<PairRun> runs;
  runs.reserve(pairs.size());
  std::size_t epochs = 0;
  for (const PairData& d : pairs) {
    GRACELOOP_REQUIRE(d.orbit && d.observations, "a pair without orbit or observations");
    GRACELOOP_REQUIRE(model_params.max_degree() == params.max_degree() ||
                          (d.observations->model_degree == model_params.max_degree() &&
                           d.observations->l_model_m_s2.size() == d.observations->l_m_s2.size()),
                      "observations synthesised without the reduction to model_degree");
    runs.emplace_back(s, d, basis, span_params, model_basis, model_params, field_basis);
    epochs += d.orbit->size();
  }
  const bool several = runs.size() > 1;
  out.arc_parameter_count = runs.front().weighting.polynomial_parameters();
  out.arc_field_degree = field_degree;
  out.spectrum_hz = spectrum_axis(s.sampling_s);
  if (!pairs.front().budget.empty())
    for (double f : out.spectrum_hz) out.target_psd.push_back(pairs.front().budget.at(f));
  std::optional<parallel::BlockCyclicMatrix<parallel::Structure::upper_triangular>> factor;
  for (int it = 0; it < iterations; ++it) {
    const bool last = it + 1 == iterations;
    const Parameters& p = last ? span_params : model_params;
    const GradientBasis& b = last ? basis : model_basis;
    auto rows = [last](PairRun& r) -> DesignRows& { return last ? r.design : r.model_design; };
    auto l = [&](const PairRun& r) -> const std::vector<double>& {
      return last || p.max_degree() == params.max_degree() ? r.obs.l_m_s2 : r.obs.l_model_m_s2;
    };
    IterationSummary sum;
    sum.filter_order = runs.front().weighting.filter().order();
    sum.max_degree = p.max_degree();
    long arc_count = 0;
    for (const PairRun& r : runs) arc_count += r.arc_parameters();
    sum.redundancy = static_cast<long>(epochs) - p.size() - arc_count;
    const long redundancy = sum.redundancy;
    // N = sum_k w_k A_k^T P_k A_k (the first pair's weight is 1: its normals are taken as they are)
    std::optional<NormalEquations> normals;
    for (PairRun& r : runs) {
      AssemblyResult a = assemble(comm, grid, b, p, r.orbit, l(r), r.arcs, r.weighting, s.block_size, s.batch_size);
      if (!a.ok()) {
        out.failed_iteration = it;
        out.problem = "iteration " + std::to_string(it) + ": " + a.problem;
        return out;
      }
      add(sum.assembly, a.timing);
      if (!normals) normals = std::move(a.normals);
      else accumulate(*normals, a.normals, r.weight);
    }
    if (last && s.write_normals) out.normals = *normals;
    auto t0 = Clock::now();
    parallel::CholeskyResult chol = parallel::cholesky(std::move(normals->n));
    if (!chol.ok()) {
      out.failing_minor = chol.failing_minor;
      out.failed_iteration = it;
      out.problem = "normal matrix of iteration " + std::to_string(it) + " is not positive definite: leading minor " +
                    std::to_string(chol.failing_minor) + " (parameter " + p[chol.failing_minor - 1].name() + ")";
      return out;
    }
    auto x_dist = parallel::solve(*chol.factor, std::move(normals->w));
    sum.solve_s = seconds_since(t0);
    t0 = Clock::now();
    Refined refined = refine(comm, grid, *chol.factor, s, x_dist.gather(comm).col(0), [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd g = refinement_rhs(comm, rows(runs.front()), l(runs.front()), x, runs.front().arcs, runs.front().weighting, s.batch_size);
      for (std::size_t k = 1; k < runs.size(); ++k)
        g += runs[k].weight * refinement_rhs(comm, rows(runs[k]), l(runs[k]), x, runs[k].arcs, runs[k].weighting, s.batch_size);
      return g;
    });
    sum.refinement_s = seconds_since(t0);
    sum.refinement_dx = std::move(refined.dx_norms);
    const Eigen::VectorXd& x = refined.x;
    out.x.assign(x.data(), x.data() + x.size());
    std::vector<PostFit> fits;
    for (PairRun& r : runs) fits.push_back(post_fit(residuals(comm, rows(r), l(r), x, s.batch_size), r.arcs, r.weighting));
    sum.vpv = fits.front().vpv;
    for (std::size_t k = 1; k < runs.size(); ++k) sum.vpv += runs[k].weight * fits[k].vpv;
    sum.sigma0_m_s2 = std::sqrt(sum.vpv / static_cast<double>(redundancy));
    // each pair's own sigma0: its v^T P v over its observations, its arc parameters and its share of the unknowns
    std::vector<double> sigma0(runs.size(), sum.sigma0_m_s2);
    if (several)
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const double n_k = static_cast<double>(runs[k].orbit.size());
        sigma0[k] = std::sqrt(fits[k].vpv / (n_k - static_cast<double>(runs[k].arc_parameters()) - p.size() * n_k / static_cast<double>(epochs)));
        runs[k].fit.sigma0_m_s2.push_back(sigma0[k]);
        runs[k].fit.weight.push_back(runs[k].weight);
      }
    sum.model_psd = filter_psd(runs.front().weighting.filter(), sigma0.front() * sigma0.front(), s.sampling_s, out.spectrum_hz);
    sum.residual_psd = arc_welch_psd(fits.front().v, runs.front().arcs, s.sampling_s, out.spectrum_hz);
    spdlog::info("gfr iteration {}: sigma0 {:.4e} m/s^2 (degree {}, model {}, filter order {}, {} arc parameters), "
                 "assembly {:.2f} s, solve {:.2f} s, {} refinement steps {:.2f} s",
                 it, sum.sigma0_m_s2, sum.max_degree, s.stochastic->name, sum.filter_order, arc_count, sum.assembly.total_s, sum.solve_s,
                 sum.refinement_dx.size(), sum.refinement_s);
    for (std::size_t k = 0; several && k < runs.size(); ++k)
      spdlog::info("gfr iteration {}: pair {} sigma0 {:.4e} m/s^2, weight {:.4f}, filter order {}", it, k + 1, sigma0[k], runs[k].weight,
                   runs[k].weighting.filter().order());
    out.iterations.push_back(sum);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      runs[k].fit.residuals_m_s2 = fits[k].v;
      runs[k].fit.arc_parameters = fits[k].arc_params;
    }
    if (last) {
      out.residuals_m_s2 = std::move(fits.front().v);
      out.arc_parameters = std::move(fits.front().arc_params);
      out.arc_fields = std::move(fits.front().field_params);
      out.arc_field_variance = std::move(fits.front().field_variance);
      for (std::size_t a : runs.front().arcs) out.arc_starts_t_tt_s.push_back(runs.front().orbit.t_tt_s[a]);
      factor = std::move(chol.factor);
      break;
    }
    // The correction assumes that this iteration's weighting has the noise's shape: from
    // iteration 2 on, whose filter was re-estimated from coloured-model residuals (P = I's
    // residuals of iteration 0 overstate the gravity band up to 100x, and iteration 1's model
    // with them; E[v v^T] = C - A N^-1 A^T holds for P = C^-1 only).
    const bool draw = s.stochastic->uses_absorbed_draws && s.absorbed_noise_draws > 0 && it >= 2;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      PairRun& r = runs[k];
      std::vector<std::vector<double>> draws;
      if (draw) {
        t0 = Clock::now();
        draws = absorbed_draws(comm, grid, *chol.factor, rows(r), r.orbit.size(), r.arcs, r.weighting, sum.sigma0_m_s2,
                               s.absorbed_noise_draws, it, s.batch_size);
        out.iterations.back().absorbed_s += seconds_since(t0);
      }
      const ResidualNoise noise{fits[k].v, r.arcs, r.order, draws, r.weighting, sigma0[k], s.sampling_s};
      auto next = correlation_filter(s.stochastic->reestimate(noise), r.order);
      if (!next) {
        out.failed_iteration = it;
        out.problem = "the residuals of iteration " + std::to_string(it) + (several ? " of pair " + std::to_string(k + 1) : std::string()) +
                      " give no positive definite autocovariance (all residuals zero?): cannot re-weight";
        return out;
      }
      r.weighting = ArcWeighting(std::move(*next), s.arc_polynomial_degree, r.weighting.fields());
      r.weight = sigma0.front() * sigma0.front() / (sigma0[k] * sigma0[k]);
    }
  }
  if (several)
    for (PairRun& r : runs) out.pairs.push_back(std::move(r.fit));
  if (s.formal_errors) {
    auto t0 = Clock::now();
    auto inv = parallel::inverse(std::move(*factor));
    std::vector<double> d = parallel::diagonal(inv, comm);
    double sigma0 = out.iterations.back().sigma0_m_s2;
    out.formal.resize(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) out.formal[i] = sigma0 * std::sqrt(d[i]);
    out.formal_s = seconds_since(t0);
  }
  if (field_degree > 0) expand_arc_fields(out, params, span_params);
  return out;
}

std::vector<double> degree_rms_geoid_m(const Parameters& params, const std::vector<double>& values, double radius_m) {
  GRACELOOP_REQUIRE(values.size() == static_cast<std::size_t>(params.size()), "one value per parameter expected");
  std::vector<double> sum(static_cast<std::size_t>(params.max_degree()) + 1, 0.0);
  for (int i = 0; i < params.size(); ++i) sum[static_cast<std::size_t>(params[i].n)] += values[static_cast<std::size_t>(i)] * values[static_cast<std::size_t>(i)];
  for (std::size_t n = 0; n < sum.size(); ++n) sum[n] = radius_m * std::sqrt(sum[n] / (2.0 * static_cast<double>(n) + 1.0));
  return sum;
}

}  // namespace graceloop::gfr
