// A payload at the end effector as a point mass rigidly merged into the last
// link (mass, COM and inertia by the parallel-axis theorem). Applied to the
// Chain before building a plant, so the ODE and reference plants (and a
// model the controller may use) see the same body.
#pragma once

#include "plant/urdf_chain.hpp"

namespace tauq::plant {

// mass in kg (>= 0), offset in m in the end-effector frame. Throws
// std::invalid_argument on a negative or non-finite mass.
Chain with_payload(const Chain& chain, double mass, const double (&offset_ee)[3]);

}  // namespace tauq::plant
