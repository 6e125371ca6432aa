// The layout of every HDF5 file graceloop writes, declared once: for each file kind (orbit,
// noise, lut, gfr) its datasets and attributes with path, units, shape and a one-line
// description; and the names of a campaign's run directory (layout::run). Writers and readers name a dataset by its constant here (layout::orbit::t_tt_s),
// so that a rename breaks the build of each of them; `graceloop layout` prints the
// declarations (docs/layout.md and tools/layout.json, which the Python tools read, are
// generated from it). Every file carries the root attributes `layout_version` and
// `content_sha256` (io::Writer).
//
// A path with `{sat}` repeats per satellite (A, B): layout::at(entry, "A") gives the path.
#pragma once

#include <array>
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

/// `d.path` with `{sat}` replaced by `satellite`.
std::string at(const Dataset& d, std::string_view satellite);
/// A path (e.g. an Attribute's object) with `{sat}` replaced by `satellite`.
std::string at(std::string_view path, std::string_view satellite);
/// `d.path`; PreconditionError when the path repeats per satellite (use at()).
std::string path(const Dataset& d);

/// One file kind and everything declared for it.
struct FileKind {
  std::string name;         ///< orbit, noise, lut, gfr
  std::string produced_by;  ///< the command that writes it
  std::string description;
  std::vector<const Dataset*> datasets;
  std::vector<const Attribute*> attributes;
};

/// All file kinds, in pipeline order.
const std::vector<FileKind>& kinds();
/// The kind called `name`; PreconditionError when there is none.
const FileKind& kind(std::string_view name);

/// The declarations as JSON: {"layout_version": N, "content_attribute": NAME, "kinds": {NAME: {"datasets": {KEY:
/// {path, units, shape, description, width}}, "attributes": {KEY: {object, name, units,
/// description}}}}, "run_directory": {KEY: {scope, path, produced_by, description}}} (the
/// format tools/layout.json has).
std::string json();
/// The declarations of one kind (all when empty) as Markdown tables (docs/layout.md).
std::string markdown(const std::string& kind = "");

/// The force lookup table (`graceloop lut`, geometry/lut.cpp): n_theta x n_phi directions d.
namespace lut {
inline constexpr Dataset theta_rad{"theta_rad", "/theta_rad", "rad", "n_theta", "polar angle of the direction from +Z (nadir) of the SRF"};
inline constexpr Dataset phi_rad{"phi_rad", "/phi_rad", "rad", "n_phi", "azimuth of the direction from +X towards +Y of the SRF (periodic)"};
inline constexpr Dataset projected_area{"projected_area", "/projected_area_m2", "m^2", "n_theta x n_phi", "shadow-aware projected area seen from d"};
inline constexpr Dataset drag_force{"drag_force", "/drag/force_coefficient_m2", "m^2", "n_theta x n_phi x 3", "drag force per unit 1/2 rho v^2 c_D, SRF components, d = velocity direction"};
inline constexpr Dataset drag_torque{"drag_torque", "/drag/torque_coefficient_m3", "m^3", "n_theta x n_phi x 3", "drag torque about the centre of mass per unit 1/2 rho v^2 c_D, SRF components"};
inline constexpr Dataset srp_force{"srp_force", "/srp/force_coefficient_m2", "m^2", "n_theta x n_phi x 3", "SRP force per unit P, SRF components, d = direction to the Sun"};
inline constexpr Dataset srp_torque{"srp_torque", "/srp/torque_coefficient_m3", "m^3", "n_theta x n_phi x 3", "SRP torque about the centre of mass per unit P, SRF components"};
inline constexpr Dataset mass{"mass", "/shape/mass_kg", "kg", "1", "satellite mass"};
inline constexpr Dataset center_of_mass{"center_of_mass", "/shape/center_of_mass_m", "m", "3", "centre of mass in the SRF (torque reference point)"};
inline constexpr Dataset inertia{"inertia", "/shape/inertia_kg_m2", "kg m^2", "3 x 3", "inertia tensor about the centre of mass, SRF axes (symmetric)"};
inline constexpr Dataset drag_coefficient{"drag_coefficient", "/shape/drag_coefficient", "1", "1", "c_D given with the shape (0: none)"};
inline constexpr Dataset triangles{"triangles", "/shape/triangles_m", "m", "triangles x 3 x 3", "ray-tracing triangles: vertex, coordinate (SRF)"};
inline constexpr Dataset triangle_facet{"triangle_facet", "/shape/triangle_facet", "1", "triangles (integers)", "facet index of each triangle"};
inline constexpr Dataset facet_names{"facet_names", "/shape/facet_names", "", "facets (strings)", "facet names in input order"};

inline constexpr Attribute format{"format", "/", "format", "", "file format tag of the force lookup table"};
inline constexpr Attribute shape_name{"shape_name", "/", "shape_name", "", "name of the shape"};
inline constexpr Attribute direction_convention{"direction_convention", "/", "direction_convention", "", "how d is parametrised"};
inline constexpr Attribute drag_convention{"drag_convention", "/", "drag_convention", "", "what the drag coefficients multiply"};
inline constexpr Attribute srp_convention{"srp_convention", "/", "srp_convention", "", "what the SRP coefficients multiply"};
inline constexpr Attribute grid{"grid", "/", "grid", "", "the direction grid and the array order"};
inline constexpr Attribute resolution_deg{"resolution_deg", "/", "resolution_deg", "deg", "grid step h"};
inline constexpr Attribute sample_spacing_m{"sample_spacing_m", "/", "sample_spacing_m", "m", "ray spacing of the ray tracing"};
inline constexpr Attribute wall_time_s{"wall_time_s", "/", "wall_time_s", "s", "wall time of the table's build"};
}  // namespace lut

