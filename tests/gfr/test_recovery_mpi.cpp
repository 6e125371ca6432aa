// The distributed recovery on 1, 2 and 4 real MPI ranks (CTest runs this program under
// mpiexec with each count): block-cyclic normal equations and ScaLAPACK against serial
// references, and the closed loop of issue 7's acceptance.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <chrono>
#include <optional>
#include <random>

#include "closed_loop.hpp"
#include "core/random.hpp"
#include "gfr/cost_model.hpp"
#include "gfr/gfr_file.hpp"
#include "gfr/recovery.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "parallel/gram.hpp"
#include "parallel/scalapack.hpp"
#include "reference_basis.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
using namespace graceloop::gfr;
using parallel::BlockCyclicMatrix;
using parallel::Structure;

extern "C" {
void dposv_(const char* uplo, const int* n, const int* nrhs, double* a, const int* lda, double* b, const int* ldb,
            int* info);
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dpotrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda, double* b, const int* ldb,
             int* info);
void dgels_(const char* trans, const int* m, const int* n, const int* nrhs, double* a, const int* lda, double* b,
            const int* ldb, double* work, const int* lwork, int* info);
}

namespace {

/// The input record of a test's one pair (no reference file, background or signal).
InputRecord one_pair_record(const PairOrbit& orbit, const Observations& obs) {
  InputRecord record;
  record.pairs.push_back({&orbit, &obs, "orbit.h5", ""});
  return record;
}

/// Serial LAPACK solve of N x = w (DPOSV), the reference for the distributed solve.
Eigen::VectorXd lapack_solve(Eigen::MatrixXd n, Eigen::VectorXd w) {
  int size = static_cast<int>(n.rows()), one = 1, info = 0;
  dposv_("U", &size, &one, n.data(), &size, w.data(), &size, &info);
  EXPECT_EQ(info, 0);
  return w;
}

Eigen::MatrixXd random_matrix(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) a(i, j) = g(rng);
  return a;
}

/// The columns `which` of a (for the local parts of a design matrix).
Eigen::MatrixXd columns(const Eigen::MatrixXd& a, const std::vector<int>& which) {
  Eigen::MatrixXd out(a.rows(), static_cast<Eigen::Index>(which.size()));
  for (std::size_t j = 0; j < which.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = a.col(which[j]);
  return out;
}

}  // namespace

// Guards: add_gram/add_cross (one DSYRK on a 1x1 grid; otherwise wide DGEMMs per column
// panel, narrow DGEMMs for the rest above each diagonal block, DSYRK on diagonal blocks,
// nothing below) give the upper triangle of A^T A and A^T l as a serial product (Eigen),
// for ragged blocks (n = 37, nb = 5) on this run's grid (1x1, 1x2 or 2x2), with panels of
// one block, two, three (ragged last panel) and all blocks.
class GramPanels : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(BlockCyclic, GramPanels, ::testing::Values(5, 10, 15, 1024));
TEST_P(GramPanels, GramUpdateEqualsSerialProduct) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  const int n = 37, nb = 5, panel = GetParam();
  BlockCyclicMatrix<Structure::symmetric_upper> nm(grid, n, n, nb);
  BlockCyclicMatrix<Structure::general> w(grid, n, 1, nb);
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd wref = Eigen::VectorXd::Zero(n);
  for (int batch = 0; batch < 3; ++batch) {
    Eigen::MatrixXd a = random_matrix(23 + batch, n, 11 + batch), l = random_matrix(23 + batch, 1, 99 + batch);
    Eigen::MatrixXd ar = columns(a, nm.layout().global_rows()), ac = columns(a, nm.layout().global_cols());
    parallel::add_gram(nm, ar.data(), ac.data(), static_cast<int>(a.rows()), panel);
    parallel::add_cross(w, ar.data(), l.data(), static_cast<int>(a.rows()));
    ref += a.transpose() * a;
    wref += a.transpose() * l;
  }
  Eigen::MatrixXd got = nm.gather(world);
  EXPECT_LT((got - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());
  EXPECT_LT((w.gather(world).col(0) - wref).cwiseAbs().maxCoeff(), 1e-12 * wref.cwiseAbs().maxCoeff());
  // Below-diagonal blocks are never written.
  Eigen::MatrixXd raw = parallel::gather_local(nm.layout(), nm.data(), world);
  for (int j = 0; j < n; ++j)
    for (int i = (j / nb + 1) * nb; i < n; ++i) EXPECT_EQ(raw(i, j), 0.0);
}

// Guards: PDPOTRF/PDPOTRS/PDPOTRI wrappers against serial LAPACK DPOSV and Eigen's inverse,
// and a matrix that is not positive definite reports its failing leading minor (here 3,
// from a negative third pivot) instead of crashing.
TEST(BlockCyclic, CholeskySolveInverseAndFailingMinor) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  const int n = 29, nb = 4;
  Eigen::MatrixXd a = random_matrix(60, n, 5);
  Eigen::MatrixXd full = a.transpose() * a;
  Eigen::VectorXd b = random_matrix(n, 1, 6).col(0);
  BlockCyclicMatrix<Structure::symmetric_upper> nm(parallel::distribute(grid, full, nb).layout(),
                                                   std::move(parallel::distribute(grid, full, nb)).release());
  auto chol = parallel::cholesky(std::move(nm));
  ASSERT_TRUE(chol.ok());
  // A vector, not `auto`: .col(0) of the gathered temporary would dangle past this line.
  const Eigen::VectorXd x = parallel::solve(*chol.factor, parallel::distribute(grid, b, nb)).gather(world).col(0);
  Eigen::VectorXd xref = lapack_solve(full, b);
  EXPECT_LT((x - xref).cwiseAbs().maxCoeff(), 1e-12 * xref.cwiseAbs().maxCoeff());
  auto inv = parallel::diagonal(parallel::inverse(std::move(*chol.factor)), world);
  Eigen::VectorXd dref = full.inverse().diagonal();
  for (int i = 0; i < n; ++i) EXPECT_NEAR(inv[static_cast<std::size_t>(i)], dref(i), 1e-11 * dref(i));

  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(n, n);
  bad(2, 2) = -1.0;
  BlockCyclicMatrix<Structure::symmetric_upper> nb_bad(parallel::distribute(grid, bad, nb).layout(),
                                                       std::move(parallel::distribute(grid, bad, nb)).release());
  auto failed = parallel::cholesky(std::move(nb_bad));
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(failed.failing_minor, 3);
  EXPECT_FALSE(failed.factor.has_value());
}

