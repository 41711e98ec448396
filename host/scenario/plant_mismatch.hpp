// Model mismatch in a scenario's plant section: `plant.robot` (another
// built-in robot or URDF for the plant to simulate, with the same joints as
// the scenario's robot, which the firmware's model stays) and
// `plant.perturb` (per link: mass_scale, inertia_scale, com_offset; per
// joint: viscous, coulomb added to plant.friction). docs/scenario-format.md.
#pragma once

#include "host/scenario/scenario.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

// Reads `robot` and `perturb` from the plant section into p (after the
// friction fields are read). `chain` is the scenario's robot.
void read_plant_mismatch(MapReader& plant, const plant::Chain& chain, const std::string& display_name,
                         const LoadOptions& options, PlantOptions& p);

}  // namespace tauq::scenario
