// Distributed normal equations of the recovery, N = A^T P A and w = A^T P l, accumulated
// block-cyclically over all ranks of one BLACS grid.
//
// Observations are processed arc by arc (arcs are independent: the decorrelation restarts at
// each arc) in batches of `batch_size` epochs. For each batch every rank computes the design
// matrix rows of its share of the epochs (1/P of them for P ranks on its node), whitens them
// along time with the arc's prediction-error filter (P = L^-T L^-1), and receives from the
// node's other ranks the columns its blocks of N need (parallel::RowShare); it adds
// A_w^T A_w to its upper-triangle blocks with DGEMM/DSYRK (parallel::add_gram) and A_w^T l_w
// to its part of w.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gfr/observations.hpp"
#include "gfr/noise_model.hpp"
#include "gfr/stochastic.hpp"
#include "parallel/block_cyclic.hpp"

namespace graceloop::gfr {

struct NormalEquations {
  parallel::BlockCyclicMatrix<parallel::Structure::symmetric_upper> n;  ///< A^T P A [(m/s^2)^-2 units of P]
  parallel::BlockCyclicMatrix<parallel::Structure::general> w;          ///< A^T P l, n x 1
  double lpl = 0;           ///< l^T P l
  long observations = 0;    ///< s, the number of observations
};

/// Wall-clock split of one assembly on this rank [s].
struct AssemblyTiming {
  double setup_s = 0;    ///< allocating (first touch of) this rank's share of N and w, and the row exchange's set-up
  double design_s = 0;   ///< design matrix rows (Legendre recursions)
  double exchange_s = 0; ///< receiving the other ranks' shares of the rows (parallel::RowShare)
  double whiten_s = 0;   ///< decorrelation along time
  double update_s = 0;   ///< DSYRK/DGEMM updates of N and w
  double total_s = 0;
  double received_values = 0;  ///< design-row values received from other ranks [1] (x 8 B: bytes moved)
};

struct AssemblyResult {
  NormalEquations normals;
  AssemblyTiming timing;
  std::string problem;  ///< empty, or why an arc's own parameters could not be eliminated (normals then incomplete)
  bool ok() const { return problem.empty(); }
};

/// First epoch index of each arc of `arc_epochs` epochs; a remainder shorter than half an arc
/// joins the last full arc (so a span sampled at both ends keeps whole arcs).
std::vector<std::size_t> arc_starts(std::size_t epochs, std::size_t arc_epochs);

/// Assembles N and w for observations l (one per orbit epoch) with the weighting's filter
/// (identity: P = I) and its per-arc polynomial eliminated at the end of each arc:
/// with C = [A l]_w^T B_w and D = B_w^T B_w = L L^T accumulated over the arc's batches,
/// G = L^-1 C^T, N -= G_A^T G_A, w -= G_A^T g_l, l^T P l -= g_l^T g_l (the Schur complement).
/// Collective over comm, which the grid spans. The rows are shared among the ranks of one node
/// (`Comm::split_shared`): each node computes every row once and nothing crosses the network;
/// `row_ranks` replaces that group (the tests: each rank alone computes every row).
AssemblyResult assemble(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const GradientBasis& basis, const Parameters& params,
                        const PairOrbit& orbit, std::span<const double> l, const std::vector<std::size_t>& arcs,
                        const ArcWeighting& weighting, int block_size, int batch_size,
                        const parallel::Comm* row_ranks = nullptr);

}  // namespace graceloop::gfr
