// A chain (plant::Chain, fixed joints already folded) as URDF text that
// plant::load_chain reads back to the same chain: base link, one link per
// movable joint with its inertial (mass, COM, inertia about the COM in the
// link's axes), joints with origin (xyz, rpy), axis, limits and <dynamics
// damping friction> (the viscous and Coulomb friction the firmware's model
// compensates with `controller.friction: model`), then a fixed joint to the
// end-effector link. %.17g: every double survives the round trip.
#pragma once

#include <string>

#include "plant/urdf_chain.hpp"

namespace tauq::identify {

std::string urdf_text(const plant::Chain& chain, const std::string& robot_name, const std::string& comment);

}  // namespace tauq::identify
