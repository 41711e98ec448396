// Fields whose shape depends on the robot: joint vectors (DOF entries, or
// one value for every joint), positions inside the joint limits, task-space
// vectors and gains. Shared by the scenario loader's parts.
#pragma once

#include <vector>

#include "host/scenario/scenario.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

// Exactly DOF numbers; with `broadcast`, a single number stands for all.
std::vector<double> joint_values(const Field& f, const plant::Chain& chain, bool broadcast);
// Every value >= lo (per entry, naming the joint).
std::vector<double> joint_values_at_least(const Field& f, const plant::Chain& chain, bool broadcast, double lo);
// DOF positions, each inside its joint's [q_min, q_max].
std::vector<double> joint_positions(const Field& f, const plant::Chain& chain);
// Fails at the entry if q[i] is outside joint i's limits.
void check_joint_limits(const Field& f, const plant::Chain& chain, const std::vector<double>& q);
// Three numbers (x, y, z).
Vec3 vec3(const Field& f);
// A gain: one number, or `n` numbers; each >= lo (> lo when strict).
Gain gain(const Field& f, size_t n, double lo, bool strict);

}  // namespace tauq::scenario
