// `graceloop report RUN -o OUT`: the campaign report (PNG figures of Leipner et al., a table
// per scenario, index.html) drawn by tools/report.py (Debian's python3 with matplotlib and
// h5py) from the HDF5 files of a run directory; also the campaign's last stage.
#include <spdlog/spdlog.h>

#include <memory>

#include "command.hpp"
#include "io/guard.hpp"
#include "io/layout.hpp"
#include "core/error.hpp"
#include "stages/report.hpp"

namespace {

using namespace graceloop;
namespace fs = std::filesystem;

/// `graceloop report` alone: the report folder claimed (checked, locked) like every output.
int report_command(const fs::path& run, const fs::path& out, const std::string& script) {
  if (!fs::is_directory(run)) throw InputError({run.string()}, "run directory not found (give the -o DIR of `graceloop run`)");
  const io::OutputClaim claim({{out, true}}, {}, "-o", "graceloop report -o " + out.string());
  return stages::draw_report(run, out, script);
}

struct Options {
  std::string run, output, script;
};

app::Registration reg("report", "Campaign report: Leipner et al.'s figures (PNG), a table and index.html from a run directory",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  cmd.add_option("run", o->run, "Run directory of `graceloop run` (RUN/<scenario>/*.h5)")->required();
  cmd.add_option("-o,--output", o->output, "Output directory (default: RUN/report)");
  cmd.add_option("--script", o->script, "Report script (default: tools/report.py of the source tree)");
  return [o](const parallel::Comm& world) {
    if (world.rank() != 0) return 0;
    return report_command(o->run, o->output.empty() ? fs::path(o->run) / layout::run::report.path : fs::path(o->output),
                          o->script);
  };
});

}  // namespace
