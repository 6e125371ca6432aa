// The central body's field and its term (see gravity.hpp).
#include "dynamics/forces/gravity.hpp"

#include "core/datadir.hpp"
#include "gravity/field.hpp"
#include "gravity/icgem.hpp"

namespace graceloop::dynamics {

GravityConfig GravityConfig::read(const config::Node& g) {
  GravityConfig c;
  c.enabled = g.get<bool>("enabled", true, "", "gravity field on");
  c.model = g.get<std::string>("model", "spherical_harmonics", "", "spherical_harmonics (ICGEM file), point_mass or low_degree (J2, C22, S22)",
                               config::one_of({"spherical_harmonics", "point_mass", "low_degree"}));
  c.file = g.get<std::string>("file", "gravity/eigen-6s.gfc", "", "ICGEM .gfc file (relative to the data directory, or absolute)");
  c.degree = g.get<int>("degree", 90, "1", "maximum degree and order", config::non_negative_int);
  c.gm_m3_s2 = g.get<double>("gm_m3_s2", constants::gm_earth_egm2008_m3_s2, "m^3/s^2", "GM (point_mass, low_degree; EGM2008 and EIGEN-6S header value)", config::positive);
  c.radius_m = g.get<double>("radius_m", constants::radius_earth_egm2008_m, "m", "reference radius (low_degree; EGM2008 header value)", config::positive);
  c.j2 = g.get<double>("j2", constants::j2_earth_egm2008, "1", "unnormalised J2 = -C20 (low_degree; EGM2008 tide-free: -sqrt(5) C20bar)");
  c.c22 = g.get<double>("c22", 0.0, "1", "unnormalised C22 (low_degree)");
  c.s22 = g.get<double>("s22", 0.0, "1", "unnormalised S22 (low_degree)");
  c.time_variable = g.get<std::string>("time_variable", "interpolated", "",
                                       "the file's time-variable terms (trend, periodic): interpolated (evaluated every time_variable_step_h "
                                       "from the epoch, linear in time between) or epoch (evaluated at the epoch and held)",
                                       config::one_of({"interpolated", "epoch"}));
  c.time_variable_step_s =
      g.get<double>("time_variable_step_h", 24.0, "h", "node spacing of time_variable: interpolated", config::positive) * 3600.0;
  return c;
}

GravityModel build_gravity(const GravityConfig& g, const Epoch& epoch, double t_begin_s, double t_end_s) {
  if (g.model == "point_mass") return GravityModel::low_degree(g.gm_m3_s2, g.radius_m, 0.0);
  if (g.model == "low_degree") return GravityModel::low_degree(g.gm_m3_s2, g.radius_m, g.j2, g.c22, g.s22);
  auto icgem = gravity::IcgemModel::read(data_file(g.file), g.degree);
  GravityModel m;
  m.name = "spherical_harmonics " + icgem.header().model_name + " d/o " + std::to_string(g.degree);
  if (icgem.time_variable() && g.time_variable == "interpolated") {
    auto field = std::make_shared<const gravity::TimeVariableField>(icgem, epoch.tt.mjd(), g.time_variable_step_s, t_begin_s, t_end_s);
    m.gm_m3_s2 = field->gm_m3_s2();
    m.radius_m = field->radius_m();
    m.time_variable = "interpolated";
    m.time_variable_step_s = g.time_variable_step_s;
    m.evaluate = [field](double t, const Eigen::Vector3d& r) {
      auto pa = field->potential_acceleration(t, r);
      return GravityValue{pa.potential_m2_s2, pa.acceleration_itrf_m_s2};
    };
    return m;
  }
  auto field = std::make_shared<const gravity::SphericalHarmonicField>(icgem.at_epoch_mjd_tt(epoch.tt.mjd()),
                                                                       gravity::SphericalHarmonicField::Outputs::acceleration);
  m.gm_m3_s2 = field->gm_m3_s2();
  m.radius_m = field->radius_m();
  m.time_variable = icgem.time_variable() ? "epoch" : "none";
  m.evaluate = [field](double, const Eigen::Vector3d& r) {
    auto pa = field->potential_acceleration(r);
    return GravityValue{pa.potential_m2_s2, pa.acceleration_itrf_m_s2};
  };
  return m;
}

namespace {

/// a = R_itrf_gcrf^T grad U(r_itrf): the field evaluated Earth-fixed, rotated to GCRF.
class CentralField final : public ForceTerm {
 public:
  explicit CentralField(GravityModel field) : field_(std::move(field)) {}
  std::string_view name() const override { return "gravity"; }
  std::array<ForceContribution, 2> at(const PairInstant& x) const override {
    std::array<ForceContribution, 2> c;
    for (int k = 0; k < 2; ++k)
      c[k].a_gcrf_m_s2 = x.rotation.R_itrf_gcrf.transpose() * field_.evaluate(x.t_s, x.satellites[k].r_itrf_m).acceleration_itrf_m_s2;
    return c;
  }

 private:
  GravityModel field_;
};

}  // namespace

std::unique_ptr<const ForceTerm> central_field_term(GravityModel field) { return std::make_unique<CentralField>(std::move(field)); }

}  // namespace graceloop::dynamics
