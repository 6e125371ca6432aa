// `graceloop export l1b RUN/SCENARIO -o DIR`: the simulated mission as GRACE-FO Level-1B
// files (apps/export_l1b.cpp, docs/export.md).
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
#include "export_l1b.hpp"
#include "core/error.hpp"
#include "gravity/basis.hpp"
#include "gravity/icgem.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace {

using namespace graceloop;
namespace G = layout::gfr;

/// A (L+1) x (L+1) [n][m] dataset of the gfr file as triangular coefficients.
std::vector<double> triangular(const io::Reader& r, const layout::Dataset& d, int degree) {
  const io::Dataset v = r.read(layout::path(d));
  const std::size_t side = static_cast<std::size_t>(degree) + 1;
  if (v.dims.size() != 2 || v.dims[0] != side || v.dims[1] != side)
    throw InputError({r.path().string(), 0, layout::path(d)}, "expected a " + std::to_string(side) + " x " + std::to_string(side) + " array");
  std::vector<double> t(gravity::tri_index(degree, degree) + 1);
  for (int n = 0; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) t[gravity::tri_index(n, m)] = v.values[static_cast<std::size_t>(n) * side + static_cast<std::size_t>(m)];
  return t;
}

/// The solution's tide system: the reference field's, recorded by the gfr stage; for a file
/// written before it was recorded, from the reference field's header if the file is there.
std::string tide_system(const io::Reader& r) {
  const auto& tide = G::reference_tide_system;
  if (r.has_attribute(tide.object, tide.name)) return r.attribute(tide.object, tide.name);
  const std::filesystem::path reference = r.attribute(G::reference_field.object, G::reference_field.name);
  if (!std::filesystem::is_regular_file(reference)) return "unknown";
  return gravity::IcgemModel::read(reference, 0).header().tide_system;
}

/// The recovered field of a gfr file, with its ICGEM header and provenance comments.
std::string gfc_text(const io::Reader& r, const std::string& model_name) {
  auto text = [&](const layout::Attribute& a) { return r.attribute(a.object, a.name); };
  auto number = [&](const layout::Attribute& a) { return r.attribute_number(a.object, a.name); };
  const int degree = static_cast<int>(number(G::max_degree)), min_degree = static_cast<int>(number(G::min_degree));
  gravity::Coefficients cf;
  cf.degree = degree;
  cf.gm_m3_s2 = number(G::gm_m3_s2), cf.radius_m = number(G::radius_m);
  cf.c = triangular(r, G::solution_C, degree), cf.s = triangular(r, G::solution_S, degree);
  const bool formal = r.has(layout::path(G::formal_C));
  if (formal) cf.sigma_c = triangular(r, G::formal_C, degree), cf.sigma_s = triangular(r, G::formal_S, degree);
  if (min_degree > 0) cf.c[0] = 1.0;  // degrees below min_degree: the reference's, known (see the file's head)
  gravity::IcgemHeader h;
  h.model_name = model_name;
  h.gm_m3_s2 = cf.gm_m3_s2, h.radius_m = cf.radius_m, h.max_degree = degree;
  h.errors = formal ? "formal" : "no";
  h.tide_system = tide_system(r);
  const io::Provenance p = r.provenance();
  std::vector<std::string> comments = {
      "Gravity field recovered by graceloop (closed-loop simulation of a GRACE-like mission), " + p.version + " " + p.git_commit,
      "from " + r.path().string() + " (gfr stage, config_sha256 " + p.config_hash + ", created " + p.created_utc + ")",
      "  orbit: " + text(G::orbit_file), "  noise: " + text(G::noise_file),
      "  reference field: " + text(G::reference_field) + " (" + text(G::reference_time) + ")",
      "  functional model: " + text(G::functional_model) + ", stochastic model: " + text(G::stochastic_model),
      "  estimated degrees " + std::to_string(min_degree) + ".." + std::to_string(degree) +
          (min_degree > 0 ? "; below them the reference's, taken as known (C00 = 1, degree 1 zero)" : ""),
      std::string("  errors: ") + (formal ? "formal, sigma0 sqrt(diag N^-1) of the last iteration" : "none in the file")};
  return gravity::format_icgem(h, cf, comments);
}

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
  const auto files = app::export_l1b(orbit, noise_file, output);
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
    io::write_text_file(out, gfc_text(r, o->model_name.empty() ? out.stem().string() : o->model_name));
    spdlog::info("export: {} -> {}", o->input, out.string());
    return 0;
  };
});

}  // namespace
