// The stochastic models of the recovery (gfr/noise_model.hpp): autocovariance from a PSD,
// the AR model's PSD, the Hann-tapered estimator, the per-arc polynomial weighting, and the
// default model against the campaign's noise budget.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <numbers>
#include <random>

#include "coloured_series.hpp"
#include "core/config.hpp"
#include "gfr/noise_model.hpp"
#include "gfr/normals.hpp"
#include "sensors/lri.hpp"
#include "sensors/noise.hpp"
#include "sensors/sgrs.hpp"

using namespace graceloop;
using namespace graceloop::gfr;

namespace {

constexpr double dt = 5.0;

/// One-sided PSD of the AR(1) process x_t = phi x_{t-1} + w_t with var(x) = 1:
/// 2 dt (1 - phi^2) / |1 - phi e^{-i 2 pi f dt}|^2 (Box & Jenkins, Time Series Analysis, sec. 3.2).
double ar1_psd(double phi, double f) {
  return 2 * dt * (1 - phi * phi) / std::norm(1.0 - phi * std::polar(1.0, -2 * std::numbers::pi * f * dt));
}

NoisePsd tabulated(const std::function<double(double)>& s, double f_lo, double f_hi, int points) {
  NoisePsd p;
  for (int i = 0; i < points; ++i) {
    double f = f_lo * std::pow(f_hi / f_lo, static_cast<double>(i) / (points - 1));
    p.frequency_hz.push_back(f);
    p.psd.push_back(s(f));
  }
  p.floor_hz = f_lo;
  return p;
}

using fixture::coloured;

PredictionErrorFilter filter_of(const std::vector<double>& r, int order) {
  std::vector<double> c(r.begin(), r.begin() + order + 1);
  for (double& x : c) x /= r[0];
  auto f = PredictionErrorFilter::from_autocovariance(c, order);
  EXPECT_TRUE(f);
  return *f;
}

}  // namespace

// Guards: the autocovariance of a tabulated PSD (inverse FFT) against the analytic AR(1)
// autocovariance r_k = phi^k (Box & Jenkins): 1e-3 relative for lags 0..30.
TEST(NoiseModel, AutocovarianceFromPsdEqualsAnalyticAr1) {
  const double phi = 0.9;
  NoisePsd p = tabulated([&](double f) { return ar1_psd(phi, f); }, 1e-5, 0.1, 2000);
  std::vector<double> r = autocovariance_from_psd(p, dt, 30);
  for (int k = 0; k <= 30; ++k) EXPECT_NEAR(r[static_cast<std::size_t>(k)], std::pow(phi, k), 1e-3 * std::pow(phi, k)) << k;
}

// Guards: the PSD of a filter's AR model is the analytic AR(1) PSD when the filter comes
// from r_k = phi^k (Levinson-Durbin gives a_1 = phi, E_1 = 1 - phi^2 exactly).
TEST(NoiseModel, FilterPsdOfAr1IsAnalytic) {
  const double phi = 0.7;
  std::vector<double> r{1.0, phi, phi * phi};
  auto f = PredictionErrorFilter::from_autocovariance(r, 2);
  ASSERT_TRUE(f);
  std::vector<double> freq{1e-5, 1e-3, 0.01, 0.05, 0.099};
  std::vector<double> s = filter_psd(*f, 1.0, dt, freq);
  for (std::size_t i = 0; i < freq.size(); ++i) EXPECT_NEAR(s[i], ar1_psd(phi, freq[i]), 1e-12 * s[i]);
}

// Guards: the tapered estimator is a variance estimate (r_0 of a constant c is c^2 exactly,
// the Hann weights cancel) and finds white noise white (|r_k| / r_0 < 4 / sqrt(N) for k > 0).
TEST(NoiseModel, TaperedAutocovarianceOfConstantAndWhite) {
  std::vector<double> c(1000, 3.0);
  EXPECT_NEAR(tapered_autocovariance(c, {0, 400}, 0)[0], 9.0, 1e-12);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 2.0);
  std::vector<double> w(20000);
  for (double& x : w) x = g(rng);
  std::vector<double> r = tapered_autocovariance(w, {0, 10000}, 10);
  EXPECT_NEAR(r[0], 4.0, 0.1);
  for (int k = 1; k <= 10; ++k) EXPECT_LT(std::abs(r[static_cast<std::size_t>(k)]) / r[0], 4.0 / std::sqrt(20000.0)) << k;
}

