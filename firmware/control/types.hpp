// What every joint-space controller reads and writes: the measured joint
// state, the joint reference of the tick, and the limited torque command.
#pragma once

#include <cstdint>
#include <type_traits>

#include "fx/generic.hpp"
#include "model/spatial.hpp"

namespace tauq::control {

// The measured joint angle at the encoder's resolution (issue 22): Q4.27 in
// fixed point (+-16 rad or m, 7.5e-9: a 2^24-count encoder's 0.37 urad is
// 50 LSB, where Q11.20's LSB is 0.95 urad and Q16.16's 15 urad); the scalar
// itself for double and float.
template <typename S>
using FineAngleT = fx::FinerT<S, 27>;

// Whether the firmware forms the joint error from the fine angle: in the
// formats finer than Q16.16 (Q11.20: iiwa14, omni3). Q16.16 (rrr3, planar2,
// rprp4) keeps q: the fine path costs rrr3's computed torque ~60 of its
// 3,000 instructions a tick (docs/fixed-point.md, "Encoder resolution").
template <typename S>
constexpr bool kFineJointError = false;
template <int F>
constexpr bool kFineJointError<fx::Fixed<F>> = F > 16;

// A member that is there only where kFineJointError holds (else empty, with
// nothing to initialise: the Q16.16 tick is unchanged).
struct NoFineAngle {};
template <typename S, int N>
using FineAngles = std::conditional_t<kFineJointError<S>, model::VecN<FineAngleT<S>, N>, NoFineAngle>;

template <typename S, int N>
struct JointState {
    model::VecN<S, N> q;   // rad (m)
    model::VecN<S, N> qd;  // rad/s (m/s)
    // q at the encoder's resolution, when the caller has it (app/joint_estimator.hpp):
    // the joint-space controllers form K_P (q_ref - q) from it (p_term below).
    std::conditional_t<kFineJointError<S>, const FineAngles<S, N>*, NoFineAngle> q_fine{};
};

// K_P (q_ref - q) for joint i, one rounding. With the fine angle: q_ref - q in
// Q4.27 (exact; both are inside +-16 within the joint limits), so one
// encoder count moves the torque by K_P times it even below the format's LSB.
template <typename S, int N>
TAUQ_FX_INLINE inline S p_term(const model::VecN<S, N>& kp, const model::VecN<S, N>& q_ref, const JointState<S, N>& s,
                               int i) {
    if constexpr (kFineJointError<S>) {
        if (s.q_fine != nullptr) {
            using Fine = FineAngleT<S>;
            return fx::mul_as<S>(kp(i), fx::convert<Fine>(q_ref(i)) - (*s.q_fine)(i));
        }
    }
    return kp(i) * (q_ref(i) - s.q(i));
}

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
