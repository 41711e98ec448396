// Per-joint effort limits, applied to every controller's output: one helper,
// one saturation flag word (bit i = joint i was clamped to +-tau_max(i)).
#pragma once

#include <cstdint>

#include "control/types.hpp"
#include "model/chain_params.hpp"

namespace tauq::control {

// The robot description's effort limits (URDF <limit effort=...>).
template <typename S, int N>
model::VecN<S, N> effort_limits(const model::ChainParams<S, N>& p) {
    model::VecN<S, N> out;
    for (int i = 0; i < N; ++i) out(i) = p.joints[i].tau_max;
    return out;
}

// Clamps tau(i) into [-tau_max(i), tau_max(i)]; tau_max(i) > 0 (checked by
// each controller's configure).
template <typename S, int N>
TorqueCommand<S, N> limit_torque(const model::VecN<S, N>& tau, const model::VecN<S, N>& tau_max) {
    TorqueCommand<S, N> out{tau, 0u};
    for (int i = 0; i < N; ++i) {
        if (tau(i) > tau_max(i)) {
            out.tau(i) = tau_max(i);
            out.saturated |= 1u << i;
        } else if (tau(i) < -tau_max(i)) {
            out.tau(i) = -tau_max(i);
            out.saturated |= 1u << i;
        }
    }
    return out;
}

}  // namespace tauq::control
