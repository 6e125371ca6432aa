// The solid Earth tide raised by the Sun and the Moon (kind "solid_earth_tides"), IERS
// Conventions 2010 sec. 6.2 (tides/solid_earth.hpp): a correction of the central field's
// coefficients of degrees 2-4, evaluated once per instant from the tabulated Sun and Moon
// rotated to ITRF and the instant's Earth rotation angle.
#include "core/constants.hpp"
#include "core/error.hpp"
#include "dynamics/force_term.hpp"
#include "tides/solid_earth.hpp"

namespace graceloop::dynamics {

namespace {

class SolidEarthTides final : public FieldCorrection {
 public:
  explicit SolidEarthTides(tides::SolidEarthTide tide) : tide_(std::move(tide)) {}
  std::string_view name() const override { return "solid_earth_tides"; }
  gravity::Coefficients at(const PairInstant& x) const override {
    const Eigen::Matrix3d& R = x.rotation.R_itrf_gcrf;
    const tides::TideRaisingBody bodies[] = {{constants::gm_sun_m3_s2, R * x.r_sun_gcrf_m}, {constants::gm_moon_m3_s2, R * x.r_moon_gcrf_m}};
    return tide_.at(bodies, tides::tide_arguments(x.epoch->tt_at(x.t_s), x.rotation.era_rad));
  }

 private:
  tides::SolidEarthTide tide_;
};

/// Whether the permanent tide is removed: the key's value, or the field's tide system.
bool remove_permanent(const std::string& key, std::string_view tide_system, const InputLocation& where) {
  if (key != "field") return key == "remove";
  if (tide_system == "tide_free") return false;
  if (tide_system == "zero_tide") return true;
  throw InputError(where, "permanent_tide: field needs a tide-free or zero-tide gravity field, but forces.gravity's field states tide_system '" +
                              std::string(tide_system) + "'; set permanent_tide to keep (the field lacks the permanent tide) or remove (it holds it)");
}

ForceDescription read(const config::Node& n) {
  const bool on = n.get<bool>("enabled", false, "", "solid Earth tides on (IERS 2010 sec. 6.2; off in Leipner et al.'s set-up)");
  tides::SolidEarthTideSettings s;
  s.frequency_dependence = n.get<bool>("frequency_dependence", true, "", "Step 2: the frequency dependence of k_2m (IERS 2010 eq. 6.8, Tables 6.5a-c)");
  s.degree_4 = n.get<bool>("degree_4", true, "", "the degree-4 changes through k(+)_2m (IERS 2010 eq. 6.7)");
  const InputLocation where = n.location("permanent_tide");
  const std::string permanent = n.get<std::string>(
      "permanent_tide", "field", "",
      "the permanent part of the degree-2 zonal tide (IERS 2010 sec. 6.2.2): field (kept for a tide-free field, removed for a "
      "zero-tide one, from the file's tide_system), keep or remove",
      config::one_of({"field", "keep", "remove"}));
  if (!on) return {};
  return {{},
          [s, permanent, where](const ForceBuildContext& c) -> std::unique_ptr<const FieldCorrection> {
            tides::SolidEarthTideSettings t = s;
            t.remove_permanent = remove_permanent(permanent, c.central_tide_system, where);
            return std::make_unique<SolidEarthTides>(tides::SolidEarthTide(t, c.central_gm_m3_s2, c.central_radius_m));
          },
          std::nullopt};
}

}  // namespace

ForceKind solid_earth_tides_kind() {
  return {"solid_earth_tides", "solid Earth tides of the Sun and Moon (IERS Conventions 2010 sec. 6.2)", "", read, true};
}

}  // namespace graceloop::dynamics
