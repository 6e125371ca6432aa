// A pair's initial states from mean orbital elements (see orbit_family.hpp).
#include "dynamics/orbit_family.hpp"

#include <erfa.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace graceloop::dynamics {

namespace {

constexpr double step_s = 5.0;  ///< RK4 step of the averaging [s]

/// Point mass plus J2 about z [m/s^2].
Eigen::Vector3d acceleration(const Eigen::Vector3d& r, const ZonalField& f) {
  const double r2 = r.squaredNorm(), rn = std::sqrt(r2), z2 = r.z() * r.z() / r2;
  const double k = 1.5 * f.j2 * f.gm_m3_s2 * f.radius_m * f.radius_m / (r2 * r2 * rn);
  return -f.gm_m3_s2 / (r2 * rn) * r - k * Eigen::Vector3d(r.x() * (1 - 5 * z2), r.y() * (1 - 5 * z2), r.z() * (3 - 5 * z2));
}

OrbitState rk4(const OrbitState& s, double h, const ZonalField& f) {
  const auto d = [&f](const OrbitState& x) { return OrbitState{x.v_m_s, acceleration(x.r_m, f)}; };
  const auto add = [](const OrbitState& x, const OrbitState& k, double c) { return OrbitState{x.r_m + c * k.r_m, x.v_m_s + c * k.v_m_s}; };
  const OrbitState k1 = d(s), k2 = d(add(s, k1, h / 2)), k3 = d(add(s, k2, h / 2)), k4 = d(add(s, k3, h));
  return {s.r_m + h / 6 * (k1.r_m + 2 * k2.r_m + 2 * k3.r_m + k4.r_m), s.v_m_s + h / 6 * (k1.v_m_s + 2 * k2.v_m_s + 2 * k3.v_m_s + k4.v_m_s)};
}

/// Osculating a, i, e cos(omega), e sin(omega) and the argument of latitude u of a state.
struct Osculating {
  double a, i, ex, ey, u;
};

Osculating osculating(const OrbitState& s, double gm) {
  const Eigen::Vector3d& r = s.r_m;
  const Eigen::Vector3d& v = s.v_m_s;
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(h).normalized();
  const Eigen::Vector3d across = h.normalized().cross(node);
  const Eigen::Vector3d e = ((v.squaredNorm() - gm / r.norm()) * r - r.dot(v) * v) / gm;
  Osculating o;
  o.a = 1.0 / (2.0 / r.norm() - v.squaredNorm() / gm);
  o.i = std::atan2(std::hypot(h.x(), h.y()), h.z());
  o.ex = e.dot(node), o.ey = e.dot(across);
  o.u = std::atan2(r.dot(across), r.dot(node));
  return o;
}

/// The state of osculating a, i, node, ex, ey and u.
OrbitState state(double a, double i, double raan, double ex, double ey, double u, double gm) {
  const double e = std::hypot(ex, ey), omega = std::atan2(ey, ex), nu = u - omega, p = a * (1 - e * e);
  const double r = p / (1 + e * std::cos(nu));
  const Eigen::Vector3d r_pf(r * std::cos(nu), r * std::sin(nu), 0);
  const Eigen::Vector3d v_pf = std::sqrt(gm / p) * Eigen::Vector3d(-std::sin(nu), e + std::cos(nu), 0);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(i, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(omega, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return {R * r_pf, R * v_pf};
}

/// The angle from a to b, in [0, 2 pi).
double ahead(double a, double b) {
  const double d = std::fmod(b - a, 2 * std::numbers::pi);
  return d < 0 ? d + 2 * std::numbers::pi : d;
}

}  // namespace

MeanElements mean_elements(const OrbitState& s0, const ZonalField& f) {
  OrbitState s = s0;
  const double u0 = osculating(s, f.gm_m3_s2).u;
  MeanElements m;
  double t = 0, covered = 0;
  // trapezoidal time average over one revolution of u, the last step cut where u returns
  Osculating prev = osculating(s, f.gm_m3_s2);
  for (int k = 0; k < 1000000; ++k) {
    const OrbitState next = rk4(s, step_s, f);
    const Osculating o = osculating(next, f.gm_m3_s2);
    const double du = ahead(prev.u, o.u);
    double h = step_s, w = 1;
    if (covered + du >= 2 * std::numbers::pi) w = (2 * std::numbers::pi - covered) / du, h = step_s * w;
    // the values at the cut, linearly between the step's ends
    const auto at = [&](double x0, double x1) { return x0 + w * (x1 - x0); };
    m.a_m += h / 2 * (prev.a + at(prev.a, o.a));
    m.inclination_rad += h / 2 * (prev.i + at(prev.i, o.i));
    m.ex += h / 2 * (prev.ex + at(prev.ex, o.ex));
    m.ey += h / 2 * (prev.ey + at(prev.ey, o.ey));
    t += h;
    if (w < 1) break;
    covered += du;
    s = next;
    prev = o;
  }
  GRACELOOP_REQUIRE(t > 0 && std::isfinite(u0), "mean_elements: the revolution did not close");
  m.a_m /= t, m.inclination_rad /= t, m.ex /= t, m.ey /= t;
  m.period_s = t;
  return m;
}

OrbitState state_for_mean(double a_m, double inclination_rad, double raan_rad, double u_rad, const ZonalField& f) {
  double a = a_m, i = inclination_rad, ex = 0, ey = 0;
  for (int k = 0; k < 20; ++k) {
    const OrbitState s = state(a, i, raan_rad, ex, ey, u_rad, f.gm_m3_s2);
    const MeanElements m = mean_elements(s, f);
    const double da = a_m - m.a_m, di = inclination_rad - m.inclination_rad;
    if (std::abs(da) < 1e-3 && std::abs(di) < 1e-10 && std::hypot(m.ex, m.ey) < 1e-9) return s;
    a += da, i += di, ex -= m.ex, ey -= m.ey;
  }
  throw Error("state_for_mean: the mean elements did not converge (a " + std::to_string(a_m) + " m, i " + std::to_string(inclination_rad) +
              " rad)");
}

Eigen::Matrix3d gcrf_to_cirs(const time::TimeTT& epoch) {
  double m[3][3];
  eraC2i06a(epoch.jd1(), epoch.jd2(), m);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  return R;
}

std::array<OrbitState, 2> pair_states_gcrf(const MeanOrbit& o, const time::TimeTT& epoch, const ZonalField& f) {
  const double deg = std::numbers::pi / 180.0;
  const double a = constants::earth_equatorial_radius_grs80_m + o.height_m;
  const Eigen::Matrix3d to_gcrf = gcrf_to_cirs(epoch).transpose();
  std::array<OrbitState, 2> out;
  const double u[2] = {o.arg_latitude_deg * deg, o.arg_latitude_deg * deg - o.separation_m / a};
  for (int k = 0; k < 2; ++k) {
    const OrbitState s = state_for_mean(a, o.inclination_deg * deg, o.raan_deg * deg, u[k], f);
    out[k] = {to_gcrf * s.r_m, to_gcrf * s.v_m_s};
  }
  return out;
}

}  // namespace graceloop::dynamics
