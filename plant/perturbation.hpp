// Model mismatch: the plant's body differs from the model the firmware
// carries. Per link i (0-based, base to tip): mass × mass_scale[i], the
// inertia about the COM × inertia_scale[i], the COM moved by com_offset[i]
// (m, in link i's frame). Applied to the Chain before a plant is built (as
// with_payload is), so the ODE and the RK4 reference plant see the same body.
// Joint friction mismatch is PlantOptions' viscous / coulomb.
#pragma once

#include <array>
#include <vector>

#include "plant/urdf_chain.hpp"

namespace tauq::plant {

struct Perturbation {
    std::vector<double> mass_scale;                 // > 0 per link; empty: 1
    std::vector<double> inertia_scale;              // > 0 per link; empty: 1
    std::vector<std::array<double, 3>> com_offset;  // m per link, link frame; empty: 0

    bool empty() const { return mass_scale.empty() && inertia_scale.empty() && com_offset.empty(); }
};

// Throws std::invalid_argument if a non-empty vector does not have one entry
// per link, or a scale is not finite and > 0, or an offset is not finite.
Chain perturbed(const Chain& chain, const Perturbation& p);

}  // namespace tauq::plant
