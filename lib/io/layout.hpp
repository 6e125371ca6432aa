// The layout of every HDF5 file graceloop writes, declared once: for each file kind (lut,
// orbit, noise, gfr, noise_budget, spectrum, montecarlo) its datasets and attributes with
// path, units, shape and a one-line description; the attributes every file carries
// (layout::every_file: provenance, `complete`, each dataset's units); and the names of a
// campaign's run directory (layout::run). Each kind declares its datasets and attributes in
// one array each (layout::gfr::datasets, ...), which kinds(), `graceloop layout` and the docs
// use as they stand; writers and readers name an entry by its constant (layout::orbit::t_tt_s,
// a reference into that array looked up by key at compile time), so that a rename breaks the
// build of each of them. `graceloop layout` prints the declarations (docs/layout.md and
// tools/layout.json, which the Python tools read, are generated from it). Every file carries
// the root attributes `layout_version` and `content_sha256` (io::Writer).
//
// A path with a placeholder in braces repeats: `{sat}` per satellite (A, B), `{model}` per
// stochastic model of a Monte Carlo summary, `{component}` per component of a noise budget,
// `{pair}` per pair of a recovery over several (1, 2, ...);
// layout::at(entry, "A") gives the path.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace graceloop::layout {

/// Written as the integer root attribute `layout_version` of every file; raised whenever a
/// declared path, unit or shape changes. A file of another version is never taken as a
/// stage's complete output (io::is_complete_output): the stage writes it anew.
/// 2: rotations named to-from like their matrices (q_srf_gcrf, was q_gcrf_to_srf); the lut
///    datasets carry their units in their names (projected_area_m2, shape/mass_kg, ...).
/// 3: the orbit's TAI-UTC per epoch (/time/tai_minus_utc_s; the attribute, TAI-UTC at the
///    epoch, is epoch_tai_minus_utc_s) and /time/mjd_utc from it, right across leap seconds.
inline constexpr int version = 3;
inline constexpr const char* version_attribute = "layout_version";
/// The root attribute with the content checksum of a finished file (io/content.hpp): written
/// by io::Writer::commit(), verified by every reader of a stage's output (io::Reader::
/// require_complete) and by the skip test (io::is_complete_output). A file without it (written
/// before graceloop recorded one) is never a complete output; the report still reads it.
inline constexpr const char* content_attribute = "content_sha256";

/// A dataset: `key` names it for the Python tools (tools/layout.json), `width` is the number
/// of columns of a per-epoch series (1: a 1-D series; the orbit's row columns use it).
struct Dataset {
  const char* key;
  const char* path;
  const char* units;
  const char* shape;
  const char* description;
  int width = 1;
};

/// An attribute `name` on the object `object` ("/" for the file root).
struct Attribute {
  const char* key;
  const char* object;
  const char* name;
  const char* units;
  const char* description;
};

/// What a file kind is: its name, the command that writes it and what it holds.
struct Kind {
  const char* name;
  const char* produced_by;
  const char* description;
};

/// The entry of `list` whose key is `key`, at compile time: a key that `list` does not declare
/// does not compile (the throw is no constant expression).
template <class Entry, std::size_t N>
consteval const Entry& declared(const std::array<Entry, N>& list, std::string_view key) {
  for (const Entry& e : list)
    if (std::string_view(e.key) == key) return e;
  throw "layout: no entry with this key";
}

/// `d.path` with its placeholder (`{sat}`, `{model}`, `{component}`, `{pair}`) replaced by `value`.
std::string at(const Dataset& d, std::string_view value);
/// A path (e.g. an Attribute's object) with its placeholder replaced by `value`;
/// PreconditionError when it has none.
std::string at(std::string_view path, std::string_view value);
/// `d.path`; PreconditionError when the path has a placeholder (use at()).
std::string path(const Dataset& d);

/// One file kind and everything declared for it.
struct FileKind {
  std::string name;         ///< lut, orbit, noise, gfr, noise_budget, spectrum, montecarlo
  std::string produced_by;  ///< the command that writes it
  std::string description;
  std::vector<const Dataset*> datasets;
  std::vector<const Attribute*> attributes;
};

/// All file kinds, the pipeline's in its order, then those of the other commands.
const std::vector<FileKind>& kinds();
/// The kind called `name`; PreconditionError when there is none.
const FileKind& kind(std::string_view name);

/// The declarations as JSON: {"layout_version": N, "content_attribute": NAME, "kinds": {NAME:
/// {produced_by, description, "datasets": {KEY: {path, units, shape, width, description}},
/// "attributes": {KEY: {object, name, units, description}}}}, "every_file": {"description": SUMMARY,
/// "attributes": {KEY: {...}}, "complete_yes", "complete_no"}, "run_directory": {KEY: {scope,
/// path, produced_by, description}}} (the format tools/layout.json has).
std::string json();
/// The declarations of one kind (all when empty; `every_file`, `run`) as Markdown tables
/// (docs/layout.md).
std::string markdown(const std::string& kind = "");

/// The attributes io::Writer gives every file and each of its datasets, besides
/// layout_version and content_sha256: the provenance (io/provenance.hpp) and whether the file
/// is finished. `{dataset}` stands for the path of any dataset.
namespace every_file {
inline constexpr const char* summary =
    "the provenance of the file (io/provenance.hpp), whether it is finished, and the units and description of each dataset";
inline constexpr auto attributes = std::to_array<Attribute>({
    {"graceloop_version", "/", "graceloop_version", "", "version of the graceloop that wrote the file"},
    {"git_commit", "/", "git_commit", "", "commit of the build that wrote the file"},
    {"config_sha256", "/", "config_sha256", "", "SHA-256 of the config attribute: identifies the output (a stage whose output is complete with this hash is not run again)"},
    {"config", "/", "config", "", "the resolved config (YAML: every key, defaults filled in)"},
    {"created_utc", "/", "created_utc", "", "creation time, ISO 8601 UTC"},
    {"stage", "/", "stage", "", "the command that wrote the file (orbit, noise-series, gfr, spectrum, ...)"},
    {"complete", "/", "complete", "", "no while the file is written, yes once io::Writer::commit() finished it"},
    {"units", "{dataset}", "units", "", "units of the dataset, as declared"},
    {"description", "{dataset}", "description", "", "the dataset in one line (when there is one)"},
});
/// The values of `complete`.
inline constexpr const char* complete_no = "no";
inline constexpr const char* complete_yes = "yes";

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Attribute& graceloop_version = declared(attributes, "graceloop_version");
inline constexpr const Attribute& git_commit = declared(attributes, "git_commit");
inline constexpr const Attribute& config_sha256 = declared(attributes, "config_sha256");
inline constexpr const Attribute& config = declared(attributes, "config");
inline constexpr const Attribute& created_utc = declared(attributes, "created_utc");
inline constexpr const Attribute& stage = declared(attributes, "stage");
inline constexpr const Attribute& complete = declared(attributes, "complete");
inline constexpr const Attribute& units = declared(attributes, "units");
inline constexpr const Attribute& description = declared(attributes, "description");
}  // namespace every_file

