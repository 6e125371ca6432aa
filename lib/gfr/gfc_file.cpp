#include "gfr/gfc_file.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "gravity/basis.hpp"
#include "gravity/icgem.hpp"
#include "io/layout.hpp"

namespace graceloop::gfr {

namespace {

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
  return gravity::read_icgem_header(reference).tide_system;
}

}  // namespace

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

}  // namespace graceloop::gfr