namespace {

struct Loop {
  Settings settings;
  PairOrbit orbit;
  Coefficients reference;
  Parameters params{2, 20};
  GradientBasis basis;
};

Loop make_loop(int degree, double days) {
  Loop lp;
  auto node = config::Node::from_string("max_degree: " + std::to_string(degree) +
                                            "\niterations: 1\nblock_size: 32\nbatch_size: 1000\n",
                                        "test.yaml");
  lp.settings = Settings::read(node);
  lp.orbit = fixture::kepler_pair(days, 5.0);
  lp.reference = fixture::synthetic_field(degree);
  lp.params = Parameters(2, degree);
  lp.basis = gravity_basis(fixture::gm, fixture::radius, degree);
  return lp;
}

/// The order-5 prediction-error filter of the autocovariance 1, 0.8, 0.5, 0.3, 0.1, 0.05 that
/// the filtered-assembly tests share.
std::optional<PredictionErrorFilter> order5_filter() {
  return PredictionErrorFilter::from_autocovariance(std::vector<double>{1.0, 0.8, 0.5, 0.3, 0.1, 0.05}, 5);
}

}  // namespace

/// Serial LAPACK least-squares solve of A x = l by Householder QR (DGELS): no normal
/// equations, so its accuracy is that of a backward-stable solver, ~ u kappa(A).
Eigen::VectorXd lapack_least_squares(Eigen::MatrixXd a, Eigen::VectorXd l) {
  int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols()), one = 1, info = 0, lwork = -1;
  double query = 0;
  dgels_("N", &m, &n, &one, a.data(), &m, l.data(), &m, &query, &lwork, &info);
  lwork = static_cast<int>(query);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgels_("N", &m, &n, &one, a.data(), &m, l.data(), &m, work.data(), &lwork, &info);
  EXPECT_EQ(info, 0);
  return l.head(n);
}

/// Serial LAPACK normal-equation solve with the same refinement as gfr::recover, written
/// independently on one process: N = A^T A and w = A^T l by Eigen, DPOTRF, DPOTRS, then
/// `steps` times dx = N^-1 A^T (l - A x) with the same factor (DPOTRS), the residuals
/// accumulated in long double row by row.
Eigen::VectorXd lapack_refined(const Eigen::MatrixXd& a, const Eigen::VectorXd& l, int steps) {
  int n = static_cast<int>(a.cols()), one = 1, info = 0;
  Eigen::MatrixXd r = a.transpose() * a;
  dpotrf_("U", &n, r.data(), &n, &info);
  EXPECT_EQ(info, 0);
  Eigen::VectorXd x = a.transpose() * l;
  dpotrs_("U", &n, &one, r.data(), &n, x.data(), &n, &info);
  for (int k = 0; k < steps; ++k) {
    Eigen::VectorXd v(a.rows());
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      long double acc = l(i);
      for (Eigen::Index j = 0; j < a.cols(); ++j) acc -= static_cast<long double>(a(i, j)) * x(j);
      v(i) = static_cast<double>(acc);
    }
    Eigen::VectorXd g = a.transpose() * v;
    dpotrs_("U", &n, &one, r.data(), &n, g.data(), &n, &info);
    x += g;
  }
  return x;
}

double worst_relative(const std::vector<double>& x, const Eigen::VectorXd& ref) {
  double worst = 0;
  for (Eigen::Index i = 0; i < ref.size(); ++i)
    worst = std::max(worst, std::abs(x[static_cast<std::size_t>(i)] - ref(i)) / std::abs(ref(i)));
  return worst;
}

// Guards: the acceptance closed loop of issue 7: noise-free, d/o 20, 1 day at 5 s (17,280
// observations, 437 unknowns): the reference field is recovered to 1e-10 relative in every
// coefficient (9.1e-12 measured), and the distributed solution (this run's 1, 2 or 4 ranks:
// 1x1, 1x2, 2x2 grids, block 32) equals a serial LAPACK solve to 1e-10 relative in every
// coefficient (< 1e-15 measured); as every run is compared with the same serial solve, the
// runs with 1, 2 and 4 ranks agree with each other to 1e-10.
// One day gives ~31 equator crossings, fewer than the 2L+1 = 41 of the Colombo-Nyquist rule,
// so N is ill-conditioned (kappa ~ 1e11) and the plain Cholesky solution is off by ~1e-6;
// the iterative refinement (refinement_steps, default 2) is what makes 1e-10 hold. The test
// also checks that without it (refinement_steps 0) the error is far above 1e-10, so that it
// cannot pass by accident, and that the second step is much smaller than the first.
// Serial references: (1) DPOTRF/DPOTRS of N and w formed serially (Eigen) with the same
// refinement written independently (lapack_refined, long double residuals row by row):
// guards the distributed assembly, solve and refinement; (2) DGELS, Householder QR of the
// design matrix, a backward-stable method that never forms N. In double precision DGELS is
// itself only accurate to 0.9-3e-10 here (measured, depending on the OpenBLAS kernel), so
// (2) guards against gross disagreement only (1e-9).
TEST(ClosedLoop, NoiseFreeDegree20OneDay) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(20, 1.0);
  ASSERT_EQ(lp.orbit.size(), 17280u);
  ASSERT_EQ(lp.settings.refinement_steps, 2);  // the default
  check_inputs(lp.settings, lp.orbit, lp.reference.max_degree, "synthetic");
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, lp.settings.model, world);
  Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(r.ok()) << r.problem;
  std::vector<double> ref_v = lp.params.values(lp.reference);
  Eigen::Map<const Eigen::VectorXd> ref(ref_v.data(), static_cast<Eigen::Index>(ref_v.size()));
  double worst = worst_relative(r.x, ref);
  EXPECT_LT(worst, 1e-10) << "worst relative coefficient error " << worst;
  const auto& dx = r.iterations[0].refinement_dx;
  ASSERT_EQ(dx.size(), 2u);
  EXPECT_LT(dx[1], 1e-3 * dx[0]);

  // The serial references on rank 0 only (the others take its figures by a max-reduction).
  double diff = 0, diff_qr = 0, qr_error = 0;
  if (world.rank() == 0) {
    Eigen::MatrixXd a = design_rows(lp.basis, lp.params, lp.orbit, 0, lp.orbit.size());
    Eigen::Map<const Eigen::VectorXd> l(obs.l_m_s2.data(), static_cast<Eigen::Index>(obs.l_m_s2.size()));
    diff = worst_relative(r.x, lapack_refined(a, l, lp.settings.refinement_steps));
    Eigen::VectorXd qr = lapack_least_squares(a, l);
    diff_qr = worst_relative(r.x, qr);
    qr_error = worst_relative(ref_v, qr);
  }
  diff = world.max(diff);
  diff_qr = world.max(diff_qr);
  EXPECT_LT(diff, 1e-10) << "distributed vs serial LAPACK (DPOTRF/DPOTRS + refinement) " << diff;
  EXPECT_LT(diff_qr, 1e-9) << "distributed vs serial LAPACK DGELS " << diff_qr;

  Settings plain = lp.settings;
  plain.refinement_steps = 0;
  Recovery r0 = recover(world, grid, plain, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(r0.ok()) << r0.problem;
  double worst0 = worst_relative(r0.x, ref);
  EXPECT_GT(worst0, 1e-8) << "without refinement the ill-conditioned case should miss 1e-10 by far";
  if (world.rank() == 0)
    std::printf("noise-free d/o 20, 1 day, %d ranks: worst relative coefficient error %.3e (without refinement "
                "%.3e), |dx| %.2e, %.2e; vs serial DPOTRS+refinement %.3e; vs DGELS %.3e; DGELS vs reference %.3e\n",
                world.size(), worst, worst0, dx[0], dx[1], diff, diff_qr, qr_error);
}

