// Benchmark of the recovery's heavy parts (not a test; CTest label `bench`):
//   bench_gfr [--degree 90] [--days 1] [--block 128] [--batch 1024] [--filter-order 0] [--no-solve]
//             [--write-orbit orbit.h5 --write-noise noise.h5 --sigma 1e-9]
//             [--panels]
// Prints the DSYRK rate of this machine (n = unknowns, k = batch, measured in the same run on
// every rank at once), the N assembly time and GFLOP/s for the given span (identity
// filter, or one of --filter-order), its split, the cost model's prediction of it, the whitening cost with a filter of order 100, PDPOTRF time and memory
// per rank. With --write-orbit it only writes the test pair orbit (and white noise) for the
// `graceloop gfr` command.
#include <sys/resource.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "closed_loop.hpp"
#include "gfr/cost_model.hpp"
#include "gfr/recovery.hpp"
#include "parallel/gram.hpp"
#include "parallel/scalapack.hpp"

using namespace graceloop;
using namespace graceloop::gfr;

extern "C" void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
                       const double* a, const int* lda, const double* beta, double* c, const int* ldc);

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
/// CPU time of the calling thread [s] (BLAS runs in it with OPENBLAS_NUM_THREADS=1): rates
/// by CPU time are less disturbed by other jobs on a shared machine than wall-clock rates.
double cpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}
}  // namespace

