// The layout of every HDF5 file graceloop writes, declared once: for each file kind (orbit,
// noise, lut, gfr) its datasets and attributes with path, units, shape and a one-line
// description. Writers and readers name a dataset by its constant here (layout::orbit::t_tt_s),
// so that a rename breaks the build of each of them; `graceloop layout` prints the
// declarations (docs/layout.md and tools/layout.json, which the Python tools read, are
// generated from it). Every file carries the root attribute `layout_version` (io::Writer).
//
// A path with `{sat}` repeats per satellite (A, B): layout::at(entry, "A") gives the path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace graceloop::layout {

/// Written as the integer root attribute `layout_version` of every file; raised whenever a
/// declared path, unit or shape changes.
inline constexpr int version = 1;
inline constexpr const char* version_attribute = "layout_version";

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

/// The declarations as JSON: {"layout_version": N, "kinds": {NAME: {"datasets": {KEY:
/// {path, units, shape, description, width}}, "attributes": {KEY: {object, name, units,
/// description}}}}} (the format tools/layout.json has).
std::string json();
/// The declarations of one kind (all when empty) as Markdown tables (docs/layout.md).
std::string markdown(const std::string& kind = "");

/// The orbit file (`graceloop orbit`, lib/dynamics/output.cpp).
namespace orbit {
inline constexpr Dataset t_tt_s{"t_tt_s", "/time/t_tt_s", "s", "N", "TT seconds since the epoch (the integrator's time variable)"};
inline constexpr Dataset mjd_tt{"mjd_tt", "/time/mjd_tt", "d", "N", "Modified Julian Date, TT"};
inline constexpr Dataset mjd_utc{"mjd_utc", "/time/mjd_utc", "d", "N", "Modified Julian Date, UTC (TAI-UTC constant over the run, see attribute)"};

// Per-satellite series, in the order of the orbit stage's rows (dynamics/output.hpp pack()).
inline constexpr Dataset r_gcrf_m{"r_gcrf_m", "/satellites/{sat}/r_gcrf_m", "m", "N x 3", "position, GCRF", 3};
inline constexpr Dataset v_gcrf_m_s{"v_gcrf_m_s", "/satellites/{sat}/v_gcrf_m_s", "m/s", "N x 3", "velocity, GCRF", 3};
inline constexpr Dataset r_itrf_m{"r_itrf_m", "/satellites/{sat}/r_itrf_m", "m", "N x 3", "position, ITRF", 3};
inline constexpr Dataset v_itrf_m_s{"v_itrf_m_s", "/satellites/{sat}/v_itrf_m_s", "m/s", "N x 3", "velocity, ITRF (relative to the rotating Earth)", 3};
inline constexpr Dataset q_gcrf_to_srf{"q_gcrf_to_srf", "/satellites/{sat}/q_gcrf_to_srf", "1", "N x 4", "attitude quaternion (w, x, y, z), rotation matrix R_srf_gcrf", 4};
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
inline constexpr Attribute tai_minus_utc_s{"tai_minus_utc_s", "/time", "tai_minus_utc_s", "s", "TAI-UTC over the run"};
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

}  // namespace graceloop::layout
