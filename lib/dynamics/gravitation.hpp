// The Earth's gravitation as a scenario's config declares it, on its own: the central field
// (forces.gravity: static and time-variable) and the corrections of its coefficients (the
// registered FieldCorrection kinds, the tides), with the Earth rotation (earth_rotation) and the
// Sun and Moon they are evaluated with; no satellites and no other forces. prepare_models builds
// the orbit's force model on these pieces; the gfr stage rebuilds them from an orbit file's
// resolved config as the truth its observations hold, and from its own choices as the
// background it reduces them by (background/background.hpp).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "dynamics/force_term.hpp"
#include "dynamics/forces/gravity.hpp"
#include "ephemeris/sun_moon.hpp"
#include "time/time.hpp"

namespace graceloop::dynamics {

/// The section earth_rotation: GCRF <-> ITRF.
struct RotationConfig {
  std::string model = "iers";                 ///< iers | uniform
  std::string eop_file = "eop/finals2000A.all";
  bool subdaily_eop = true;                   ///< add the sub-daily ocean-tide and libration EOP terms
  std::string leap_second_file = "eop/tai-utc.dat";  ///< USNO tai-utc.dat, checked against ERFA over the span
  double omega_rad_s = constants::earth_rotation_rate_rad_s;  ///< uniform model rate [rad/s]
  double theta0_rad = 0;                      ///< uniform model angle at the epoch [rad]
  /// Reads the keys of earth_rotation.
  static RotationConfig read(const config::Node& section);
};

/// The forces are evaluated from this long before the epoch to this long after the span's
/// end (integrator start-up and overshoot) [s].
inline constexpr double force_margin_s = 600.0;

/// The section `forces` as read: the central field and every registered kind that is on.
struct ForceSections {
  GravityConfig gravity;                                               ///< forces.gravity
  std::vector<std::pair<std::string, ForceBuilder>> forces;            ///< the terms that are on, in the order of the sum
  std::vector<std::pair<std::string, CorrectionBuilder>> corrections;  ///< the correction kinds that are on, in registry order
  std::optional<EclipseModel> shadow;                                  ///< a radiation kind's Earth-shadow model
  /// Reads forces.gravity and each registered kind's forces.<name>, and finishes them
  /// (unknown keys are errors); the caller finishes `forces` itself.
  static ForceSections read(const config::Node& forces);
};

/// The central field's part of a scenario config.
struct GravitationConfig {
  GravityConfig gravity;                                               ///< forces.gravity
  std::vector<std::pair<std::string, CorrectionBuilder>> corrections;  ///< the correction kinds that are on, in registry order
  RotationConfig rotation;                                             ///< earth_rotation
  /// Reads forces.gravity, every registered kind's forces.<name> (keeping the corrections)
  /// and earth_rotation of a scenario's root node; other sections are not looked at.
  static GravitationConfig read(const config::Node& root);
};

/// The built pieces over the span [-force_margin_s, span_s + force_margin_s]: the Earth
/// rotation, the Sun and Moon, the central field, and what a term or correction is built with.
/// Holds its epoch (the instants and the build context refer to it): neither copied nor moved.
class Gravitation {
 public:
  /// Loads the data (EOP, gravity field) with the orbit stage's coverage checks of the EOP and
  /// leap seconds (InputError at `where`, the config's epoch key).
  Gravitation(const GravityConfig& gravity, const RotationConfig& rotation, const time::TimeUTC& epoch_utc, double span_s,
              const InputLocation& where);
  Gravitation(const Gravitation&) = delete;
  Gravitation& operator=(const Gravitation&) = delete;

  /// The corrections of a config, built against this field (its GM, R, degree, tide system).
  std::vector<std::unique_ptr<const FieldCorrection>> build(const std::vector<std::pair<std::string, CorrectionBuilder>>& builders) const;
  /// What terms and corrections are built with.
  ForceBuildContext context() const;
  /// The instant t_s (TT s since the epoch) without satellites: rotation, Sun, Moon (what a
  /// correction reads).
  PairInstant instant(double t_s) const;
  /// The same as a function that holds what it needs (it outlives this object).
  std::function<PairInstant(double)> instants() const;

  const Epoch& epoch() const { return epoch_; }
  const EarthRotationModel& rotation() const { return rotation_; }
  const GravityModel& field() const { return field_; }
  const std::shared_ptr<const ephemeris::SunMoonTable>& sun_moon() const { return sun_moon_; }

 private:
  Epoch epoch_;
  double span_s_;
  InputLocation where_;
  EarthRotationModel rotation_;
  std::shared_ptr<const ephemeris::SunMoonTable> sun_moon_;
  GravityModel field_;
};

/// The sum of the corrections at x (degree the highest of theirs; zero of degree 0 when there
/// are none), in GM and R of `field`.
gravity::Coefficients sum_at(const std::vector<std::unique_ptr<const FieldCorrection>>& corrections, const PairInstant& x,
                             const GravityModel& field);

}  // namespace graceloop::dynamics
