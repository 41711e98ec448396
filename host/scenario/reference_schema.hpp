// The `reference:` section: step, joint_move, waypoints, sinusoid, line,
// circle, with the fields each kind takes and their checks against the
// robot (joint targets inside the limits, enough limits to plan a move
// without a duration).
#pragma once

#include "host/scenario/scenario.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

// `initial_q` is the start (empty when the scenario starts from an ee
// target) and `duration_s` the run's length, for the checks that need them.
Reference read_reference(const Field& f, const plant::Chain& chain, const std::vector<double>& initial_q,
                         double duration_s);

}  // namespace tauq::scenario
