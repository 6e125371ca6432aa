#include "gfr/normals.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "parallel/gram.hpp"
#include "parallel/row_share.hpp"

namespace graceloop::gfr {

namespace {


/// The share of the arc's own parameters (polynomial, per-arc field) in the normal equations,
/// accumulated batch by batch and eliminated at the arc's end.
class ArcElimination {
 public:
  ArcElimination(const ArcWeighting& weighting, Eigen::Index columns)
      : weighting_(weighting), whitener_(weighting.filter(), weighting.arc_parameters()),
        c_(Eigen::MatrixXd::Zero(columns, weighting.arc_parameters())),
        d_(Eigen::MatrixXd::Zero(weighting.arc_parameters(), weighting.arc_parameters())) {}

  /// Adds the batch [first, first + z.rows()) of the arc [lo, hi): z the whitened [A l] rows.
  void add(const Eigen::MatrixXd& z, std::size_t lo, std::size_t hi, std::size_t first, bool identity) {
    if (weighting_.arc_parameters() == 0) return;
    const Eigen::MatrixXd b = weighting_.arc_rows(lo, hi, first, static_cast<std::size_t>(z.rows()));
    const Eigen::MatrixXd& bw = identity ? b : whitener_.next(b);
    c_.noalias() += z.transpose() * bw;
    d_.noalias() += bw.transpose() * bw;
  }

  /// G = L^-1 C^T (arc_parameters() x columns), D = L L^T: N -= G_A^T G_A and so on; nothing
  /// when D is not positive definite (the arc's observations do not determine its parameters).
  std::optional<Eigen::MatrixXd> reduction() const {
    Eigen::LLT<Eigen::MatrixXd> llt(d_);
    if (llt.info() != Eigen::Success) return std::nullopt;
    return llt.matrixL().solve(c_.transpose());
  }

  /// Why reduction() gave nothing for the arc starting at epoch `lo`.
  std::string problem(std::size_t lo) const {
    return "the normal matrix of the own parameters of the arc starting at epoch " + std::to_string(lo) + " (" +
           std::to_string(weighting_.polynomial_parameters()) + " polynomial, " + std::to_string(weighting_.field_parameters()) +
           " field coefficients) is not positive definite: the arc's observations do not determine them "
           "(a lower arc_field_degree, or longer arcs)";
  }

 private:
  const ArcWeighting& weighting_;
  ArcWhitener whitener_;
  Eigen::MatrixXd c_, d_;
};

}  // namespace

std::vector<std::size_t> arc_starts(std::size_t epochs, std::size_t arc_epochs) {
  GRACELOOP_REQUIRE(arc_epochs > 0, "arcs need at least one epoch");
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < epochs; i += arc_epochs) starts.push_back(i);
  // A remainder shorter than half an arc (e.g. the closing epoch of a span sampled at both
  // ends) joins the previous arc instead of forming an arc too short to decorrelate.
  if (starts.size() > 1 && epochs - starts.back() < (arc_epochs + 1) / 2) starts.pop_back();
  return starts;
}