// Guards: refinement stops when a step no longer changes the solution (refinement_tolerance,
// issue 25), and stopping changes nothing that matters. Noise-free d/o 8 over one day is
// well conditioned (~31 equator crossings, 2L+1 = 17): the first correction is ~1e-15 of x
// (measured 8e-16 on 2 ranks), below the default tolerance 1e-12, so one step is taken, not
// two; with the tolerance 0 both run, and the two solutions agree to 1e-13 relative in the
// worst coefficient (measured: identical). The ill-conditioned d/o 20 case above (first
// correction ~1e-9 of x) still takes both steps, which NoiseFreeDegree20OneDay asserts.
TEST(ClosedLoop, RefinementStopsWhenAStepChangesNothing) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(8, 1.0);
  ASSERT_EQ(lp.settings.refinement_tolerance, 1e-12);  // the default
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, lp.settings.model, world);
  Recovery early = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(early.ok()) << early.problem;
  Settings every = lp.settings;
  every.refinement_tolerance = 0;
  Recovery full = recover(world, grid, every, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(full.ok()) << full.problem;
  const auto& dx = early.iterations[0].refinement_dx;
  Eigen::Map<const Eigen::VectorXd> x_full(full.x.data(), static_cast<Eigen::Index>(full.x.size()));
  ASSERT_EQ(dx.size(), 1u) << "the second step should have been skipped";
  EXPECT_EQ(full.iterations[0].refinement_dx.size(), 2u);
  EXPECT_LT(dx[0] / x_full.norm(), 1e-12);
  const double change = worst_relative(early.x, x_full);
  EXPECT_LT(change, 1e-13) << "stopping early changed the solution by " << change;
  if (world.rank() == 0)
    std::printf("refinement stop, d/o 8 noise-free, %d ranks: |dx|/|x| %.2e after step 1; one step vs two: %.2e\n",
                world.size(), dx[0] / x_full.norm(), change);
}

// Guards: the formal errors are right in scale. White noise of known sigma on the
// observations, P = I in iteration 0 and the re-weighted iteration 1 (filter order 20):
// sigma0 within 2% of sigma in both (expected scatter 0.5%), and the empirical coefficient
// errors match the formal ones within 20%: pooled over all coefficients (expected scatter
// about 4%) and for the median per-degree ratio of the degree-RMS curves (single low degrees
// have 2n+1 coefficients only, too few for a 20% test one by one).
TEST(ClosedLoop, WhiteNoiseSigma0AndFormalErrors) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(20, 2.0);  // iterations: 1, P = I as the issue asks
  const double sigma = 1e-9;
  std::mt19937 rng(42);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> noise(lp.orbit.size());
  for (double& v : noise) v = g(rng);
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world);
  Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(r.ok()) << r.problem;
  ASSERT_EQ(r.iterations.size(), 1u);
  for (const auto& it : r.iterations) EXPECT_NEAR(it.sigma0_m_s2 / sigma, 1.0, 0.02);
  std::vector<double> ref = lp.params.values(lp.reference), diff(ref.size());
  double se = 0, sf = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    diff[i] = r.x[i] - ref[i];
    se += diff[i] * diff[i];
    sf += r.formal[i] * r.formal[i];
  }
  EXPECT_NEAR(std::sqrt(se / sf), 1.0, 0.2);
  auto emp = degree_rms_geoid_m(lp.params, diff, fixture::radius), formal = degree_rms_geoid_m(lp.params, r.formal, fixture::radius);
  std::vector<double> ratio;
  for (int n = 2; n <= lp.params.max_degree(); ++n) ratio.push_back(emp[static_cast<std::size_t>(n)] / formal[static_cast<std::size_t>(n)]);
  std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
  EXPECT_NEAR(ratio[ratio.size() / 2], 1.0, 0.2);
  if (world.rank() == 0)
    std::printf("white noise: sigma0/sigma %.4f, pooled empirical/formal %.3f, median degree ratio %.3f\n",
                r.iterations[0].sigma0_m_s2 / sigma, std::sqrt(se / sf), ratio[ratio.size() / 2]);
}

// Guards the stochastic model "white" (stochastic_models/white.cpp, the seam's first new
// model): with 4 iterations asked for it solves once, without arc parameters (auto), and its
// solution is exactly the P = I solution of the default model's first iteration without arc
// parameters (same assembly, bit for bit); its sigma0 estimates the white noise's sigma to 2 %.
TEST(ClosedLoop, WhiteModelIsOrdinaryLeastSquares) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(12, 1.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1e-9);
  std::vector<double> noise(lp.orbit.size());
  for (double& v : noise) v = g(rng);
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world);
  Settings white = lp.settings, first = lp.settings;
  white.stochastic = &stochastic_kind("white");
  white.iterations = 4;
  white.arc_polynomial_degree = white.stochastic->auto_arc_polynomial_degree;
  first.iterations = 1;
  first.arc_polynomial_degree = -1;
  Recovery a = recover(world, grid, white, lp.basis, lp.params, lp.orbit, obs);
  Recovery b = recover(world, grid, first, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(a.ok() && b.ok()) << a.problem << b.problem;
  EXPECT_EQ(white.arc_polynomial_degree, -1);
  ASSERT_EQ(a.iterations.size(), 1u);
  EXPECT_EQ(a.arc_parameter_count, 0);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NEAR(a.iterations[0].sigma0_m_s2 / 1e-9, 1.0, 0.02);
}

// Guards: issue 12's white-noise acceptance: the default stochastic model (welch, bias and
// drift per arc, absorbed-noise draws, 4 solutions) keeps white noise white. Over 8
// realisations of white noise (sigma 1e-9 m/s^2) on d/o 16 from 1 day, the pooled RMS of
// true error / formal error over all coefficients and realisations lies in [0.9, 1.1]. On
// 2 ranks only (the rank independence of the recovery is guarded by the other tests).
TEST(ClosedLoop, WhiteNoiseDefaultModelFormalErrorsTellTheTruth) {
  auto world = parallel::Comm::world();
  if (world.size() != 2) GTEST_SKIP() << "runs on 2 ranks";
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(16, 1.0);
  lp.settings.iterations = 4;
  lp.settings.refinement_steps = 1;
  std::vector<double> ref = lp.params.values(lp.reference);
  double sum = 0;
  long count = 0;
  for (unsigned k = 0; k < 8; ++k) {
    std::mt19937 rng(100 + k);
    std::normal_distribution<double> g(0.0, 1e-9);
    std::vector<double> noise(lp.orbit.size());
    for (double& v : noise) v = g(rng);
    Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world);
    Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
    ASSERT_TRUE(r.ok()) << r.problem;
    ASSERT_EQ(r.iterations.size(), 4u);
    for (std::size_t i = 0; i < ref.size(); ++i, ++count) sum += std::pow((r.x[i] - ref[i]) / r.formal[i], 2);
  }
  const double pooled = std::sqrt(sum / static_cast<double>(count));
  if (world.rank() == 0) std::printf("white noise, default model, 8 realisations: pooled RMS(true/formal) %.3f\n", pooled);
  EXPECT_GT(pooled, 0.9);
  EXPECT_LT(pooled, 1.1);
}

