// `tauq scenario check FILE...`: validates scenario files
// (docs/scenario-format.md) and prints one summary line per file: robot,
// DOF, controller, reference, duration and ticks. Any invalid file: every
// problem on stderr as FILE:LINE:COL: field '...': ..., nothing on stdout,
// exit status 2. Nothing is written.
#pragma once

#include <ostream>
#include <string>

#include "host/scenario/scenario.hpp"

namespace CLI {
class App;
}

namespace tauq::cli {

// Registers the `scenario` subcommand (with its `check` subcommand).
void add_scenario_command(CLI::App& app);

// "FILE: NAME: robot rrr3 (3 DOF), controller computed_torque/full,
// reference step (q), 3 s at 1000 Hz = 3000 ticks, fixed".
std::string scenario_summary(const scenario::Scenario& s);

}  // namespace tauq::cli
