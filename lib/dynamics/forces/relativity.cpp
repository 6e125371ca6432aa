// Relativistic corrections to the geocentric motion (kind "relativity"), IERS Conventions 2010
// sec. 10.3, eq. 10.12, with the PPN parameters beta = gamma = 1 by default:
//   Schwarzschild:  GM/(c^2 r^3) { [2(beta + gamma) GM/r - gamma |v|^2] r + 2(1 + gamma)(r.v) v }
//   Lense-Thirring: (1 + gamma) GM/(c^2 r^3) [ 3/r^2 (r x v)(r.J) + (v x J) ]
//   de Sitter:      (1 + 2 gamma) [ Rdot x (-GM_S R/(c^2 R^3)) ] x v
// r, v the satellite's geocentric position and velocity (GCRF), GM the central field's, J the
// Earth's angular momentum per unit mass (|J| = 9.8e8 m^2/s, IERS 2010 sec. 10.3) along the
// Earth's rotation axis (the ITRF z axis in GCRF), R and Rdot the Earth's position and velocity
// relative to the Sun (minus the tabulated geocentric Sun and its central difference over
// +-60 s: error below 1e-4 m/s of 3e4 m/s). Sizes in a 500 km orbit: 2e-8, 2e-10 and 5e-11 m/s^2.
#include <Eigen/Geometry>

#include "core/constants.hpp"
#include "dynamics/force_term.hpp"

namespace graceloop::dynamics {

namespace {

struct RelativityConfig {
  bool schwarzschild = true, lense_thirring = true, de_sitter = true;
  double beta = 1, gamma = 1;                 ///< PPN parameters [1]
  double angular_momentum_m2_s = 9.8e8;       ///< |J|, the Earth's angular momentum per unit mass [m^2/s]
};

class Relativity final : public ForceTerm {
 public:
  Relativity(RelativityConfig c, double gm_m3_s2, std::shared_ptr<const ephemeris::SunMoonTable> table)
      : c_(c), gm_(gm_m3_s2), table_(std::move(table)) {}
  std::string_view name() const override { return "relativity"; }

  std::array<ForceContribution, 2> at(const PairInstant& x) const override {
    constexpr double c2 = constants::speed_of_light_m_s * constants::speed_of_light_m_s;
    const Eigen::Vector3d J = c_.angular_momentum_m2_s * x.rotation.R_itrf_gcrf.row(2).transpose();
    Eigen::Vector3d omega_ds = Eigen::Vector3d::Zero();  // Rdot x (-GM_S R/(c^2 R^3))
    if (c_.de_sitter) {
      const Eigen::Vector3d R = -x.r_sun_gcrf_m, Rdot = -sun_velocity_m_s(x);
      omega_ds = Rdot.cross(-constants::gm_sun_m3_s2 * R / (c2 * R.squaredNorm() * R.norm()));
    }
    std::array<ForceContribution, 2> out;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d& r = x.satellites[k].r_gcrf_m;
      const Eigen::Vector3d& v = x.satellites[k].v_gcrf_m_s;
      const double rn = r.norm(), f = gm_ / (c2 * rn * rn * rn);
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      if (c_.schwarzschild)
        a += f * ((2 * (c_.beta + c_.gamma) * gm_ / rn - c_.gamma * v.squaredNorm()) * r + 2 * (1 + c_.gamma) * r.dot(v) * v);
      if (c_.lense_thirring) a += (1 + c_.gamma) * f * (3 / (rn * rn) * r.cross(v) * r.dot(J) + v.cross(J));
      if (c_.de_sitter) a += (1 + 2 * c_.gamma) * omega_ds.cross(v);
      out[k].a_gcrf_m_s2 = a;
    }
    return out;
  }

 private:
  Eigen::Vector3d sun_velocity_m_s(const PairInstant& x) const {
    constexpr double h = 60.0;
    return (table_->sun_gcrf_m(x.epoch->tt_at(x.t_s + h)) - table_->sun_gcrf_m(x.epoch->tt_at(x.t_s - h))) / (2 * h);
  }
  RelativityConfig c_;
  double gm_;
  std::shared_ptr<const ephemeris::SunMoonTable> table_;
};

ForceDescription read(const config::Node& n) {
  const bool on = n.get<bool>("enabled", false, "", "relativistic corrections on (IERS 2010 eq. 10.12; off in Leipner et al.'s set-up)");
  RelativityConfig c;
  c.schwarzschild = n.get<bool>("schwarzschild", true, "", "Schwarzschild term (~2e-8 m/s^2 in a low orbit)");
  c.lense_thirring = n.get<bool>("lense_thirring", true, "", "Lense-Thirring term (~2e-10 m/s^2)");
  c.de_sitter = n.get<bool>("de_sitter", true, "", "de Sitter (geodetic precession) term (~5e-11 m/s^2)");
  c.beta = n.get<double>("ppn_beta", 1.0, "1", "PPN parameter beta (1 in general relativity)");
  c.gamma = n.get<double>("ppn_gamma", 1.0, "1", "PPN parameter gamma (1 in general relativity)");
  c.angular_momentum_m2_s = n.get<double>("angular_momentum_m2_s", 9.8e8, "m^2/s",
                                          "the Earth's angular momentum per unit mass |J| (IERS 2010 sec. 10.3)", config::non_negative);
  if (!on) return {};
  return {[c](const ForceBuildContext& ctx) -> std::unique_ptr<const ForceTerm> {
            return std::make_unique<Relativity>(c, ctx.central_gm_m3_s2, ctx.sun_moon);
          },
          {},
          std::nullopt};
}

}  // namespace

ForceKind relativity_kind() { return {"relativity", "relativistic corrections (IERS Conventions 2010 sec. 10.3)", "", read}; }

}  // namespace graceloop::dynamics
