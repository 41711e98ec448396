// The loaded chain as an Orocos KDL chain: an independent oracle for FK,
// Jacobians and dynamics. Built from the Chain's numbers only, never from
// tauq's model code.
#pragma once

#include <kdl/chain.hpp>

#include "plant/urdf_chain.hpp"

namespace tauq::test {

// One segment per movable joint (tip = that joint's child link frame,
// inertia of the link, rotor inertia 0), then a fixed segment "<ee_link>"
// for the end-effector transform.
KDL::Chain to_kdl(const tauq::plant::Chain& chain);

}  // namespace tauq::test
