// Forces on the pair (see forces.hpp).
#include "dynamics/forces.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include "attitude/pointing.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "ephemeris/sun_moon.hpp"

namespace graceloop::dynamics {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Eigen::Vector3d third_body(const Eigen::Vector3d& r, const Eigen::Vector3d& s, double gm) {
  Eigen::Vector3d d = s - r;
  double dn = d.norm(), sn = s.norm();
  return gm * (d / (dn * dn * dn) - s / (sn * sn * sn));
}
}  // namespace

PairState PairState::from_array(const double* y) {
  PairState s;
  for (int k = 0; k < 2; ++k) {
    s.r_gcrf_m[k] = Eigen::Vector3d(y[6 * k], y[6 * k + 1], y[6 * k + 2]);
    s.v_gcrf_m_s[k] = Eigen::Vector3d(y[6 * k + 3], y[6 * k + 4], y[6 * k + 5]);
  }
  return s;
}

void PairState::to_array(double* y) const {
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) {
      y[6 * k + i] = r_gcrf_m[k][i];
      y[6 * k + 3 + i] = v_gcrf_m_s[k][i];
    }
}

ForceModel::ForceModel(Epoch epoch, ForceSettings settings, EarthRotationModel rotation, GravityModel gravity,
                       std::optional<DensityModel> density, std::array<SatelliteBody, 2> bodies, double t_begin,
                       double t_end)
    : epoch_(epoch),
      settings_(settings),
      rotation_(std::move(rotation)),
      gravity_(std::move(gravity)),
      density_(std::move(density)),
      bodies_(std::move(bodies)),
      sun_moon_(epoch.tt_at(t_begin), epoch.tt_at(t_end)) {
  GRACELOOP_REQUIRE(!settings_.drag || density_, "drag needs a density model");
  GRACELOOP_REQUIRE(gravity_.gm_m3_s2 > 0 && std::isfinite(gravity_.gm_m3_s2),
                    "the gravity model '" + gravity_.name + "' has no positive GM (" + std::to_string(gravity_.gm_m3_s2) +
                        " m^3/s^2); it is also the GM of the attitude reference and the gravity-gradient torque");
}

Eigen::Vector3d ForceModel::sun_gcrf_m(double t) const { return sun_moon_.sun_gcrf_m(epoch_.tt_at(t)); }

std::array<ForceDetail, 2> ForceModel::evaluate(double t, const PairState& s,
                                                const std::array<Eigen::Quaterniond, 2>& error) const {
  auto t0 = Clock::now();
  frames::EarthRotation rot = rotation_.at(t);
  timing_.rotation_s += since(t0);
  t0 = Clock::now();
  const bool need_sun = settings_.sun || settings_.srp;
  Eigen::Vector3d r_sun = need_sun ? sun_gcrf_m(t) : Eigen::Vector3d::Zero();
  Eigen::Vector3d r_moon = settings_.moon ? sun_moon_.moon_gcrf_m(epoch_.tt_at(t)) : Eigen::Vector3d::Zero();
  std::optional<time::TimeUTC> utc;
  if (settings_.drag) utc = epoch_.utc_at(t);
  timing_.other_s += since(t0);

  std::array<ForceDetail, 2> out;
  for (int k = 0; k < 2; ++k) {
    const SatelliteBody& body = bodies_[k];
    const Eigen::Vector3d& r = s.r_gcrf_m[k];
    const Eigen::Vector3d& v = s.v_gcrf_m_s[k];
    ForceDetail& d = out[k];
    d.r_itrf_m = rot.R_itrf_gcrf * r;
    d.v_itrf_m_s = rot.R_itrf_gcrf * v + rot.dR_itrf_gcrf * r;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (settings_.gravity) {
      t0 = Clock::now();
      a += rot.R_itrf_gcrf.transpose() * gravity_.evaluate(t, d.r_itrf_m).acceleration_itrf_m_s2;
      timing_.gravity_s += since(t0);
    }
    t0 = Clock::now();
    if (settings_.sun) a += third_body(r, r_sun, constants::gm_sun_m3_s2);
    if (settings_.moon) a += third_body(r, r_moon, constants::gm_moon_m3_s2);
    Eigen::Matrix3d R_srf = (error[k] * Eigen::Quaterniond(attitude::los_frame(r, s.r_gcrf_m[1 - k]))).toRotationMatrix();
    d.q_srf_gcrf = Eigen::Quaterniond(R_srf);
    timing_.other_s += since(t0);
    if (settings_.drag) {
      t0 = Clock::now();
      if (density_->needs_geodetic) d.geodetic = frames::to_geodetic(d.r_itrf_m);
      d.density_kg_m3 = density_->evaluate(*utc, d.r_itrf_m, d.geodetic);
      timing_.density_s += since(t0);
    }
    if (body.surface.drag) {
      t0 = Clock::now();
      Eigen::Vector3d v_rel_srf = R_srf * (rot.R_itrf_gcrf.transpose() * d.v_itrf_m_s);
      double vr = v_rel_srf.norm();
      SurfaceCoefficients c = body.surface.drag(v_rel_srf / vr);
      d.cross_section_area_m2 = c.projected_area_m2;
      if (settings_.drag) {
        double q = 0.5 * body.c_d * d.density_kg_m3 * vr * vr;
        d.a_drag_srf_m_s2 = q * c.force_srf_m2 / body.mass_kg;
        d.torque_drag_srf_N_m = q * c.torque_srf_m3;
      }
      timing_.surface_s += since(t0);
    }
    if (settings_.srp) {
      t0 = Clock::now();
      d.sunlight_fraction = sunlight_fraction(settings_.eclipse, r, r_sun);
      if (d.sunlight_fraction > 0) {
        Eigen::Vector3d to_sun = r_sun - r;
        double dist = to_sun.norm();
        double w = settings_.srp_flux_w_m2;
        if (settings_.srp_scale_with_distance) w *= (constants::au_m / dist) * (constants::au_m / dist);
        double p = d.sunlight_fraction * w / constants::speed_of_light_m_s;
        SurfaceCoefficients c = body.surface.srp(R_srf * (to_sun / dist));
        d.a_srp_srf_m_s2 = p * c.force_srf_m2 / body.mass_kg;
        d.torque_srp_srf_N_m = p * c.torque_srf_m3;
      }
      timing_.surface_s += since(t0);
    } else {
      d.sunlight_fraction = sunlight_fraction(settings_.eclipse, r, sun_gcrf_m(t));
    }
    a += R_srf.transpose() * (d.a_drag_srf_m_s2 + d.a_srp_srf_m_s2);
    d.a_total_gcrf_m_s2 = a;
  }
  ++timing_.evaluations;
  return out;
}

}  // namespace graceloop::dynamics
