#include "gfr/stochastic.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "parallel/block_cyclic.hpp"

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
                       const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace graceloop::gfr {

namespace {
/// Offset of the order-q coefficients in the concatenation of orders 1, 2, ...: q(q-1)/2.
std::size_t offset(int q) { return q > 0 ? static_cast<std::size_t>(q) * static_cast<std::size_t>(q - 1) / 2 : 0; }
}  // namespace

std::vector<double> biased_autocovariance(std::span<const double> v, int max_lag) {
  return pooled_autocovariance(v, {0}, max_lag);
}

std::vector<double> pooled_autocovariance(std::span<const double> v, const std::vector<std::size_t>& arc_starts,
                                          int max_lag) {
  GRACELOOP_REQUIRE(max_lag >= 0 && !v.empty(), "autocovariance needs data and a lag >= 0");
  GRACELOOP_REQUIRE(!arc_starts.empty() && arc_starts.front() == 0, "the first arc must start at 0");
  std::vector<double> r(static_cast<std::size_t>(max_lag) + 1, 0.0);
  for (std::size_t a = 0; a < arc_starts.size(); ++a) {
    std::size_t lo = arc_starts[a], hi = a + 1 < arc_starts.size() ? arc_starts[a + 1] : v.size();
    GRACELOOP_REQUIRE(lo < hi && hi <= v.size(), "arc starts must increase within the series");
    const double* x = v.data() + lo;
    std::size_t n = hi - lo;
    for (std::size_t i = 0; i <= static_cast<std::size_t>(max_lag) && i < n; ++i) {
      double s = 0;
      for (std::size_t k = 0; k + i < n; ++k) s += x[k] * x[k + i];
      r[i] += s;
    }
  }
  for (double& x : r) x /= static_cast<double>(v.size());
  return r;
}

std::optional<PredictionErrorFilter> PredictionErrorFilter::from_autocovariance(std::span<const double> r, int order) {
  GRACELOOP_REQUIRE(order >= 0 && r.size() > static_cast<std::size_t>(order), "need r_0..r_order");
  PredictionErrorFilter f;
  f.order_ = order;
  f.e_.assign(static_cast<std::size_t>(order) + 1, 0.0);
  f.a_.assign(static_cast<std::size_t>(order) * static_cast<std::size_t>(order + 1) / 2, 0.0);
  if (!(r[0] > 0)) return std::nullopt;
  f.e_[0] = r[0];
  // Durbin's recursion: kappa_q = (r_q - sum_i a_{q-1,i} r_{q-i}) / E_{q-1};
  // a_{q,i} = a_{q-1,i} - kappa a_{q-1,q-i}; a_{q,q} = kappa; E_q = E_{q-1} (1 - kappa^2).
  for (int q = 1; q <= order; ++q) {
    const double* prev = f.a_.data() + offset(q - 1);
    double* cur = f.a_.data() + offset(q);
    double acc = r[static_cast<std::size_t>(q)];
    for (int i = 1; i < q; ++i) acc -= prev[i - 1] * r[static_cast<std::size_t>(q - i)];
    double kappa = acc / f.e_[static_cast<std::size_t>(q - 1)];
    for (int i = 1; i < q; ++i) cur[i - 1] = prev[i - 1] - kappa * prev[q - i - 1];
    cur[q - 1] = kappa;
    double e = f.e_[static_cast<std::size_t>(q - 1)] * (1.0 - kappa * kappa);
    if (!(e > 0) || !(std::abs(kappa) < 1)) return std::nullopt;
    f.e_[static_cast<std::size_t>(q)] = e;
  }
  return f;
}

std::span<const double> PredictionErrorFilter::coefficients(int q) const {
  GRACELOOP_REQUIRE(q >= 0 && q <= order_, "filter order out of range");
  return {a_.data() + offset(q), static_cast<std::size_t>(q)};
}

Eigen::VectorXd PredictionErrorFilter::whiten(std::span<const double> x) const {
  ArcWhitener w(*this, 1);
  Eigen::MatrixXd raw = Eigen::Map<const Eigen::MatrixXd>(x.data(), static_cast<Eigen::Index>(x.size()), 1);
  return w.next(raw).col(0);
}

Eigen::VectorXd PredictionErrorFilter::weight(std::span<const double> x) const { return whiten_transposed(whiten(x)); }

Eigen::VectorXd PredictionErrorFilter::whiten_transposed(const Eigen::VectorXd& z) const {
  // y = W^T z: row t of W holds 1/sqrt(E_q) at column t and -a_{q,j}/sqrt(E_q) at t - j
  // (q = min(t, p)), so z_t scatters into y_t and y_{t-1..t-q}.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(z.size());
  for (Eigen::Index t = 0; t < z.size(); ++t) {
    const int q = static_cast<int>(std::min<Eigen::Index>(t, order_));
    const double s = z(t) / std::sqrt(e_[static_cast<std::size_t>(q)]);
    const double* a = a_.data() + offset(q);
    y(t) += s;
    for (int j = 1; j <= q; ++j) y(t - j) -= a[j - 1] * s;
  }
  return y;
}

namespace {
/// T(r, c) = w_{r + p - c} with w_0 = 1, w_j = -a_{p,j}, divided by sqrt(E_p); zero outside the band.
Eigen::MatrixXd band(const PredictionErrorFilter& f, int b) {
  const int p = f.order();
  auto a = f.coefficients(p);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(b, b + p);
  double scale = 1.0 / std::sqrt(f.error_variance(p));
  for (int r = 0; r < b; ++r) {
    t(r, r + p) = scale;
    for (int j = 1; j <= p; ++j) t(r, r + p - j) = -a[static_cast<std::size_t>(j - 1)] * scale;
  }
  return t;
}
/// out[i0 .. i0+rows) = T[0..rows, 0..rows+p) * ext[e0 .. e0+rows+p) with BLAS DGEMM
/// (T is the band, rows <= its rows).
void band_product(const Eigen::MatrixXd& t, Eigen::Index rows, const Eigen::MatrixXd& ext, Eigen::Index e0,
                  Eigen::MatrixXd& out, Eigen::Index i0) {
  const int m = static_cast<int>(rows), n = static_cast<int>(ext.cols());
  const int k = static_cast<int>(rows + t.cols() - t.rows());
  const int ldt = static_cast<int>(t.rows()), lde = static_cast<int>(ext.rows()), ldo = static_cast<int>(out.rows());
  const double one = 1.0, zero = 0.0;
  dgemm_("N", "N", &m, &n, &k, &one, t.data(), &ldt, ext.data() + e0, &lde, &zero, out.data() + i0, &ldo);
}
}  // namespace

ArcWhitener::ArcWhitener(const PredictionErrorFilter& filter, Eigen::Index cols)
    : filter_(filter), history_(0, cols) {}

void ArcWhitener::restart_at(const Eigen::MatrixXd& history, long seen) {
  GRACELOOP_REQUIRE(history.rows() == std::min<long>(seen, filter_.order()) && (history.rows() == 0 || history.cols() == history_.cols()),
                    "ArcWhitener::restart_at: the history must be the min(seen, order) rows before the restart");
  if (history.rows() > 0) history_ = history;
  else history_.resize(0, history_.cols());
  seen_ = seen;
}

const Eigen::MatrixXd& ArcWhitener::next(const Eigen::MatrixXd& raw) {
  GRACELOOP_REQUIRE(raw.cols() == history_.cols(), "batch has a different number of columns");
  const int p = filter_.order();
  const Eigen::Index k = raw.rows(), cols = raw.cols(), h = history_.rows();
  if (p == 0) {
    seen_ += k;
    out_ = raw / std::sqrt(filter_.error_variance(0));
    return out_;
  }
  // ext = [history; raw]: row h + i is arc sample seen_ + i.
  Eigen::MatrixXd& ext = ext_;
  parallel::resize_advised(ext, h + k, cols);
  ext.topRows(h) = history_;
  ext.bottomRows(k) = raw;
  Eigen::MatrixXd& out = out_;
  parallel::resize_advised(out, k, cols);
  out = raw;
  // Start-up rows (arc sample t < p) use the order-t filter.
  Eigen::Index startup = std::clamp<Eigen::Index>(p - seen_, 0, k);
  for (Eigen::Index i = 0; i < startup; ++i) {
    int q = static_cast<int>(seen_ + i);
    auto a = filter_.coefficients(q);
    for (int j = 1; j <= q; ++j) out.row(i) -= a[static_cast<std::size_t>(j - 1)] * ext.row(h + i - j);
    out.row(i) /= std::sqrt(filter_.error_variance(q));
  }
  // Steady state: z_t = (x_t - sum_j a_{p,j} x_{t-j}) / sqrt(E_p). Done in sub-blocks of b
  // rows as one matrix product out[b rows] = T * ext[b + p rows] with the banded Toeplitz T
  // (b x (b + p)), so that it runs at matrix-product speed.
  if (startup < k) {
    if (band_.rows() == 0) band_ = band(filter_, std::max(p, 32));
    const Eigen::Index b = band_.rows();
    Eigen::Index i0 = startup;
    for (; i0 < k; i0 += b) band_product(band_, std::min(b, k - i0), ext, h + i0 - p, out, i0);
  }
  seen_ += k;
  Eigen::Index keep = std::min<Eigen::Index>(p, h + k);
  history_ = ext.bottomRows(keep);
  return out_;
}

}  // namespace graceloop::gfr