// Guards: solutions before the last at a lower degree (Settings::model_degree) estimate the
// same noise model: with model_degree 8 of d/o 16 the iterations before the last solve for
// degrees 2..8 only, with the reference's degrees 9..16 reduced from their observations
// (Observations::l_model_m_s2), and the last solution to d/o 16 keeps the pooled RMS of
// true / formal error in [0.9, 1.1] over 4 white-noise realisations, with degrees 9..16 as
// accurate as the rest (a last solution fitted to the reduced observations would miss them
// by the whole signal).
TEST(ClosedLoop, LowerDegreeModelSolutionsKeepTheFormalErrors) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(16, 1.0);
  lp.settings.iterations = 4;
  lp.settings.refinement_steps = 1;
  lp.settings.model_degree = 8;
  std::vector<double> ref = lp.params.values(lp.reference);
  double sum = 0, sum_high = 0;
  long count = 0, count_high = 0;
  for (unsigned k = 0; k < 4; ++k) {
    std::mt19937 rng(200 + k);
    std::normal_distribution<double> g(0.0, 1e-9);
    std::vector<double> noise(lp.orbit.size());
    for (double& v : noise) v = g(rng);
    Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world, 8);
    ASSERT_EQ(obs.model_degree, 8);
    Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
    ASSERT_TRUE(r.ok()) << r.problem;
    ASSERT_EQ(r.iterations.size(), 4u);
    EXPECT_EQ(r.iterations[0].max_degree, 8);
    EXPECT_EQ(r.iterations[2].max_degree, 8);
    EXPECT_EQ(r.iterations[3].max_degree, 16);
    EXPECT_EQ(r.iterations[0].redundancy - r.iterations[3].redundancy, parameter_count(2, 16) - parameter_count(2, 8));
    for (std::size_t i = 0; i < ref.size(); ++i, ++count) {
      const double q = std::pow((r.x[i] - ref[i]) / r.formal[i], 2);
      sum += q;
      if (lp.params[static_cast<int>(i)].n > 8) sum_high += q, ++count_high;
    }
  }
  const double pooled = std::sqrt(sum / static_cast<double>(count));
  const double pooled_high = std::sqrt(sum_high / static_cast<double>(count_high));
  if (world.rank() == 0)
    std::printf("model_degree 8 of 16, 4 realisations: pooled RMS(true/formal) %.3f, degrees 9..16 %.3f\n", pooled,
                pooled_high);
  EXPECT_GT(pooled, 0.9);
  EXPECT_LT(pooled, 1.1);
  EXPECT_GT(pooled_high, 0.85);
  EXPECT_LT(pooled_high, 1.15);
}

// Guards: the iterative stochastic model does its job on coloured noise. AR(1) noise
// (phi = 0.95, innovation sigma 1e-10 m/s^2) on d/o 20 over 2 days: P = I's formal errors
// (white-noise assumption) are 6.7x too optimistic; after one re-weighting (filter order 5)
// the true errors are 1.30-1.33x the formal ones (measured): the post-fit residuals lack the
// low-frequency noise that the fit absorbed, so the empirical model is somewhat optimistic
// (docs/gfr.md), and the true errors do not grow. The ratio of 437 coefficients scatters by
// ~1/sqrt(2 x 437) = 3.4 %, so [1.2, 1.47] is 1.33 +- 3 sigma: a model that lost its
// optimism (ratio ~1) or its decorrelation (ratio > 1.5) fails.
TEST(ClosedLoop, ColouredNoiseIsDecorrelated) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(20, 2.0);
  lp.settings.filter_order = 5;
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0.0, 1e-10);
  std::vector<double> noise(lp.orbit.size());
  double prev = 0;
  for (double& v : noise) v = prev = 0.95 * prev + g(rng);
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world);
  std::vector<double> ref = lp.params.values(lp.reference);
  auto errors = [&](int iterations) {
    lp.settings.iterations = iterations;
    Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
    EXPECT_TRUE(r.ok()) << r.problem;
    double se = 0, sf = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      se += (r.x[i] - ref[i]) * (r.x[i] - ref[i]);
      sf += r.formal[i] * r.formal[i];
    }
    return std::pair{std::sqrt(se / static_cast<double>(ref.size())), std::sqrt(se / sf)};
  };
  auto [rms0, ratio0] = errors(1);
  auto [rms1, ratio1] = errors(2);
  if (world.rank() == 0)
    std::printf("AR(1) noise: rms error P=I %.3e (empirical/formal %.2f), re-weighted %.3e (%.2f)\n", rms0, ratio0, rms1,
                ratio1);
  EXPECT_LE(rms1, rms0);
  EXPECT_GT(ratio1, 1.2);
  EXPECT_LT(ratio1, 1.47);
  EXPECT_GT(ratio0, 3.0);
}

// Guards: the assembly with a decorrelation filter (and the refinement right-hand side with
// it) equals the explicit computation: every
// column of the design matrix and l whitened arc by arc with PredictionErrorFilter::whiten
// (itself tested against the Toeplitz Cholesky), then A_w^T A_w serially. Several arcs,
// ragged batches and blocks.
TEST(ClosedLoop, FilteredAssemblyEqualsExplicitWhitening) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(4, 0.3);
  auto f = order5_filter();
  ASSERT_TRUE(f);
  std::vector<double> l(lp.orbit.size());
  for (std::size_t i = 0; i < l.size(); ++i) l[i] = std::sin(0.01 * static_cast<double>(i));
  auto arcs = arc_starts(lp.orbit.size(), 1728);
  AssemblyResult as = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, ArcWeighting(*f, -1), 3, 100);
  Eigen::MatrixXd a = design_rows(lp.basis, lp.params, lp.orbit, 0, lp.orbit.size(), l);
  Eigen::MatrixXd z(a.rows(), a.cols());
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    Eigen::Index lo = static_cast<Eigen::Index>(arcs[k]);
    Eigen::Index hi = k + 1 < arcs.size() ? static_cast<Eigen::Index>(arcs[k + 1]) : a.rows();
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      Eigen::VectorXd col = a.col(j).segment(lo, hi - lo);
      z.col(j).segment(lo, hi - lo) = f->whiten(std::span<const double>(col.data(), static_cast<std::size_t>(col.size())));
    }
  }
  const Eigen::Index np = lp.params.size();
  Eigen::MatrixXd nref = z.leftCols(np).transpose() * z.leftCols(np);
  Eigen::VectorXd wref = z.leftCols(np).transpose() * z.col(np);
  EXPECT_LT((as.normals.n.gather(world) - nref).cwiseAbs().maxCoeff(), 1e-10 * nref.cwiseAbs().maxCoeff());
  EXPECT_LT((as.normals.w.gather(world).col(0) - wref).cwiseAbs().maxCoeff(), 1e-10 * wref.cwiseAbs().maxCoeff());
  EXPECT_NEAR(as.normals.lpl, z.col(np).squaredNorm(), 1e-10 * z.col(np).squaredNorm());

  // The refinement right-hand side A^T P (l - A x) (P v = W^T W v, design not whitened)
  // equals the explicit Z_A^T (z_l - Z_A x) from the same whitened columns, for a filter and
  // (one-pass path) for P = I.
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(np, -1.0, 2.0) * 1e-3;
  DesignRows design(lp.basis, lp.params, lp.orbit);
  Eigen::VectorXd g = refinement_rhs(world, design, l, x, arcs, ArcWeighting(*f, -1), 100);
  Eigen::VectorXd gref = z.leftCols(np).transpose() * (z.col(np) - z.leftCols(np) * x);
  EXPECT_LT((g - gref).cwiseAbs().maxCoeff(), 1e-10 * gref.cwiseAbs().maxCoeff());
  Eigen::VectorXd g0 = refinement_rhs(world, design, l, x, arcs, ArcWeighting(PredictionErrorFilter(), -1), 100);
  Eigen::VectorXd g0ref = a.leftCols(np).transpose() * (a.col(np) - a.leftCols(np) * x);
  EXPECT_LT((g0 - g0ref).cwiseAbs().maxCoeff(), 1e-10 * g0ref.cwiseAbs().maxCoeff());
}

