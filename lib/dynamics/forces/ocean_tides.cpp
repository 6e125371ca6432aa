// The ocean tide (kind "ocean_tides"), IERS Conventions 2010 sec. 6.3 (tides/ocean.hpp): a
// correction of the central field's coefficients of degrees 2..`degree` from a model file in
// the conventions' format (FES2004 by default), evaluated once per instant from the Doodson
// arguments of its time and Earth rotation angle. Degrees above the central field's are not
// synthesised (the field's degree bounds the sum).
#include <algorithm>

#include "core/datadir.hpp"
#include "dynamics/force_term.hpp"
#include "tides/ocean.hpp"

namespace graceloop::dynamics {

namespace {

class OceanTides final : public FieldCorrection {
 public:
  OceanTides(tides::OceanTideModel model, double gm_m3_s2, double radius_m) : model_(std::move(model)), gm_(gm_m3_s2), radius_(radius_m) {}
  std::string_view name() const override { return "ocean_tides"; }
  gravity::Coefficients at(const PairInstant& x) const override {
    return model_.at(tides::tide_arguments(x.epoch->tt_at(x.t_s), x.rotation.era_rad), gm_, radius_);
  }

 private:
  tides::OceanTideModel model_;
  double gm_, radius_;
};

ForceDescription read(const config::Node& n) {
  const bool on = n.get<bool>("enabled", false, "", "ocean tides on (IERS 2010 sec. 6.3; off in Leipner et al.'s set-up)");
  const std::string file = n.get<std::string>("file", "tides/fes2004_Cnm-Snm.dat", "",
                                              "ocean-tide model in the IERS format (eq. 6.15; data directory relative or absolute): FES2004's "
                                              "main and long-period waves by default");
  const int degree = n.get<int>("degree", 0, "1", "highest degree used (0: all the file holds; the central field's degree bounds the sum)",
                                config::non_negative_int);
  const double error = n.get<double>(
      "error_relative", 0.0, "1",
      "a seeded random error of the model (tides::OceanTideModel::with_error): each coefficient of wave f and degree n plus "
      "error_relative times the wave's degree RMS times N(0, 1); a stand-in for the difference between two tide models as "
      "the gfr stage's background (docs/gfr.md, \"Truth and background\"); 0: the file's model",
      config::within(0, 10, "of each wave's degree RMS"));
  const int seed = n.get<int>("error_seed", 1, "1", "seed of error_relative's random numbers", config::non_negative_int);
  if (!on) return {};
  return {{},
          [file, degree, error, seed](const ForceBuildContext& c) -> std::unique_ptr<const FieldCorrection> {
            // the central field's degree bounds what the one-pass synthesis holds
            const auto model = tides::OceanTideModel::read(data_file(file), degree == 0 ? -1 : degree);
            return std::make_unique<OceanTides>(model.truncated(c.central_degree).with_error(error, static_cast<std::uint64_t>(seed)),
                                                c.central_gm_m3_s2, c.central_radius_m);
          },
          std::nullopt};
}

}  // namespace

ForceKind ocean_tides_kind() { return {"ocean_tides", "ocean tides from a model file (IERS Conventions 2010 sec. 6.3)", "", read, true}; }

}  // namespace graceloop::dynamics