/// The orbit file (`graceloop orbit`, lib/dynamics/output.cpp).
namespace orbit {
/// The satellites of an orbit file, the values of `{sat}`: the leading A and the trailing B.
inline constexpr std::array<const char*, 2> satellites{"A", "B"};
inline constexpr Dataset t_tt_s{"t_tt_s", "/time/t_tt_s", "s", "N", "TT seconds since the epoch (the integrator's time variable)"};
inline constexpr Dataset mjd_tt{"mjd_tt", "/time/mjd_tt", "d", "N", "Modified Julian Date, TT"};
inline constexpr Dataset mjd_utc{"mjd_utc", "/time/mjd_utc", "d", "N", "Modified Julian Date, UTC, with each epoch's TAI-UTC (on a day with a leap second ERFA's quasi-MJD: its 86401 s span one day)"};
inline constexpr Dataset tai_minus_utc_s{"tai_minus_utc_s", "/time/tai_minus_utc_s", "s", "N", "TAI-UTC at each epoch (leap seconds: ERFA's table)"};

// Per-satellite series, in the order of the orbit stage's rows (dynamics/output.hpp pack()).
inline constexpr Dataset r_gcrf_m{"r_gcrf_m", "/satellites/{sat}/r_gcrf_m", "m", "N x 3", "position, GCRF", 3};
inline constexpr Dataset v_gcrf_m_s{"v_gcrf_m_s", "/satellites/{sat}/v_gcrf_m_s", "m/s", "N x 3", "velocity, GCRF", 3};
inline constexpr Dataset r_itrf_m{"r_itrf_m", "/satellites/{sat}/r_itrf_m", "m", "N x 3", "position, ITRF", 3};
inline constexpr Dataset v_itrf_m_s{"v_itrf_m_s", "/satellites/{sat}/v_itrf_m_s", "m/s", "N x 3", "velocity, ITRF (relative to the rotating Earth)", 3};
inline constexpr Dataset q_srf_gcrf{"q_srf_gcrf", "/satellites/{sat}/q_srf_gcrf", "1", "N x 4", "attitude quaternion (w, x, y, z), rotation matrix R_srf_gcrf", 4};
inline constexpr Dataset omega_srf_rad_s{"omega_srf_rad_s", "/satellites/{sat}/omega_srf_rad_s", "rad/s", "N x 3", "angular velocity w.r.t. GCRF, SRF axes", 3};
inline constexpr Dataset a_drag_srf_m_s2{"a_drag_srf_m_s2", "/satellites/{sat}/a_drag_srf_m_s2", "m/s^2", "N x 3", "drag acceleration, SRF", 3};
inline constexpr Dataset a_srp_srf_m_s2{"a_srp_srf_m_s2", "/satellites/{sat}/a_srp_srf_m_s2", "m/s^2", "N x 3", "solar radiation pressure acceleration, SRF", 3};
inline constexpr Dataset torque_control_srf_N_m{"torque_control_srf_N_m", "/satellites/{sat}/torque_control_srf_N_m", "N m", "N x 3", "control (wheel) torque on the body, SRF (held from this time for one controller period)", 3};
inline constexpr Dataset torque_drag_srf_N_m{"torque_drag_srf_N_m", "/satellites/{sat}/torque_drag_srf_N_m", "N m", "N x 3", "drag torque about the centre of mass, SRF", 3};
inline constexpr Dataset torque_srp_srf_N_m{"torque_srp_srf_N_m", "/satellites/{sat}/torque_srp_srf_N_m", "N m", "N x 3", "SRP torque about the centre of mass, SRF", 3};
inline constexpr Dataset torque_gravity_gradient_srf_N_m{"torque_gravity_gradient_srf_N_m", "/satellites/{sat}/torque_gravity_gradient_srf_N_m", "N m", "N x 3", "gravity-gradient torque (point-mass Earth), SRF", 3};
inline constexpr Dataset wheel_momentum_srf_N_m_s{"wheel_momentum_srf_N_m_s", "/satellites/{sat}/wheel_momentum_srf_N_m_s", "N m s", "N x 3", "accumulated wheel angular momentum, SRF", 3};
inline constexpr Dataset wheel_unloadings{"wheel_unloadings", "/satellites/{sat}/wheel_unloadings", "1", "N", "number of wheel momentum dumps so far (attitude.unload_threshold_N_m_s)"};
inline constexpr Dataset pointing_error_srf_rad{"pointing_error_srf_rad", "/satellites/{sat}/pointing_error_srf_rad", "rad", "N x 3", "rotation from the LoS reference to the body attitude (rotation vector, SRF)", 3};
inline constexpr Dataset density_kg_m3{"density_kg_m3", "/satellites/{sat}/density_kg_m3", "kg/m^3", "N", "air density (0 when drag is off)"};
inline constexpr Dataset latitude_rad{"latitude_rad", "/satellites/{sat}/latitude_rad", "rad", "N", "geodetic latitude, GRS80"};
inline constexpr Dataset longitude_rad{"longitude_rad", "/satellites/{sat}/longitude_rad", "rad", "N", "geodetic longitude (east), GRS80"};
inline constexpr Dataset height_m{"height_m", "/satellites/{sat}/height_m", "m", "N", "geodetic height, GRS80"};
inline constexpr Dataset cross_section_area_m2{"cross_section_area_m2", "/satellites/{sat}/cross_section_area_m2", "m^2", "N", "projected area along the relative wind"};
inline constexpr Dataset sunlight_fraction{"sunlight_fraction", "/satellites/{sat}/sunlight_fraction", "1", "N", "fraction of the solar disc visible (1 sunlit, 0 umbra)"};
inline constexpr Dataset eclipse{"eclipse", "/satellites/{sat}/eclipse", "1", "N", "eclipse flag: 1 when in (partial) shadow, else 0"};

/// The per-satellite series in row order.
const std::vector<const Dataset*>& row_columns();

inline constexpr Dataset mass_kg{"mass_kg", "/satellites/{sat}/mass_kg", "kg", "1", "satellite mass"};
inline constexpr Dataset c_d{"c_d", "/satellites/{sat}/c_d", "1", "1", "drag coefficient"};
inline constexpr Dataset inertia_kg_m2{"inertia_kg_m2", "/satellites/{sat}/inertia_kg_m2", "kg m^2", "3 x 3", "inertia tensor about the centre of mass, SRF"};

inline constexpr Dataset revolution_start_t_s{"revolution_start_t_s", "/diagnostics/{sat}/revolution_start_t_s", "s", "revolutions", "ascending node starting each complete revolution (TT s since epoch)"};
inline constexpr Dataset revolution_end_t_s{"revolution_end_t_s", "/diagnostics/{sat}/revolution_end_t_s", "s", "revolutions", "next ascending node"};
inline constexpr Dataset max_height_m{"max_height_m", "/diagnostics/{sat}/max_height_m", "m", "revolutions", "maximum geodetic height per revolution (node to node)"};
inline constexpr Dataset max_height_t_s{"max_height_t_s", "/diagnostics/{sat}/max_height_t_s", "s", "revolutions", "time of the maximum height"};
inline constexpr Dataset mean_cross_section_area_m2{"mean_cross_section_area_m2", "/diagnostics/{sat}/mean_cross_section_area_m2", "m^2", "1", "mean cross-sectional area over the run (monthly mean for a month)"};
inline constexpr Dataset max_wheel_momentum_N_m_s{"max_wheel_momentum_N_m_s", "/diagnostics/{sat}/max_wheel_momentum_N_m_s", "N m s", "1", "largest |accumulated wheel momentum|"};
inline constexpr Dataset total_wheel_unloadings{"total_wheel_unloadings", "/diagnostics/{sat}/wheel_unloadings", "1", "1", "wheel momentum dumps over the run"};
inline constexpr Dataset max_pointing_error_rad{"max_pointing_error_rad", "/diagnostics/{sat}/max_pointing_error_rad", "rad", "1", "largest |pointing error| at the output times"};
inline constexpr Dataset distance_revolution_start_t_s{"distance_revolution_start_t_s", "/diagnostics/distance_revolution_start_t_s", "s", "revolutions", "revolutions of satellite A (node to node)"};
inline constexpr Dataset distance_min_m{"distance_min_m", "/diagnostics/distance_min_m", "m", "revolutions", "minimum inter-satellite distance per revolution of A"};
inline constexpr Dataset distance_max_m{"distance_max_m", "/diagnostics/distance_max_m", "m", "revolutions", "maximum inter-satellite distance per revolution of A"};

inline constexpr Attribute scenario{"scenario", "/", "scenario", "", "scenario name"};
inline constexpr Attribute gravity_time_variable{"gravity_time_variable", "/", "gravity_time_variable", "", "how the gravity field followed time (none, interpolated, ...; docs/gfr.md)"};
inline constexpr Attribute gravity_time_variable_step_s{"gravity_time_variable_step_s", "/", "gravity_time_variable_step_s", "s", "node spacing of the interpolated field"};
inline constexpr Attribute epoch_utc{"epoch_utc", "/time", "epoch_utc", "", "scenario epoch, ISO 8601 UTC"};
inline constexpr Attribute epoch_mjd_tt{"epoch_mjd_tt", "/time", "epoch_mjd_tt", "d", "scenario epoch, MJD TT"};
inline constexpr Attribute epoch_mjd_utc{"epoch_mjd_utc", "/time", "epoch_mjd_utc", "d", "scenario epoch, MJD UTC"};
inline constexpr Attribute time_scale{"time_scale", "/time", "scale", "", "time scale of /time/t_tt_s (TT)"};
inline constexpr Attribute epoch_tai_minus_utc_s{"epoch_tai_minus_utc_s", "/time", "epoch_tai_minus_utc_s", "s", "TAI-UTC at the epoch (per epoch: /time/tai_minus_utc_s)"};
inline constexpr Attribute surface{"surface", "/satellites/{sat}", "surface", "", "source of the satellite's surface model"};
inline constexpr Attribute steps{"steps", "/integrator", "steps", "1", "integrator steps"};
inline constexpr Attribute rhs_evaluations{"rhs_evaluations", "/integrator", "rhs_evaluations", "1", "force-model evaluations"};
inline constexpr Attribute error_test_failures{"error_test_failures", "/integrator", "error_test_failures", "1", "rejected steps"};
inline constexpr Attribute integrator_wall_time_s{"integrator_wall_time_s", "/integrator", "wall_time_s", "s", "wall time of the integration"};
inline constexpr Attribute wall_time_s{"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"};
}  // namespace orbit