namespace {

/// The columns of [A l] this process needs: the global rows and columns of its blocks of N
/// and the observation column np, ascending.
std::vector<int> needed_columns(const parallel::Layout& layout, int np) {
  std::vector<int> u = layout.global_rows();
  const std::vector<int> c = layout.global_cols();
  u.insert(u.end(), c.begin(), c.end());
  u.push_back(np);
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

/// Where each of `global` sits in the ascending list `u` (which holds all of them).
std::vector<int> positions_in(const std::vector<int>& global, const std::vector<int>& u) {
  std::vector<int> at;
  at.reserve(global.size());
  for (int g : global) at.push_back(static_cast<int>(std::lower_bound(u.begin(), u.end(), g) - u.begin()));
  return at;
}

/// This rank's part of an update of the normal equations by rows z of [A l] (columns in the
/// order of u, the observation column last): N += alpha Z_A^T Z_A on its blocks, w += alpha
/// Z_A^T z_l, l^T P l += alpha z_l^T z_l, taking the columns of its local rows and columns.
class LocalUpdate {
 public:
  LocalUpdate(const parallel::Layout& layout, const std::vector<int>& u)
      : rows_(positions_in(layout.global_rows(), u)), cols_(positions_in(layout.global_cols(), u)),
        rows_direct_(parallel::is_prefix(rows_)), same_(rows_ == cols_), lcol_(static_cast<Eigen::Index>(u.size()) - 1) {}

  void add(NormalEquations& ne, const Eigen::MatrixXd& z, double alpha = 1.0) {
    const int k = static_cast<int>(z.rows());
    const double* a_rows = z.data();
    if (!rows_direct_) {
      parallel::pick_columns(z, rows_, picked_rows_);
      a_rows = picked_rows_.data();
    }
    const double* a_cols = a_rows;
    if (!same_) {
      parallel::pick_columns(z, cols_, picked_cols_);
      a_cols = picked_cols_.data();
    }
    parallel::add_gram(ne.n, a_rows, a_cols, k, 1024, alpha);
    parallel::add_cross(ne.w, a_rows, z.col(lcol_).data(), k, alpha);
    for (int i = 0; i < k; ++i) ne.lpl += alpha * z(i, lcol_) * z(i, lcol_);
  }

 private:
  std::vector<int> rows_, cols_;
  bool rows_direct_, same_;
  Eigen::Index lcol_;
  Eigen::MatrixXd picked_rows_, picked_cols_;
};

}  // namespace

AssemblyResult assemble(const parallel::Comm& comm, const parallel::BlacsGrid& grid, const GradientBasis& basis,
                        const Parameters& params, const PairOrbit& orbit, std::span<const double> l,
                        const std::vector<std::size_t>& arcs, const ArcWeighting& weighting, int block_size, int batch_size,
                        const parallel::Comm* row_ranks) {
  using clock = std::chrono::steady_clock;
  GRACELOOP_REQUIRE(l.size() == orbit.size(), "one observation per orbit epoch expected");
  GRACELOOP_REQUIRE(batch_size > 0, "batch size must be positive");
  GRACELOOP_REQUIRE(comm.size() == grid.nprow() * grid.npcol(), "assemble: the grid must span the communicator");
  auto t_start = clock::now();
  const int np = params.size();
  AssemblyResult out{{parallel::BlockCyclicMatrix<parallel::Structure::symmetric_upper>(grid, np, np, block_size),
                      parallel::BlockCyclicMatrix<parallel::Structure::general>(grid, np, 1, block_size), 0.0, 0},
                     {},
                     {}};
  NormalEquations& ne = out.normals;
  // Each rank computes a share of every batch's rows and receives from the other ranks of its
  // node the columns its blocks need (docs/gfr.md "Rows computed once"); u: those columns,
  // the observation column last.
  std::optional<parallel::Comm> node;
  const parallel::Comm& sharing = row_ranks ? *row_ranks : node.emplace(comm.split_shared());
  parallel::RowShare share(sharing, needed_columns(ne.n.layout(), np), np + 1);
  const std::vector<int>& u = share.needed();
  LocalUpdate update(ne.n.layout(), u);
  const PredictionErrorFilter& filter = weighting.filter();
  const bool identity = filter.order() == 0 && filter.error_variance(0) == 1.0;
  DesignRows design(basis, params, orbit), history(basis, params, orbit);
  // Progress lines (rank 0) for assemblies of more than about ten seconds: epochs x unknowns^2
  // above 1e12 (a month at d/o 40; d/o 180 is 5.6e14, about an hour on two ranks).
  std::optional<Progress> progress;
  if (comm.rank() == 0 && static_cast<double>(orbit.size()) * np * np > 1e12)
    progress.emplace(fmt::format("gfr assembly ({} unknowns, {} epochs)", np, orbit.size()), static_cast<double>(orbit.size()));
  std::size_t epochs_done = 0;
  out.timing.setup_s = seconds_since(t_start);
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    std::size_t lo = arcs[a], hi = a + 1 < arcs.size() ? arcs[a + 1] : orbit.size();
    ArcWhitener whitener(filter, np + 1);
    std::size_t whitened_to = lo;  // the end of the last share this rank whitened in the arc
    ArcElimination elimination(weighting, static_cast<Eigen::Index>(u.size()));
    for (std::size_t first = lo; first < hi; first += static_cast<std::size_t>(batch_size)) {
      const int count = static_cast<int>(std::min(hi - first, static_cast<std::size_t>(batch_size)));
      const auto [s0, s1] = share.share(count);
      auto t0 = clock::now();
      const auto mine_first = first + static_cast<std::size_t>(s0), mine_count = static_cast<std::size_t>(s1 - s0);
      const Eigen::MatrixXd& raw = design.compute(mine_first, mine_count, l.subspan(mine_first, mine_count));
      // Each rank whitens its own share (all columns) before the exchange, taking up the arc
      // where the share begins with the raw rows just before it (recomputed: at most `order`).
      // On one rank the shares follow each other and the whitener simply goes on.
      const std::size_t h0 = mine_first - std::min<std::size_t>(mine_first - lo, static_cast<std::size_t>(filter.order()));
      const Eigen::MatrixXd* before = nullptr;
      const bool restart = !identity && mine_count > 0 && mine_first != whitened_to;
      if (restart) before = &history.compute(h0, mine_first - h0, l.subspan(h0, mine_first - h0));
      auto t1 = clock::now();
      out.timing.design_s += std::chrono::duration<double>(t1 - t0).count();
      const Eigen::MatrixXd* mine = &raw;
      if (!identity && mine_count > 0) {
        if (restart) whitener.restart_at(*before, static_cast<long>(mine_first - lo));
        mine = &whitener.next(raw);
        whitened_to = mine_first + mine_count;
      }
      auto t2 = clock::now();
      out.timing.whiten_s += std::chrono::duration<double>(t2 - t1).count();
      const auto& chunks = share.exchange(*mine, count);
      out.timing.exchange_s += seconds_since(t2);
      for (int q = 0; q < sharing.size(); ++q) {  // the chunks in row order
        const Eigen::MatrixXd& z = *chunks[static_cast<std::size_t>(q)];
        const int k = static_cast<int>(z.rows());
        if (k == 0) continue;
        auto t3 = clock::now();
        update.add(ne, z);
        ne.observations += k;
        elimination.add(z, lo, hi, first + static_cast<std::size_t>(share.share(count, q).first), identity);
        out.timing.update_s += seconds_since(t3);
      }
      epochs_done += static_cast<std::size_t>(count);
      if (progress) progress->update(static_cast<double>(epochs_done));
    }
    if (weighting.arc_parameters() > 0) {
      auto t0 = clock::now();
      const std::optional<Eigen::MatrixXd> g = elimination.reduction();
      if (!g) {  // the same on every rank: D is summed from the same rows in the same order
        out.problem = elimination.problem(lo);
        return out;
      }
      update.add(ne, *g, -1.0);
      out.timing.update_s += seconds_since(t0);
    }
  }
  if (progress) progress->finish();
  out.timing.received_values = share.received_values();
  out.timing.total_s = seconds_since(t_start);
  return out;
}

}  // namespace graceloop::gfr
