// `graceloop export l1b RUN/SCENARIO -o DIR`: the simulated mission as GRACE-FO Level-1B
// files (io/l1b_export.cpp, docs/export.md).
// `graceloop export gfc GFR.h5 -o FILE.gfc`: the recovered field in the ICGEM 2.0 format that
// GROOPS, pyshtools and the ICGEM calculation service read: the solution's coefficients with
// their formal errors (%.16e: they read back to the same doubles), the reference field's GM,
// radius and tide system, and the file's provenance in the comment lines before the header.
// Degrees below the recovery's min_degree are the reference's, taken as known: C00 = 1 and
// degree 1 zero (a geocentric field; the recovery estimates degrees 2 and up by default).
#include <spdlog/spdlog.h>

#include <cmath>
#include <optional>

#include "command.hpp"
#include "core/error.hpp"
#include "gfr/gfc_file.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/l1b_export.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace {

using namespace graceloop;
namespace G = layout::gfr;

/// `export l1b INPUT`: a scenario's run folder (its orbit.h5, and noise.h5 when there) or an
/// orbit file (with --noise FILE, or none).
int run_l1b(const std::string& input, const std::string& noise, const std::string& output) {
  namespace fs = std::filesystem;
  fs::path orbit = input;
  std::optional<fs::path> noise_file;
  if (!noise.empty()) noise_file = noise;
  if (fs::is_directory(orbit)) {
    const fs::path dir = orbit;
    orbit = dir / layout::run::orbit.path;
    if (!noise_file && fs::exists(dir / layout::run::noise.path)) noise_file = dir / layout::run::noise.path;
  }
  if (!fs::is_regular_file(orbit)) throw InputError({orbit.string()}, "no orbit file: expected a scenario's run folder or the orbit stage's file");
  if (fs::exists(output) && !fs::is_directory(output)) throw InputError({output, 0, "-o"}, "exists and is not a folder");
  const auto files = io::export_l1b(orbit, noise_file, output);
  spdlog::info("export l1b: {} files from {}{} -> {}", files.size(), orbit.string(), noise_file ? " and " + noise_file->string() : " (no noise)", output);
  return 0;
}

app::Registration reg("export", "Write a stage's results in a format other tools read (gfc: the recovered field, ICGEM 2.0; l1b: the simulated mission as GRACE-FO Level-1B files)",
                      [](CLI::App& cmd) -> app::Action {
  struct Options {
    std::string format, input, output, model_name, noise;
  };
  auto o = std::make_shared<Options>();
  cmd.add_option("format", o->format, "gfc: the recovered field of a gfr file in ICGEM 2.0 format; l1b: GNV1B, SCA1B, ACT1B and LRI1B files per satellite and day")
      ->required()->check(CLI::IsMember({"gfc", "l1b"}));
  cmd.add_option("input", o->input, "gfc: the gfr stage's file (gfr.h5); l1b: a scenario's run folder or its orbit file")->required();
  cmd.add_option("-o,--output", o->output, "gfc: the .gfc file to write; l1b: the folder to write into")->required();
  cmd.add_option("--model-name", o->model_name, "gfc: the file's modelname (default: the output's stem)");
  cmd.add_option("--noise", o->noise, "l1b: the noise stage's file (default: noise.h5 of the run folder; none: noise-free)");
  return [o](const parallel::Comm& world) {
    if (world.rank() != 0) return 0;
    if (o->format == "l1b") return run_l1b(o->input, o->noise, o->output);
    const std::filesystem::path out(o->output);
    io::check_outputs({{out}}, {o->input}, "-o");
    const io::Reader r(o->input);
    r.require_complete();
    const auto& stage = layout::every_file::stage;
    if (r.attribute(stage.object, stage.name) != G::kind.name)
      throw InputError({o->input}, "stage '" + r.attribute(stage.object, stage.name) + "'; export gfc needs the gfr stage's file");
    io::write_text_file(out, gfr::gfc_text(r, o->model_name.empty() ? out.stem().string() : o->model_name));
    spdlog::info("export: {} -> {}", o->input, out.string());
    return 0;
  };
});

}  // namespace
