// The `controller:` section: which kinds exist and which gains each takes
// (shape, range, alternatives such as kp/kd or wn/zeta). The controllers
// themselves live in firmware/control/; this only checks what a scenario
// may say about them.
#pragma once

#include <string>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

const std::vector<std::string>& controller_kinds();

// Reads and validates `controller:` (a map) for `chain`.
Controller read_controller(const Field& f, const plant::Chain& chain);

}  // namespace tauq::scenario
