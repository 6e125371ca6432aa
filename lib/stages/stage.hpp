// A stage of the closed loop as one unit of the library, and the table of them that
// `graceloop run` executes.
//
// Every stage has the same small interface: `check` reads and checks its part of a scenario
// without doing any work (InputError naming file and key; nothing written, no collective
// calls), `run` states its identity (the resolved settings plus the config hashes of its input
// files), returns at once when a complete output of that identity is there, and otherwise
// writes its output into the scenario's run directory. A stage's own subcommand (apps/cmd_*.cpp)
// only parses its command line and calls the same functions of the stage's file here.
#pragma once

#include <string>

#include "campaign/plan.hpp"

namespace graceloop::stages {

struct Stage {
  std::string name;             ///< as a campaign's `stages:` names it
  campaign::StageFunction run;  ///< runs it for one scenario on the context's ranks
  campaign::StageCheck check;   ///< the up-front check (empty: the stage has nothing to check before it runs)
};

Stage lut_stage();       ///< stages/lut.hpp
Stage orbit_stage();     ///< stages/orbit.hpp
Stage noise_stage();     ///< stages/noise.hpp
Stage lifetime_stage();  ///< stages/lifetime.hpp
Stage gfr_stage();       ///< stages/gfr.hpp
Stage report_stage();    ///< stages/report.hpp

/// The stages `graceloop run` knows: lut, orbit, noise, lifetime, gfr, report.
const campaign::StageTable& table();

}  // namespace graceloop::stages
