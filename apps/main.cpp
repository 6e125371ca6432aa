// graceloop: closed-loop simulation of GRACE-like gravimetry missions (git-style subcommands).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "command.hpp"
#include "core/datadir.hpp"
#include "core/log.hpp"
#include "graceloop_version.hpp"
#include "io/signal_cleanup.hpp"
#include "parallel/mpi.hpp"

using namespace graceloop;

namespace {

/// Runs the chosen command; an error on any rank ends the run on all ranks.
int run_action(const app::Action& action, const parallel::Comm& world, const std::string& name) {
  try {
    return action(world);
  } catch (const parallel::CollectiveError& e) {
    if (world.rank() == 0) spdlog::error("graceloop {}: {}", name, e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("graceloop {}: {}", name, e.what());
    if (world.size() > 1) {
      spdlog::error("graceloop {}: aborting all {} ranks", name, world.size());
      spdlog::default_logger()->flush();
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  parallel::Environment env(argc, argv);
  auto world = parallel::Comm::world();

  CLI::App cli{"graceloop: closed-loop simulation of GRACE-like gravimetry missions\n"
               "(orbits and attitude of a satellite pair, accelerometer and ranging noise,\n"
               "gravity field recovery by distributed least squares, and reports)."};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", std::string("graceloop ") + build::version + " (commit " + build::git_commit + ")");
  std::string data_dir, log_level = "info";
  cli.add_option("--data-dir", data_dir, "Data directory (default: $GRACELOOP_DATA, else ../shared/data)");
  cli.add_option("--log-level", log_level, "Log level: trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));

  auto sorted = app::commands();
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::pair<std::string, app::Action>> actions;
  for (const auto& c : sorted) {
    CLI::App* sub = cli.add_subcommand(c.name, c.help);
    actions[sub] = {c.name, c.setup(*sub)};
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with 0; every command-line error with 1 (README), whatever
    // CLI11's own code for the kind of error.
    const int rc = world.rank() == 0 ? cli.exit(e) : e.get_exit_code();
    return rc == 0 ? 0 : 1;
  }
  setup_logging(log_level, world.rank(), world.size());
  // SIGTERM (Slurm's scancel, a time limit) and SIGINT remove lock and temporary files.
  io::remove_registered_files_on_signals();
  set_default_data_dir(DataDir::resolve(data_dir.empty() ? std::nullopt : std::optional<std::string>(data_dir)));
  for (auto& [sub, named] : actions)
    if (sub->parsed()) return run_action(named.second, world, named.first);
  return 1;
}