// Guards: the zero-padded tapered periodogram and its inverse DFT reproduce the tapered lagged
// products (Wiener-Khinchin for finite sequences: no wrap when m >= 2 x the longest arc), for
// arcs of different lengths; and the redundancy correction with nothing absorbed changes nothing.
TEST(NoiseModel, PeriodogramInverseIsTaperedAutocovariance) {
  const std::vector<double> v = coloured(5000, 4);
  const std::vector<std::size_t> arcs{0, 2000, 3500};
  const long m = periodogram_length(arcs, v.size());
  EXPECT_EQ(m, 4096);
  const std::vector<double> r = autocovariance_from_periodogram(tapered_periodogram(v, arcs, m), m, 20);
  const std::vector<double> ref = tapered_autocovariance(v, arcs, 20);
  for (std::size_t k = 0; k < ref.size(); ++k) EXPECT_NEAR(r[k], ref[k], 1e-10 * ref[0]) << k;
  PredictionErrorFilter f = filter_of(ref, 20);
  const std::vector<double> same =
      redundancy_corrected_autocovariance(v, {std::vector<double>(v.size(), 0.0)}, f, ref[0], dt, arcs, 20);
  for (std::size_t k = 0; k < ref.size(); ++k) EXPECT_NEAR(same[k], ref[k], 1e-10 * ref[0]) << k;
}

// Guards: the per-arc weighting equals the explicit matrix W^T (I - Q) W, Q the projector
// on the whitened Legendre columns W B (a second implementation with dense matrices and
// Eigen's QR), and absorbs a polynomial of its degree completely.
TEST(NoiseModel, ArcWeightingEqualsExplicitProjection) {
  const std::size_t n = 60;
  PredictionErrorFilter f = filter_of(biased_autocovariance(coloured(5000, 2), 5), 5);
  for (int degree : {-1, 0, 1, 2}) {
    ArcWeighting w(f, degree);
    Eigen::MatrixXd wm(n, n);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> e(n, 0.0);
      e[j] = 1.0;
      wm.col(static_cast<Eigen::Index>(j)) = f.whiten(e);
    }
    Eigen::MatrixXd proj = Eigen::MatrixXd::Identity(n, n);
    if (degree >= 0) {
      Eigen::MatrixXd bw = wm * w.polynomial_rows(0, n, 0, n);
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(bw);
      Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, bw.cols());
      proj -= q * q.transpose();
    }
    std::vector<double> v = coloured(n, 9);
    Eigen::VectorXd ref = wm.transpose() * proj * wm * Eigen::Map<Eigen::VectorXd>(v.data(), n);
    EXPECT_LT((w.weight(v) - ref).cwiseAbs().maxCoeff(), 1e-10 * ref.cwiseAbs().maxCoeff()) << degree;
  }
  ArcWeighting w(f, 1);
  std::vector<double> line(n);
  for (std::size_t i = 0; i < n; ++i) line[i] = 3.0 + 2.0 * (2.0 * static_cast<double>(i) / (n - 1) - 1.0);
  ArcWeighting::ArcFit fit = w.fit(line);
  EXPECT_NEAR(fit.parameters(0), 3.0, 1e-10);
  EXPECT_NEAR(fit.parameters(1), 2.0, 1e-10);
  EXPECT_LT(fit.whitened.cwiseAbs().maxCoeff(), 1e-10);
}

