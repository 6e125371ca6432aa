#include "campaign/plan.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "core/log.hpp"
#include "core/error.hpp"
#include "io/guard.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace graceloop::campaign {

Assignment assign(int ranks, int rank, std::size_t scenarios) {
  GRACELOOP_REQUIRE(ranks > 0 && rank >= 0 && rank < ranks, "rank outside the communicator");
  Assignment a;
  a.groups = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(ranks), std::max<std::size_t>(scenarios, 1)));
  // Contiguous blocks: group g holds ranks [g*ranks/groups, (g+1)*ranks/groups).
  for (int g = 0; g < a.groups; ++g)
    if (rank >= g * ranks / a.groups && rank < (g + 1) * ranks / a.groups) a.group = g;
  for (std::size_t i = 0; i < scenarios; ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(a.groups)) == a.group) a.scenarios.push_back(i);
  return a;
}

const StageFunction* StageTable::find(const std::string& name) const {
  for (const auto& [n, f] : stages)
    if (n == name) return &f;
  return nullptr;
}

namespace {

bool selected(const Campaign& c, const RunOptions& o, const std::string& stage) {
  if (!c.runs(stage)) return false;
  return o.stages.empty() || std::find(o.stages.begin(), o.stages.end(), stage) != o.stages.end();
}

/// Campaign-level progress: stages done and an estimate of what remains (each stage's mean
/// time so far times its remaining count), one log line per stage and scenario.
class Book {
 public:
  explicit Book(std::map<std::string, int> planned) : planned_(std::move(planned)) {}
  /// A stage run ended; skipped runs count as done but not into the stage's mean time.
  void done(const std::string& stage, double seconds, bool skipped) {
    Tally& t = done_[stage];
    t.finished += 1;
    if (!skipped) {
      t.timed += 1;
      t.seconds += seconds;
    }
  }
  std::string status() const {
    int total = 0, finished = 0;
    double remaining = 0;
    bool known = true;
    for (const auto& [stage, n] : planned_) {
      total += n;
      auto it = done_.find(stage);
      const Tally t = it == done_.end() ? Tally{} : it->second;
      finished += t.finished;
      if (t.finished < n && t.timed == 0) known = false;
      if (t.timed > 0) remaining += (n - t.finished) * t.seconds / t.timed;
    }
    const double elapsed = seconds_since(start_);
    return fmt::format("[{}/{}] elapsed {:.0f} s, {}", finished, total, elapsed,
                       known ? fmt::format("about {:.0f} s to go", remaining)
                             : fmt::format("at least {:.0f} s to go (more once every stage has run)", remaining));
  }

 private:
  struct Tally {
    int finished = 0, timed = 0;
    double seconds = 0;
  };
  std::map<std::string, int> planned_;
  std::map<std::string, Tally> done_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void run_one(const StageFunction& f, const std::string& stage, const Campaign& c, std::size_t index,
             const RunOptions& o, const parallel::Comm& comm, Book& book) {
  const Scenario& s = c.scenarios[index];
  auto t0 = std::chrono::steady_clock::now();
  if (comm.rank() == 0) spdlog::info("{} {}: started", stage, s.name);
  config::Node node = s.config();
  StageOutcome out = f(StageContext{comm, s, node, o.output / s.name, c.stages});
  double dt = seconds_since(t0);
  book.done(stage, dt, out.skipped);
  if (comm.rank() == 0)
    spdlog::info("{} {}: {} in {:.1f} s -> {}  {}", stage, s.name,
                 out.skipped ? "complete output exists, skipped" : "done", dt, out.output.string(), book.status());
}

/// What was run, next to the results: RUN/campaign.yaml and RUN/<scenario>/scenario.yaml.
void write_run_description(const Campaign& c, const std::vector<std::size_t>& scenarios, const RunOptions& o) {
  std::filesystem::create_directories(o.output);
  io::write_text_file(o.output / layout::run::campaign.path, c.resolved_yaml);
  for (std::size_t i : scenarios) {
    const Scenario& s = c.scenarios[i];
    std::filesystem::create_directories(o.output / s.name);
    YAML::Emitter e;
    e << s.config().yaml();
    io::write_text_file(o.output / s.name / layout::run::scenario.path,
                        "# " + s.file.string() + " with the overrides of campaign '" + c.name + "'\n" + e.c_str() + "\n");
  }
}

}  // namespace

void run(const Campaign& c, const StageTable& table, const RunOptions& o, const parallel::Comm& world) {
  if (o.scenario_index >= static_cast<long>(c.scenarios.size()))
    throw InputError({c.file.string(), 0, "--scenario-index"},
                     std::to_string(o.scenario_index) + " is beyond the campaign's " +
                         std::to_string(c.scenarios.size()) + " scenarios");
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < c.scenarios.size(); ++i)
    if (o.scenario_index < 0 || static_cast<long>(i) == o.scenario_index) all.push_back(i);

