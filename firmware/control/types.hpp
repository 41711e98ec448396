// What every joint-space controller reads and writes: the measured joint
// state, the joint reference of the tick, and the limited torque command.
#pragma once

#include <cstdint>
#include <type_traits>

#include "fx/generic.hpp"
#include "model/spatial.hpp"

namespace tauq::control {

// The measured joint angle at the encoder's resolution (issue 22), where q
// (Q16.16: 15 urad; Q11.20: 0.95 urad) rounds away a 2^20-count encoder's
// 6 urad or a 2^24-count one's 0.37 urad: in fixed point, each joint's angle
// modulo 1 rad (or m) in Q0.32 (2.3e-10; one 2^24 count is 1608.5 LSB), from
// the counts by one product (app/joint_estimator.hpp). Modulo 1 because only
// the joint error needs it and that is small: p_term below takes the rest
// from q. Floating scalars have no such member (q is the fine angle).
template <typename S>
constexpr bool kFineJointError = fx::kIsFixed<S>;

template <int N>
struct FineAngles {
    uint32_t frac[N];  // round(2^32 q_exact) mod 2^32
};
// A member that is there only in fixed point (else empty, with nothing to initialise).
struct NoFineAngle {};
template <typename S, int N>
using FineAnglesT = std::conditional_t<fx::kIsFixed<S>, FineAngles<N>, NoFineAngle>;

template <typename S, int N>
struct JointState {
    model::VecN<S, N> q;   // rad (m)
    model::VecN<S, N> qd;  // rad/s (m/s)
    // q at the encoder's resolution, when the caller has it (app/joint_estimator.hpp):
    // the joint-space controllers form K_P (q_ref - q) from it (p_term below).
    std::conditional_t<fx::kIsFixed<S>, const FineAngles<N>*, NoFineAngle> q_fine{};
};

// K_P (q_ref - q) for joint i, one rounding. With the fine angle, where
// |q_ref - q| < 1/4 rad (m): the error e in Q0.32, q_ref's raw value shifted
// to Q32 minus the fine angle modulo 2^32, is exact, because q is within
// half its LSB of the exact angle (and 2.4e-10 rad a turn, 2 pi's rounding
// in Q28: under 0.03 rad for the 2^27 turns of int32 counts of an encoder
// of 16 or more counts a turn), so |e| < 1/2 fits the int32 (q saturates
// only beyond 2^(31-F) rad, twice every robot's limits, never near q_ref).
// K_P e is then the high word of one SMULL, rounded: |kp raw| < 2^31 and
// |e| <= 2^31 keep it below 2^30, nothing to clamp (no 64-bit shift either:
// the fine format is Q32 so that both products' shifts are 32). Beyond 1/4
// rad, q (q's rounding is then under 2^(1-F) of the error).
template <typename S, int N>
TAUQ_FX_INLINE inline S p_term(const model::VecN<S, N>& kp, const model::VecN<S, N>& q_ref, const JointState<S, N>& s,
                               int i) {
    const S d = q_ref(i) - s.q(i);
    if constexpr (kFineJointError<S>) {
        constexpr int F = S::kFracBits;
        static_assert(F >= 2 && F < 32, "a format with an integer bit and a quarter");
        const bool small = static_cast<uint32_t>(d.raw()) + (uint32_t{1} << (F - 2)) < (uint32_t{1} << (F - 1));
        if (s.q_fine != nullptr && small) {
            const uint32_t ref = static_cast<uint32_t>(q_ref(i).raw()) << (32 - F);
            const int32_t e = static_cast<int32_t>(ref - s.q_fine->frac[i]);
            return S::from_raw(static_cast<int32_t>(fx::detail::round_shift(int64_t{kp(i).raw()} * e, 32)));
        }
    }
    return kp(i) * d;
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
