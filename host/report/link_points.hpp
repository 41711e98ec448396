// Where the arm is: the base origin, every joint frame origin and the end
// effector, from forward kinematics with the firmware's own model code
// (firmware/model/kinematics.hpp) in double. Drawn by `tauq replay` and used
// for the desired end-effector path of joint-space runs in `tauq plot`.
#pragma once

#include <array>
#include <vector>

#include "plant/urdf_chain.hpp"

namespace tauq::report {

using Point = std::array<double, 3>;  // m, base frame

// For each joint vector in `qs` (chain.dof() entries each): dof + 2 points,
// base origin, joint 1..N frame origins, end effector. Throws
// plant::ModelError for a chain of more than kMaxJoints joints and
// std::invalid_argument for a joint vector of the wrong size.
std::vector<std::vector<Point>> link_points(const plant::Chain& chain, const std::vector<std::vector<double>>& qs);

}  // namespace tauq::report
