// The file layout catalogue and its JSON/Markdown forms (see layout.hpp).
#include "io/layout.hpp"

#include "core/error.hpp"

namespace graceloop::layout {

namespace {

constexpr std::string_view kSat = "{sat}";

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// A Markdown table cell: `|` escaped.
std::string cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string at(std::string_view path, std::string_view satellite) {
  std::string p(path);
  const auto i = p.find(kSat);
  GRACELOOP_REQUIRE(i != std::string::npos, "layout: " + p + " does not repeat per satellite");
  return p.replace(i, kSat.size(), satellite);
}

std::string at(const Dataset& d, std::string_view satellite) { return at(std::string_view(d.path), satellite); }

std::string path(const Dataset& d) {
  GRACELOOP_REQUIRE(std::string_view(d.path).find(kSat) == std::string_view::npos,
                    std::string("layout: ") + d.path + " repeats per satellite: name one (layout::at)");
  return d.path;
}

namespace orbit {
const std::vector<const Dataset*>& row_columns() {
  static const std::vector<const Dataset*> columns{
      &r_gcrf_m, &v_gcrf_m_s, &r_itrf_m, &v_itrf_m_s, &q_srf_gcrf, &omega_srf_rad_s, &a_drag_srf_m_s2,
      &a_srp_srf_m_s2, &torque_control_srf_N_m, &torque_drag_srf_N_m, &torque_srp_srf_N_m,
      &torque_gravity_gradient_srf_N_m, &wheel_momentum_srf_N_m_s, &wheel_unloadings, &pointing_error_srf_rad,
      &density_kg_m3, &latitude_rad, &longitude_rad, &height_m, &cross_section_area_m2, &sunlight_fraction, &eclipse};
  return columns;
}
}  // namespace orbit

const std::vector<FileKind>& kinds() {
  static const std::vector<FileKind> all = [] {
    std::vector<FileKind> k;
    k.push_back({"lut", "graceloop lut", "drag and SRP force and torque coefficients of a shape over the directions of the SRF",
                 {&lut::theta_rad, &lut::phi_rad, &lut::projected_area, &lut::drag_force, &lut::drag_torque, &lut::srp_force,
                  &lut::srp_torque, &lut::mass, &lut::center_of_mass, &lut::inertia, &lut::drag_coefficient, &lut::triangles,
                  &lut::triangle_facet, &lut::facet_names},
                 {&lut::format, &lut::shape_name, &lut::direction_convention, &lut::drag_convention, &lut::srp_convention,
                  &lut::grid, &lut::resolution_deg, &lut::sample_spacing_m, &lut::wall_time_s}});
    {
      FileKind f{"orbit", "graceloop orbit", "the two satellites' states, attitude, forces and per-revolution diagnostics at the output times",
                 {&orbit::t_tt_s, &orbit::mjd_tt, &orbit::mjd_utc, &orbit::tai_minus_utc_s}, {}};
      for (const Dataset* c : orbit::row_columns()) f.datasets.push_back(c);
      for (const Dataset* d : {&orbit::mass_kg, &orbit::c_d, &orbit::inertia_kg_m2, &orbit::revolution_start_t_s,
                               &orbit::revolution_end_t_s, &orbit::max_height_m, &orbit::max_height_t_s,
                               &orbit::mean_cross_section_area_m2, &orbit::max_wheel_momentum_N_m_s,
                               &orbit::total_wheel_unloadings, &orbit::max_pointing_error_rad,
                               &orbit::distance_revolution_start_t_s, &orbit::distance_min_m, &orbit::distance_max_m})
        f.datasets.push_back(d);
      f.attributes = {&orbit::scenario, &orbit::gravity_time_variable, &orbit::gravity_time_variable_step_s,
                      &orbit::epoch_utc, &orbit::epoch_mjd_tt, &orbit::epoch_mjd_utc, &orbit::time_scale,
                      &orbit::epoch_tai_minus_utc_s, &orbit::surface, &orbit::steps, &orbit::rhs_evaluations,
                      &orbit::error_test_failures, &orbit::integrator_wall_time_s, &orbit::wall_time_s};
      k.push_back(std::move(f));
    }
    k.push_back({"noise", "graceloop noise series",
                 "instrument noise series at the orbit's epochs (epoch i at i * sampling_s) and their target spectra",
                 {&noise::accelerometer, &noise::lri, &noise::target_frequency_hz, &noise::target_accelerometer, &noise::target_lri},
                 {&noise::sampling_s, &noise::samples, &noise::scenario, &noise::orbit_config_sha256,
                  &noise::orbit_epoch_utc, &noise::f_floor_hz, &noise::wall_time_s}});
    k.push_back({"gfr", "graceloop gfr", "the recovered gravity field, its errors per degree, the iterations' stochastic models, "
                 "observations, residuals and normal equations",
                 {&gfr::parameter_names, &gfr::parameter_degree, &gfr::parameter_order, &gfr::parameter_is_sine,
                  &gfr::solution_x, &gfr::solution_C, &gfr::solution_S, &gfr::reference_C, &gfr::reference_S,
                  &gfr::difference_C, &gfr::difference_S, &gfr::formal_x, &gfr::formal_C, &gfr::formal_S, &gfr::degree,
                  &gfr::geoid_height_m, &gfr::formal_geoid_height_m, &gfr::reference_geoid_height_m,
                  &gfr::monthly_signal_geoid_height_m, &gfr::sigma0, &gfr::filter_order, &gfr::redundancy,
                  &gfr::iteration_max_degree, &gfr::refinement_dx, &gfr::stochastic_frequency_hz, &gfr::model_asd,
                  &gfr::residual_asd, &gfr::target_asd, &gfr::arc_parameters, &gfr::t_tt_s, &gfr::reduced_m_s2,
                  &gfr::noise_m_s2, &gfr::centrifugal_m_s2, &gfr::residuals_m_s2, &gfr::normals_N, &gfr::normals_w,
                  &gfr::normals_lPl},
                 {&gfr::functional_model, &gfr::min_degree, &gfr::max_degree, &gfr::gm_m3_s2, &gfr::radius_m, &gfr::ranks,
                  &gfr::refinement_steps, &gfr::stochastic_model, &gfr::arc_polynomial_degree, &gfr::signal_year,
                  &gfr::reference_field, &gfr::reference_time, &gfr::orbit_file, &gfr::noise_file, &gfr::wall_time_s}});
    return k;
  }();
  return all;
}

namespace run {
const std::vector<const RunEntry*>& entries() {
  static const std::vector<const RunEntry*> all{&campaign, &scenario, &lock, &lut_table, &lut_tables, &orbit,
                                                &orbit_checkpoint, &noise, &gfr, &report, &slurm_logs};
  return all;
}
}  // namespace run

const FileKind& kind(std::string_view name) {
  for (const FileKind& k : kinds())
    if (k.name == name) return k;
  GRACELOOP_REQUIRE(false, "layout: no file kind " + std::string(name));
  return kinds().front();
}

std::string json() {
  std::string out = "{\n  \"layout_version\": " + std::to_string(version) + ",\n  \"content_attribute\": " +
                    json_string(content_attribute) + ",\n  \"kinds\": {";
  bool first_kind = true;
  for (const FileKind& k : kinds()) {
    out += std::string(first_kind ? "" : ",") + "\n    " + json_string(k.name) + ": {\n      \"produced_by\": " +
           json_string(k.produced_by) + ",\n      \"description\": " + json_string(k.description) + ",\n      \"datasets\": {";
    first_kind = false;
    for (std::size_t i = 0; i < k.datasets.size(); ++i) {
      const Dataset& d = *k.datasets[i];
      out += std::string(i ? "," : "") + "\n        " + json_string(d.key) + ": {\"path\": " + json_string(d.path) +
             ", \"units\": " + json_string(d.units) + ", \"shape\": " + json_string(d.shape) +
             ", \"width\": " + std::to_string(d.width) + ", \"description\": " + json_string(d.description) + "}";
    }
    out += "\n      },\n      \"attributes\": {";
    for (std::size_t i = 0; i < k.attributes.size(); ++i) {
      const Attribute& a = *k.attributes[i];
      out += std::string(i ? "," : "") + "\n        " + json_string(a.key) + ": {\"object\": " + json_string(a.object) +
             ", \"name\": " + json_string(a.name) + ", \"units\": " + json_string(a.units) +
             ", \"description\": " + json_string(a.description) + "}";
    }
    out += "\n      }\n    }";
  }
  out += "\n  },\n  \"run_directory\": {";
  for (std::size_t i = 0; i < run::entries().size(); ++i) {
    const RunEntry& r = *run::entries()[i];
    out += std::string(i ? "," : "") + "\n    " + json_string(r.key) + ": {\"scope\": " + json_string(r.scope) +
           ", \"path\": " + json_string(r.path) + ", \"produced_by\": " + json_string(r.produced_by) +
           ", \"description\": " + json_string(r.description) + "}";
  }
  return out + "\n  }\n}\n";
}

std::string markdown(const std::string& kind) {
  std::string out;
  for (const FileKind& k : kinds()) {
    if (!kind.empty() && k.name != kind) continue;
    out += "\n## " + k.name + "\n\nWritten by `" + k.produced_by + "`: " + k.description + ".\n\n";
    out += "| dataset | units | shape | description |\n|---|---|---|---|\n";
    for (const Dataset* d : k.datasets)
      out += "| `" + std::string(d->path) + "` | " + cell(d->units) + " | " + cell(d->shape) + " | " + cell(d->description) + " |\n";
    out += "\n| attribute | on | units | description |\n|---|---|---|---|\n";
    out += std::string("| `") + version_attribute + "` | `/` | 1 | layout version (integer, " + std::to_string(version) + ") |\n";
    out += std::string("| `") + content_attribute + "` | `/` |  | SHA-256 of the file's content (every dataset and attribute but this one and `complete`; io/content.hpp) |\n";
    for (const Attribute* a : k.attributes)
      out += "| `" + std::string(a->name) + "` | `" + a->object + "` | " + cell(a->units) + " | " + cell(a->description) + " |\n";
  }
  if (kind.empty() || kind == "run") {
    out += "\n## run directory\n\nWhat `graceloop run -o RUN` writes; `<scenario>/` is one folder per scenario.\n\n";
    out += "| path | written by | description |\n|---|---|---|\n";
    for (const RunEntry* r : run::entries())
      out += "| `" + std::string(std::string_view(r->scope) == "run" ? "" : "<scenario>/") + r->path + "` | " +
             r->produced_by + " | " + cell(r->description) + " |\n";
  }
  return out;
}

}  // namespace graceloop::layout
