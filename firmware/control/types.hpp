// What every joint-space controller reads and writes: the measured joint
// state, the joint reference of the tick, and the limited torque command.
#pragma once

#include <cstdint>

#include "model/spatial.hpp"

namespace tauq::control {

template <typename S, int N>
struct JointState {
    model::VecN<S, N> q;   // rad (m)
    model::VecN<S, N> qd;  // rad/s (m/s)
};

template <typename S, int N>
struct JointReference {
    model::VecN<S, N> q;    // rad (m)
    model::VecN<S, N> qd;   // rad/s
    model::VecN<S, N> qdd;  // rad/s^2
    model::VecN<S, N> tau;  // torque feedforward, N m (used by the PID; 0 elsewhere)

    static JointReference hold(const model::VecN<S, N>& q) {
        const model::VecN<S, N> zero = model::VecN<S, N>::Zero();
        return {q, zero, zero, zero};
    }
};

// Torque after the effort limits; bit i of `saturated` set when joint i was clamped.
template <typename S, int N>
struct TorqueCommand {
    model::VecN<S, N> tau;  // N m (N)
    uint32_t saturated;
};

}  // namespace tauq::control
