// The central body's field: the section forces.gravity read into a GravityConfig, built into a
// GravityModel (ICGEM spherical harmonics, point mass or low degree), and its term of the force
// sum. The central field is not a registered kind: the attitude reference and the
// gravity-gradient torque take their GM from it even when its term is off.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "dynamics/force_term.hpp"

namespace graceloop::dynamics {

struct GravityConfig {
  bool enabled = true;                        ///< the field accelerates the orbits
  std::string model = "spherical_harmonics";  ///< spherical_harmonics | point_mass | low_degree
  std::string file = "gravity/eigen-6s.gfc";  ///< ICGEM file (data directory relative or absolute)
  int degree = 90;                            ///< maximum degree and order
  double gm_m3_s2 = constants::gm_earth_egm2008_m3_s2;  ///< GM for point_mass / low_degree [m^3/s^2]
  double radius_m = constants::radius_earth_egm2008_m;  ///< reference radius [m]
  double j2 = constants::j2_earth_egm2008;             ///< unnormalised J2 (low_degree) [1]
  double c22 = 0, s22 = 0;                    ///< unnormalised C22, S22 (low_degree) [1]
  /// The file's time-variable terms: "interpolated" (nodes every time_variable_step_s from
  /// the epoch, linear in between) or "epoch" (evaluated at the epoch and held).
  std::string time_variable = "interpolated";
  double time_variable_step_s = 86400.0;      ///< node spacing of "interpolated" [s]
  /// The corrections (tides) evaluated at nodes k * correction_step_s and linearly
  /// interpolated in between (0: at every instant) [s].
  double correction_step_s = 0;

  /// Reads the keys of forces.gravity.
  static GravityConfig read(const config::Node& section);
};

/// The field over [t_begin_s, t_end_s] (TT s since the epoch): an ICGEM file's time-variable
/// terms interpolated between nodes (gravity::TimeVariableField) or held at the epoch.
GravityModel build_gravity(const GravityConfig& config, const Epoch& epoch, double t_begin_s, double t_end_s);

/// The field's term of the force sum (named "gravity"): R^T grad U(R r) in GCRF, U the field
/// plus the corrections' coefficients (tides). The corrections are evaluated once per instant
/// (the integrator's predictor and corrector share one; an instant is its TT time t_s) and
/// synthesised with a spherical-harmonic field in one pass; with a point_mass or low_degree
/// field, or with the field itself off (static_field false: the corrections alone), they are
/// a second synthesis. With correction_step_s > 0 and a spherical-harmonic field whose term
/// is on, the corrected weights are made at the nodes k correction_step_s (from instant_at's
/// instants: rotation, Sun and Moon at the node) and blended linearly in the synthesis, so an
/// interval of 12 steps costs two corrections instead of 12; error of linear interpolation,
/// h^2/8 (2 pi/P)^2 of a wave of period P. Not for concurrent use (the instant's corrections
/// are held).
std::unique_ptr<const ForceTerm> central_field_term(GravityModel field, std::vector<std::unique_ptr<const FieldCorrection>> corrections = {},
                                                    bool static_field = true, double correction_step_s = 0,
                                                    std::function<PairInstant(double)> instant_at = {});

}  // namespace graceloop::dynamics
