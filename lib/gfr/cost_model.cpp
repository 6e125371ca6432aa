#include "gfr/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "gfr/parameters.hpp"
#include "parallel/blacs.hpp"

namespace graceloop::gfr::cost {

namespace {

/// N's blocks as the block-cyclic layout sees them: block sizes and which process row/column
/// owns each (block I: process row I mod nprow, process column I mod npcol).
struct Blocks {
  std::vector<double> size;  ///< b(I) [1]
  explicit Blocks(int n, int nb) {
    for (int i = 0; i < n; i += nb) size.push_back(std::min(nb, n - i));
  }
};

/// What process (r, c) owns and needs.
struct Share {
  double entries = 0;        ///< upper-triangle entries of its blocks (a diagonal block: b (b+1) / 2)
  double local_rows = 0, local_cols = 0, needed = 0;
  bool rows_prefix = true;   ///< its rows are the first of its needed columns (no column pick)
  bool same = true;          ///< its rows and columns coincide
  bool holds_w = false;      ///< in process column 0, which holds w (n x 1)
};

Share share_of(const Blocks& b, int nprow, int npcol, int r, int c) {
  Share s;
  const int nbk = static_cast<int>(b.size.size());
  double before = 0;  // rows owned in row blocks before J
  double overlap = 0;
  for (int j = 0; j < nbk; ++j) {
    const bool row = j % nprow == r, col = j % npcol == c;
    const double bj = b.size[static_cast<std::size_t>(j)];
    if (row) s.local_rows += bj;
    if (col) {
      s.local_cols += bj;
      s.entries += before * bj + (row ? bj * (bj + 1) / 2 : 0.0);
    }
    if (row && col) overlap += bj;
    if (row != col) s.same = false;
    if (row) before += bj;
  }
  s.holds_w = c == 0;
  s.needed = s.local_rows + s.local_cols - overlap + 1;  // + the observation column
  s.rows_prefix = s.local_rows == s.needed - 1 || nprow * npcol == 1;
  return s;
}

}  // namespace

std::vector<Cost> predict_ranks(const Problem& p, const Machine& m) {
  GRACELOOP_REQUIRE(p.ranks > 0 && p.batch > 0 && p.block > 0 && p.epochs > 0, "cost::predict: sizes must be positive");
  const int n = parameter_count(p.min_degree, p.max_degree);
  const Blocks blocks(n, p.block);
  const auto [nprow, npcol] = parallel::squarest_shape(p.ranks);
  const double ranks = p.ranks, coefficients = (p.max_degree + 1.0) * (p.max_degree + 1.0);
  const double slowdown = m.cores > 0 ? std::max(1.0, ranks / m.cores) : 1.0;
  // The rows are shared by the ranks of a node (normals.hpp): each node computes every row.
  const double per_node = m.ranks_per_node > 0 ? std::min<double>(m.ranks_per_node, ranks) : ranks;
  const double share_rows = std::ceil(p.batch / per_node), batches = std::ceil(p.epochs / p.batch);
  // Ranks that need every column receive unpacked chunks; the others make senders pack.
  std::vector<Share> shares;
  for (int r = 0; r < nprow; ++r)
    for (int c = 0; c < npcol; ++c) shares.push_back(share_of(blocks, nprow, npcol, r, c));
  double packed = 0;  // values a sender packs per batch for the receivers of a column subset
  for (const Share& s : shares)
    if (s.needed < n + 1) packed += share_rows * s.needed;  // (all ranks: an upper bound for a node's)
  std::vector<Cost> out;
  for (const Share& s : shares) {
    Cost c;
    c.unknowns = n;
    c.nprow = nprow;
    c.npcol = npcol;
    c.update_flops = p.epochs * 2.0 * s.entries;
    // With a filter and more than one rank per node, each share recomputes the `order` raw
    // rows before it, to whiten its own rows (normals.cpp).
    c.design_epochs = std::ceil(p.epochs / per_node) + (p.filter_order > 0 && per_node > 1 ? batches * p.filter_order : 0.0);
    c.needed_columns = s.needed;
    c.received_values = p.epochs * (per_node - 1) / per_node * s.needed;
    c.whiten_flops = p.filter_order > 0 ? 2.0 * p.filter_order * std::ceil(p.epochs / per_node) * (n + 1) : 0.0;
    c.factor_flops = static_cast<double>(n) * n * n / 3.0 / ranks;
    c.normals_bytes = 8.0 * s.local_rows * (s.local_cols + (s.holds_w ? 1 : 0));
    double values = share_rows * (n + 1)                                 // its own share of the rows
                    + (p.batch - share_rows) * s.needed * (per_node > 1) // the other ranks' chunks
                    + (per_node > 1 ? packed : 0.0)                      // packed sends
                    + (s.rows_prefix ? 0.0 : share_rows * s.local_rows)  // picked columns of its rows
                    + (s.same ? 0.0 : share_rows * s.local_cols)
                    + (p.filter_order > 0 ? (2.0 * share_rows + 3.0 * p.filter_order) * (n + 1) : 0.0)  // whitener, history rows
                    + static_cast<double>(p.batch) * (n + 1);            // the refinement's rows (kept by the pair)
    c.batch_bytes = 8.0 * values;
    c.series_bytes = 40.0 * 8.0 * p.epochs;
    c.process_bytes = m.process_bytes;
    const double efficiency = p.ranks > 1 ? m.grid_update_efficiency : 1.0;
    c.setup_s = c.normals_bytes / m.first_touch_bytes_s;
    c.design_s = c.design_epochs * coefficients * m.design_s_per_coefficient * slowdown;
    c.exchange_s = 8.0 * c.received_values / m.receive_bytes_s * slowdown;
    c.whiten_s = c.whiten_flops / m.whiten_flop_s * slowdown;
    c.update_s = c.update_flops / (m.update_flop_s * efficiency) * slowdown;
    c.factor_s = c.factor_flops / m.factor_flop_s * slowdown;
    out.push_back(c);
  }
  return out;
}

Cost predict(const Problem& p, const Machine& m) {
  const std::vector<Cost> all = predict_ranks(p, m);
  return *std::max_element(all.begin(), all.end(), [](const Cost& a, const Cost& b) { return a.assembly_s() < b.assembly_s(); });
}

std::string formulas() {
  return R"(n = (L+1)^2 - L_min^2 unknowns in blocks of nb; grid nprow x npcol, the most nearly square for P ranks;
E epochs, k = batch, s = ceil(k / p_node) rows per share; process (r, c) owns N's blocks (I, J) with I = r mod nprow,
J = c mod npcol, I <= J, and needs u = |its rows U its columns| + 1 columns of [A l]. For the busiest rank:
  update   = E * 2 * sum over its blocks of b_I b_J (diagonal: b (b + 1) / 2)   flop / (R_syrk * e_grid)
  (the rows are shared by the p_node ranks of a node; every node computes every row)
  design   = [ceil(E / p_node) + (p_node > 1 and order > 0) * ceil(E / k) * order] * (L+1)^2 * t_coef   s
  exchange = 8 E u (p_node - 1) / p_node                                      B / B_recv
  whiten   = 2 * order * ceil(E / p_node) * (n + 1)                             flop / R_band
  set-up   = 8 * local_rows * (local_cols + [c = 0])                            B / B_touch
  factor   = n^3 / 3 / P                                                        flop / R_potrf
  memory   = 8 [local_rows (local_cols + [c = 0]) + s (n+1) + (k - s) u + packed + picks + (2 s + 3 order) (n+1) + k (n+1)
              + 40 E] + process
with every rate divided by max(1, P / cores) when P ranks share fewer cores.)";
}

}  // namespace graceloop::gfr::cost