// Guards: the elimination of the per-arc polynomial (bias + drift) from the normal equations
// (Schur complement per arc, N -= G^T G with alpha = -1 through add_gram) equals the explicit
// projection: whitened columns Z of [A l] and B per arc, Z_p = (I - Q) Z with Q the projector
// on W B (Eigen's QR), N = Z_pA^T Z_pA, w = Z_pA^T z_pl; and so does the refinement
// right-hand side A^T W^T (I - Q) W (l - A x). Several arcs (one of them longer), ragged
// batches and blocks, on this run's grid.
TEST(ClosedLoop, ArcPolynomialEliminationEqualsExplicitProjection) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(4, 0.3);
  auto f = order5_filter();
  ASSERT_TRUE(f);
  std::vector<double> l(lp.orbit.size());
  for (std::size_t i = 0; i < l.size(); ++i) l[i] = std::sin(0.01 * static_cast<double>(i)) + 1e-3 * static_cast<double>(i % 7);
  auto arcs = arc_starts(lp.orbit.size(), 1728);
  ArcWeighting weighting(*f, 1);
  AssemblyResult as = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, weighting, 3, 100);
  Eigen::MatrixXd a = design_rows(lp.basis, lp.params, lp.orbit, 0, lp.orbit.size(), l);
  Eigen::MatrixXd zp(a.rows(), a.cols());
  auto whiten = [&](const Eigen::VectorXd& col) {
    return f->whiten(std::span<const double>(col.data(), static_cast<std::size_t>(col.size())));
  };
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    Eigen::Index lo = static_cast<Eigen::Index>(arcs[k]);
    Eigen::Index hi = k + 1 < arcs.size() ? static_cast<Eigen::Index>(arcs[k + 1]) : a.rows();
    Eigen::MatrixXd b = weighting.polynomial_rows(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi),
                                                  static_cast<std::size_t>(lo), static_cast<std::size_t>(hi - lo));
    Eigen::MatrixXd bw(b.rows(), b.cols()), z(hi - lo, a.cols());
    for (Eigen::Index j = 0; j < b.cols(); ++j) bw.col(j) = whiten(b.col(j));
    for (Eigen::Index j = 0; j < a.cols(); ++j) z.col(j) = whiten(a.col(j).segment(lo, hi - lo));
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(bw);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(bw.rows(), bw.cols());
    zp.middleRows(lo, hi - lo) = z - q * (q.transpose() * z);
  }
  const Eigen::Index np = lp.params.size();
  Eigen::MatrixXd nref = zp.leftCols(np).transpose() * zp.leftCols(np);
  Eigen::VectorXd wref = zp.leftCols(np).transpose() * zp.col(np);
  Eigen::MatrixXd n = as.normals.n.gather(world).triangularView<Eigen::Upper>();
  Eigen::MatrixXd nref_upper = nref.triangularView<Eigen::Upper>();
  EXPECT_LT((n - nref_upper).cwiseAbs().maxCoeff(), 1e-10 * nref.cwiseAbs().maxCoeff());
  EXPECT_LT((as.normals.w.gather(world).col(0) - wref).cwiseAbs().maxCoeff(), 1e-10 * wref.cwiseAbs().maxCoeff());
  EXPECT_NEAR(as.normals.lpl, zp.col(np).squaredNorm(), 1e-10 * zp.col(np).squaredNorm());
  // The elimination changes N by much more than the tolerance (so this test can fail).
  AssemblyResult plain = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, ArcWeighting(*f, -1), 3, 100);
  EXPECT_GT((plain.normals.w.gather(world).col(0) - wref).cwiseAbs().maxCoeff(), 1e-3 * wref.cwiseAbs().maxCoeff());

  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(np, -1.0, 2.0) * 1e-3;
  DesignRows design(lp.basis, lp.params, lp.orbit);
  Eigen::VectorXd g = refinement_rhs(world, design, l, x, arcs, weighting, 100);
  Eigen::VectorXd gref = zp.leftCols(np).transpose() * (zp.col(np) - zp.leftCols(np) * x);
  EXPECT_LT((g - gref).cwiseAbs().maxCoeff(), 1e-10 * gref.cwiseAbs().maxCoeff());
}

// Guards: per-arc fields (arc_field_degree, Wiese et al. 2011) follow a low-degree field that
// changes from arc to arc. Noise-free, 3 days, d/o 12, daily arcs with bias and drift; the
// truth is a static field plus, on each day, its own change of degrees 2..4 (about 1e-8, a
// tenth of the static coefficients there). Each arc's field must equal that day's truth, the
// span's degrees 5..12 the static field and the solution's degrees 2..4 the days' mean, all
// to 1e-8 relative (the exact least-squares answer: the observations hold nothing else).
// Without per-arc fields the changes alias: the low degrees miss the days' mean by more than
// 1 % of the changes (so the test can fail).
// Guards that arcs too short for their own parameters end the recovery with a status, not an
// exception: 10-minute arcs (121 epochs) cannot determine 2 polynomial and 117 field
// coefficients of degrees 2..10 together (B^T B of the arc is singular), on every rank alike.
TEST(ClosedLoop, ArcsTooShortForTheirFieldsAreAStatus) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(12, 0.05);
  auto node = config::Node::from_string("max_degree: 12\niterations: 1\nblock_size: 32\nbatch_size: 1000\narc_length_s: 600\n"
                                        "arc_parameters: bias_drift\narc_field_degree: 10\n", "test.yaml");
  const Settings short_arcs = Settings::read(node);
  const Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, lp.settings.model, world);
  const Recovery r = recover(world, grid, short_arcs, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failed_iteration, 0);
  EXPECT_NE(r.problem.find("iteration 0: the normal matrix of the own parameters of the arc starting at epoch 0 "
                           "(2 polynomial, 117 field coefficients) is not positive definite"),
            std::string::npos)
      << r.problem;
}

