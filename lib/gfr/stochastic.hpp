// The empirical stochastic model of the recovery (Leipner et al., sec. "Gravity field recovery",
// after Koch 2010): from post-fit residuals v_0..v_{N-1} the biased autocovariance
//
//   r_i = 1/N sum_{n=0}^{N-1-i} v_n v_{n+i},   i = 0..p                     (biased estimate)
//
// defines a Toeplitz covariance C = toeplitz(r). The observations are decorrelated with the
// inverse of its Cholesky factor, C = L L^T, z = L^-1 x. L^-1 is computed without forming C:
// its row t is the prediction-error filter of order q = min(t, p) from the Levinson-Durbin
// recursion (Durbin 1960; Golub & Van Loan, Matrix Computations, 4th ed., alg. 4.7.1),
//
//   z_t = (x_t - sum_{i=1}^{q} a_{q,i} x_{t-i}) / sqrt(E_q),
//
// with E_q the order-q prediction-error variance. For p = N-1 this is exactly L^-1 x; for
// p < N-1 it treats the noise as autoregressive of order p (covariance beyond lag p
// extrapolated by the AR model). Cost O(N p) per series instead of O(N^2) (plus O(p^2) once).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace graceloop::gfr {

/// Biased autocovariance r_0..r_max_lag of one series (the 1/N estimate above). [unit^2]
std::vector<double> biased_autocovariance(std::span<const double> v, int max_lag);

/// The same pooled over independent arcs: sums of lagged products within each arc, divided
/// by the total number of samples. `arc_starts` are the first indices of the arcs of v
/// (the first is 0), each arc running to the next start or the end.
std::vector<double> pooled_autocovariance(std::span<const double> v, const std::vector<std::size_t>& arc_starts,
                                          int max_lag);

class PredictionErrorFilter {
 public:
  /// The identity (white noise of unit variance, P = I).
  PredictionErrorFilter() = default;
  /// Levinson-Durbin on r_0..r_p (p = order); empty when the Toeplitz matrix is not positive
  /// definite (then `failing_order` of the result of levinson_durbin() says where).
  static std::optional<PredictionErrorFilter> from_autocovariance(std::span<const double> r, int order);

  int order() const { return order_; }
  /// a_{q,1..q} of order q (q <= order()).
  std::span<const double> coefficients(int q) const;
  /// E_q [unit^2].
  double error_variance(int q) const { return e_[static_cast<std::size_t>(q)]; }

  /// Whitens one whole series (the arc starts at its first sample): z = W x, W = L^-1.
  Eigen::VectorXd whiten(std::span<const double> x) const;
  /// P x = W^T W x for one whole series (C^-1 x for p = N-1): the weighting of a residual
  /// vector, for right-hand sides A^T P v without whitening the design matrix. O(N p).
  Eigen::VectorXd weight(std::span<const double> x) const;
  /// W^T z for one whole series (the adjoint of whiten()). O(N p).
  Eigen::VectorXd whiten_transposed(const Eigen::VectorXd& z) const;

 private:
  int order_ = 0;
  std::vector<double> a_;  // orders 1..p, concatenated: order q at offset q(q-1)/2
  std::vector<double> e_{1.0};
};

/// Whitens the columns of one arc batch by batch (for design matrices that come in batches):
/// keeps the last order() raw rows of the previous batch.
class ArcWhitener {
 public:
  ArcWhitener(const PredictionErrorFilter& filter, Eigen::Index cols);
  /// The whitened rows for the next raw rows of the arc (k x cols, column-major); the
  /// reference stays valid until the next call (buffers are reused between batches).
  const Eigen::MatrixXd& next(const Eigen::MatrixXd& raw);
  /// Continues the arc at arc sample `seen` with `history`, the raw rows just before it
  /// (min(seen, order) of them): a process that whitens only its share of a batch
  /// (gfr::assemble) takes up the arc where its share begins.
  void restart_at(const Eigen::MatrixXd& history, long seen);

 private:
  const PredictionErrorFilter& filter_;
  Eigen::MatrixXd history_;  // the last min(seen, order) raw rows
  Eigen::MatrixXd band_;     // the steady-state filter as a banded Toeplitz block
  Eigen::MatrixXd ext_, out_;  // [history; raw] and the result, reused
  long seen_ = 0;
};

}  // namespace graceloop::gfr
