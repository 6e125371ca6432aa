#include "gfr/noise_model.hpp"

#include <fftw3.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "core/error.hpp"
#include "gfr/arc_fields.hpp"
#include "spectra/welch.hpp"
#include "spectra/window.hpp"

namespace graceloop::gfr {


double NoisePsd::at(double f_hz) const {
  GRACELOOP_REQUIRE(!frequency_hz.empty() && frequency_hz.size() == psd.size(), "NoisePsd needs a table");
  const double f = std::max({f_hz, floor_hz, frequency_hz.front()});
  if (f >= frequency_hz.back()) return psd.back();
  auto hi = std::upper_bound(frequency_hz.begin(), frequency_hz.end(), f);
  const std::size_t i = static_cast<std::size_t>(hi - frequency_hz.begin());
  const double t = std::log(f / frequency_hz[i - 1]) / std::log(frequency_hz[i] / frequency_hz[i - 1]);
  return std::exp((1 - t) * std::log(psd[i - 1]) + t * std::log(psd[i]));
}

namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

std::size_t arc_end(const std::vector<std::size_t>& arcs, std::size_t a, std::size_t n) {
  return a + 1 < arcs.size() ? arcs[a + 1] : n;
}

long next_pow2(double x) {
  long p = 1;
  while (static_cast<double>(p) < x) p <<= 1;
  return p;
}

}  // namespace

std::vector<double> tapered_autocovariance(std::span<const double> v, const std::vector<std::size_t>& arcs,
                                           int max_lag) {
  GRACELOOP_REQUIRE(max_lag >= 0 && !v.empty() && !arcs.empty() && arcs.front() == 0,
                    "tapered_autocovariance needs data, arcs from 0 and a lag >= 0");
  std::vector<double> r(static_cast<std::size_t>(max_lag) + 1, 0.0);
  double weight = 0;
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const std::size_t lo = arcs[a], n = arc_end(arcs, a, v.size()) - lo;
    GRACELOOP_REQUIRE(n > 1, "arcs must hold at least two samples");
    const std::vector<double> w = spectra::hann_periodic(static_cast<int>(n));
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = w[i] * v[lo + i];
    for (std::size_t k = 0; k <= static_cast<std::size_t>(max_lag) && k < n; ++k) {
      double s = 0;
      for (std::size_t i = 0; i + k < n; ++i) s += x[i] * x[i + k];
      r[k] += s;
    }
    weight += spectra::window_sums(w).s2;
  }
  for (double& x : r) x /= weight;
  return r;
}

long periodogram_length(const std::vector<std::size_t>& arcs, std::size_t samples) {
  std::size_t longest = 0;
  for (std::size_t a = 0; a < arcs.size(); ++a) longest = std::max(longest, arc_end(arcs, a, samples) - arcs[a]);
  return next_pow2(2.0 * static_cast<double>(longest));
}

std::vector<double> tapered_periodogram(std::span<const double> v, const std::vector<std::size_t>& arcs, long m) {
  const long bins = m / 2 + 1;
  std::unique_ptr<double, FftwFree> in(fftw_alloc_real(static_cast<std::size_t>(m)));
  std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(static_cast<std::size_t>(bins)));
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(m), in.get(), out.get(), FFTW_ESTIMATE);
  std::vector<double> p(static_cast<std::size_t>(bins), 0.0);
  double weight = 0;
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const std::size_t lo = arcs[a], n = arc_end(arcs, a, v.size()) - lo;
    GRACELOOP_REQUIRE(2 * static_cast<long>(n) <= m, "periodogram length must be >= twice the longest arc");
    const std::vector<double> w = spectra::hann_periodic(static_cast<int>(n));
    std::fill(in.get(), in.get() + m, 0.0);
    for (std::size_t i = 0; i < n; ++i) in.get()[i] = w[i] * v[lo + i];
    fftw_execute(plan);
    for (long j = 0; j < bins; ++j) p[static_cast<std::size_t>(j)] += out.get()[j][0] * out.get()[j][0] + out.get()[j][1] * out.get()[j][1];
    weight += spectra::window_sums(w).s2;
  }
  fftw_destroy_plan(plan);
  for (double& x : p) x /= weight;
  return p;
}

std::vector<double> autocovariance_from_periodogram(const std::vector<double>& p, long m, int max_lag) {
  GRACELOOP_REQUIRE(static_cast<long>(p.size()) == m / 2 + 1 && max_lag < m / 2, "periodogram of m/2 + 1 bins expected");
  std::unique_ptr<fftw_complex, FftwFree> in(fftw_alloc_complex(p.size()));
  std::unique_ptr<double, FftwFree> out(fftw_alloc_real(static_cast<std::size_t>(m)));
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(m), in.get(), out.get(), FFTW_ESTIMATE);
  for (std::size_t j = 0; j < p.size(); ++j) in.get()[j][0] = p[j], in.get()[j][1] = 0.0;
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<double> r(static_cast<std::size_t>(max_lag) + 1);
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = out.get()[k] / static_cast<double>(m);
  return r;
}