  std::vector<io::Lock> locks;  // one per scenario directory, held by rank 0 for the whole run
  parallel::collective(world, [&] {
    if (!o.check_only) io::check_output_directory(o.output, "-o");
    for (std::size_t i : all) {
      const config::Node node = c.scenarios[i].config();
      for (const std::string& stage : all_stages)  // in pipeline order: the scenario's own keys first
        for (const auto& [name, check] : table.checks)
          if (name == stage && selected(c, o, stage))
            check(StageContext{world, c.scenarios[i], node, o.output / c.scenarios[i].name, c.stages});
    }
    if (world.rank() == 0 && !o.check_only) {
      // Two runs in one directory would mix their files: each scenario's folder is locked
      // (scenario folders, not the whole run, so that Slurm's array tasks run side by side).
      for (std::size_t i : all) {
        std::filesystem::create_directories(o.output / c.scenarios[i].name);
        locks.emplace_back(o.output / c.scenarios[i].name / layout::run::lock.path,
                           "graceloop run " + c.file.string() + ", scenario " + c.scenarios[i].name);
      }
      write_run_description(c, all, o);
    }
  });
  if (o.check_only) {
    if (world.rank() == 0) spdlog::info("campaign {}: the checks of {} scenarios passed", c.name, all.size());
    return;
  }
  Assignment a = assign(world.size(), world.rank(), all.size());
  std::map<std::string, int> planned;
  for (const std::string& stage : preparing_stages)
    if (selected(c, o, stage)) planned[stage] = static_cast<int>(a.scenarios.size());
  if (selected(c, o, "gfr")) planned["gfr"] = static_cast<int>(c.gfr_ranks == "all" ? all.size() : a.scenarios.size());
  Book book(planned);
  parallel::Comm group = world.split(a.group, world.rank());
  for (const std::string& stage : preparing_stages) {
    if (!selected(c, o, stage)) continue;
    const StageFunction* f = table.find(stage);
    if (!f) throw Error("stage '" + stage + "' is not available in this build of graceloop");
    auto loop = [&] {
      for (std::size_t k : a.scenarios) run_one(*f, stage, c, all[k], o, group, book);
    };
    // With one rank per group an error becomes every rank's error, cleanly; with larger groups
    // a failing rank may leave its peers in a collective, so the error aborts the job instead
    // (outputs are atomic: a rerun continues where it stopped).
    if (group.size() == 1) parallel::collective(world, loop);
    else loop();
  }
  if (selected(c, o, "gfr")) {
    const StageFunction* f = table.find("gfr");
    if (!f) throw Error("stage 'gfr' is not available in this build of graceloop");
    if (c.gfr_ranks == "all") {
      for (std::size_t k = 0; k < all.size(); ++k) run_one(*f, "gfr", c, all[k], o, world, book);
    } else {
      for (std::size_t k : a.scenarios) run_one(*f, "gfr", c, all[k], o, group, book);
    }
  }
  if (selected(c, o, "report")) {
    const StageFunction* f = table.find("report");
    if (!f) throw Error("stage 'report' is not available in this build of graceloop");
    parallel::Comm one = world.split(world.rank() == 0 ? 0 : 1, world.rank());
    if (world.rank() == 0) {
      StageOutcome out = (*f)(StageContext{one, c.scenarios.front(), config::Node::from_string("", "report"), o.output});
      spdlog::info("report: {}", out.output.string());
    }
    world.barrier();
  }
}

}  // namespace graceloop::campaign
