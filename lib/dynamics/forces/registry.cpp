// The registered force models, in the order of the sum after the central field (corrections
// of the central field, the tides, are summed into it in this order). Adding a
// model: its file under lib/dynamics/forces/ defines `ForceKind <name>_kind()`; declare it
// here and list it below (docs/README.md, "A new force model").
#include "dynamics/force_term.hpp"

namespace graceloop::dynamics {

ForceKind sun_kind();
ForceKind moon_kind();
ForceKind drag_kind();
ForceKind srp_kind();
ForceKind relativity_kind();
ForceKind solid_earth_tides_kind();
ForceKind ocean_tides_kind();
ForceKind pole_tides_kind();

std::span<const ForceKind> force_kinds() {
  static const ForceKind kinds[] = {sun_kind(), moon_kind(), drag_kind(), srp_kind(), relativity_kind(), solid_earth_tides_kind(),
                                    ocean_tides_kind(), pole_tides_kind()};
  return kinds;
}

}  // namespace graceloop::dynamics
