// The empirical stochastic model: biased autocovariance, Levinson-Durbin filter, whitening.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "coloured_series.hpp"
#include "gfr/stochastic.hpp"

using namespace graceloop::gfr;

namespace {

/// A coloured series (coloured_series.hpp) with the seed these tests were written for.
std::vector<double> coloured(std::size_t n) { return fixture::coloured(n, 3); }

Eigen::MatrixXd toeplitz(const std::vector<double>& r, std::size_t n) {
  Eigen::MatrixXd c(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) c(i, j) = r[i > j ? i - j : j - i];
  return c;
}

}  // namespace

// Guards: the acceptance of issue 7: for a 2,000-sample series the Levinson-Durbin
// prediction-error filter of full order whitens exactly as L^-1 with L the Cholesky factor of
// the Toeplitz covariance (reference: Eigen's LLT of the explicit 2000 x 2000 matrix).
TEST(Stochastic, FullOrderFilterEqualsToeplitzCholeskyWhitening) {
  const std::size_t n = 2000;
  std::vector<double> v = coloured(n);
  std::vector<double> r = biased_autocovariance(v, static_cast<int>(n) - 1);
  auto filter = PredictionErrorFilter::from_autocovariance(r, static_cast<int>(n) - 1);
  ASSERT_TRUE(filter.has_value());
  std::vector<double> x = coloured(n + 17);  // another series to whiten
  x.resize(n);
  Eigen::VectorXd z = filter->whiten(x);
  Eigen::LLT<Eigen::MatrixXd> llt(toeplitz(r, n));
  ASSERT_EQ(llt.info(), Eigen::Success);
  Eigen::VectorXd ref = llt.matrixL().solve(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(n)));
  double err = (z - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
  EXPECT_LT(err, 1e-10) << "max relative difference " << err;
}

// Guards: whitening in batches (as the assembly does) equals whitening the whole arc, for a
// filter order below and above the batch size and with a ragged last batch.
TEST(Stochastic, BatchwiseWhiteningEqualsWholeSeries) {
  std::vector<double> v = coloured(1500);
  for (int order : {5, 40, 150}) {
    auto f = PredictionErrorFilter::from_autocovariance(biased_autocovariance(v, order), order);
    ASSERT_TRUE(f);
    Eigen::VectorXd whole = f->whiten(v);
    for (int batch : {7, 64, 333}) {
      Eigen::MatrixXd cols(1500, 2);
      cols.col(0) = Eigen::Map<const Eigen::VectorXd>(v.data(), 1500);
      cols.col(1) = 2.0 * cols.col(0);
      ArcWhitener w(*f, 2);
      Eigen::MatrixXd out(1500, 2);
      for (int i = 0; i < 1500; i += batch) {
        int k = std::min(batch, 1500 - i);
        out.middleRows(i, k) = w.next(cols.middleRows(i, k));
      }
      EXPECT_LT((out.col(0) - whole).cwiseAbs().maxCoeff(), 1e-12 * whole.cwiseAbs().maxCoeff()) << order << " " << batch;
      EXPECT_LT((out.col(1) - 2.0 * whole).cwiseAbs().maxCoeff(), 1e-12 * whole.cwiseAbs().maxCoeff());
    }
  }
}

// Guards: Levinson-Durbin against the analytic AR(1) case r_i = phi^i: a_1 = phi, all higher
// coefficients zero, E_q = 1 - phi^2 for q >= 1 (Box & Jenkins, AR(1) partial autocorrelation).
TEST(Stochastic, LevinsonDurbinOnAr1) {
  const double phi = 0.7;
  std::vector<double> r(6);
  for (int i = 0; i < 6; ++i) r[static_cast<std::size_t>(i)] = std::pow(phi, i);
  auto f = PredictionErrorFilter::from_autocovariance(r, 5);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->error_variance(0), 1.0, 1e-15);
  for (int q = 1; q <= 5; ++q) {
    EXPECT_NEAR(f->coefficients(q)[0], phi, 1e-14);
    for (int i = 1; i < q; ++i) EXPECT_NEAR(f->coefficients(q)[static_cast<std::size_t>(i)], 0.0, 1e-14);
    EXPECT_NEAR(f->error_variance(q), 1 - phi * phi, 1e-14);
  }
}

// Guards: the biased estimate divides by N (not N - i); hand-computed for v = (1, 2, 3):
// r0 = 14/3, r1 = (2 + 6)/3, r2 = 3/3.
TEST(Stochastic, BiasedAutocovarianceByHand) {
  std::vector<double> v{1, 2, 3};
  auto r = biased_autocovariance(v, 2);
  EXPECT_DOUBLE_EQ(r[0], 14.0 / 3.0);
  EXPECT_DOUBLE_EQ(r[1], 8.0 / 3.0);
  EXPECT_DOUBLE_EQ(r[2], 1.0);
  // Pooled over arcs (1,2 | 3): lagged products stay within arcs.
  auto p = pooled_autocovariance(v, {0, 2}, 1);
  EXPECT_DOUBLE_EQ(p[0], 14.0 / 3.0);
  EXPECT_DOUBLE_EQ(p[1], 2.0 / 3.0);
}

// Guards: a non-positive-definite sequence is a status (no filter), not a crash or NaN.
TEST(Stochastic, NotPositiveDefiniteIsReported) {
  std::vector<double> r{1.0, 1.2, 0.0};
  EXPECT_FALSE(PredictionErrorFilter::from_autocovariance(r, 2).has_value());
  std::vector<double> zero{0.0, 0.0};
  EXPECT_FALSE(PredictionErrorFilter::from_autocovariance(zero, 1).has_value());
}

// Guards: the weighting P v = W^T W v used for the refinement right-hand sides A^T P v
// equals the explicit product with W built column by column from whiten() of unit vectors
// (whiten itself is tested against the Toeplitz Cholesky above), for a filter order below the
// series length (start-up rows with lower orders, then steady state) and for full order,
// where it must also equal C^-1 v (Eigen LLT of the explicit Toeplitz matrix).
TEST(Stochastic, WeightingEqualsExplicitWTransposeW) {
  const std::size_t n = 300;
  std::vector<double> v = coloured(n);
  std::vector<double> x = coloured(n + 5);
  x.resize(n);
  Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(n));
  for (int order : {7, static_cast<int>(n) - 1}) {
    std::vector<double> r = biased_autocovariance(v, order);
    auto f = PredictionErrorFilter::from_autocovariance(r, order);
    ASSERT_TRUE(f.has_value());
    Eigen::MatrixXd w(n, n);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> e(n, 0.0);
      e[j] = 1.0;
      w.col(static_cast<Eigen::Index>(j)) = f->whiten(e);
    }
    Eigen::VectorXd ref = w.transpose() * (w * xv);
    Eigen::VectorXd got = f->weight(x);
    double err = (got - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-12) << "order " << order << ": max relative difference " << err;
    if (order == static_cast<int>(n) - 1) {
      Eigen::VectorXd cinv = Eigen::LLT<Eigen::MatrixXd>(toeplitz(r, n)).solve(xv);
      double e2 = (got - cinv).cwiseAbs().maxCoeff() / cinv.cwiseAbs().maxCoeff();
      EXPECT_LT(e2, 1e-9) << "full order vs C^-1 x: " << e2;
    }
  }
}