std::vector<double> redundancy_corrected_autocovariance(std::span<const double> v,
                                                        const std::vector<std::vector<double>>& draws,
                                                        const PredictionErrorFilter& model, double variance, double dt,
                                                        const std::vector<std::size_t>& arcs, int max_lag) {
  const long m = periodogram_length(arcs, v.size());
  const std::vector<double> r = tapered_periodogram(v, arcs, m);
  std::vector<double> a(r.size(), 0.0);
  for (const auto& d : draws) {
    const std::vector<double> pd = tapered_periodogram(d, arcs, m);
    for (std::size_t j = 0; j < a.size(); ++j) a[j] += pd[j] / static_cast<double>(draws.size());
  }
  std::vector<double> f(r.size());
  for (std::size_t j = 0; j < f.size(); ++j) f[j] = static_cast<double>(j) / (static_cast<double>(m) * dt);
  // The model in the periodogram's normalisation: P_j = S(f_j) / (2 dt) for a one-sided S.
  const std::vector<double> s_model = filter_psd(model, variance, dt, f);
  std::vector<double> rho(r.size());
  for (std::size_t j = 0; j < rho.size(); ++j) rho[j] = a[j] / (s_model[j] / (2.0 * dt));
  const long half = 16;
  std::vector<double> corrected(r.size());
  for (std::size_t j = 0; j < r.size(); ++j) {
    const long lo = std::max(0L, static_cast<long>(j) - half), hi = std::min<long>(static_cast<long>(r.size()) - 1, static_cast<long>(j) + half);
    double mean = 0;
    for (long i = lo; i <= hi; ++i) mean += rho[static_cast<std::size_t>(i)];
    mean /= static_cast<double>(hi - lo + 1);
    corrected[j] = r[j] / (1.0 - std::clamp(mean, 0.0, 0.9));
  }
  return autocovariance_from_periodogram(corrected, m, max_lag);
}

std::vector<double> autocovariance_from_psd(const NoisePsd& psd, double dt, int max_lag) {
  GRACELOOP_REQUIRE(dt > 0 && max_lag >= 0 && !psd.empty(), "autocovariance_from_psd needs dt > 0, a lag and a PSD");
  const double floor = std::max(psd.floor_hz > 0 ? psd.floor_hz : psd.frequency_hz.front(), 1e-9);
  const long m = std::clamp(next_pow2(std::max(64.0 / (floor * dt), 8.0 * (max_lag + 1))), 1024L, 1L << 24);
  const long bins = m / 2 + 1;
  std::unique_ptr<fftw_complex, FftwFree> spec(fftw_alloc_complex(static_cast<std::size_t>(bins)));
  std::unique_ptr<double, FftwFree> out(fftw_alloc_real(static_cast<std::size_t>(m)));
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(m), spec.get(), out.get(), FFTW_ESTIMATE);
  for (long j = 0; j < bins; ++j) {
    spec.get()[j][0] = psd.at(static_cast<double>(j) / (static_cast<double>(m) * dt));
    spec.get()[j][1] = 0.0;
  }
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  // out_k = S_0 + 2 sum_j S_j cos(2 pi j k / m) + S_{m/2} (-1)^k, and r_k = (df / 2) out_k:
  // the trapezoidal rule for the integral of the even two-sided density S/2 over (-f_N, f_N).
  const double df = 1.0 / (static_cast<double>(m) * dt);
  std::vector<double> r(static_cast<std::size_t>(max_lag) + 1);
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = 0.5 * df * out.get()[k];
  return r;
}

std::vector<double> filter_psd(const PredictionErrorFilter& filter, double variance, double dt,
                               std::span<const double> f) {
  const int p = filter.order();
  auto a = filter.coefficients(p);
  std::vector<double> s(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::complex<double> den = 1.0;
    for (int j = 1; j <= p; ++j)
      den -= a[static_cast<std::size_t>(j - 1)] * std::polar(1.0, -2.0 * std::numbers::pi * f[i] * j * dt);
    s[i] = variance * 2.0 * dt * filter.error_variance(p) / std::norm(den);
  }
  return s;
}

namespace {

/// Averages a spectrum over the bins between the geometric midpoints of the axis points;
/// where no bin falls, log-log interpolation between the neighbouring bins.
std::vector<double> binned(const spectra::Spectrum& s, std::span<const double> f) {
  std::vector<double> out(f.size(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double lo = i > 0 ? std::sqrt(f[i - 1] * f[i]) : f[i] / 1.01;
    const double hi = i + 1 < f.size() ? std::sqrt(f[i] * f[i + 1]) : f[i] * 1.01;
    double sum = 0;
    int count = 0;
    for (std::size_t k = 1; k < s.frequency_hz.size(); ++k)
      if (s.frequency_hz[k] >= lo && s.frequency_hz[k] < hi) sum += s.psd[k], ++count;
    if (count > 0) {
      out[i] = sum / count;
      continue;
    }
    auto it = std::upper_bound(s.frequency_hz.begin() + 1, s.frequency_hz.end(), f[i]);
    std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.frequency_hz.begin()), 2, s.psd.size() - 1);
    const double t = (f[i] - s.frequency_hz[k - 1]) / (s.frequency_hz[k] - s.frequency_hz[k - 1]);
    out[i] = std::exp((1 - t) * std::log(s.psd[k - 1]) + t * std::log(s.psd[k]));
  }
  return out;
}

}  // namespace