TEST(ClosedLoop, ArcFieldsFollowAFieldThatChangesFromArcToArc) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(12, 3.0);
  auto node = config::Node::from_string("max_degree: 12\niterations: 1\nblock_size: 32\nbatch_size: 1000\n"
                                        "arc_parameters: bias_drift\narc_field_degree: 4\n", "test.yaml");
  const Settings with_fields = Settings::read(node);
  const Parameters low(2, 4);
  const std::vector<double> static_low = low.values(lp.reference);
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, lp.settings.model, world);
  const std::size_t day = 17280, k = static_cast<std::size_t>(low.size());
  std::vector<std::vector<double>> truth(3);  // each day's low-degree field
  std::vector<double> mean(k, 0.0);
  for (std::size_t d = 0; d < 3; ++d) {
    std::mt19937 rng(100 + static_cast<unsigned>(d));
    std::normal_distribution<double> g;
    Eigen::VectorXd delta(static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < k; ++j) delta(static_cast<Eigen::Index>(j)) = 1e-8 * g(rng);
    const Eigen::MatrixXd a = design_rows(lp.basis, low, lp.orbit, d * day, day);
    const Eigen::VectorXd dl = a * delta;
    for (std::size_t i = 0; i < day; ++i) obs.l_m_s2[d * day + i] += dl(static_cast<Eigen::Index>(i));
    for (std::size_t j = 0; j < k; ++j) {
      truth[d].push_back(static_low[j] + delta(static_cast<Eigen::Index>(j)));
      mean[j] += truth[d][j] / 3.0;
    }
  }
  Recovery r = recover(world, grid, with_fields, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(r.ok()) << r.problem;
  ASSERT_EQ(r.arc_fields.size(), 3 * k);
  ASSERT_EQ(r.x.size(), static_cast<std::size_t>(lp.params.size()));
  double worst_arc = 0;
  for (std::size_t d = 0; d < 3; ++d) {
    const std::vector<double> got(r.arc_fields.begin() + static_cast<std::ptrdiff_t>(d * k),
                                  r.arc_fields.begin() + static_cast<std::ptrdiff_t>((d + 1) * k));
    worst_arc = std::max(worst_arc, worst_relative(got, Eigen::Map<const Eigen::VectorXd>(truth[d].data(), static_cast<Eigen::Index>(k))));
  }
  std::vector<double> expected = lp.params.values(lp.reference);
  std::copy(mean.begin(), mean.end(), expected.begin());
  const double worst = worst_relative(r.x, Eigen::Map<const Eigen::VectorXd>(expected.data(), static_cast<Eigen::Index>(expected.size())));
  EXPECT_LT(worst_arc, 1e-8) << "an arc's field against its day's truth";
  EXPECT_LT(worst, 1e-8) << "the solution (degrees 2..4: the days' mean) against the truth";
  ASSERT_EQ(r.formal.size(), r.x.size());
  for (std::size_t j = 0; j < k; ++j) EXPECT_GT(r.formal[j], 0.0);

  // The file holds every arc's field under its declared name and units, the days' mean in /solution.
  std::string dir = world.broadcast(test::temp_dir("gfr_arc_fields").string(), 0);
  const auto path = std::filesystem::path(dir) / ("gfr_" + std::to_string(world.size()) + ".h5");
  write_gfr_file(path, io::make_provenance("gfr", "test: 1\n"), world, with_fields, lp.params, lp.reference,
                 one_pair_record(lp.orbit, obs), r, std::chrono::steady_clock::now());
  world.barrier();
  {
    namespace G = layout::gfr;
    io::Reader in(path);
    for (const layout::Dataset* d : {&G::arc_field_x, &G::arc_field_formal_x, &G::arc_field_start_t_tt_s}) {
      ASSERT_TRUE(in.has(layout::path(*d))) << d->path;
      EXPECT_EQ(in.read(layout::path(*d)).units, d->units) << d->path;
    }
    const io::Dataset x = in.read(layout::path(G::arc_field_x));
    EXPECT_EQ(x.dims, (std::vector<hsize_t>{3, k}));
    EXPECT_EQ(x.values, r.arc_fields);
    EXPECT_EQ(in.read_strings(layout::path(G::arc_field_names)).front(), "C_2_0");
    EXPECT_EQ(in.read(layout::path(G::arc_field_start_t_tt_s)).values, (std::vector<double>{0.0, 86400.0, 172800.0}));
    EXPECT_EQ(in.attribute_number(G::arc_field_degree.object, G::arc_field_degree.name), 4.0);
  }

  Recovery aliased = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(aliased.ok()) << aliased.problem;
  double miss = 0, change = 0;
  for (std::size_t j = 0; j < k; ++j) {
    miss = std::max(miss, std::abs(aliased.x[j] - mean[j]));
    for (std::size_t d = 0; d < 3; ++d) change = std::max(change, std::abs(truth[d][j] - mean[j]));
  }
  EXPECT_GT(miss, 0.01 * change) << "without per-arc fields the changes should alias into the low degrees";
  if (world.rank() == 0)
    std::printf("per-arc fields d/o 4 on d/o 12, 3 days, %d ranks: worst arc field %.2e, solution %.2e; without them the "
                "low degrees miss the mean by %.2e (changes up to %.2e)\n",
                world.size(), worst_arc, worst, miss, change);
}

// Guards: a singular normal matrix is a returned status naming the minor and parameter. An
// equatorial orbit with the line of sight in the equator sees no C_nm/S_nm with n - m odd
// (their value, radial and east derivatives vanish at the equator, the north one is
// orthogonal to e), so the column of C_2_1 (parameter 2) is zero.
TEST(ClosedLoop, SingularNormalsAreAStatus) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(4, 0.1);
  for (auto* v : {&lp.orbit.r_a_itrf_m, &lp.orbit.r_b_itrf_m})
    for (auto& r : *v) r = Eigen::Vector3d(r.x(), std::hypot(r.y(), r.z()) * (r.y() < 0 ? -1 : 1), 0.0);
  lp.basis = fixture::ReferenceBasis(fixture::gm, fixture::radius, 4).basis();  // exact zeros at the equator
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, FunctionalModel::gradient_only, world);
  Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.failing_minor, 2);
  EXPECT_NE(r.problem.find("C_2_1"), std::string::npos) << r.problem;
}