int main(int argc, char** argv) {
  parallel::Environment env(argc, argv);
  auto world = parallel::Comm::world();
  int degree = 90, block = 128, batch = 1024, order = 0;
  double days = 1, sigma = 1e-9;
  bool solve = true, panels = false;
  std::string orbit_out, noise_out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&] { return std::string(argv[++i]); };
    if (a == "--degree") degree = std::stoi(next());
    else if (a == "--days") days = std::stod(next());
    else if (a == "--block") block = std::stoi(next());
    else if (a == "--batch") batch = std::stoi(next());
    else if (a == "--sigma") sigma = std::stod(next());
    else if (a == "--no-solve") solve = false;
    else if (a == "--filter-order") order = std::stoi(next());
    else if (a == "--panels") panels = true;
    else if (a == "--write-orbit") orbit_out = next();
    else if (a == "--write-noise") noise_out = next();
  }
  PairOrbit orbit = fixture::kepler_pair(days, 5.0);
  if (!orbit_out.empty()) {
    if (world.rank() == 0) {
      write_pair_orbit(orbit_out, orbit);
      if (!noise_out.empty()) {
        NoiseSeries n;
        n.t_tt_s = orbit.t_tt_s;
        std::mt19937 rng(1);
        std::normal_distribution<double> g(0.0, sigma);
        for (std::size_t i = 0; i < orbit.size(); ++i) n.lri_m_s2.push_back(g(rng));
        write_noise(noise_out, n);
      }
      std::printf("wrote %s (%zu epochs)\n", orbit_out.c_str(), orbit.size());
    }
    return 0;
  }
  Parameters params(2, degree);
  const int np = params.size();
  auto grid = parallel::BlacsGrid::squarest(world);
  // DSYRK reference rate, all ranks at once (as in the assembly); measured again after the
  // assembly, and the fraction taken against the mean (the machine is shared).
  auto dsyrk_rate = [&](const char* when) {
    std::vector<double> a(static_cast<std::size_t>(batch) * static_cast<std::size_t>(np)), c(static_cast<std::size_t>(np) * static_cast<std::size_t>(np), 0.0);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::sin(static_cast<double>(i));
    const double one = 1.0;
    dsyrk_("U", "T", &np, &batch, &one, a.data(), &batch, &one, c.data(), &np);  // warm-up
    world.barrier();
    double t0 = now(), c0 = cpu();
    const int reps = 2;
    for (int r = 0; r < reps; ++r) dsyrk_("U", "T", &np, &batch, &one, a.data(), &batch, &one, c.data(), &np);
    double t = now() - t0, tc = cpu() - c0;
    double rate = parallel::gram_flops(np, static_cast<double>(batch) * reps) / t * 1e-9;
    double worst = -world.max(-rate);
    double cpu_rate = -world.max(-parallel::gram_flops(np, static_cast<double>(batch) * reps) / tc * 1e-9);
    if (world.rank() == 0)
      std::printf("DSYRK n=%d k=%d (%s): %.2f GFLOP/s per rank (slowest of %d ranks running at once), by CPU time %.2f\n",
                  np, batch, when, worst, world.size(), cpu_rate);
    return std::pair{worst, cpu_rate};
  };
  const auto dsyrk_before = dsyrk_rate("before");
  // The update alone on this grid, the same batch repeated: add_gram with column panels of
  // nb (one DGEMM per block, the old scheme) and wider, against the DSYRK rate above.
  if (panels) {
    std::vector<double> a(static_cast<std::size_t>(batch) * static_cast<std::size_t>(np));
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::sin(static_cast<double>(i));
    parallel::BlockCyclicMatrix<parallel::Structure::symmetric_upper> nm(grid, np, np, block);
    const auto rows = nm.layout().global_rows(), cols = nm.layout().global_cols();
    std::vector<double> ar, ac;
    for (int c : rows) ar.insert(ar.end(), a.begin() + static_cast<long>(c) * batch, a.begin() + static_cast<long>(c + 1) * batch);
    for (int c : cols) ac.insert(ac.end(), a.begin() + static_cast<long>(c) * batch, a.begin() + static_cast<long>(c + 1) * batch);
    parallel::add_gram(nm, ar.data(), ac.data(), batch);  // first touch
    for (int panel : {block, 512, 1024, 2048}) {
      world.barrier();
      double t0 = now();
      for (int r = 0; r < 2; ++r) parallel::add_gram(nm, ar.data(), ac.data(), batch, panel);
      world.barrier();
      double t = now() - t0;
      if (world.rank() == 0)
        std::printf("update only, panel %d columns: %.2f GFLOP/s per rank\n", panel,
                    parallel::gram_flops(np, 2.0 * batch) / t * 1e-9 / world.size());
    }
  }
  Coefficients ref = fixture::synthetic_field(degree);
  GradientBasis basis = gravity_basis(fixture::gm, fixture::radius, degree);
  Observations obs = synthesise(basis, params, ref, orbit, {}, FunctionalModel::with_centrifugal, world);
  auto arcs = arc_starts(orbit.size(), 17280);
  // The basis kernel alone (gravity::BasisGradient::projected), and the design rows.
  {
    std::vector<double> dc(tri(degree + 1, 0)), ds(dc.size());
    Eigen::Vector3d e(0.6, 0.0, 0.8);
    basis.projected(orbit.r_a_itrf_m[0], e, dc, ds);
    double t0 = now();
    for (int i = 0; i < 200; ++i) basis.projected(orbit.r_a_itrf_m[static_cast<std::size_t>(i)], e, dc, ds);
    if (world.rank() == 0) std::printf("gravity::BasisGradient::projected d/o %d: %.1f us per call\n", degree, (now() - t0) / 200 * 1e6);
  }
  {
    DesignRows rows(basis, params, orbit);
    rows.compute(0, static_cast<std::size_t>(batch));  // first touch of the buffer
    double t0 = now();
    for (int b = 1; b <= 4; ++b) rows.compute(static_cast<std::size_t>(b * batch), static_cast<std::size_t>(batch));
    double t = (now() - t0) / 4;
    if (world.rank() == 0)
      std::printf("design rows: %.1f us per observation (%d x %d batch, buffer reused), %.2f s per day\n", t / batch * 1e6,
                  batch, np, t / batch * 17280);
  }
  PredictionErrorFilter identity;
  // --filter-order p: the assembly whitens with a filter of order p (an exponential
  // autocovariance), as the iterations after the first do.
  std::optional<PredictionErrorFilter> assembly_filter;
  if (order > 0) {
    std::vector<double> r(static_cast<std::size_t>(order) + 1);
    for (int i = 0; i <= order; ++i) r[static_cast<std::size_t>(i)] = std::exp(-0.05 * i);
    assembly_filter = PredictionErrorFilter::from_autocovariance(r, order);
  }
  world.barrier();
  double t0 = now(), c_as = cpu();
  AssemblyResult as = assemble(world, grid, basis, params, orbit, obs.l_m_s2, arcs,
                               ArcWeighting(assembly_filter ? *assembly_filter : identity, -1), block, batch);
  c_as = world.max(cpu() - c_as);
  world.barrier();
  double t_as = now() - t0;
  double flops = parallel::gram_flops(np, static_cast<double>(orbit.size()));
  if (world.rank() == 0) {
    std::printf("assembly: %d unknowns, %zu observations, block %d, batch %d, %d ranks (%dx%d grid)\n", np, orbit.size(),
                block, batch, world.size(), grid.nprow(), grid.npcol());
    std::printf("assembly: %.2f s wall, %.2f GFLOP/s job, %.2f GFLOP/s per rank; rank 0 split set-up %.2f s, design %.2f s, "
                "exchange %.2f s (%.0f MB received), whitening %.2f s, update %.2f s\n",
                t_as, flops / t_as * 1e-9, flops / t_as * 1e-9 / world.size(), as.timing.setup_s, as.timing.design_s,
                as.timing.exchange_s, as.timing.received_values * 8e-6, as.timing.whiten_s, as.timing.update_s);
    std::printf("assembly: month (30 days, 518,400 observations) by linear extrapolation of all but the set-up: %.0f s\n",
                as.timing.setup_s + (t_as - as.timing.setup_s) * 30.0 / days);
  }
  // Whitening with a filter of order 100 on one batch of the full width (design + l).
  {
    std::vector<double> r(101);
    for (int i = 0; i <= 100; ++i) r[static_cast<std::size_t>(i)] = std::exp(-0.05 * i);
    auto f = PredictionErrorFilter::from_autocovariance(r, 100);
    ArcWhitener w(*f, np + 1);
    Eigen::MatrixXd raw = Eigen::MatrixXd::Random(batch, np + 1);
    w.next(raw);
    double tw = now();
    w.next(raw);
    tw = now() - tw;
    if (world.rank() == 0)
      std::printf("whitening, order 100: %.3f s per batch of %d x %d -> %.1f s per day per rank\n", tw, batch, np + 1,
                  tw * 17280.0 / batch);
  }
  const double setup_max = world.max(as.timing.setup_s);
  double mem_n = static_cast<double>(as.normals.n.layout().lld()) * as.normals.n.layout().local_cols * 8 / 1048576.0;
  const double update_s = as.timing.update_s;
  if (solve) {
    world.barrier();
    // One day of d/o 90 is below the ground-track Nyquist limit (docs/gfr.md): N is made safely
    // positive definite for the timing by adding 1e-6 of its mean diagonal (same work for PDPOTRF).
    auto& l = as.normals.n.layout();
    auto diag = parallel::diagonal(as.normals.n, world);
    double mean = 0;
    for (double v : diag) mean += v / static_cast<double>(diag.size());
    for (int g = 0; g < np; ++g)
      if (l.owns_row(g) && l.owns_col(g)) as.normals.n.local()(l.local_row(g), l.local_col(g)) += 1e-6 * mean;
    world.barrier();
    double tc = now();
    auto chol = parallel::cholesky(std::move(as.normals.n));
    world.barrier();
    tc = now() - tc;
    if (world.rank() == 0)
      std::printf("PDPOTRF n=%d: %.2f s (%s, minor %d), %.2f GFLOP/s\n", np, tc, chol.ok() ? "ok" : "not PD",
                  chol.failing_minor, static_cast<double>(np) * np * np / 3.0 / tc * 1e-9);
    // One refinement step (gfr::recover, refinement_steps): the right-hand side A^T P (l - A x)
    // from the observations and one PDPOTRS with the factor, with P = I and with a filter of
    // order 100, against the assembly time above.
    if (chol.ok()) {
      DesignRows design(basis, params, orbit);
      std::vector<double> xv = params.values(ref);
      Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(xv.data(), np);
      std::vector<double> r(101);
      for (int i = 0; i <= 100; ++i) r[static_cast<std::size_t>(i)] = std::exp(-0.05 * i);
      auto f100 = PredictionErrorFilter::from_autocovariance(r, 100);
      for (const PredictionErrorFilter* f : {&identity, &*f100}) {
        world.barrier();
        double t1 = now();
        Eigen::VectorXd g = refinement_rhs(world, design, obs.l_m_s2, x0, arcs, ArcWeighting(*f, -1), batch);
        double t_rhs = now() - t1;
        auto dx = parallel::solve(*chol.factor, parallel::distribute(grid, g, block));
        world.barrier();
        double t_step = now() - t1;
        if (world.rank() == 0)
          std::printf("refinement step, filter order %d: %.2f s (right-hand side %.2f s, PDPOTRS %.2f s) = %.1f%% of the assembly\n",
                      f->order(), t_step, t_rhs, t_step - t_rhs, 100.0 * t_step / t_as);
      }
    }
  }
  double rss = world.max(peak_rss_mb());
  if (world.rank() == 0) std::printf("memory: local N %.0f MiB per rank, peak RSS %.0f MiB (largest rank)\n", mem_n, rss);
  const auto dsyrk_after = dsyrk_rate("after");
  const double dsyrk_mean = 0.5 * (dsyrk_before.first + dsyrk_after.first);
  const double dsyrk_cpu = 0.5 * (dsyrk_before.second + dsyrk_after.second);
  const double steady = t_as - setup_max;
  if (world.rank() == 0) {
    std::printf("assembly: %.1f%% of the mean DSYRK rate per rank (%.2f GFLOP/s); update alone %.2f GFLOP/s = %.1f%%\n",
                100.0 * flops / t_as * 1e-9 / world.size() / dsyrk_mean, dsyrk_mean,
                flops / world.size() / update_s * 1e-9,
                100.0 * flops / world.size() / update_s * 1e-9 / dsyrk_mean);
    // The set-up (first touch of N) is paid once per assembly: a month's assembly runs at the
    // steady-state rate to within set-up / (30 days of work).
    std::printf("assembly without the one-time set-up (%.2f s): %.2f s, %.1f%% of DSYRK\n", t_as - steady, steady,
                100.0 * flops / steady * 1e-9 / world.size() / dsyrk_mean);
    std::printf("assembly by CPU time: %.2f s (slowest rank), %.2f GFLOP/s per rank = %.1f%% of DSYRK by CPU time (%.2f)\n",
                c_as, flops / world.size() / c_as * 1e-9, 100.0 * flops / world.size() / c_as * 1e-9 / dsyrk_cpu, dsyrk_cpu);
    // The cost model (gfr/cost_model.hpp) with this run's DSYRK rate (measured with all ranks
    // running at once, so an oversubscribed run needs no core count) and the other rates at
    // their defaults, against what was measured.
    cost::Machine machine;
    machine.update_flop_s = dsyrk_mean * 1e9;
    machine.cores = 0;
    // The other rates are per core: ranks beyond the cores share them.
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    const double slow = std::max(1.0, world.size() / cores);
    machine.design_s_per_coefficient *= slow;
    machine.receive_bytes_s /= slow;
    machine.first_touch_bytes_s /= slow;
    const cost::Cost c = cost::predict({2, degree, static_cast<double>(orbit.size()), world.size(), block, batch, order}, machine);
    std::printf("model (DSYRK %.1f GFLOP/s): assembly %.2f s predicted, %.2f s measured (ratio %.3f); set-up %.2f, design %.2f, "
                "exchange %.2f, whitening %.2f, update %.2f s (busiest rank); received %.0f MB by the busiest rank\n",
                dsyrk_mean, c.assembly_s(), t_as, t_as / c.assembly_s(), c.setup_s, c.design_s, c.exchange_s, c.whiten_s, c.update_s,
                8e-6 * c.received_values);
  }

  return 0;
}