/// The noise series file (`graceloop noise series`, apps/cmd_noise.cpp).
namespace noise {
inline constexpr Dataset accelerometer{"accelerometer", "/satellites/{sat}/accelerometer/a_srf_m_s2", "m/s^2", "N x 3", "SGRS acceleration noise, SRF axes x,y,z (same budget on each axis)", 3};
inline constexpr Dataset lri{"lri", "/lri/range_acceleration_m_s2", "m/s^2", "N", "LRI range-acceleration noise"};
inline constexpr Dataset target_frequency_hz{"target_frequency_hz", "/targets/frequency_hz", "Hz", "F", "frequency axis of the target ASDs"};
inline constexpr Dataset target_accelerometer{"target_accelerometer", "/targets/satellites/{sat}/accelerometer/a_srf_m_s2", "m/s^2/sqrt(Hz)", "F", "target one-sided ASD of the accelerometer noise"};
inline constexpr Dataset target_lri{"target_lri", "/targets/lri/range_acceleration_m_s2", "m/s^2/sqrt(Hz)", "F", "target one-sided ASD of the LRI noise"};

inline constexpr Attribute sampling_s{"sampling_s", "/", "sampling_s", "s", "sampling interval of the series (the orbit's output step); also on each series"};
inline constexpr Attribute samples{"samples", "/", "samples", "1", "epochs N"};
inline constexpr Attribute scenario{"scenario", "/", "scenario", "", "scenario name"};
inline constexpr Attribute orbit_config_sha256{"orbit_config_sha256", "/", "orbit_config_sha256", "", "config hash of the orbit the series was made for"};
inline constexpr Attribute orbit_epoch_utc{"orbit_epoch_utc", "/", "orbit_epoch_utc", "", "epoch of that orbit"};
inline constexpr Attribute f_floor_hz{"f_floor_hz", "/targets", "f_floor_hz", "Hz", "below this frequency the shaping filter is flat"};
inline constexpr Attribute wall_time_s{"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"};
}  // namespace noise

