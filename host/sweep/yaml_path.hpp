// A scenario field by its path, as the scenario loader names fields in its
// messages: keys joined by '.', list entries by [i] (0-based), every entry
// of a list by [*]: "plant.perturb.mass_scale[2]", "controller.wn",
// "plant.perturb.com_offset[1][0]", "plant.perturb.mass_scale[*]".
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace tauq::sweep {

struct PathStep {
    std::string key;  // a map key, or empty for an index
    int index = -1;   // >= 0: list entry; -2: every entry ([*])
    bool every() const { return index == -2; }
};

// Throws std::invalid_argument saying what is wrong with the text.
std::vector<PathStep> parse_path(const std::string& text);

// The concrete paths `steps` names in `root` ([*] expanded to each entry),
// each as text ("a.b[0]"). Throws std::invalid_argument when an index is
// out of range or a list / map is missing where the path needs one
// (a missing final key is fine: set() creates it).
std::vector<std::string> expand(const YAML::Node& root, const std::vector<PathStep>& steps);

// Sets the field at a concrete path (no [*]) to `value`, creating missing
// map keys. Throws std::invalid_argument as expand() does.
void set(YAML::Node root, const std::vector<PathStep>& steps, const YAML::Node& value);

}  // namespace tauq::sweep
