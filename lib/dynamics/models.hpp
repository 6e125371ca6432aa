// The seams between the orbit integrator and the physical models: small value types holding
// std::function members, so that the real models (spherical-harmonic gravity, NRLMSISE-00,
// the shape's force lookup table, the IERS Earth orientation) and the simple analytic ones
// used by the tests (point mass, J2/C22, constant or exponential density, cannonball) drop in
// without changing the integrator.
//
// Time argument of every model: t_s, TT seconds since the scenario epoch (see Epoch).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "core/constants.hpp"
#include "frames/earth_rotation.hpp"
#include "frames/geodetic.hpp"
#include "gravity/field.hpp"
#include "time/time.hpp"

namespace graceloop::dynamics {

/// The scenario epoch and the conversion of the integrator's time variable.
struct Epoch {
  time::TimeUTC utc;  ///< epoch in UTC
  time::TimeTT tt;    ///< the same instant in TT
  explicit Epoch(const time::TimeUTC& epoch_utc) : utc(epoch_utc), tt(time::to_tt(epoch_utc)) {}
  /// TT instant t_s [s] after the epoch.
  time::TimeTT tt_at(double t_s) const { return tt.plus_seconds(t_s); }
  /// UTC instant t_s [s] (TT seconds) after the epoch.
  time::TimeUTC utc_at(double t_s) const { return time::to_utc(tt_at(t_s)); }
};

/// Earth rotation GCRF -> ITRF as a function of time.
struct EarthRotationModel {
  std::string name;                                            ///< "iers" or "uniform"
  std::function<frames::EarthRotation(double t_s)> at;         ///< rotation and derivative at t_s
  /// The full IAU 2006/2000A model from EOP (frames::EarthOrientation::at, tabulated CIP).
  static EarthRotationModel iers(std::shared_ptr<const frames::EarthOrientation> eo, Epoch epoch);
  /// R = R3(theta0 + omega t): a uniformly rotating Earth about the GCRF z axis (for the
  /// Jacobi-integral test; Montenbruck & Gill 2000 sec. 3.2.1 rotating frame).
  static EarthRotationModel uniform(double omega_rad_s = constants::earth_rotation_rate_rad_s, double theta0_rad = 0.0);
};

/// Gravitational potential and acceleration in ITRF.
struct GravityValue {
  double potential_m2_s2 = 0;                               ///< U [m^2/s^2], U = GM/r for a point mass
  Eigen::Vector3d acceleration_itrf_m_s2 = Eigen::Vector3d::Zero();  ///< grad U [m/s^2]
};

struct GravityModel {
  std::string name;
  double gm_m3_s2 = 0;   ///< GM of the model [m^3/s^2] (also used for the gravity-gradient torque)
  double radius_m = 0;   ///< reference radius [m]
  /// The highest degree of a correction (tides) its synthesis carries: a spherical-harmonic
  /// field's own degree (corrections are summed into its rows); 2190 for point_mass and
  /// low_degree, which synthesise corrections apart.
  int max_correction_degree = 2190;
  /// How the coefficients follow time: "none" (a static model), "epoch" (the file's
  /// time-variable terms evaluated at the epoch and held) or "interpolated" (evaluated every
  /// time_variable_step_s and linearly interpolated, gravity::TimeVariableField).
  std::string time_variable = "none";
  double time_variable_step_s = 0;  ///< node spacing of "interpolated" [s]
  /// Potential and acceleration at t_s (TT s since the epoch) and an Earth-fixed point.
  std::function<GravityValue(double t_s, const Eigen::Vector3d& r_itrf_m)> evaluate;
  /// The permanent tide in the coefficients: the file's tide_system ("tide_free",
  /// "zero_tide", "mean_tide", "unknown"); "tide_free" for point_mass and low_degree (whose
  /// default J2 is EGM2008's tide-free value).
  std::string tide_system = "unknown";
  /// Spherical-harmonic models only (empty otherwise): the weights at t_s with a coefficient
  /// correction added (tides; gravity::SphericalHarmonicField::corrected), and the synthesis
  /// with them, so that the corrected field costs one pass.
  std::function<gravity::WeightPrefix(double t_s, const gravity::Coefficients& delta)> corrected;
  std::function<GravityValue(const Eigen::Vector3d& r_itrf_m, const gravity::WeightPrefix& prefix)> evaluate_corrected;
  /// The same with the prefix base + w rate (two instants' corrected weights, base and their
  /// difference): corrections interpolated between nodes (GravityConfig::correction_step_s).
  std::function<GravityValue(const Eigen::Vector3d& r_itrf_m, const gravity::WeightPrefix& base, const gravity::WeightPrefix& rate, double w)>
      evaluate_between;
  /// Spherical-harmonic models only (empty otherwise): the coefficients at t_s the synthesis
  /// uses (interpolated: the interpolated ones; epoch and none: the held ones).
  std::function<gravity::Coefficients(double t_s)> coefficients;
  /// Point mass plus unnormalised J2 (= -C20), C22, S22 (Montenbruck & Gill 2000 eq. 3.13
  /// with Cartesian V_nm of sec. 3.2.4: U_20 = GM R^2 C20 (3z^2 - r^2)/(2 r^5),
  /// U_22 = 3 GM R^2 (C22 (x^2 - y^2) + 2 S22 x y)/r^5).
  static GravityModel low_degree(double gm_m3_s2, double radius_m, double j2, double c22 = 0, double s22 = 0);
};

/// Atmospheric mass density at a place and time.
struct DensityModel {
  std::string name;
  std::function<double(const time::TimeUTC& utc, const Eigen::Vector3d& r_itrf_m, const frames::Geodetic& g)> evaluate;
  bool needs_geodetic = true;  ///< the model reads g (else it may be left unfilled)
  static DensityModel constant(double rho_kg_m3);
  /// rho = rho0 exp(-(h - h0)/H) with the geodetic height h (Vallado 2013 sec. 8.6.2 form).
  static DensityModel exponential(double rho0_kg_m3, double h0_m, double scale_height_m);
};

/// Force and torque coefficients for one incidence direction (as geometry::ForceTable gives).
struct SurfaceCoefficients {
  Eigen::Vector3d force_srf_m2 = Eigen::Vector3d::Zero();   ///< force per unit pressure, SRF [m^2]
  Eigen::Vector3d torque_srf_m3 = Eigen::Vector3d::Zero();  ///< torque about the centre of mass per unit pressure [m^3]
  double projected_area_m2 = 0;                             ///< projected area seen from the direction [m^2]
};

/// A satellite's surface: drag coefficients per unit 1/2 c_D rho v^2 for the relative-wind
/// direction, SRP coefficients per unit P for the Sun direction (both unit vectors in SRF).
struct SurfaceModel {
  std::string name;
  std::function<SurfaceCoefficients(const Eigen::Vector3d& v_hat_srf)> drag;
  std::function<SurfaceCoefficients(const Eigen::Vector3d& s_hat_srf)> srp;
  /// A sphere-like body of area A: drag force -A v_hat, SRP force -c_R A s_hat, with forces
  /// applied at a centre of pressure offset from the centre of mass (gives torques).
  static SurfaceModel cannonball(double area_m2, double c_r, const Eigen::Vector3d& cp_offset_srf_m = Eigen::Vector3d::Zero());
};

}  // namespace graceloop::dynamics