/// The gravity field recovery file (`graceloop gfr`, gfr/recovery.cpp write_recovery, apps/cmd_gfr.cpp).
/// P unknowns, maximum degree L, I iterations, F frequencies, N epochs.
namespace gfr {
inline constexpr Dataset parameter_names{"parameter_names", "/parameters/names", "", "P (strings)", "unknowns in the order of /solution/x and /normals"};
inline constexpr Dataset parameter_degree{"parameter_degree", "/parameters/degree", "1", "P (integers)", "degree n of each unknown"};
inline constexpr Dataset parameter_order{"parameter_order", "/parameters/order", "1", "P (integers)", "order m of each unknown"};
inline constexpr Dataset parameter_is_sine{"parameter_is_sine", "/parameters/is_sine", "1", "P (integers)", "1 for S_nm, 0 for C_nm"};
inline constexpr Dataset solution_x{"solution_x", "/solution/x", "1", "P", "estimated coefficients in /parameters order"};
inline constexpr Dataset solution_C{"solution_C", "/solution/C", "1", "(L+1) x (L+1)", "estimated coefficients: C_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset solution_S{"solution_S", "/solution/S", "1", "(L+1) x (L+1)", "estimated coefficients: S_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset reference_C{"reference_C", "/reference/C", "1", "(L+1) x (L+1)", "reference field truncated to the recovery degree: C_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset reference_S{"reference_S", "/reference/S", "1", "(L+1) x (L+1)", "reference field truncated to the recovery degree: S_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset difference_C{"difference_C", "/difference/C", "1", "(L+1) x (L+1)", "estimated minus reference: C_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset difference_S{"difference_S", "/difference/S", "1", "(L+1) x (L+1)", "estimated minus reference: S_nm at [n][m], fully normalised; zero where not estimated"};
inline constexpr Dataset formal_x{"formal_x", "/solution/formal_x", "1", "P", "formal errors sigma0 sqrt(diag N^-1) in /parameters order (with formal errors)"};
inline constexpr Dataset formal_C{"formal_C", "/solution/formal_C", "1", "(L+1) x (L+1)", "formal errors of C_nm at [n][m]"};
inline constexpr Dataset formal_S{"formal_S", "/solution/formal_S", "1", "(L+1) x (L+1)", "formal errors of S_nm at [n][m]"};
inline constexpr Dataset degree{"degree", "/degree_rms/degree", "1", "L+1", "index of the degree-RMS datasets"};
inline constexpr Dataset geoid_height_m{"geoid_height_m", "/degree_rms/geoid_height_m", "m", "L+1", "degree RMS of estimated minus reference, times the reference radius (index = degree)"};
inline constexpr Dataset formal_geoid_height_m{"formal_geoid_height_m", "/degree_rms/formal_geoid_height_m", "m", "L+1", "degree RMS of the formal errors, times the reference radius (index = degree)"};
inline constexpr Dataset reference_geoid_height_m{"reference_geoid_height_m", "/degree_rms/reference_geoid_height_m", "m", "L+1", "degree RMS of the reference field (signal), times the reference radius"};
inline constexpr Dataset monthly_signal_geoid_height_m{"monthly_signal_geoid_height_m", "/degree_rms/monthly_signal_geoid_height_m", "m", "L+1",
    "time-variable signal reference: degree RMS of the reference model's monthly means minus their mean over the calendar year of the orbit's epoch, "
    "RMS over the 12 months (trend and periodic terms only; a proxy of Leipner et al.'s mean monthly HIS signal; zero above the model's "
    "time-variable degree); only with a time-variable reference"};
inline constexpr Dataset sigma0{"sigma0", "/sigma0", "m/s^2", "I", "a-posteriori sigma0 per iteration (iteration 0: P = I)"};
inline constexpr Dataset filter_order{"filter_order", "/iterations/filter_order", "1", "I", "order of the decorrelation filter per iteration (0: P = I)"};
inline constexpr Dataset redundancy{"redundancy", "/iterations/redundancy", "1", "I", "observations minus unknowns minus arc parameters (sigma0's degrees of freedom)"};
inline constexpr Dataset iteration_max_degree{"iteration_max_degree", "/iterations/max_degree", "1", "I", "highest degree of each iteration's solution (model_degree before the last)"};
inline constexpr Dataset refinement_dx{"refinement_dx", "/iterations/refinement_dx", "1", "I x refinement_steps", "|dx| of each refinement step [iteration][step] (corrected semi-normal equations); 0 for a step not taken (refinement_tolerance reached); only with refinement_steps > 0"};
inline constexpr Dataset stochastic_frequency_hz{"stochastic_frequency_hz", "/stochastic/frequency_hz", "Hz", "F", "frequency axis of the stochastic model's spectra"};
inline constexpr Dataset model_asd{"model_asd", "/stochastic/model_asd", "m/s^2/sqrt(Hz)", "I x F", "noise ASD the weighting of each iteration assumes: sigma0 times the filter's AR model [iteration][f]"};
inline constexpr Dataset residual_asd{"residual_asd", "/stochastic/residual_asd", "m/s^2/sqrt(Hz)", "I x F", "Welch ASD of each iteration's post-fit residuals, one Hann segment per arc, averaged in log bins [iteration][f]"};
inline constexpr Dataset target_asd{"target_asd", "/stochastic/target_asd", "m/s^2/sqrt(Hz)", "F", "a-priori line-of-sight noise ASD: LRI plus both accelerometers, from the noise file's targets (with a noise file that has them)"};
inline constexpr Dataset arc_parameters{"arc_parameters", "/arc_parameters/values", "m/s^2", "arcs x (arc_polynomial_degree + 1)", "per-arc Legendre polynomial coefficients in time (P_0 bias, P_1 drift over the arc) of the last iteration [arc][j]; only with arc parameters"};
/// The observations' epochs: the orbit's time axis, under the orbit's name.
inline constexpr Dataset t_tt_s{"t_tt_s", orbit::t_tt_s.path, orbit::t_tt_s.units, "N", "epochs of the observations (the orbit file's TT seconds since the epoch)"};
inline constexpr Dataset reduced_m_s2{"reduced_m_s2", "/observations/reduced_m_s2", "m/s^2", "N", "reduced range-acceleration observations l"};
inline constexpr Dataset noise_m_s2{"noise_m_s2", "/observations/noise_m_s2", "m/s^2", "N", "noise added to the observations"};
inline constexpr Dataset centrifugal_m_s2{"centrifugal_m_s2", "/observations/centrifugal_m_s2", "m/s^2", "N", "centrifugal term rdot_AB . edot_AB (zero for gradient_only)"};
inline constexpr Dataset residuals_m_s2{"residuals_m_s2", "/residuals/range_acceleration_m_s2", "m/s^2", "N", "post-fit residuals of the last iteration"};
inline constexpr Dataset normals_N{"normals_N", "/normals/N", "(m/s^2)^-2", "P x P", "A^T P A of the last iteration; upper triangle valid, lower triangle zero (symmetric)"};
inline constexpr Dataset normals_w{"normals_w", "/normals/w", "(m/s^2)^-1", "P", "A^T P l of the last iteration"};
inline constexpr Dataset normals_lPl{"normals_lPl", "/normals/lPl", "1", "1", "l^T P l of the last iteration"};

inline constexpr Attribute functional_model{"functional_model", "/", "functional_model", "", "functional model of the observations"};
inline constexpr Attribute min_degree{"min_degree", "/", "min_degree", "1", "lowest estimated degree"};
inline constexpr Attribute max_degree{"max_degree", "/", "max_degree", "1", "highest estimated degree L"};
inline constexpr Attribute gm_m3_s2{"gm_m3_s2", "/", "gm_m3_s2", "m^3/s^2", "GM of the reference field"};
inline constexpr Attribute radius_m{"radius_m", "/", "radius_m", "m", "reference radius of the field"};
inline constexpr Attribute ranks{"ranks", "/", "ranks", "1", "MPI ranks of the recovery"};
inline constexpr Attribute refinement_steps{"refinement_steps", "/", "refinement_steps", "1", "refinement steps per iteration"};
inline constexpr Attribute stochastic_model{"stochastic_model", "/", "stochastic_model", "", "stochastic model of the weighting"};
inline constexpr Attribute arc_polynomial_degree{"arc_polynomial_degree", "/", "arc_polynomial_degree", "1", "degree of the per-arc polynomials (-1: none)"};
inline constexpr Attribute signal_year{"signal_year", "/degree_rms/monthly_signal_geoid_height_m", "year", "1", "calendar year of the time-variable signal proxy"};
inline constexpr Attribute reference_field{"reference_field", "/", "reference_field", "", "the reference gravity field file"};
inline constexpr Attribute reference_time{"reference_time", "/", "reference_time", "", "how the reference field follows time"};
inline constexpr Attribute orbit_file{"orbit_file", "/", "orbit_file", "", "the orbit file"};
inline constexpr Attribute noise_file{"noise_file", "/", "noise_file", "", "the noise file, or none (noise-free)"};
inline constexpr Attribute wall_time_s{"wall_time_s", "/", "wall_time_s", "s", "wall time of the stage"};
}  // namespace gfr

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
inline constexpr RunEntry campaign{"campaign", "run", "campaign.yaml", "graceloop run", "the campaign as read, defaults filled in"};
inline constexpr RunEntry scenario{"scenario", "scenario", "scenario.yaml", "graceloop run", "the scenario with the campaign's overrides merged in"};
inline constexpr RunEntry lock{"lock", "scenario", ".lock", "graceloop run", "held while a run works in the folder (who holds it, inside)"};
inline constexpr RunEntry lut_table{"lut_table", "scenario", "lut/{shape}-{hash12}.h5", "lut stage", "force table of a shape (kind lut); hash12: the first 12 hex digits of its identity"};
inline constexpr RunEntry lut_tables{"lut_tables", "scenario", "lut/tables.yaml", "lut stage", "the lut stage's statement: satellite -> {shape, table, identity}; the orbit stage and the report take the tables from it"};
inline constexpr RunEntry orbit{"orbit", "scenario", "orbit.h5", "orbit stage", "kind orbit"};
inline constexpr RunEntry orbit_checkpoint{"orbit_checkpoint", "scenario", "orbit.h5.ckpt", "orbit stage", "daily checkpoint while the orbit runs (removed when complete)"};
inline constexpr RunEntry noise{"noise", "scenario", "noise.h5", "noise stage", "kind noise"};
inline constexpr RunEntry gfr{"gfr", "scenario", "gfr.h5", "gfr stage", "kind gfr"};
inline constexpr RunEntry report{"report", "run", "report", "report stage", "folder: index.html, the PNG figures, summary.csv and summary.json"};
inline constexpr RunEntry slurm_logs{"slurm_logs", "run", "logs", "graceloop slurm", "folder: the Slurm jobs' logs (prepare_<job>_<task>.log, gfr_..., report_...)"};
/// All entries, in pipeline order.
const std::vector<const RunEntry*>& entries();
}  // namespace run

}  // namespace graceloop::layout