// Guards: the cost model's counts are the assembly's own, on this run's grid (1x1, 1x2, 2x2):
// this rank's share of N and w in bytes (the layout's storage), its upper-triangle entries
// counted independently from the layout's global indices (pairs i <= j; over all ranks
// n (n + 1) / 2), and the design values it received from the other ranks (RowShare's count:
// the model's E (P-1)/P rows of u columns, which a ragged batch's share misses by less than a
// row, so within u per batch; over all ranks of a 1xP grid, where u is the same, exactly).
TEST(CostModel, CountsAreTheAssemblysOwn) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(6, 0.3);
  std::vector<double> l(lp.orbit.size(), 1.0);
  auto arcs = arc_starts(lp.orbit.size(), 1728);
  AssemblyResult as = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, ArcWeighting(PredictionErrorFilter(), -1), 3, 100);
  const cost::Problem problem{2, 6, static_cast<double>(lp.orbit.size()), world.size(), 3, 100, 0};
  const std::vector<cost::Cost> ranks = cost::predict_ranks(problem, cost::Machine{});
  ASSERT_EQ(ranks.size(), static_cast<std::size_t>(world.size()));
  const cost::Cost& mine = ranks[static_cast<std::size_t>(world.rank())];
  EXPECT_EQ(mine.nprow, grid.nprow());
  EXPECT_EQ(mine.normals_bytes, 8.0 * static_cast<double>(as.normals.n.local().size() + as.normals.w.local().size()));
  const auto rows = as.normals.n.layout().global_rows(), cols = as.normals.n.layout().global_cols();
  double entries = 0;
  for (int i : rows)
    for (int j : cols) entries += i <= j;
  EXPECT_EQ(mine.update_flops, 2.0 * entries * static_cast<double>(lp.orbit.size()));
  const double n = lp.params.size();
  EXPECT_EQ(world.sum(entries), n * (n + 1) / 2);
  double batches = 0;
  for (std::size_t a = 0; a < arcs.size(); ++a)
    batches += std::ceil(static_cast<double>((a + 1 < arcs.size() ? arcs[a + 1] : lp.orbit.size()) - arcs[a]) / 100.0);
  EXPECT_LE(std::abs(mine.received_values - as.timing.received_values), mine.needed_columns * batches);
  if (grid.nprow() == 1) {
    EXPECT_NEAR(world.sum(mine.received_values), world.sum(as.timing.received_values), 1e-9 * mine.received_values);
  }
  if (world.size() > 1) {
    EXPECT_GT(as.timing.received_values, 0.0);
  }
}

// Guards: rows shared (the default: the ranks of the node split every batch and exchange
// columns) and rows computed by every rank alone (as on nodes of one rank each) give the same
// normal equations to round-off, with a filter (each share takes up the arc with recomputed
// history rows) and the arc polynomial; alone, nothing is received.
TEST(ClosedLoop, SharedRowsEqualRowsComputedAlone) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(6, 0.3);
  auto f = order5_filter();
  ASSERT_TRUE(f);
  std::vector<double> l(lp.orbit.size());
  for (std::size_t i = 0; i < l.size(); ++i) l[i] = std::cos(0.013 * static_cast<double>(i));
  auto arcs = arc_starts(lp.orbit.size(), 1728);
  ArcWeighting weighting(*f, 1);
  AssemblyResult shared = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, weighting, 3, 97);
  const parallel::Comm alone = world.split(world.rank(), 0);
  AssemblyResult own = assemble(world, grid, lp.basis, lp.params, lp.orbit, l, arcs, weighting, 3, 97, &alone);
  EXPECT_EQ(own.timing.received_values, 0.0);
  const Eigen::MatrixXd a = shared.normals.n.gather(world), b = own.normals.n.gather(world);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-13 * a.cwiseAbs().maxCoeff());
  const Eigen::MatrixXd wa = shared.normals.w.gather(world), wb = own.normals.w.gather(world);
  EXPECT_LT((wa - wb).cwiseAbs().maxCoeff(), 1e-13 * wa.cwiseAbs().maxCoeff());
  EXPECT_NEAR(shared.normals.lpl, own.normals.lpl, 1e-13 * own.normals.lpl);
}

// Guards: the output layout of the issue, written collectively to one parallel HDF5 file:
// /solution/C and /S as [n][m], degree RMS indexed by degree, sigma0 per iteration, the
// parameter order, and N (upper triangle, assembled block by block from every rank's slabs)
// equal to the serial A^T A.
TEST(ClosedLoop, WritesTheDocumentedLayout) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(8, 1.0);
  lp.settings.write_normals = true;
  lp.settings.block_size = 7;
  lp.settings.arc_polynomial_degree = -1;  // N = A^T A exactly (no arc parameters eliminated)
  Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, {}, lp.settings.model, world);
  Recovery r = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  ASSERT_TRUE(r.ok()) << r.problem;
  std::string dir = world.broadcast(test::temp_dir("gfr_out").string(), 0);
  auto path = std::filesystem::path(dir) / ("gfr_" + std::to_string(world.size()) + ".h5");
  write_gfr_file(path, io::make_provenance("gfr", "test: 1\n"), world, lp.settings, lp.params, lp.reference,
                 one_pair_record(lp.orbit, obs), r, std::chrono::steady_clock::now());
  world.barrier();
  io::Reader in(path);
  namespace G = layout::gfr;
  auto read = [&in](const layout::Dataset& d) { return in.read(layout::path(d)); };
  auto c = read(G::solution_C);
  ASSERT_EQ(c.dims, (std::vector<hsize_t>{9, 9}));
  EXPECT_NEAR(c.values[2 * 9 + 0], lp.reference.c[tri(2, 0)], 1e-9 * 4.84e-4);
  EXPECT_EQ(c.values[0], 0.0);  // degree 0 not estimated
  EXPECT_EQ(read(G::geoid_height_m).values.size(), 9u);
  EXPECT_EQ(read(G::formal_geoid_height_m).units, "m");
  EXPECT_EQ(read(G::sigma0).values.size(), 1u);
  auto dx = read(G::refinement_dx);
  ASSERT_EQ(dx.dims, (std::vector<hsize_t>{1, 2}));  // one iteration, at most two refinement steps (default)
  const auto& taken = r.iterations[0].refinement_dx;
  ASSERT_FALSE(taken.empty());
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(dx.values[k], k < taken.size() ? taken[k] : 0.0) << "step " << k;
  EXPECT_EQ(in.read_strings(layout::path(G::parameter_names))[1], "C_2_1");
  EXPECT_EQ(in.attribute(G::functional_model.object, G::functional_model.name), "with_centrifugal");
  // One time axis, one name: the observations' epochs are the orbit's, under the orbit's name.
  EXPECT_EQ(layout::path(G::t_tt_s), layout::path(layout::orbit::t_tt_s));
  EXPECT_EQ(read(G::t_tt_s).values, lp.orbit.t_tt_s);
  // Every declared dataset the recovery writes in this configuration, with the declared units.
  for (const layout::Dataset* d : layout::kind("gfr").datasets) {
    if (d == &G::monthly_signal_geoid_height_m || d == &G::target_asd || d == &G::arc_parameters || d == &G::background_m_s2) continue;  // optional
    if (std::string_view(d->path).starts_with("/pairs/")) continue;  // several pairs only (cmd_gfr_test.sh)
    if (std::string_view(d->path).starts_with("/arc_fields/")) continue;  // per-arc fields only (ArcFieldsFollow... writes them)
    ASSERT_TRUE(in.has(layout::path(*d))) << d->path;
    if (d != &G::parameter_names && d != &G::parameter_degree && d != &G::parameter_order && d != &G::parameter_is_sine) {
      EXPECT_EQ(read(*d).units, d->units) << d->path;
    }
  }
  EXPECT_EQ(in.attribute_number("/", layout::version_attribute), layout::version);
  auto nfile = read(G::normals_N);
  Eigen::MatrixXd a = design_rows(lp.basis, lp.params, lp.orbit, 0, lp.orbit.size());
  Eigen::MatrixXd nref = a.transpose() * a;
  int np = lp.params.size();
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < np; ++j) {
      double v = nfile.values[static_cast<std::size_t>(i * np + j)];
      if (i <= j) EXPECT_NEAR(v, nref(i, j), 1e-10 * nref.cwiseAbs().maxCoeff()) << i << "," << j;
      else EXPECT_EQ(v, 0.0);
    }
}

