// `graceloop perf-model`: the recovery's cost model (lib/gfr/cost_model) as a table over rank
// counts: per rank the update's flops, the design values received, memory, and the seconds
// of one assembly and one Cholesky factorisation from a machine's rates (defaults: the
// reference machine of docs/performance.md; measure your own with tests/gfr/bench_gfr).
#include <cstdio>

#include "command.hpp"
#include "gfr/cost_model.hpp"

namespace {

using namespace graceloop;

struct Options {
  gfr::cost::Problem problem;
  gfr::cost::Machine machine;
  double days = 30, sampling_s = 5;
  std::vector<int> ranks{1, 2, 4, 8, 16, 32, 64, 128, 256};
  bool formulas = false;
};

void print(const Options& o) {
  std::printf("# d/o %d..%d, %.0f epochs (%.4g days at %g s), batch %d, block %d, filter order %d\n", o.problem.min_degree,
              o.problem.max_degree, o.days * 86400.0 / o.sampling_s, o.days, o.sampling_s, o.problem.batch, o.problem.block,
              o.problem.filter_order);
  std::printf("ranks,grid,unknowns,update_gflop_per_rank,received_gb_per_rank,memory_gb_per_rank,setup_s,design_s,exchange_s,"
              "whiten_s,update_s,assembly_s,factor_s\n");
  for (int r : o.ranks) {
    gfr::cost::Problem p = o.problem;
    p.ranks = r;
    p.epochs = o.days * 86400.0 / o.sampling_s;
    const gfr::cost::Cost c = gfr::cost::predict(p, o.machine);
    std::printf("%d,%dx%d,%.0f,%.1f,%.2f,%.3f,%.2f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n", r, c.nprow, c.npcol, c.unknowns,
                c.update_flops * 1e-9, 8e-9 * c.received_values, c.memory_bytes() * 1e-9, c.setup_s, c.design_s, c.exchange_s,
                c.whiten_s, c.update_s, c.assembly_s(), c.factor_s);
  }
}

app::Registration reg("perf-model", "The recovery's cost model: flops, bytes moved, memory and seconds per rank over rank counts",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  gfr::cost::Problem& p = o->problem;
  gfr::cost::Machine& m = o->machine;
  cmd.add_option("--degree", p.max_degree, "Maximum degree L")->check(CLI::Range(2, 2000))->capture_default_str();
  cmd.add_option("--min-degree", p.min_degree, "Minimum degree")->check(CLI::Range(0, 2000))->capture_default_str();
  cmd.add_option("--days", o->days, "Span of the observations [d]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--sampling", o->sampling_s, "Sampling of the observations [s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--ranks", o->ranks, "Rank counts")->check(CLI::PositiveNumber)->delimiter(',');
  cmd.add_option("--batch", p.batch, "Epochs per batch (gfr.batch_size)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--block", p.block, "Block size of N (gfr.block_size)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--filter-order", p.filter_order, "Whitening filter order (0: none, the first iteration)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd.add_option("--dsyrk-gflops", m.update_flop_s, "DSYRK rate per rank [flop/s]")->capture_default_str();
  cmd.add_option("--grid-efficiency", m.grid_update_efficiency, "Update on grids other than 1x1, of DSYRK [1]")->capture_default_str();
  cmd.add_option("--design-s-per-coefficient", m.design_s_per_coefficient, "Design row time per (L+1)^2 [s]")->capture_default_str();
  cmd.add_option("--receive-bytes-s", m.receive_bytes_s, "On-node receive rate per rank [B/s]")->capture_default_str();
  cmd.add_option("--ranks-per-node", m.ranks_per_node, "Ranks per node, which share the design rows (0: one node)")->capture_default_str();
  cmd.add_option("--cores", m.cores, "Cores the ranks share (0: one per rank)")->capture_default_str();
  cmd.add_option("--potrf-gflops", m.factor_flop_s, "PDPOTRF rate per rank [flop/s]")->capture_default_str();
  cmd.add_option("--touch-bytes-s", m.first_touch_bytes_s, "First-touch rate of new memory [B/s]")->capture_default_str();
  cmd.add_flag("--formulas", o->formulas, "Print the model's formulas");
  return [o](const parallel::Comm& world) {
    if (world.rank() != 0) return 0;
    if (o->formulas) std::printf("%s\n\n", gfr::cost::formulas().c_str());
    print(*o);
    return 0;
  };
});

}  // namespace
