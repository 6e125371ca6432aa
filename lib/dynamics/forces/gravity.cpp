// The central body's field and its term (see gravity.hpp).
#include "dynamics/forces/gravity.hpp"

#include <cmath>
#include <limits>

#include "core/datadir.hpp"
#include "dynamics/gravitation.hpp"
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
  c.correction_step_s = g.get<double>(
      "correction_step_s", 0.0, "s",
      "the tides (field corrections) evaluated every this many seconds from the epoch and linearly interpolated in between, "
      "in the one-pass synthesis (error below 4e-5 of the fastest wave, M4, at 60 s); 0: evaluated at every instant. With "
      "time_variable interpolated it must divide time_variable_step_h",
      config::within(0, 3600, "s"));
  if (!g.documenting() && c.correction_step_s > 0 && c.time_variable == "interpolated") {
    const double ratio = c.time_variable_step_s / c.correction_step_s;
    if (std::abs(ratio - std::round(ratio)) > 1e-9)
      g.fail("correction_step_s", "value " + std::to_string(c.correction_step_s) + " must divide time_variable_step_h (" +
                                      std::to_string(c.time_variable_step_s) + " s): the nodes of both interpolations must coincide");
  }
  return c;
}

GravityModel build_gravity(const GravityConfig& g, const Epoch& epoch, double t_begin_s, double t_end_s) {
  if (g.model == "point_mass") return GravityModel::low_degree(g.gm_m3_s2, g.radius_m, 0.0);  // tide-free: no C20 at all
  if (g.model == "low_degree") return GravityModel::low_degree(g.gm_m3_s2, g.radius_m, g.j2, g.c22, g.s22);
  auto icgem = gravity::IcgemModel::read(data_file(g.file), g.degree);
  GravityModel m;
  m.name = "spherical_harmonics " + icgem.header().model_name + " d/o " + std::to_string(g.degree);
  m.tide_system = icgem.header().tide_system;
  m.max_correction_degree = icgem.degree();
  auto value = [](const gravity::PotentialAcceleration& pa) { return GravityValue{pa.potential_m2_s2, pa.acceleration_itrf_m_s2}; };
  if (icgem.time_variable() && g.time_variable == "interpolated") {
    auto field = std::make_shared<const gravity::TimeVariableField>(icgem, epoch.tt.mjd(), g.time_variable_step_s, t_begin_s, t_end_s);
    m.gm_m3_s2 = field->gm_m3_s2();
    m.radius_m = field->radius_m();
    m.time_variable = "interpolated";
    m.time_variable_step_s = g.time_variable_step_s;
    m.evaluate = [field, value](double t, const Eigen::Vector3d& r) { return value(field->potential_acceleration(t, r)); };
    m.corrected = [field](double t, const gravity::Coefficients& delta) { return field->corrected(t, delta); };
    m.evaluate_corrected = [field, value](const Eigen::Vector3d& r, const gravity::WeightPrefix& p) {
      return value(field->static_field().potential_acceleration(r, p));
    };
    m.evaluate_between = [field, value](const Eigen::Vector3d& r, const gravity::WeightPrefix& b, const gravity::WeightPrefix& d, double w) {
      return value(field->static_field().potential_acceleration(r, b, d, w));
    };
    m.coefficients = [field](double t) { return field->coefficients_at(t); };
    return m;
  }
  auto held = std::make_shared<const gravity::Coefficients>(icgem.at_epoch_mjd_tt(epoch.tt.mjd()));
  auto field = std::make_shared<const gravity::SphericalHarmonicField>(*held, gravity::SphericalHarmonicField::Outputs::acceleration);
  m.gm_m3_s2 = field->gm_m3_s2();
  m.radius_m = field->radius_m();
  m.time_variable = icgem.time_variable() ? "epoch" : "none";
  m.evaluate = [field, value](double, const Eigen::Vector3d& r) { return value(field->potential_acceleration(r)); };
  m.corrected = [field](double, const gravity::Coefficients& delta) { return field->corrected(delta); };
  m.evaluate_corrected = [field, value](const Eigen::Vector3d& r, const gravity::WeightPrefix& p) {
    return value(field->potential_acceleration(r, p));
  };
  m.evaluate_between = [field, value](const Eigen::Vector3d& r, const gravity::WeightPrefix& b, const gravity::WeightPrefix& d, double w) {
    return value(field->potential_acceleration(r, b, d, w));
  };
  m.coefficients = [held](double) { return *held; };
  return m;
}