// Guards the recovery over two pairs (issue 21's double pair: a polar pair with white noise of
// 1e-9 m/s^2 and one at 70 deg, node 0.5 rad, with 2e-9; 2 days at 5 s each, d/o 12, welch with
// 2 iterations): (1) the second pair's weight is its variance component, (1e-9/2e-9)^2 = 0.25
// to 5 %; (2) the pair's formal errors lie below each single pair's at every degree; (3) its
// true errors agree with its formal ones over 6 noise realisations, pooled over all
// coefficients (1,000 values: 2 % scatter) to 10 %.
TEST(ClosedLoop, DoublePairBeatsEachPairAndItsFormalErrorsHold) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  const int degree = 12;
  Settings s = Settings::read(config::Node::from_string("max_degree: 12\niterations: 2\nblock_size: 32\nbatch_size: 1000\nfilter_order: 20\n", "test.yaml"));
  const Coefficients reference = fixture::synthetic_field(degree);
  const Parameters params(2, degree);
  const GradientBasis basis = gravity_basis(fixture::gm, fixture::radius, degree);
  const PairOrbit polar = fixture::kepler_pair(2.0, 5.0), inclined = fixture::kepler_pair(2.0, 5.0, 70.0, 0.5);
  auto noisy = [&](const PairOrbit& o, double sigma, int seed) {
    std::vector<double> z = GaussianStream({static_cast<std::uint64_t>(seed), "double-pair", "test", std::to_string(sigma), ""}).samples(0, static_cast<long>(o.size()));
    for (double& v : z) v *= sigma;
    return synthesise(basis, params, reference, o, z, s.model, world);
  };
  auto true_errors = [&](const Recovery& r) {
    std::vector<double> ref = params.values(reference), d(ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) d[i] = r.x[i] - ref[i];
    return d;
  };
  const Observations obs_p = noisy(polar, 1e-9, 1), obs_i = noisy(inclined, 2e-9, 1);
  const Recovery one_p = recover(world, grid, s, basis, params, polar, obs_p), one_i = recover(world, grid, s, basis, params, inclined, obs_i);
  const PairData both[] = {{&polar, &obs_p, {}}, {&inclined, &obs_i, {}}};
  const Recovery two = recover(world, grid, s, basis, params, both);
  ASSERT_TRUE(one_p.ok() && one_i.ok() && two.ok()) << two.problem;
  ASSERT_EQ(two.pairs.size(), 2u);
  EXPECT_NEAR(two.pairs[1].weight.back(), 0.25, 0.25 * 0.05);
  const auto fp = degree_rms_geoid_m(params, one_p.formal, 1.0), fi = degree_rms_geoid_m(params, one_i.formal, 1.0),
             f2 = degree_rms_geoid_m(params, two.formal, 1.0);
  for (int n = 2; n <= degree; ++n) {
    EXPECT_LT(f2[n], fp[n]) << "degree " << n;
    EXPECT_LT(f2[n], fi[n]) << "degree " << n;
  }
  double se = 0, sf = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    const Observations op = noisy(polar, 1e-9, seed), oi = noisy(inclined, 2e-9, seed);
    const PairData pair[] = {{&polar, &op, {}}, {&inclined, &oi, {}}};
    const Recovery r = recover(world, grid, s, basis, params, pair);
    ASSERT_TRUE(r.ok()) << r.problem;
    const std::vector<double> d = true_errors(r);
    for (std::size_t i = 0; i < d.size(); ++i) se += d[i] * d[i], sf += r.formal[i] * r.formal[i];
  }
  const double ratio = std::sqrt(se / sf);
  EXPECT_NEAR(ratio, 1.0, 0.1);
  if (world.rank() == 0)
    std::printf("double pair: weight %.4f, formal at degree 2/12: %.3e/%.3e (polar %.3e/%.3e, inclined %.3e/%.3e), true/formal %.3f\n",
                two.pairs[1].weight.back(), f2[2], f2[12], fp[2], fp[12], fi[2], fi[12], ratio);
}

// Guards the accumulation against an analytic case: the same pair given twice doubles N and w
// exactly, so the solution is the single pair's to round-off (1e-12 relative), both pairs keep
// weight 1 in every iteration (equal sigma0), and the formal errors are the single pair's
// divided by sqrt(2), times the ratio of the two sigma0 (whose redundancies differ by the
// unknowns counted once), to 1e-12.
TEST(ClosedLoop, SamePairTwiceHalvesTheVariance) {
  auto world = parallel::Comm::world();
  auto grid = parallel::BlacsGrid::squarest(world);
  Loop lp = make_loop(10, 1.0);
  lp.settings.iterations = 2;
  std::vector<double> noise = GaussianStream({5, "same-pair", "test", "lri", ""}).samples(0, static_cast<long>(lp.orbit.size()));
  for (double& v : noise) v *= 1e-9;
  const Observations obs = synthesise(lp.basis, lp.params, lp.reference, lp.orbit, noise, lp.settings.model, world);
  const Recovery one = recover(world, grid, lp.settings, lp.basis, lp.params, lp.orbit, obs);
  const PairData twice[] = {{&lp.orbit, &obs, {}}, {&lp.orbit, &obs, {}}};
  const Recovery two = recover(world, grid, lp.settings, lp.basis, lp.params, twice);
  ASSERT_TRUE(one.ok() && two.ok()) << two.problem;
  for (double w : two.pairs[1].weight) EXPECT_EQ(w, 1.0);
  const double ratio = two.iterations.back().sigma0_m_s2 / one.iterations.back().sigma0_m_s2 / std::sqrt(2.0);
  for (std::size_t i = 0; i < one.x.size(); ++i) {
    EXPECT_NEAR(two.x[i], one.x[i], 1e-12 * std::abs(one.x[i])) << i;
    EXPECT_NEAR(two.formal[i], one.formal[i] * ratio, 1e-12 * one.formal[i]) << i;
  }
}
