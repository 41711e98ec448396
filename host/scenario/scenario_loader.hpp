// Loads and validates a scenario file (docs/scenario-format.md). Every
// problem is a ScenarioError "FILE:LINE:COL: field 'PATH': WHAT"; loading
// reads the scenario and its robot's URDF and writes nothing.
#pragma once

#include <string>

#include "host/scenario/scenario.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

struct LoadOptions {
    // Where built-in robot names (rrr3, planar2, rprp4, omni3, iiwa14)
    // are found as NAME.urdf.
    std::string robots_dir = "plant/robots";
};

const std::vector<std::string>& builtin_robot_names();

// A built-in robot name or a URDF path (relative to display_name's
// directory), loaded; fails at f. Sets urdf_path to the file read.
plant::Chain load_robot(const Field& f, const std::string& robot, const std::string& display_name,
                        const LoadOptions& options, std::string& urdf_path);

Scenario load_scenario(const std::string& path, const LoadOptions& options = {});

// The same from text; `display_name` stands for the file in messages and
// gives the default name (its stem). A relative URDF path in `robot` is
// taken relative to display_name's directory.
Scenario load_scenario_text(const std::string& text, const std::string& display_name, const LoadOptions& options = {});

}  // namespace tauq::scenario
