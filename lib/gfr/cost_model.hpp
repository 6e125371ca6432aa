// The recovery's cost model: what one assembly of the normal equations and one Cholesky
// factorisation cost on the busiest rank, as functions of the degree, the epochs and the
// ranks. The counts (flops, values received, bytes of memory) follow the algorithm exactly:
// the block-cyclic ownership of N's upper triangle (normals.hpp, parallel::add_gram), the
// row shares and needed columns of parallel::RowShare, the buffers of the assembly. Seconds
// come from a machine's rates (measured by tests/gfr/bench_gfr, docs/performance.md
// "Performance model", with the formulas).
#pragma once

#include <string>
#include <vector>

namespace graceloop::gfr::cost {

/// A machine's rates per rank; defaults: the 2-vCPU AMD EPYC (AVX-512) reference machine of
/// docs/performance.md, OpenBLAS's SkylakeX kernels.
struct Machine {
  double update_flop_s = 90e9;             ///< DSYRK, n ~ 10^4, k = 1,024 [flop/s]
  double grid_update_efficiency = 0.96;    ///< add_gram's panels on grids other than 1x1, of the DSYRK rate [1]
  double design_s_per_coefficient = 3.6e-9;///< one design row per basis coefficient (L+1)^2 [s]
  double receive_bytes_s = 3.2e9;          ///< what one rank receives from others per second [B/s]
  double first_touch_bytes_s = 0.78e9;     ///< allocating and zeroing new memory (N) [B/s]
  double factor_flop_s = 57e9;             ///< PDPOTRF [flop/s]
  double whiten_flop_s = 12e9;             ///< the whitening (band products, 2 x order flops per value, memory-bound) [flop/s]
  double process_bytes = 120e6;            ///< a rank's memory besides the recovery's arrays (program, MPI, BLAS) [B]
  int cores = 0;                           ///< cores the ranks share on one node (0: a core per rank) [1]
  int ranks_per_node = 0;                  ///< ranks on one node, which share the design rows (0: all on one) [1]
};

/// One assembly's size.
struct Problem {
  int min_degree = 2, max_degree = 90;
  double epochs = 518400;  ///< observations [1]
  int ranks = 1;
  int block = 128, batch = 1024;
  int filter_order = 0;    ///< the whitening filter's order (0: P = I, no whitening) [1]
};

/// The busiest rank's share. Counts are exact for the algorithm; seconds from Machine.
struct Cost {
  double unknowns = 0;
  int nprow = 1, npcol = 1;
  double update_flops = 0;     ///< its upper-triangle blocks of N: epochs x 2 x entries [flop]
  double design_epochs = 0;    ///< epochs whose design rows it computes [1]
  double needed_columns = 0;   ///< columns of [A l] its blocks need (RowShare) [1]
  double received_values = 0;  ///< design values received from the other ranks [1] (x 8 B)
  double whiten_flops = 0;     ///< 2 x order per value whitened [flop]
  double factor_flops = 0;     ///< n^3 / 3 / ranks [flop]
  double normals_bytes = 0;    ///< its share of N and w [B]
  double batch_bytes = 0;      ///< the assembly's row buffers [B]
  double series_bytes = 0;     ///< orbit, observations, residuals, weights: 40 values per epoch [B]
  double process_bytes = 0;    ///< Machine::process_bytes [B]
  double setup_s = 0, design_s = 0, exchange_s = 0, whiten_s = 0, update_s = 0, factor_s = 0;  ///< [s]
  double assembly_s() const { return setup_s + design_s + exchange_s + whiten_s + update_s; }
  double memory_bytes() const { return normals_bytes + batch_bytes + series_bytes + process_bytes; }
};

/// Every rank's cost, in BLACS row-major order (rank = myrow x npcol + mycol).
std::vector<Cost> predict_ranks(const Problem& problem, const Machine& machine);

/// The busiest rank's (the longest assembly).
Cost predict(const Problem& problem, const Machine& machine);

/// The formulas of predict() in words, for `graceloop perf-model` and the docs.
std::string formulas();

}  // namespace graceloop::gfr::cost