namespace {

/// a = R_itrf_gcrf^T grad U(r_itrf): the field evaluated Earth-fixed, rotated to GCRF.
class CentralField final : public ForceTerm {
 public:
  CentralField(GravityModel field, std::vector<std::unique_ptr<const FieldCorrection>> corrections, bool static_field, double step_s,
               std::function<PairInstant(double)> instant_at)
      : field_(std::move(field)), corrections_(std::move(corrections)), static_(static_field), step_(step_s), instant_at_(std::move(instant_at)) {}
  std::string_view name() const override { return "gravity"; }
  std::array<ForceContribution, 2> at(const PairInstant& x) const override {
    std::array<ForceContribution, 2> c;
    if (interpolating()) {
      const double w = hold_interval(x.t_s);
      for (int k = 0; k < 2; ++k)
        c[k].a_gcrf_m_s2 = x.rotation.R_itrf_gcrf.transpose() *
                           field_.evaluate_between(x.satellites[k].r_itrf_m, base_, rate_, w).acceleration_itrf_m_s2;
      return c;
    }
    if (!corrections_.empty() && !(held_.t_s == x.t_s)) held_ = hold(x);
    for (int k = 0; k < 2; ++k)
      c[k].a_gcrf_m_s2 = x.rotation.R_itrf_gcrf.transpose() * acceleration_itrf(x.t_s, x.satellites[k].r_itrf_m);
    return c;
  }

 private:
  /// The corrections at one instant, in the form the synthesis uses.
  struct Held {
    double t_s = std::numeric_limits<double>::quiet_NaN();
    gravity::WeightPrefix prefix;                              ///< field plus corrections, one pass
    std::shared_ptr<const gravity::SphericalHarmonicField> alone;  ///< the corrections as a field of their own
  };

  Held hold(const PairInstant& x) const {
    const gravity::Coefficients delta = sum_at(corrections_, x, field_);
    Held h;
    h.t_s = x.t_s;
    if (static_ && field_.corrected) h.prefix = field_.corrected(x.t_s, delta);
    else h.alone = std::make_shared<const gravity::SphericalHarmonicField>(delta, gravity::SphericalHarmonicField::Outputs::acceleration);
    return h;
  }

  Eigen::Vector3d acceleration_itrf(double t_s, const Eigen::Vector3d& r) const {
    if (corrections_.empty()) return field_.evaluate(t_s, r).acceleration_itrf_m_s2;
    if (!held_.alone) return field_.evaluate_corrected(r, held_.prefix).acceleration_itrf_m_s2;
    Eigen::Vector3d a = held_.alone->potential_acceleration(r).acceleration_itrf_m_s2;
    if (static_) a += field_.evaluate(t_s, r).acceleration_itrf_m_s2;
    return a;
  }

  /// Corrections interpolated between nodes k step: a spherical-harmonic field with its own term on.
  bool interpolating() const {
    return step_ > 0 && !corrections_.empty() && static_ && field_.corrected && field_.evaluate_between && instant_at_;
  }
  /// The corrected weights at node k (its own instant: rotation, Sun and Moon at k step).
  gravity::WeightPrefix prefix_at(long k) const {
    const double t = static_cast<double>(k) * step_;
    return field_.corrected(t, sum_at(corrections_, instant_at_(t), field_));
  }
  /// Holds the weights of the interval of t (base at its first node, rate to the next);
  /// returns w = (t - t_k)/step.
  double hold_interval(double t) const {
    const long k = static_cast<long>(std::floor(t / step_));
    if (k != node_) {
      base_ = k == node_ + 1 ? std::move(next_) : prefix_at(k);
      next_ = prefix_at(k + 1);
      rate_.rows = base_.rows;
      rate_.g.resize(base_.g.size());
      for (std::size_t i = 0; i < rate_.g.size(); ++i) rate_.g[i] = next_.g[i] - base_.g[i];
      node_ = k;
    }
    return (t - static_cast<double>(k) * step_) / step_;
  }

  GravityModel field_;
  std::vector<std::unique_ptr<const FieldCorrection>> corrections_;
  bool static_;
  double step_;
  std::function<PairInstant(double)> instant_at_;
  mutable Held held_;
  mutable long node_ = std::numeric_limits<long>::min();
  mutable gravity::WeightPrefix base_, next_, rate_;
};

}  // namespace

std::unique_ptr<const ForceTerm> central_field_term(GravityModel field, std::vector<std::unique_ptr<const FieldCorrection>> corrections,
                                                    bool static_field, double correction_step_s,
                                                    std::function<PairInstant(double)> instant_at) {
  return std::make_unique<CentralField>(std::move(field), std::move(corrections), static_field, correction_step_s, std::move(instant_at));
}

}  // namespace graceloop::dynamics
