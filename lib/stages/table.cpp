#include "stages/stage.hpp"

namespace graceloop::stages {

const campaign::StageTable& table() {
  static const campaign::StageTable t = [] {
    campaign::StageTable out;
    for (Stage s : {lut_stage(), orbit_stage(), noise_stage(), lifetime_stage(), gfr_stage(), report_stage()}) {
      if (s.check) out.checks.emplace_back(s.name, std::move(s.check));
      out.stages.emplace_back(std::move(s.name), std::move(s.run));
    }
    return out;
  }();
  return t;
}

}  // namespace graceloop::stages