/// The force lookup table (`graceloop lut`, geometry/lut.cpp): n_theta x n_phi directions d.
namespace lut {
inline constexpr Kind kind{"lut", "graceloop lut", "drag and SRP force and torque coefficients of a shape over the directions of the SRF"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"theta_rad", "/theta_rad", "rad", "n_theta", "polar angle of the direction from +Z (nadir) of the SRF"},
    {"phi_rad", "/phi_rad", "rad", "n_phi", "azimuth of the direction from +X towards +Y of the SRF (periodic)"},
    {"projected_area", "/projected_area_m2", "m^2", "n_theta x n_phi", "shadow-aware projected area seen from d"},
    {"drag_force", "/drag/force_coefficient_m2", "m^2", "n_theta x n_phi x 3", "drag force per unit 1/2 rho v^2 c_D, SRF components, d = velocity direction"},
    {"drag_torque", "/drag/torque_coefficient_m3", "m^3", "n_theta x n_phi x 3", "drag torque about the centre of mass per unit 1/2 rho v^2 c_D, SRF components"},
    {"srp_force", "/srp/force_coefficient_m2", "m^2", "n_theta x n_phi x 3", "SRP force per unit P, SRF components, d = direction to the Sun"},
    {"srp_torque", "/srp/torque_coefficient_m3", "m^3", "n_theta x n_phi x 3", "SRP torque about the centre of mass per unit P, SRF components"},
    {"mass", "/shape/mass_kg", "kg", "1", "satellite mass"},
    {"center_of_mass", "/shape/center_of_mass_m", "m", "3", "centre of mass in the SRF (torque reference point)"},
    {"inertia", "/shape/inertia_kg_m2", "kg m^2", "3 x 3", "inertia tensor about the centre of mass, SRF axes (symmetric)"},
    {"drag_coefficient", "/shape/drag_coefficient", "1", "1", "c_D given with the shape (0: none)"},
    {"triangles", "/shape/triangles_m", "m", "triangles x 3 x 3", "ray-tracing triangles: vertex, coordinate (SRF)"},
    {"triangle_facet", "/shape/triangle_facet", "1", "triangles (integers)", "facet index of each triangle"},
    {"facet_names", "/shape/facet_names", "", "facets (strings)", "facet names in input order"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"format", "/", "format", "", "file format tag of the force lookup table"},
    {"shape_name", "/", "shape_name", "", "name of the shape"},
    {"direction_convention", "/", "direction_convention", "", "how d is parametrised"},
    {"drag_convention", "/", "drag_convention", "", "what the drag coefficients multiply"},
    {"srp_convention", "/", "srp_convention", "", "what the SRP coefficients multiply"},
    {"grid", "/", "grid", "", "the direction grid and the array order"},
    {"resolution_deg", "/", "resolution_deg", "deg", "grid step h"},
    {"sample_spacing_m", "/", "sample_spacing_m", "m", "ray spacing of the ray tracing"},
    {"wall_time_s", "/", "wall_time_s", "s", "wall time of the table's build"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& theta_rad = declared(datasets, "theta_rad");
inline constexpr const Dataset& phi_rad = declared(datasets, "phi_rad");
inline constexpr const Dataset& projected_area = declared(datasets, "projected_area");
inline constexpr const Dataset& drag_force = declared(datasets, "drag_force");
inline constexpr const Dataset& drag_torque = declared(datasets, "drag_torque");
inline constexpr const Dataset& srp_force = declared(datasets, "srp_force");
inline constexpr const Dataset& srp_torque = declared(datasets, "srp_torque");
inline constexpr const Dataset& mass = declared(datasets, "mass");
inline constexpr const Dataset& center_of_mass = declared(datasets, "center_of_mass");
inline constexpr const Dataset& inertia = declared(datasets, "inertia");
inline constexpr const Dataset& drag_coefficient = declared(datasets, "drag_coefficient");
inline constexpr const Dataset& triangles = declared(datasets, "triangles");
inline constexpr const Dataset& triangle_facet = declared(datasets, "triangle_facet");
inline constexpr const Dataset& facet_names = declared(datasets, "facet_names");
inline constexpr const Attribute& format = declared(attributes, "format");
inline constexpr const Attribute& shape_name = declared(attributes, "shape_name");
inline constexpr const Attribute& direction_convention = declared(attributes, "direction_convention");
inline constexpr const Attribute& drag_convention = declared(attributes, "drag_convention");
inline constexpr const Attribute& srp_convention = declared(attributes, "srp_convention");
inline constexpr const Attribute& grid = declared(attributes, "grid");
inline constexpr const Attribute& resolution_deg = declared(attributes, "resolution_deg");
inline constexpr const Attribute& sample_spacing_m = declared(attributes, "sample_spacing_m");
inline constexpr const Attribute& wall_time_s = declared(attributes, "wall_time_s");
}  // namespace lut

/// The orbit file (`graceloop orbit`, lib/dynamics/output.cpp).
namespace orbit {
inline constexpr Kind kind{"orbit", "graceloop orbit", "the two satellites' states, attitude, forces and per-revolution diagnostics at the output times"};
/// The satellites of an orbit file, the values of `{sat}`: the leading A and the trailing B.
inline constexpr std::array<const char*, 2> satellites{"A", "B"};

/// The time axis.
inline constexpr auto epochs = std::to_array<Dataset>({
    {"t_tt_s", "/time/t_tt_s", "s", "N", "TT seconds since the epoch (the integrator's time variable)"},
    {"mjd_tt", "/time/mjd_tt", "d", "N", "Modified Julian Date, TT"},
    {"mjd_utc", "/time/mjd_utc", "d", "N", "Modified Julian Date, UTC, with each epoch's TAI-UTC (on a day with a leap second ERFA's quasi-MJD: its 86401 s span one day)"},
    {"tai_minus_utc_s", "/time/tai_minus_utc_s", "s", "N", "TAI-UTC at each epoch (leap seconds: ERFA's table)"},
});
/// The per-satellite series, in the order of the orbit stage's rows (dynamics/output.hpp pack()).
inline constexpr auto rows = std::to_array<Dataset>({
    {"r_gcrf_m", "/satellites/{sat}/r_gcrf_m", "m", "N x 3", "position, GCRF", 3},
    {"v_gcrf_m_s", "/satellites/{sat}/v_gcrf_m_s", "m/s", "N x 3", "velocity, GCRF", 3},
    {"r_itrf_m", "/satellites/{sat}/r_itrf_m", "m", "N x 3", "position, ITRF", 3},
    {"v_itrf_m_s", "/satellites/{sat}/v_itrf_m_s", "m/s", "N x 3", "velocity, ITRF (relative to the rotating Earth)", 3},
    {"q_srf_gcrf", "/satellites/{sat}/q_srf_gcrf", "1", "N x 4", "attitude quaternion (w, x, y, z), rotation matrix R_srf_gcrf", 4},
    {"omega_srf_rad_s", "/satellites/{sat}/omega_srf_rad_s", "rad/s", "N x 3", "angular velocity w.r.t. GCRF, SRF axes", 3},
    {"a_drag_srf_m_s2", "/satellites/{sat}/a_drag_srf_m_s2", "m/s^2", "N x 3", "drag acceleration, SRF", 3},
    {"a_srp_srf_m_s2", "/satellites/{sat}/a_srp_srf_m_s2", "m/s^2", "N x 3", "solar radiation pressure acceleration, SRF", 3},
    {"torque_control_srf_N_m", "/satellites/{sat}/torque_control_srf_N_m", "N m", "N x 3", "control (wheel) torque on the body, SRF (held from this time for one controller period)", 3},
    {"torque_drag_srf_N_m", "/satellites/{sat}/torque_drag_srf_N_m", "N m", "N x 3", "drag torque about the centre of mass, SRF", 3},
    {"torque_srp_srf_N_m", "/satellites/{sat}/torque_srp_srf_N_m", "N m", "N x 3", "SRP torque about the centre of mass, SRF", 3},
    {"torque_gravity_gradient_srf_N_m", "/satellites/{sat}/torque_gravity_gradient_srf_N_m", "N m", "N x 3", "gravity-gradient torque (point-mass Earth), SRF", 3},
    {"wheel_momentum_srf_N_m_s", "/satellites/{sat}/wheel_momentum_srf_N_m_s", "N m s", "N x 3", "accumulated wheel angular momentum, SRF", 3},
    {"wheel_unloadings", "/satellites/{sat}/wheel_unloadings", "1", "N", "number of wheel momentum dumps so far (attitude.unload_threshold_N_m_s)"},
    {"pointing_error_srf_rad", "/satellites/{sat}/pointing_error_srf_rad", "rad", "N x 3", "rotation from the LoS reference to the body attitude (rotation vector, SRF)", 3},
    {"density_kg_m3", "/satellites/{sat}/density_kg_m3", "kg/m^3", "N", "air density (0 when drag is off)"},
    {"latitude_rad", "/satellites/{sat}/latitude_rad", "rad", "N", "geodetic latitude, GRS80"},
    {"longitude_rad", "/satellites/{sat}/longitude_rad", "rad", "N", "geodetic longitude (east), GRS80"},
    {"height_m", "/satellites/{sat}/height_m", "m", "N", "geodetic height, GRS80"},
    {"cross_section_area_m2", "/satellites/{sat}/cross_section_area_m2", "m^2", "N", "projected area along the relative wind"},
    {"sunlight_fraction", "/satellites/{sat}/sunlight_fraction", "1", "N", "fraction of the solar disc visible (1 sunlit, 0 umbra)"},
    {"eclipse", "/satellites/{sat}/eclipse", "1", "N", "eclipse flag: 1 when in (partial) shadow, else 0"},
    {"thrust_srf_N", "/satellites/{sat}/thrust_srf_N", "N", "N x 3", "drag-compensation thrust over the control period that ends here, SRF (what the accelerometer reads here with drag and SRP; 0 when free)", 3},
    {"propellant_used_kg", "/satellites/{sat}/propellant_used_kg", "kg", "N", "propellant used so far (the mass is mass_kg minus it)"},
    {"thruster_power_w", "/satellites/{sat}/thruster_power_w", "W", "N", "electrical power of that thrust"},
});
/// Per-satellite constants and per-revolution diagnostics.
inline constexpr auto summaries = std::to_array<Dataset>({
    {"mass_kg", "/satellites/{sat}/mass_kg", "kg", "1", "satellite mass"},
    {"c_d", "/satellites/{sat}/c_d", "1", "1", "drag coefficient"},
    {"inertia_kg_m2", "/satellites/{sat}/inertia_kg_m2", "kg m^2", "3 x 3", "inertia tensor about the centre of mass, SRF"},
    {"revolution_start_t_s", "/diagnostics/{sat}/revolution_start_t_s", "s", "revolutions", "ascending node starting each complete revolution (TT s since epoch)"},
    {"revolution_end_t_s", "/diagnostics/{sat}/revolution_end_t_s", "s", "revolutions", "next ascending node"},
    {"max_height_m", "/diagnostics/{sat}/max_height_m", "m", "revolutions", "maximum geodetic height per revolution (node to node)"},
    {"max_height_t_s", "/diagnostics/{sat}/max_height_t_s", "s", "revolutions", "time of the maximum height"},
    {"mean_cross_section_area_m2", "/diagnostics/{sat}/mean_cross_section_area_m2", "m^2", "1", "mean cross-sectional area over the run (monthly mean for a month)"},
    {"max_wheel_momentum_N_m_s", "/diagnostics/{sat}/max_wheel_momentum_N_m_s", "N m s", "1", "largest |accumulated wheel momentum|"},
    {"total_wheel_unloadings", "/diagnostics/{sat}/wheel_unloadings", "1", "1", "wheel momentum dumps over the run"},
    {"max_pointing_error_rad", "/diagnostics/{sat}/max_pointing_error_rad", "rad", "1", "largest |pointing error| at the output times"},
    {"mean_thrust_N", "/diagnostics/{sat}/mean_thrust_N", "N", "1", "mean |thrust| of the drag compensation at the output times"},
    {"mean_thruster_power_w", "/diagnostics/{sat}/mean_thruster_power_w", "W", "1", "mean electrical power of the thrust"},
    {"total_propellant_used_kg", "/diagnostics/{sat}/propellant_used_kg", "kg", "1", "propellant used over the run"},
    {"propellant_empty_t_s", "/diagnostics/{sat}/propellant_empty_t_s", "s", "1", "when the propellant ran out (TT s since epoch; -1: it did not)"},
    {"saturated_control_periods", "/diagnostics/{sat}/saturated_control_periods", "1", "1", "control periods whose thrust command hit the thruster's range"},
    {"along_track_rms_m_s2", "/diagnostics/{sat}/along_track_rms_m_s2", "m/s^2", "1", "RMS of the along-track (SRF x) non-gravitational acceleration the accelerometer reads: drag + SRP + thrust / mass (what its actuation balances)"},
    {"distance_revolution_start_t_s", "/diagnostics/distance_revolution_start_t_s", "s", "revolutions", "revolutions of satellite A (node to node)"},
    {"distance_min_m", "/diagnostics/distance_min_m", "m", "revolutions", "minimum inter-satellite distance per revolution of A"},
    {"distance_max_m", "/diagnostics/distance_max_m", "m", "revolutions", "maximum inter-satellite distance per revolution of A"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"scenario", "/", "scenario", "", "scenario name"},
    {"gravity_time_variable", "/", "gravity_time_variable", "", "how the gravity field followed time (none, interpolated, ...; docs/gfr.md)"},
    {"gravity_time_variable_step_s", "/", "gravity_time_variable_step_s", "s", "node spacing of the interpolated field"},
    {"epoch_utc", "/time", "epoch_utc", "", "scenario epoch, ISO 8601 UTC"},
    {"epoch_mjd_tt", "/time", "epoch_mjd_tt", "d", "scenario epoch, MJD TT"},
    {"epoch_mjd_utc", "/time", "epoch_mjd_utc", "d", "scenario epoch, MJD UTC"},
    {"time_scale", "/time", "scale", "", "time scale of /time/t_tt_s (TT)"},
    {"epoch_tai_minus_utc_s", "/time", "epoch_tai_minus_utc_s", "s", "TAI-UTC at the epoch (per epoch: /time/tai_minus_utc_s)"},
    {"surface", "/satellites/{sat}", "surface", "", "source of the satellite's surface model"},
    {"platform", "/satellites/{sat}", "platform", "", "platform mode: free or drag_compensated (satellites.<S>.platform.mode)"},
    {"thruster", "/satellites/{sat}", "thruster", "", "the drag compensation's thruster (its file's name; none when free)"},
    {"steps", "/integrator", "steps", "1", "integrator steps"},
    {"rhs_evaluations", "/integrator", "rhs_evaluations", "1", "force-model evaluations"},
    {"error_test_failures", "/integrator", "error_test_failures", "1", "rejected steps"},
    {"integrator_wall_time_s", "/integrator", "wall_time_s", "s", "wall time of the integration"},
    {"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"},
});

/// The per-satellite series in row order: pointers into `rows`.
const std::vector<const Dataset*>& row_columns();

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& t_tt_s = declared(epochs, "t_tt_s");
inline constexpr const Dataset& mjd_tt = declared(epochs, "mjd_tt");
inline constexpr const Dataset& mjd_utc = declared(epochs, "mjd_utc");
inline constexpr const Dataset& tai_minus_utc_s = declared(epochs, "tai_minus_utc_s");
inline constexpr const Dataset& r_gcrf_m = declared(rows, "r_gcrf_m");
inline constexpr const Dataset& v_gcrf_m_s = declared(rows, "v_gcrf_m_s");
inline constexpr const Dataset& r_itrf_m = declared(rows, "r_itrf_m");
inline constexpr const Dataset& v_itrf_m_s = declared(rows, "v_itrf_m_s");
inline constexpr const Dataset& q_srf_gcrf = declared(rows, "q_srf_gcrf");
inline constexpr const Dataset& omega_srf_rad_s = declared(rows, "omega_srf_rad_s");
inline constexpr const Dataset& a_drag_srf_m_s2 = declared(rows, "a_drag_srf_m_s2");
inline constexpr const Dataset& a_srp_srf_m_s2 = declared(rows, "a_srp_srf_m_s2");
inline constexpr const Dataset& torque_control_srf_N_m = declared(rows, "torque_control_srf_N_m");
inline constexpr const Dataset& torque_drag_srf_N_m = declared(rows, "torque_drag_srf_N_m");
inline constexpr const Dataset& torque_srp_srf_N_m = declared(rows, "torque_srp_srf_N_m");
inline constexpr const Dataset& torque_gravity_gradient_srf_N_m = declared(rows, "torque_gravity_gradient_srf_N_m");
inline constexpr const Dataset& wheel_momentum_srf_N_m_s = declared(rows, "wheel_momentum_srf_N_m_s");
inline constexpr const Dataset& wheel_unloadings = declared(rows, "wheel_unloadings");
inline constexpr const Dataset& pointing_error_srf_rad = declared(rows, "pointing_error_srf_rad");
inline constexpr const Dataset& density_kg_m3 = declared(rows, "density_kg_m3");
inline constexpr const Dataset& latitude_rad = declared(rows, "latitude_rad");
inline constexpr const Dataset& longitude_rad = declared(rows, "longitude_rad");
inline constexpr const Dataset& height_m = declared(rows, "height_m");
inline constexpr const Dataset& cross_section_area_m2 = declared(rows, "cross_section_area_m2");
inline constexpr const Dataset& sunlight_fraction = declared(rows, "sunlight_fraction");
inline constexpr const Dataset& eclipse = declared(rows, "eclipse");
inline constexpr const Dataset& thrust_srf_N = declared(rows, "thrust_srf_N");
inline constexpr const Dataset& propellant_used_kg = declared(rows, "propellant_used_kg");
inline constexpr const Dataset& thruster_power_w = declared(rows, "thruster_power_w");
inline constexpr const Dataset& mass_kg = declared(summaries, "mass_kg");
inline constexpr const Dataset& c_d = declared(summaries, "c_d");
inline constexpr const Dataset& inertia_kg_m2 = declared(summaries, "inertia_kg_m2");
inline constexpr const Dataset& revolution_start_t_s = declared(summaries, "revolution_start_t_s");
inline constexpr const Dataset& revolution_end_t_s = declared(summaries, "revolution_end_t_s");
inline constexpr const Dataset& max_height_m = declared(summaries, "max_height_m");
inline constexpr const Dataset& max_height_t_s = declared(summaries, "max_height_t_s");
inline constexpr const Dataset& mean_cross_section_area_m2 = declared(summaries, "mean_cross_section_area_m2");
inline constexpr const Dataset& max_wheel_momentum_N_m_s = declared(summaries, "max_wheel_momentum_N_m_s");
inline constexpr const Dataset& total_wheel_unloadings = declared(summaries, "total_wheel_unloadings");
inline constexpr const Dataset& max_pointing_error_rad = declared(summaries, "max_pointing_error_rad");
inline constexpr const Dataset& mean_thrust_N = declared(summaries, "mean_thrust_N");
inline constexpr const Dataset& mean_thruster_power_w = declared(summaries, "mean_thruster_power_w");
inline constexpr const Dataset& total_propellant_used_kg = declared(summaries, "total_propellant_used_kg");
inline constexpr const Dataset& propellant_empty_t_s = declared(summaries, "propellant_empty_t_s");
inline constexpr const Dataset& saturated_control_periods = declared(summaries, "saturated_control_periods");
inline constexpr const Dataset& along_track_rms_m_s2 = declared(summaries, "along_track_rms_m_s2");
inline constexpr const Dataset& distance_revolution_start_t_s = declared(summaries, "distance_revolution_start_t_s");
inline constexpr const Dataset& distance_min_m = declared(summaries, "distance_min_m");
inline constexpr const Dataset& distance_max_m = declared(summaries, "distance_max_m");
inline constexpr const Attribute& scenario = declared(attributes, "scenario");
inline constexpr const Attribute& gravity_time_variable = declared(attributes, "gravity_time_variable");
inline constexpr const Attribute& gravity_time_variable_step_s = declared(attributes, "gravity_time_variable_step_s");
inline constexpr const Attribute& epoch_utc = declared(attributes, "epoch_utc");
inline constexpr const Attribute& epoch_mjd_tt = declared(attributes, "epoch_mjd_tt");
inline constexpr const Attribute& epoch_mjd_utc = declared(attributes, "epoch_mjd_utc");
inline constexpr const Attribute& time_scale = declared(attributes, "time_scale");
inline constexpr const Attribute& epoch_tai_minus_utc_s = declared(attributes, "epoch_tai_minus_utc_s");
inline constexpr const Attribute& surface = declared(attributes, "surface");
inline constexpr const Attribute& platform = declared(attributes, "platform");
inline constexpr const Attribute& thruster = declared(attributes, "thruster");
inline constexpr const Attribute& steps = declared(attributes, "steps");
inline constexpr const Attribute& rhs_evaluations = declared(attributes, "rhs_evaluations");
inline constexpr const Attribute& error_test_failures = declared(attributes, "error_test_failures");
inline constexpr const Attribute& integrator_wall_time_s = declared(attributes, "integrator_wall_time_s");
inline constexpr const Attribute& wall_time_s = declared(attributes, "wall_time_s");
}  // namespace orbit

/// The noise series file (`graceloop noise series`, sensors/noise_file.cpp).
namespace noise {
inline constexpr Kind kind{"noise", "graceloop noise series",
                           "instrument noise series at the orbit's epochs (epoch i at i * sampling_s) and their target spectra"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"accelerometer", "/satellites/{sat}/accelerometer/a_srf_m_s2", "m/s^2", "N x 3", "SGRS acceleration noise, SRF axes x,y,z (each axis its budget's total)", 3},
    {"lri", "/lri/range_acceleration_m_s2", "m/s^2", "N", "LRI range-acceleration noise"},
    {"target_frequency_hz", "/targets/frequency_hz", "Hz", "F", "frequency axis of the target ASDs"},
    {"target_accelerometer", "/targets/satellites/{sat}/accelerometer/a_srf_m_s2", "m/s^2/sqrt(Hz)", "F", "target one-sided ASD of the accelerometer noise's x axis (along the line of sight)"},
    {"target_accelerometer_axes", "/targets/satellites/{sat}/accelerometer/a_srf_axes_m_s2", "m/s^2/sqrt(Hz)", "F x 3", "target one-sided ASD of the accelerometer noise per SRF axis x, y, z (FALLBACK: absent in files written before per-axis budgets: every axis is x's)"},
    {"target_lri", "/targets/lri/range_acceleration_m_s2", "m/s^2/sqrt(Hz)", "F", "target one-sided ASD of the LRI noise"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"sampling_s", "/", "sampling_s", "s", "sampling interval of the series (the orbit's output step); also on each series"},
    {"samples", "/", "samples", "1", "epochs N"},
    {"scenario", "/", "scenario", "", "scenario name"},
    {"orbit_config_sha256", "/", "orbit_config_sha256", "", "config hash of the orbit the series was made for"},
    {"orbit_epoch_utc", "/", "orbit_epoch_utc", "", "epoch of that orbit"},
    {"f_floor_hz", "/targets", "f_floor_hz", "Hz", "below this frequency the shaping filter is flat"},
    {"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& accelerometer = declared(datasets, "accelerometer");
inline constexpr const Dataset& lri = declared(datasets, "lri");
inline constexpr const Dataset& target_frequency_hz = declared(datasets, "target_frequency_hz");
inline constexpr const Dataset& target_accelerometer = declared(datasets, "target_accelerometer");
inline constexpr const Dataset& target_accelerometer_axes = declared(datasets, "target_accelerometer_axes");
inline constexpr const Dataset& target_lri = declared(datasets, "target_lri");
inline constexpr const Attribute& sampling_s = declared(attributes, "sampling_s");
inline constexpr const Attribute& samples = declared(attributes, "samples");
inline constexpr const Attribute& scenario = declared(attributes, "scenario");
inline constexpr const Attribute& orbit_config_sha256 = declared(attributes, "orbit_config_sha256");
inline constexpr const Attribute& orbit_epoch_utc = declared(attributes, "orbit_epoch_utc");
inline constexpr const Attribute& f_floor_hz = declared(attributes, "f_floor_hz");
inline constexpr const Attribute& wall_time_s = declared(attributes, "wall_time_s");
}  // namespace noise

/// The gravity field recovery file (`graceloop gfr`; its one writer: gfr/gfr_file.cpp write_gfr_file).
/// P unknowns, maximum degree L, I iterations, F frequencies, N epochs.
namespace gfr {
inline constexpr Kind kind{"gfr", "graceloop gfr",
                           "the recovered gravity field, its errors per degree, the iterations' stochastic models, "
                           "observations, residuals and normal equations"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"parameter_names", "/parameters/names", "", "P (strings)", "unknowns in the order of /solution/x and /normals"},
    {"parameter_degree", "/parameters/degree", "1", "P (integers)", "degree n of each unknown"},
    {"parameter_order", "/parameters/order", "1", "P (integers)", "order m of each unknown"},
    {"parameter_is_sine", "/parameters/is_sine", "1", "P (integers)", "1 for S_nm, 0 for C_nm"},
    {"solution_x", "/solution/x", "1", "P", "estimated coefficients in /parameters order"},
    {"solution_C", "/solution/C", "1", "(L+1) x (L+1)", "estimated coefficients: C_nm at [n][m], fully normalised; zero where not estimated"},
    {"solution_S", "/solution/S", "1", "(L+1) x (L+1)", "estimated coefficients: S_nm at [n][m], fully normalised; zero where not estimated"},
    {"reference_C", "/reference/C", "1", "(L+1) x (L+1)", "reference field truncated to the recovery degree: C_nm at [n][m], fully normalised; zero where not estimated"},
    {"reference_S", "/reference/S", "1", "(L+1) x (L+1)", "reference field truncated to the recovery degree: S_nm at [n][m], fully normalised; zero where not estimated"},
    {"difference_C", "/difference/C", "1", "(L+1) x (L+1)", "estimated minus reference: C_nm at [n][m], fully normalised; zero where not estimated"},
    {"difference_S", "/difference/S", "1", "(L+1) x (L+1)", "estimated minus reference: S_nm at [n][m], fully normalised; zero where not estimated"},
    {"formal_x", "/solution/formal_x", "1", "P", "formal errors sigma0 sqrt(diag N^-1) in /parameters order (with formal errors)"},
    {"formal_C", "/solution/formal_C", "1", "(L+1) x (L+1)", "formal errors of C_nm at [n][m]"},
    {"formal_S", "/solution/formal_S", "1", "(L+1) x (L+1)", "formal errors of S_nm at [n][m]"},
    {"degree", "/degree_rms/degree", "1", "L+1", "index of the degree-RMS datasets"},
    {"geoid_height_m", "/degree_rms/geoid_height_m", "m", "L+1", "degree RMS of estimated minus reference, times the reference radius (index = degree)"},
    {"formal_geoid_height_m", "/degree_rms/formal_geoid_height_m", "m", "L+1", "degree RMS of the formal errors, times the reference radius (index = degree)"},
    {"reference_geoid_height_m", "/degree_rms/reference_geoid_height_m", "m", "L+1", "degree RMS of the reference field (signal), times the reference radius"},
    {"monthly_signal_geoid_height_m", "/degree_rms/monthly_signal_geoid_height_m", "m", "L+1",
        "time-variable signal reference: degree RMS of the reference model's monthly means minus their mean over the calendar year of the orbit's epoch, "
        "RMS over the 12 months (trend and periodic terms only; a proxy of Leipner et al.'s mean monthly HIS signal; zero above the model's "
        "time-variable degree); only with a time-variable reference"},
    {"sigma0", "/sigma0", "m/s^2", "I", "a-posteriori sigma0 per iteration (iteration 0: P = I)"},
    {"filter_order", "/iterations/filter_order", "1", "I", "order of the decorrelation filter per iteration (0: P = I)"},
    {"redundancy", "/iterations/redundancy", "1", "I", "observations minus unknowns minus arc parameters (sigma0's degrees of freedom)"},
    {"iteration_max_degree", "/iterations/max_degree", "1", "I", "highest degree of each iteration's solution (model_degree before the last)"},
    {"refinement_dx", "/iterations/refinement_dx", "1", "I x refinement_steps", "|dx| of each refinement step [iteration][step] (corrected semi-normal equations); 0 for a step not taken (refinement_tolerance reached); only with refinement_steps > 0"},
    {"stochastic_frequency_hz", "/stochastic/frequency_hz", "Hz", "F", "frequency axis of the stochastic model's spectra"},
    {"model_asd", "/stochastic/model_asd", "m/s^2/sqrt(Hz)", "I x F", "noise ASD the weighting of each iteration assumes: sigma0 times the filter's AR model [iteration][f]"},
    {"residual_asd", "/stochastic/residual_asd", "m/s^2/sqrt(Hz)", "I x F", "Welch ASD of each iteration's post-fit residuals, one Hann segment per arc, averaged in log bins [iteration][f]"},
    {"target_asd", "/stochastic/target_asd", "m/s^2/sqrt(Hz)", "F", "a-priori line-of-sight noise ASD: LRI plus both accelerometers, from the noise file's targets (with a noise file that has them)"},
    {"arc_parameters", "/arc_parameters/values", "m/s^2", "arcs x (arc_polynomial_degree + 1)", "per-arc Legendre polynomial coefficients in time (P_0 bias, P_1 drift over the arc) of the last iteration [arc][j]; only with arc parameters"},
    {"arc_field_x", "/arc_fields/x", "1", "arcs x K", "per-arc low-degree gravity fields of the last iteration (Wiese et al. 2011), coefficients in /arc_fields/names order [arc][k]; their mean is in /solution/x; only with arc_field_degree"},
    {"arc_field_formal_x", "/arc_fields/formal_x", "1", "arcs x K", "formal errors of each arc's field alone, sigma0 sqrt(diag (B^T P B)^-1) (conditional on the span's field) [arc][k]; only with arc_field_degree"},
    {"arc_field_names", "/arc_fields/names", "", "K (strings)", "the per-arc fields' unknowns, degrees min_degree..arc_field_degree in /parameters order; only with arc_field_degree"},
    {"arc_field_start_t_tt_s", "/arc_fields/arc_start_t_tt_s", "s", "arcs", "first epoch of each arc (the orbit's TT seconds since the epoch); only with arc_field_degree"},
    // The observations' epochs: the orbit's time axis, under the orbit's name.
    {"t_tt_s", orbit::t_tt_s.path, orbit::t_tt_s.units, "N", "epochs of the observations (the orbit file's TT seconds since the epoch)"},
    {"reduced_m_s2", "/observations/reduced_m_s2", "m/s^2", "N", "reduced range-acceleration observations l"},
    {"noise_m_s2", "/observations/noise_m_s2", "m/s^2", "N", "noise added to the observations"},
    {"background_m_s2", "/observations/background_m_s2", "m/s^2", "N",
        "what the background models get wrong, added to the observations: the truth's gravitation minus the background's "
        "along the line of sight (gfr.background; written when the background is not the truth)"},
    {"centrifugal_m_s2", "/observations/centrifugal_m_s2", "m/s^2", "N", "centrifugal term rdot_AB . edot_AB (zero for gradient_only)"},
    {"residuals_m_s2", "/residuals/range_acceleration_m_s2", "m/s^2", "N", "post-fit residuals of the last iteration"},
    // A recovery over several pairs (graceloop gfr with --orbit given more than once, gfr.pairs):
    // each pair's part, pair = 1, 2, ... in the order given; the datasets above are the first pair's.
    {"pair_reduced_m_s2", "/pairs/{pair}/reduced_m_s2", "m/s^2", "N", "the pair's reduced observations l (several pairs)"},
    {"pair_noise_m_s2", "/pairs/{pair}/noise_m_s2", "m/s^2", "N", "noise added to the pair's observations (several pairs)"},
    {"pair_residuals_m_s2", "/pairs/{pair}/residuals_m_s2", "m/s^2", "N", "the pair's post-fit residuals of the last iteration (several pairs)"},
    {"pair_sigma0", "/pairs/{pair}/sigma0_m_s2", "m/s^2", "I",
        "the pair's own sigma0 per iteration: its v^T P v over its observations, arc parameters and share of the unknowns (several pairs)"},
    {"pair_weight", "/pairs/{pair}/weight", "1", "I",
        "the pair's weight in each iteration's normal equations, relative to the first pair's: sigma0_1^2/sigma0_k^2 of the iteration before, 1 in iteration 0 (several pairs)"},
    {"normals_N", "/normals/N", "(m/s^2)^-2", "P x P", "A^T P A of the last iteration; upper triangle valid, lower triangle zero (symmetric)"},
    {"normals_w", "/normals/w", "(m/s^2)^-1", "P", "A^T P l of the last iteration"},
    {"normals_lPl", "/normals/lPl", "1", "1", "l^T P l of the last iteration"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"functional_model", "/", "functional_model", "", "functional model of the observations"},
    {"min_degree", "/", "min_degree", "1", "lowest estimated degree"},
    {"max_degree", "/", "max_degree", "1", "highest estimated degree L"},
    {"gm_m3_s2", "/", "gm_m3_s2", "m^3/s^2", "GM of the reference field"},
    {"radius_m", "/", "radius_m", "m", "reference radius of the field"},
    {"ranks", "/", "ranks", "1", "MPI ranks of the recovery"},
    {"refinement_steps", "/", "refinement_steps", "1", "refinement steps per iteration"},
    {"stochastic_model", "/", "stochastic_model", "", "stochastic model of the weighting"},
    {"arc_polynomial_degree", "/", "arc_polynomial_degree", "1", "degree of the per-arc polynomials (-1: none)"},
    {"arc_field_degree", "/", "arc_field_degree", "1", "highest degree of the per-arc gravity fields: degrees min_degree..it of /solution/x are the arcs' mean (only with arc_field_degree)"},
    {"signal_year", "/degree_rms/monthly_signal_geoid_height_m", "year", "1", "calendar year of the time-variable signal proxy"},
    {"reference_field", "/", "reference_field", "", "the reference gravity field file"},
    {"reference_time", "/", "reference_time", "", "how the reference field follows time"},
    {"reference_tide_system", "/", "reference_tide_system", "", "tide system of the reference field (its ICGEM header), and so of the solution"},
    {"orbit_file", "/", "orbit_file", "", "the orbit file"},
    {"pair_orbit_file", "/pairs/{pair}", "orbit_file", "", "the pair's orbit file (several pairs)"},
    {"pair_noise_file", "/pairs/{pair}", "noise_file", "", "the pair's noise file (several pairs)"},
    {"pairs", "/", "pairs", "1", "number of pairs whose observations the recovery combines"},
    {"background", "/", "background", "", "what the observations were reduced by (gfr.background): the truth, or how the background differs from it"},
    {"aliasing", "/", "aliasing", "", "what aliases, in short: none (background = truth), else the background's own kinds and his (time-variable field at its mean), e.g. ocean_tides_his"},
    {"noise_file", "/", "noise_file", "", "the noise file, or none (noise-free)"},
    {"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& parameter_names = declared(datasets, "parameter_names");
inline constexpr const Dataset& parameter_degree = declared(datasets, "parameter_degree");
inline constexpr const Dataset& parameter_order = declared(datasets, "parameter_order");
inline constexpr const Dataset& parameter_is_sine = declared(datasets, "parameter_is_sine");
inline constexpr const Dataset& solution_x = declared(datasets, "solution_x");
inline constexpr const Dataset& solution_C = declared(datasets, "solution_C");
inline constexpr const Dataset& solution_S = declared(datasets, "solution_S");
inline constexpr const Dataset& reference_C = declared(datasets, "reference_C");
inline constexpr const Dataset& reference_S = declared(datasets, "reference_S");
inline constexpr const Dataset& difference_C = declared(datasets, "difference_C");
inline constexpr const Dataset& difference_S = declared(datasets, "difference_S");
inline constexpr const Dataset& formal_x = declared(datasets, "formal_x");
inline constexpr const Dataset& formal_C = declared(datasets, "formal_C");
inline constexpr const Dataset& formal_S = declared(datasets, "formal_S");
inline constexpr const Dataset& degree = declared(datasets, "degree");
inline constexpr const Dataset& geoid_height_m = declared(datasets, "geoid_height_m");
inline constexpr const Dataset& formal_geoid_height_m = declared(datasets, "formal_geoid_height_m");
inline constexpr const Dataset& reference_geoid_height_m = declared(datasets, "reference_geoid_height_m");
inline constexpr const Dataset& monthly_signal_geoid_height_m = declared(datasets, "monthly_signal_geoid_height_m");
inline constexpr const Dataset& sigma0 = declared(datasets, "sigma0");
inline constexpr const Dataset& filter_order = declared(datasets, "filter_order");
inline constexpr const Dataset& redundancy = declared(datasets, "redundancy");
inline constexpr const Dataset& iteration_max_degree = declared(datasets, "iteration_max_degree");
inline constexpr const Dataset& refinement_dx = declared(datasets, "refinement_dx");
inline constexpr const Dataset& stochastic_frequency_hz = declared(datasets, "stochastic_frequency_hz");
inline constexpr const Dataset& model_asd = declared(datasets, "model_asd");
inline constexpr const Dataset& residual_asd = declared(datasets, "residual_asd");
inline constexpr const Dataset& target_asd = declared(datasets, "target_asd");
inline constexpr const Dataset& arc_parameters = declared(datasets, "arc_parameters");
inline constexpr const Dataset& arc_field_x = declared(datasets, "arc_field_x");
inline constexpr const Dataset& arc_field_formal_x = declared(datasets, "arc_field_formal_x");
inline constexpr const Dataset& arc_field_names = declared(datasets, "arc_field_names");
inline constexpr const Dataset& arc_field_start_t_tt_s = declared(datasets, "arc_field_start_t_tt_s");
inline constexpr const Dataset& t_tt_s = declared(datasets, "t_tt_s");
inline constexpr const Dataset& reduced_m_s2 = declared(datasets, "reduced_m_s2");
inline constexpr const Dataset& noise_m_s2 = declared(datasets, "noise_m_s2");
inline constexpr const Dataset& background_m_s2 = declared(datasets, "background_m_s2");
inline constexpr const Dataset& centrifugal_m_s2 = declared(datasets, "centrifugal_m_s2");
inline constexpr const Dataset& residuals_m_s2 = declared(datasets, "residuals_m_s2");
inline constexpr const Dataset& pair_reduced_m_s2 = declared(datasets, "pair_reduced_m_s2");
inline constexpr const Dataset& pair_noise_m_s2 = declared(datasets, "pair_noise_m_s2");
inline constexpr const Dataset& pair_residuals_m_s2 = declared(datasets, "pair_residuals_m_s2");
inline constexpr const Dataset& pair_sigma0 = declared(datasets, "pair_sigma0");
inline constexpr const Dataset& pair_weight = declared(datasets, "pair_weight");
inline constexpr const Dataset& normals_N = declared(datasets, "normals_N");
inline constexpr const Dataset& normals_w = declared(datasets, "normals_w");
inline constexpr const Dataset& normals_lPl = declared(datasets, "normals_lPl");
inline constexpr const Attribute& functional_model = declared(attributes, "functional_model");
inline constexpr const Attribute& min_degree = declared(attributes, "min_degree");
inline constexpr const Attribute& max_degree = declared(attributes, "max_degree");
inline constexpr const Attribute& gm_m3_s2 = declared(attributes, "gm_m3_s2");
inline constexpr const Attribute& radius_m = declared(attributes, "radius_m");
inline constexpr const Attribute& ranks = declared(attributes, "ranks");
inline constexpr const Attribute& refinement_steps = declared(attributes, "refinement_steps");
inline constexpr const Attribute& stochastic_model = declared(attributes, "stochastic_model");
inline constexpr const Attribute& arc_polynomial_degree = declared(attributes, "arc_polynomial_degree");
inline constexpr const Attribute& arc_field_degree = declared(attributes, "arc_field_degree");
inline constexpr const Attribute& signal_year = declared(attributes, "signal_year");
inline constexpr const Attribute& reference_field = declared(attributes, "reference_field");
inline constexpr const Attribute& reference_time = declared(attributes, "reference_time");
inline constexpr const Attribute& reference_tide_system = declared(attributes, "reference_tide_system");
inline constexpr const Attribute& orbit_file = declared(attributes, "orbit_file");
inline constexpr const Attribute& pair_orbit_file = declared(attributes, "pair_orbit_file");
inline constexpr const Attribute& pair_noise_file = declared(attributes, "pair_noise_file");
inline constexpr const Attribute& pairs = declared(attributes, "pairs");
inline constexpr const Attribute& background = declared(attributes, "background");
inline constexpr const Attribute& aliasing = declared(attributes, "aliasing");
inline constexpr const Attribute& noise_file = declared(attributes, "noise_file");
inline constexpr const Attribute& wall_time_s = declared(attributes, "wall_time_s");
}  // namespace gfr

/// The noise budget file (`graceloop noise budget`, apps/cmd_noise.cpp). F frequencies; the
/// /lri group only with --lri.
namespace noise_budget {
inline constexpr Kind kind{"noise_budget", "graceloop noise budget",
                           "the SGRS noise budget's ASD and its components over a log frequency axis, with the orbit conditions "
                           "it was evaluated at; with --lri the LRI's range and range-acceleration ASD"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"frequency_hz", "/frequency_hz", "Hz", "F", "log frequency axis"},
    {"sgrs_total_asd", "/sgrs/total_asd", "m/s^2/sqrt(Hz)", "F", "root sum of squares of the components on the x axis (along the line of sight)"},
    {"sgrs_axis_total_asd", "/sgrs/axis_total_asd", "m/s^2/sqrt(Hz)", "F x 3", "root sum of squares of the components on each SRF axis x, y, z"},
    {"sgrs_component", "/sgrs/components/{component}", "m/s^2/sqrt(Hz)", "F", "ASD of one component (a name of /sgrs/component_names; description: its source)"},
    {"sgrs_component_names", "/sgrs/component_names", "", "components (strings)", "component names, in budget order"},
    {"sgrs_component_sources", "/sgrs/component_sources", "", "components (strings)", "source of each component"},
    {"lri_range_asd", "/lri/range_asd", "m/sqrt(Hz)", "F", "LRI range noise"},
    {"lri_range_acceleration_asd", "/lri/range_acceleration_asd", "m/s^2/sqrt(Hz)", "F", "(2 pi f)^2 range noise"},
    {"lri_component", "/lri/components/{component}", "m/sqrt(Hz)", "F", "LRI range noise of one component (description: its source)"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"drag_m_s2", "/sgrs", "drag_m_s2", "m/s^2", "drag acceleration the actuation balances"},
    {"actuation_voltage_v", "/sgrs", "actuation_voltage_v", "V", "actuation voltage against that drag"},
    {"electrostatic_stiffness_s2", "/sgrs", "electrostatic_stiffness_s2", "1/s^2", "electrostatic stiffness at that voltage"},
    {"area_m2", "/sgrs", "area_m2", "m^2", "cross-sectional area of the orbit conditions"},
    {"c_d", "/sgrs", "c_d", "1", "drag coefficient of the orbit conditions"},
    {"density_kg_m3", "/sgrs", "density_kg_m3", "kg/m^3", "air density of the orbit conditions"},
    {"height_m", "/sgrs", "height_m", "m", "height of the orbit conditions"},
    {"mass_kg", "/sgrs", "mass_kg", "kg", "satellite mass of the orbit conditions"},
    {"separation_m", "/lri", "separation_m", "m", "inter-satellite distance of the LRI noise"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& frequency_hz = declared(datasets, "frequency_hz");
inline constexpr const Dataset& sgrs_total_asd = declared(datasets, "sgrs_total_asd");
inline constexpr const Dataset& sgrs_axis_total_asd = declared(datasets, "sgrs_axis_total_asd");
inline constexpr const Dataset& sgrs_component = declared(datasets, "sgrs_component");
inline constexpr const Dataset& sgrs_component_names = declared(datasets, "sgrs_component_names");
inline constexpr const Dataset& sgrs_component_sources = declared(datasets, "sgrs_component_sources");
inline constexpr const Dataset& lri_range_asd = declared(datasets, "lri_range_asd");
inline constexpr const Dataset& lri_range_acceleration_asd = declared(datasets, "lri_range_acceleration_asd");
inline constexpr const Dataset& lri_component = declared(datasets, "lri_component");
inline constexpr const Attribute& drag_m_s2 = declared(attributes, "drag_m_s2");
inline constexpr const Attribute& actuation_voltage_v = declared(attributes, "actuation_voltage_v");
inline constexpr const Attribute& electrostatic_stiffness_s2 = declared(attributes, "electrostatic_stiffness_s2");
inline constexpr const Attribute& area_m2 = declared(attributes, "area_m2");
inline constexpr const Attribute& c_d = declared(attributes, "c_d");
inline constexpr const Attribute& density_kg_m3 = declared(attributes, "density_kg_m3");
inline constexpr const Attribute& height_m = declared(attributes, "height_m");
inline constexpr const Attribute& mass_kg = declared(attributes, "mass_kg");
inline constexpr const Attribute& separation_m = declared(attributes, "separation_m");
}  // namespace noise_budget

/// The spectrum file (`graceloop spectrum`, apps/cmd_spectrum.cpp): F frequencies; U stands
/// for the units of the input dataset ("1" when it has none).
namespace spectrum {
inline constexpr Kind kind{"spectrum", "graceloop spectrum",
                           "LPSD or Welch spectral density of a series of an HDF5 file, one column per column of the input"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"frequency_hz", "/frequency_hz", "Hz", "F", "Fourier frequencies"},
    {"asd", "/asd", "U/sqrt(Hz)", "F (x columns)", "one-sided amplitude spectral density (column per input column)"},
    {"psd", "/psd", "(U)^2/Hz", "F (x columns)", "one-sided power spectral density"},
    {"segment_length", "/segment_length", "1", "F (integers)", "samples per segment"},
    {"averages", "/averages", "1", "F (integers)", "segments averaged"},
    {"enbw_hz", "/enbw_hz", "Hz", "F", "equivalent noise bandwidth of the segment window"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"method", "/", "method", "", "lpsd or welch"},
    {"input", "/", "input", "", "the series, FILE:/dataset"},
    {"sampling_s", "/", "sampling_s", "s", "sampling interval of the series"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& frequency_hz = declared(datasets, "frequency_hz");
inline constexpr const Dataset& asd = declared(datasets, "asd");
inline constexpr const Dataset& psd = declared(datasets, "psd");
inline constexpr const Dataset& segment_length = declared(datasets, "segment_length");
inline constexpr const Dataset& averages = declared(datasets, "averages");
inline constexpr const Dataset& enbw_hz = declared(datasets, "enbw_hz");
inline constexpr const Attribute& method = declared(attributes, "method");
inline constexpr const Attribute& input = declared(attributes, "input");
inline constexpr const Attribute& sampling_s = declared(attributes, "sampling_s");
}  // namespace spectrum

/// The Monte Carlo summary (`graceloop montecarlo`, apps/cmd_montecarlo.cpp): one group per
/// stochastic model, `{model}` a name of /models; L the maximum degree, K realisations.
namespace montecarlo {
inline constexpr Kind kind{"montecarlo", "graceloop montecarlo",
                           "per stochastic model, the Monte-Carlo RMS of the true errors per degree over K noise realisations "
                           "against the formal errors"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"models", "/models", "", "models (strings)", "stochastic models, one group each"},
    {"degree", "/{model}/degree", "1", "L+1", "index of the per-degree datasets"},
    {"true_geoid_height_m", "/{model}/true_geoid_height_m", "m", "L+1", "Monte-Carlo RMS over the realisations of the true-error degree RMS (zero below the lowest estimated degree)"},
    {"formal_geoid_height_m", "/{model}/formal_geoid_height_m", "m", "L+1", "RMS over the realisations of the formal-error degree RMS"},
    {"formal_over_true", "/{model}/formal_over_true", "1", "L+1", "formal / Monte-Carlo true degree RMS (1: the formal errors tell the truth)"},
    {"sigma0", "/{model}/sigma0", "m/s^2", "K", "last-iteration sigma0 of each realisation"},
    {"pooled_true_over_formal", "/{model}/pooled_true_over_formal", "1", "1", "RMS of true error / formal error over all coefficients and realisations"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"realisations", "/", "realisations", "1", "number K of noise realisations"},
    {"orbit_file", "/", "orbit_file", "", "the orbit file every realisation was made for"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& models = declared(datasets, "models");
inline constexpr const Dataset& degree = declared(datasets, "degree");
inline constexpr const Dataset& true_geoid_height_m = declared(datasets, "true_geoid_height_m");
inline constexpr const Dataset& formal_geoid_height_m = declared(datasets, "formal_geoid_height_m");
inline constexpr const Dataset& formal_over_true = declared(datasets, "formal_over_true");
inline constexpr const Dataset& sigma0 = declared(datasets, "sigma0");
inline constexpr const Dataset& pooled_true_over_formal = declared(datasets, "pooled_true_over_formal");
inline constexpr const Attribute& realisations = declared(attributes, "realisations");
inline constexpr const Attribute& orbit_file = declared(attributes, "orbit_file");
}  // namespace montecarlo

/// The lifetime file (`graceloop lifetime`, lib/lifetime/lifetime.cpp).
namespace lifetime {
inline constexpr Kind kind{"lifetime", "graceloop lifetime",
                           "per satellite, the mean height per revolution until the floor, the end and its reason, and the "
                           "lifetime's sensitivity to c_D"};
inline constexpr auto datasets = std::to_array<Dataset>({
    {"revolution_t_s", "/satellites/{sat}/revolution_t_s", "s", "R", "middle of each complete revolution (node to node), TT s since the epoch"},
    {"mean_height_m", "/satellites/{sat}/mean_height_m", "m", "R", "mean geodetic height over the revolution (GRS80), at the nominal c_D"},
    {"c_d", "/satellites/{sat}/c_d", "1", "1", "the nominal drag coefficient"},
    {"end_t_s", "/satellites/{sat}/end_t_s", "s", "1", "when the run ended (TT s since the epoch)"},
    {"years", "/satellites/{sat}/years", "a", "1", "lifetime: end_t_s in Julian years of 365.25 d"},
    {"propellant_used_kg", "/satellites/{sat}/propellant_used_kg", "kg", "1", "propellant the drag compensation used (0 when free)"},
    {"mean_thrust_N", "/satellites/{sat}/mean_thrust_N", "N", "1", "mean thrust of the drag compensation over the lifetime (0 when free)"},
    {"sensitivity_c_d_factor", "/satellites/{sat}/sensitivity_c_d_factor", "1", "K", "the factors on c_D of the sensitivity runs"},
    {"sensitivity_years", "/satellites/{sat}/sensitivity_years", "a", "K", "lifetime at each of those c_D"},
});
inline constexpr auto attributes = std::to_array<Attribute>({
    {"reason", "/satellites/{sat}", "reason", "", "why the run ended: floor (mean height below the floor), max_years, or propellant (the drag compensation's tank is empty)"},
    {"end_utc", "/satellites/{sat}", "end_utc", "", "the end, ISO 8601 UTC"},
    {"sensitivity_reasons", "/satellites/{sat}", "sensitivity_reasons", "", "the reasons of the sensitivity runs, comma separated"},
    {"floor_height_m", "/", "floor_height_m", "m", "the floor of the mean height"},
    {"max_years", "/", "max_years", "a", "the longest run"},
    {"step_s", "/", "step_s", "s", "the propagator's step"},
    {"gravity_degree", "/", "gravity_degree", "1", "degree and order of the field the propagator used"},
    {"scenario", "/", "scenario", "", "scenario name"},
    {"wall_time_s", "/", "wall_time_s", "s", "wall time of the runs, summed over them"},
});

// The declarations by name (declared(): a key not declared above does not compile).
inline constexpr const Dataset& revolution_t_s = declared(datasets, "revolution_t_s");
inline constexpr const Dataset& mean_height_m = declared(datasets, "mean_height_m");
inline constexpr const Dataset& c_d = declared(datasets, "c_d");
inline constexpr const Dataset& end_t_s = declared(datasets, "end_t_s");
inline constexpr const Dataset& years = declared(datasets, "years");
inline constexpr const Dataset& propellant_used_kg = declared(datasets, "propellant_used_kg");
inline constexpr const Dataset& mean_thrust_N = declared(datasets, "mean_thrust_N");
inline constexpr const Dataset& sensitivity_c_d_factor = declared(datasets, "sensitivity_c_d_factor");
inline constexpr const Dataset& sensitivity_years = declared(datasets, "sensitivity_years");
inline constexpr const Attribute& reason = declared(attributes, "reason");
inline constexpr const Attribute& end_utc = declared(attributes, "end_utc");
inline constexpr const Attribute& sensitivity_reasons = declared(attributes, "sensitivity_reasons");
inline constexpr const Attribute& floor_height_m = declared(attributes, "floor_height_m");
inline constexpr const Attribute& max_years = declared(attributes, "max_years");
inline constexpr const Attribute& step_s = declared(attributes, "step_s");
inline constexpr const Attribute& gravity_degree = declared(attributes, "gravity_degree");
inline constexpr const Attribute& scenario = declared(attributes, "scenario");
inline constexpr const Attribute& wall_time_s = declared(attributes, "wall_time_s");
}  // namespace lifetime

/// One file or folder of a campaign's run directory (`graceloop run -o RUN`): its path
/// relative to RUN (`scope` "run") or to the scenario's folder RUN/<scenario> (`scope`
/// "scenario"). A path with `{shape}` and `{hash12}` is a pattern: the lut stage's statement
/// (lut_tables) names the actual table of each satellite.
struct RunEntry {
  const char* key;
  const char* scope;
  const char* path;
  const char* produced_by;
  const char* description;
};

/// The run directory (docs/campaign.md): every stage and the report find their files here.
namespace run {
/// All entries, in pipeline order.
inline constexpr auto entries = std::to_array<RunEntry>({
    {"campaign", "run", "campaign.yaml", "graceloop run", "the campaign as read, defaults filled in"},
    {"scenario", "scenario", "scenario.yaml", "graceloop run", "the scenario with the campaign's overrides merged in"},
    {"lock", "scenario", ".lock", "graceloop run", "held while a run works in the folder (who holds it, inside)"},
    {"lut_table", "scenario", "lut/{shape}-{hash12}.h5", "lut stage", "force table of a shape (kind lut); hash12: the first 12 hex digits of its identity"},
    {"lut_tables", "scenario", "lut/tables.yaml", "lut stage", "the lut stage's statement: satellite -> {shape, table, identity}; the orbit stage and the report take the tables from it"},
    {"orbit", "scenario", "orbit.h5", "orbit stage", "kind orbit"},
    {"orbit_checkpoint", "scenario", "orbit.h5.ckpt", "orbit stage", "daily checkpoint while the orbit runs (removed when complete)"},
    {"noise", "scenario", "noise.h5", "noise stage", "kind noise"},
    {"lifetime", "scenario", "lifetime.h5", "lifetime stage", "kind lifetime (a stage a campaign names in its stages)"},
    {"lifetime_parts", "scenario", "lifetime.h5.parts", "lifetime stage", "folder: the finished runs while the stage works (removed when complete)"},
    {"gfr", "scenario", "gfr.h5", "gfr stage", "kind gfr"},
    {"report", "run", "report", "report stage", "folder: index.html, the PNG figures, summary.csv and summary.json"},
    {"slurm_logs", "run", "logs", "graceloop slurm", "folder: the Slurm jobs' logs (prepare_<job>_<task>.log, gfr_..., report_...)"},
});

// The entries by name (declared(): a key not declared above does not compile).
inline constexpr const RunEntry& campaign = declared(entries, "campaign");
inline constexpr const RunEntry& scenario = declared(entries, "scenario");
inline constexpr const RunEntry& lock = declared(entries, "lock");
inline constexpr const RunEntry& lut_table = declared(entries, "lut_table");
inline constexpr const RunEntry& lut_tables = declared(entries, "lut_tables");
inline constexpr const RunEntry& orbit = declared(entries, "orbit");
inline constexpr const RunEntry& orbit_checkpoint = declared(entries, "orbit_checkpoint");
inline constexpr const RunEntry& noise = declared(entries, "noise");
inline constexpr const RunEntry& lifetime = declared(entries, "lifetime");
inline constexpr const RunEntry& lifetime_parts = declared(entries, "lifetime_parts");
inline constexpr const RunEntry& gfr = declared(entries, "gfr");
inline constexpr const RunEntry& report = declared(entries, "report");
inline constexpr const RunEntry& slurm_logs = declared(entries, "slurm_logs");
}  // namespace run

}  // namespace graceloop::layout