std::vector<double> arc_welch_psd(std::span<const double> v, const std::vector<std::size_t>& arcs, double dt,
                                  std::span<const double> f) {
  GRACELOOP_REQUIRE(!arcs.empty() && arcs.front() == 0 && !v.empty(), "arc_welch_psd needs data and arcs from 0");
  std::vector<double> mean(f.size(), 0.0);
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const std::size_t lo = arcs[a], hi = arc_end(arcs, a, v.size());
    std::vector<double> x(v.begin() + static_cast<std::ptrdiff_t>(lo), v.begin() + static_cast<std::ptrdiff_t>(hi));
    const spectra::Spectrum s = spectra::welch(x, dt, {static_cast<long>(x.size()), 0});
    const std::vector<double> b = binned(s, f);
    for (std::size_t i = 0; i < f.size(); ++i) mean[i] += b[i] / static_cast<double>(arcs.size());
  }
  return mean;
}

ArcWeighting::ArcWeighting(PredictionErrorFilter filter, int polynomial_degree, std::shared_ptr<const ArcFieldDesign> fields)
    : filter_(std::move(filter)), degree_(polynomial_degree), fields_(std::move(fields)) {
  GRACELOOP_REQUIRE(polynomial_degree >= -1 && polynomial_degree <= 3, "arc polynomial degree must be in -1..3");
}

Eigen::MatrixXd ArcWeighting::polynomial_rows(std::size_t lo, std::size_t hi, std::size_t first, std::size_t count) const {
  GRACELOOP_REQUIRE(lo <= first && first + count <= hi && hi - lo > 1, "rows must lie within an arc of >= 2 epochs");
  const Eigen::Index k = polynomial_parameters();
  Eigen::MatrixXd b(static_cast<Eigen::Index>(count), k);
  if (k == 0) return b;
  const double scale = 2.0 / static_cast<double>(hi - lo - 1);
  for (std::size_t i = 0; i < count; ++i) {
    const double tau = scale * static_cast<double>(first + i - lo) - 1.0;
    // Legendre polynomials by j P_j = (2j - 1) tau P_{j-1} - (j - 1) P_{j-2}.
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    double older = 0.0, old = 1.0;
    b(r, 0) = 1.0;
    for (Eigen::Index j = 1; j < k; ++j) {
      const double dj = static_cast<double>(j);
      const double pj = ((2.0 * dj - 1.0) * tau * old - (dj - 1.0) * older) / dj;
      older = old;
      old = pj;
      b(r, j) = pj;
    }
  }
  return b;
}

int ArcWeighting::field_parameters() const { return fields_ ? fields_->columns() : 0; }

Eigen::MatrixXd ArcWeighting::arc_rows(std::size_t lo, std::size_t hi, std::size_t first, std::size_t count) const {
  if (!fields_) return polynomial_rows(lo, hi, first, count);
  Eigen::MatrixXd b(static_cast<Eigen::Index>(count), arc_parameters());
  b.leftCols(polynomial_parameters()) = polynomial_rows(lo, hi, first, count);
  b.rightCols(field_parameters()) = fields_->rows(first, count);
  return b;
}

ArcWeighting::ArcFit ArcWeighting::fit(std::span<const double> v, std::size_t lo) const {
  ArcFit out;
  out.whitened = filter_.whiten(v);
  out.fitted = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(v.size()));
  if (arc_parameters() == 0) return out;
  const Eigen::MatrixXd b = arc_rows(lo, lo + v.size(), lo, v.size());
  Eigen::MatrixXd bw(b.rows(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    bw.col(j) = filter_.whiten(std::span<const double>(b.col(j).data(), static_cast<std::size_t>(b.rows())));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr = bw.colPivHouseholderQr();
  out.parameters = qr.solve(out.whitened);
  out.whitened -= bw * out.parameters;
  out.fitted = b * out.parameters;
  if (fields_) {
    // diag (Bw^T Bw)^-1 = diag (P R^-1 R^-T P^T) from the pivoted QR Bw P = Q R.
    const Eigen::Index k = bw.cols();
    const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(k, k).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd r_inv = r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(k, k));
    const Eigen::VectorXd d = r_inv.rowwise().squaredNorm();
    out.variance.resize(k);
    for (Eigen::Index j = 0; j < k; ++j) out.variance(qr.colsPermutation().indices()(j)) = d(j);
  }
  return out;
}

Eigen::VectorXd ArcWeighting::weight(std::span<const double> v, std::size_t lo) const {
  return filter_.whiten_transposed(fit(v, lo).whitened);
}

std::vector<double> spectrum_axis(double dt) {
  const double lo = 1e-5, hi = 0.5 / dt;
  std::vector<double> f(200);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = lo * std::pow(hi / lo, static_cast<double>(i) / (f.size() - 1));
  return f;
}

}  // namespace graceloop::gfr