// Guards: issue 12's unit acceptance. A generated 4-day series at 5 s with the campaign's
// budget (SGRS of configs/instruments/sgrs.yaml at the quick campaign's standard-shape means,
// A_SC 1.133 m^2 and rho 1.726e-13 kg/m^3, on both satellites, plus the LRI of
// configs/instruments/lri_2033.yaml), line of sight lri + a_B,x - a_A,x: the default model
// (bias + drift per 1-day arc removed, Hann-tapered autocovariance, AR(100)) has a PSD within
// 1.3x of the target over 1e-4..0.05 Hz; Leipner et al.'s biased estimator is off by > 10x there
// (so this test can fail).
TEST(NoiseModel, DefaultModelFollowsTheCampaignBudget) {
  config::Node sn = config::Node::load_file(GRACELOOP_SOURCE_DIR "/configs/instruments/sgrs.yaml");
  const sensors::SgrsBudget sgrs = sensors::read_sgrs(sn);
  sensors::OrbitConditions oc = sgrs.orbit;
  oc.area_m2 = 1.133;
  oc.density_kg_m3 = 1.726e-13;
  const sensors::LriModel lri = sensors::load_lri(GRACELOOP_SOURCE_DIR "/configs/instruments/lri_2033.yaml");
  auto acc_asd = [&](double f) { return sensors::total_asd(sgrs, oc, f, 0); };
  auto lri_asd = [&](double f) { return sensors::lri_acceleration_asd(lri, lri.separation_m, f); };
  auto acc_filter = std::make_shared<const sensors::ShapingFilter>(sensors::design_filter(acc_asd, dt, 1e-5));
  auto lri_filter = std::make_shared<const sensors::ShapingFilter>(sensors::design_filter(lri_asd, dt, 1e-5));
  const long n = 4 * 17280 + 1;
  auto a = sensors::generate(acc_filter, {20080108, "paper-2008-01", "A", "sgrs", "x"}, n);
  auto b = sensors::generate(acc_filter, {20080108, "paper-2008-01", "B", "sgrs", "x"}, n);
  auto l = sensors::generate(lri_filter, {20080108, "paper-2008-01", "pair", "lri", "range"}, n);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = l[i] + b[i] - a[i];
  const auto arcs = arc_starts(v.size(), 17280);

  ArcWeighting white(PredictionErrorFilter(), 1);
  std::vector<double> detrended = v;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    std::size_t lo = arcs[k], hi = k + 1 < arcs.size() ? arcs[k + 1] : v.size();
    auto fit = white.fit(std::span<const double>(v).subspan(lo, hi - lo));
    for (std::size_t i = lo; i < hi; ++i) detrended[i] -= fit.fitted(static_cast<Eigen::Index>(i - lo));
  }
  std::vector<double> freq;
  for (int i = 0; i <= 40; ++i) freq.push_back(1e-4 * std::pow(500.0, i / 40.0));
  auto target = [&](double f) { return 2 * acc_asd(f) * acc_asd(f) + lri_asd(f) * lri_asd(f); };

  std::vector<double> r = tapered_autocovariance(detrended, arcs, 100);
  std::vector<double> model = filter_psd(filter_of(r, 100), r[0], dt, freq);
  double worst = 1;
  for (std::size_t i = 0; i < freq.size(); ++i) {
    const double ratio = model[i] / target(freq[i]);
    worst = std::max({worst, ratio, 1 / ratio});
    EXPECT_LT(ratio, 1.3) << freq[i] << " Hz";
    EXPECT_GT(ratio, 1 / 1.3) << freq[i] << " Hz";
  }
  std::printf("default model PSD / target over 1e-4..0.05 Hz: worst %.3f\n", worst);

  std::vector<double> rp = pooled_autocovariance(v, arcs, 100);
  std::vector<double> paper = filter_psd(filter_of(rp, 100), rp[0], dt, freq);
  double paper_worst = 1;
  for (std::size_t i = 0; i < freq.size(); ++i) paper_worst = std::max(paper_worst, paper[i] / target(freq[i]));
  std::printf("paper model PSD / target: worst %.1f\n", paper_worst);
  EXPECT_GT(paper_worst, 10.0);
}
