// Line-of-sight (LoS) pointing of a GRACE-like pair: the reference attitude, its angular
// rate, and the pointing error of an actual attitude against it.
//
// LoS frame of a satellite at r_self with its partner at r_other (Leipner et al.'s LoS mode, as
// flown by GRACE: +X towards the other satellite, +Z as close to nadir as possible):
//   x = (r_other - r_self)/|.|,  z = unit(-r_self - (-r_self . x) x),  y = z x x.
// R_ref_gcrf has rows x, y, z (v_ref = R_ref_gcrf v_gcrf).
// Pointing error: the small rotation theta (SRF axes, rad) with R_srf_gcrf = (I - [theta x]
// + O(theta^2)) R_ref_gcrf, computed exactly as theta = -2 sign(w) vec(q_srf_gcrf q_ref^-1)
// (rotation vector approximation, exact to O(theta^3)); d theta/dt = omega - omega_ref.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graceloop::attitude {

/// The LoS reference rotation R_ref_gcrf (rows: x towards the partner, y, z near nadir).
Eigen::Matrix3d los_frame(const Eigen::Vector3d& r_self_gcrf_m, const Eigen::Vector3d& r_other_gcrf_m);

/// Position, velocity and (approximate) acceleration of a point, GCRF.
struct PointMotion {
  Eigen::Vector3d r_gcrf_m;       ///< position [m]
  Eigen::Vector3d v_gcrf_m_s;     ///< velocity [m/s]
  Eigen::Vector3d a_gcrf_m_s2;    ///< acceleration [m/s^2] (a point-mass value suffices)
};

/// Reference attitude and its rate.
struct LosReference {
  Eigen::Quaterniond q_ref_gcrf;   ///< quaternion of R_ref_gcrf [1]
  Eigen::Vector3d omega_ref_rad_s;    ///< angular velocity of the LoS frame, in its own axes [rad/s]
};

/// The LoS reference at t with its rate from central differences of the frame at t -+ dt_s,
/// the points moved by second-order Taylor expansion (error O(dt^2 * jerk), ~1e-12 rad/s for
/// dt = 0.5 s in LEO).
LosReference los_reference(const PointMotion& self, const PointMotion& other, double dt_s = 0.5);

/// Pointing error theta (SRF, rad) of q_srf_gcrf against q_ref_gcrf.
Eigen::Vector3d pointing_error_rad(const Eigen::Quaterniond& q_srf_gcrf, const Eigen::Quaterniond& q_ref_gcrf);

/// Quaternion of the error rotation E = R_srf_gcrf R_ref_gcrf^T (for composing a reference
/// attitude with a known error: R_srf = E R_ref).
Eigen::Quaterniond error_rotation(const Eigen::Quaterniond& q_srf_gcrf, const Eigen::Quaterniond& q_ref_gcrf);

}  // namespace graceloop::attitude
