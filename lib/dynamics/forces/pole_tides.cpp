// The solid Earth and ocean pole tides (kind "pole_tides"), IERS Conventions 2010 sec. 6.4 and
// 6.5 (tides/pole.hpp): a correction of the central field's C21, S21 from the polar motion the
// instant's Earth rotation applied (zero with `earth_rotation.model: uniform`).
#include "dynamics/force_term.hpp"
#include "tides/pole.hpp"

namespace graceloop::dynamics {

namespace {

class PoleTides final : public FieldCorrection {
 public:
  PoleTides(tides::PoleTideSettings s, double gm_m3_s2, double radius_m) : s_(s), gm_(gm_m3_s2), radius_(radius_m) {}
  std::string_view name() const override { return "pole_tides"; }
  gravity::Coefficients at(const PairInstant& x) const override {
    return tides::pole_tide(s_, x.epoch->tt_at(x.t_s).mjd(), x.rotation.xp_rad, x.rotation.yp_rad, gm_, radius_);
  }

 private:
  tides::PoleTideSettings s_;
  double gm_, radius_;
};

ForceDescription read(const config::Node& n) {
  const bool on = n.get<bool>("enabled", false, "", "pole tides on (IERS 2010 sec. 6.4, 6.5; off in Leipner et al.'s set-up)");
  tides::PoleTideSettings s;
  s.solid = n.get<bool>("solid_earth", true, "", "the solid Earth pole tide (IERS 2010 eq. 6.22)");
  s.ocean = n.get<bool>("ocean", true, "",
                        "the ocean pole tide's degree-2 part (IERS 2010 eq. 6.24; its higher degrees need the Desai 2002 coefficient file, "
                        "not in the data directory)");
  const std::string mean = n.get<std::string>("mean_pole", "secular", "",
                                              "conventional mean pole: secular (the IERS 2010 conventions' 2018 update, linear; as "
                                              "GRACE-FO and ITSG processing) or iers2010 (eq. 7.25 as published: cubic to 2010, then linear)",
                                              config::one_of({"iers2010", "secular"}));
  s.mean_pole = mean == "secular" ? tides::MeanPole::secular : tides::MeanPole::iers2010;
  if (!on) return {};
  return {{},
          [s](const ForceBuildContext& c) -> std::unique_ptr<const FieldCorrection> {
            return std::make_unique<PoleTides>(s, c.central_gm_m3_s2, c.central_radius_m);
          },
          std::nullopt};
}

}  // namespace

ForceKind pole_tides_kind() { return {"pole_tides", "solid Earth and ocean pole tides (IERS Conventions 2010 sec. 6.4, 6.5)", "", read, true}; }

}  // namespace graceloop::dynamics
