// Forces on the satellite pair at one instant: gravity (in ITRF, rotated with the full
// GCRF<->ITRF rotation), Sun and Moon as point masses, drag and SRP from each satellite's
// surface model at its attitude, and the surface torques.
//
// Third bodies (Montenbruck & Gill 2000 eq. 3.37, direct and indirect term):
//   a = GM_b [ (s - r)/|s - r|^3 - s/|s|^3 ].
// Drag (co-rotating atmosphere): v_rel = v_itrf rotated to GCRF (= v - omega_E x r),
//   a_srf = 1/2 c_D rho |v_rel|^2 F_drag(v_rel_hat_srf) / m  (F per unit 1/2 c_D rho v^2, m^2).
// SRP: P = W / c (W = 1368 W/m^2, optionally W (1 AU / |s - r|)^2), nu the sunlight fraction,
//   a_srf = nu P F_srp(s_hat_srf) / m.
// Attitude used by drag/SRP: the LoS reference of the current positions composed with each
// satellite's latest pointing error E (R_srf = E R_ref); see docs/orbit.md for the error.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "dynamics/environment.hpp"
#include "dynamics/models.hpp"
#include "ephemeris/sun_moon.hpp"

namespace graceloop::dynamics {

/// One satellite's physical description as the forces need it.
struct SatelliteBody {
  std::string name;                 ///< "A" or "B"
  double mass_kg = 600;             ///< mass [kg]
  double c_d = 2.25;                ///< drag coefficient [1]
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Identity();  ///< inertia about the CoM, SRF [kg m^2]
  SurfaceModel surface;             ///< drag and SRP coefficients
};

/// Which forces act and their parameters.
struct ForceSettings {
  bool gravity = true;              ///< central body field on
  bool sun = true;                  ///< Sun point mass (direct + indirect)
  bool moon = true;                 ///< Moon point mass
  bool drag = true;                 ///< atmospheric drag
  bool srp = true;                  ///< solar radiation pressure
  double srp_flux_w_m2 = 1368.0;    ///< solar flux W [W/m^2]
  bool srp_scale_with_distance = false;  ///< W (1 AU / r_sun)^2 instead of constant W
  EclipseModel eclipse = EclipseModel::cylindrical;
};

/// Positions and velocities of the pair in GCRF (the integrator's 12 states).
struct PairState {
  std::array<Eigen::Vector3d, 2> r_gcrf_m;    ///< positions [m]
  std::array<Eigen::Vector3d, 2> v_gcrf_m_s;  ///< velocities [m/s]
  static PairState from_array(const double* y);
  void to_array(double* y) const;
};

/// Everything the output records about one satellite's forces at one instant.
struct ForceDetail {
  Eigen::Vector3d a_total_gcrf_m_s2 = Eigen::Vector3d::Zero();    ///< total acceleration [m/s^2]
  Eigen::Vector3d a_drag_srf_m_s2 = Eigen::Vector3d::Zero();      ///< drag acceleration, SRF [m/s^2]
  Eigen::Vector3d a_srp_srf_m_s2 = Eigen::Vector3d::Zero();       ///< SRP acceleration, SRF [m/s^2]
  Eigen::Vector3d torque_drag_srf_N_m = Eigen::Vector3d::Zero();  ///< drag torque about the CoM [N m]
  Eigen::Vector3d torque_srp_srf_N_m = Eigen::Vector3d::Zero();   ///< SRP torque about the CoM [N m]
  Eigen::Vector3d r_itrf_m = Eigen::Vector3d::Zero();             ///< position, ITRF [m]
  Eigen::Vector3d v_itrf_m_s = Eigen::Vector3d::Zero();           ///< velocity, ITRF (relative to the co-rotating air) [m/s]
  Eigen::Quaterniond q_srf_gcrf = Eigen::Quaterniond::Identity();  ///< attitude used [1]
  double density_kg_m3 = 0;         ///< air density [kg/m^3] (0 when drag is off)
  double cross_section_area_m2 = 0; ///< projected area along the relative wind [m^2]
  double sunlight_fraction = 1;     ///< 1 sunlit, 0 umbra
  frames::Geodetic geodetic{0, 0, 0};  ///< GRS80 latitude, longitude, height
};

/// Accumulated wall time per model (s) and call counts, for the benchmark's time split.
struct ForceTiming {
  double gravity_s = 0, density_s = 0, surface_s = 0, rotation_s = 0, other_s = 0;
  long evaluations = 0;
};

class ForceModel {
 public:
  ForceModel(Epoch epoch, ForceSettings settings, EarthRotationModel rotation, GravityModel gravity,
             std::optional<DensityModel> density, std::array<SatelliteBody, 2> bodies, double t_begin_s, double t_end_s);

  /// Full evaluation at t_s with the pointing-error rotations E of both satellites.
  std::array<ForceDetail, 2> evaluate(double t_s, const PairState& s, const std::array<Eigen::Quaterniond, 2>& error) const;
  /// Sun position [m, GCRF] at t_s (tabulated).
  Eigen::Vector3d sun_gcrf_m(double t_s) const;
  const ForceSettings& settings() const { return settings_; }
  const GravityModel& gravity() const { return gravity_; }
  const std::array<SatelliteBody, 2>& bodies() const { return bodies_; }
  const EarthRotationModel& rotation() const { return rotation_; }
  const Epoch& epoch() const { return epoch_; }
  const DensityModel* density() const { return density_ ? &*density_ : nullptr; }
  ForceTiming timing() const { return timing_; }

 private:
  Epoch epoch_;
  ForceSettings settings_;
  EarthRotationModel rotation_;
  GravityModel gravity_;
  std::optional<DensityModel> density_;
  std::array<SatelliteBody, 2> bodies_;
  ephemeris::SunMoonTable sun_moon_;
  mutable ForceTiming timing_;  // instrumentation only: does not affect results
};

}  // namespace graceloop::dynamics
