// Discrete PID attitude controller (see controller.hpp).
#include "attitude/controller.hpp"

#include <algorithm>

namespace graceloop::attitude {

namespace {
Eigen::Vector3d read_gains(const config::Node& node, const std::string& key, const Eigen::Vector3d& fallback,
                           const std::string& unit, const std::string& what) {
  std::vector<double> d{fallback[0], fallback[1], fallback[2]};
  if (node.has(key) && node.yaml()[key].IsScalar()) {
    double v = node.get<double>(key, 0.0, unit, what + " (one value for all axes, or [x, y, z])", config::non_negative);
    return Eigen::Vector3d::Constant(v);
  }
  std::vector<double> v = node.get<std::vector<double>>(key, d, unit, what + " per SRF axis [x, y, z] (default: from bandwidth_rad_s)");
  if (node.documenting()) return fallback;
  if (v.size() != 3) node.fail(key, "expected 3 values [x, y, z], got " + std::to_string(v.size()));
  for (double g : v)
    if (g < 0) node.fail(key, "gains must be >= 0");
  return {v[0], v[1], v[2]};
}
}  // namespace

PidSettings gains_for_bandwidth(const Eigen::Matrix3d& I, double wn) {
  PidSettings s;
  Eigen::Vector3d d = I.diagonal();
  s.kp_N_m_rad = d * wn * wn;
  s.kd_N_m_s_rad = d * 2.0 * wn;
  s.ki_N_m_rad_s = d * wn * wn * wn / 10.0;
  return s;
}

PidSettings read_pid_settings(const config::Node& n, const Eigen::Matrix3d& inertia) {
  double wn = n.get<double>("bandwidth_rad_s", 0.05, "rad/s",
                            "natural frequency giving the default gains kp = I wn^2, kd = 2 I wn, ki = I wn^3/10", config::positive);
  PidSettings s = gains_for_bandwidth(inertia, wn);
  s.enabled = n.get<bool>("enabled", true, "", "attitude controller on (off: free rigid body)");
  s.rate_hz = n.get<double>("rate_hz", 1.0, "Hz",
                            "controller rate (zero-order hold between ticks); span x rate_hz x substeps x 2 satellites "
                            "at most 4e9 attitude RK4 steps (about 8 h of one core; the ten-year default needs 6.3e8; "
                            "docs/faults.md)",
                            config::positive);
  s.kp_N_m_rad = read_gains(n, "kp", s.kp_N_m_rad, "N m/rad", "proportional gain");
  s.ki_N_m_rad_s = read_gains(n, "ki", s.ki_N_m_rad_s, "N m/(rad s)", "integral gain");
  s.kd_N_m_s_rad = read_gains(n, "kd", s.kd_N_m_s_rad, "N m s/rad", "derivative gain");
  s.rate_limit_rad_s = n.get<double>("rate_limit_rad_s", 0.01, "rad/s", "limit of the rate error in the D term", config::positive);
  s.torque_limit_N_m = n.get<double>("torque_limit_N_m", 0.01, "N m", "wheel torque limit per axis", config::positive);
  s.gyroscopic_feedforward = n.get<bool>("gyroscopic_feedforward", true, "", "add omega x (I omega + h_w) to the command");
  return s;
}

PidOutput pid_tick(const PidSettings& s, const PidState& state, const Eigen::Vector3d& theta,
                   const Eigen::Vector3d& rate_error, const Eigen::Vector3d& gyroscopic) {
  PidOutput out;
  out.state = state;
  if (!s.enabled) {
    out.torque_srf_N_m.setZero();
    return out;
  }
  double dt = 1.0 / s.rate_hz;
  for (int i = 0; i < 3; ++i) {
    double dw = std::clamp(rate_error[i], -s.rate_limit_rad_s, s.rate_limit_rad_s);
    double integral = state.integral_rad_s[i] + theta[i] * dt;
    if (s.ki_N_m_rad_s[i] > 0) {
      double cap = s.torque_limit_N_m / s.ki_N_m_rad_s[i];
      integral = std::clamp(integral, -cap, cap);
    }
    out.state.integral_rad_s[i] = integral;
    double t = -(s.kp_N_m_rad[i] * theta[i] + s.ki_N_m_rad_s[i] * integral + s.kd_N_m_s_rad[i] * dw);
    if (s.gyroscopic_feedforward) t += gyroscopic[i];
    double limited = std::clamp(t, -s.torque_limit_N_m, s.torque_limit_N_m);
    out.saturated = out.saturated || limited != t;
    out.torque_srf_N_m[i] = limited;
  }
  return out;
}

}  // namespace graceloop::attitude
