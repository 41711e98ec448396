// The kinematic state of one axis (position, velocity, acceleration) and its
// motion under a constant jerk: the building block of the jerk-limited
// profiles from any state (traj/state_profile.hpp).
#pragma once

#include "fx/divide.hpp"
#include "fx/generic.hpp"

namespace tauq::traj {

template <typename S>
struct KinState {
    S p{0};  // position (rad or m)
    S v{0};  // velocity (per s)
    S a{0};  // acceleration (per s^2)
};

// A stretch of constant jerk j (per s^3) lasting t seconds.
template <typename S>
struct JerkSegment {
    S t{0};
    S j{0};
};

// The state tau seconds after x under a constant jerk whose product with
// tau is jt (the change of acceleration). The position from the mean
// velocity, p + tau (v + v') / 2 - jt tau^2 / 12 (exact), so that fixed point
// rounds each product once: the Horner form p + tau (v + tau (a/2 + ...))
// carried the rounding of a/2 times tau^2, 85 LSB over a 9 s plateau.
// Fixed point: the scalar's operators (rounding, saturation) on the raw
// values, inlined (the planner integrates six stretches per candidate
// velocity; the operators' calls were half the cost).
template <typename S>
KinState<S> advance_by(const KinState<S>& x, S jt, S tau) {
    if constexpr (fx::kIsFixed<S>) {
        using fx::detail::add_saturated;
        using fx::detail::divide_raw_by;
        using fx::detail::mul_raw;
        using fx::detail::sub_saturated;
        constexpr int F = S::kFracBits;
        const int32_t t = tau.raw();
        const int32_t dj = jt.raw();
        const int32_t a = add_saturated(x.a.raw(), dj);
        const int32_t v = add_saturated(x.v.raw(), mul_raw<F>(t, add_saturated(x.a.raw(), divide_raw_by<2>(dj))));
        const int32_t mean = divide_raw_by<2>(mul_raw<F>(t, add_saturated(x.v.raw(), v)));
        const int32_t cubic = divide_raw_by<12>(mul_raw<F>(t, mul_raw<F>(dj, t)));
        return {S::from_raw(sub_saturated(add_saturated(x.p.raw(), mean), cubic)), S::from_raw(v), S::from_raw(a)};
    } else {
        KinState<S> y;
        y.a = x.a + jt;
        y.v = x.v + tau * (x.a + fx::divide_by(jt, 2));
        y.p = x.p + fx::divide_by(S(tau * (x.v + y.v)), 2) - fx::divide_by(S(tau * (jt * tau)), 12);
        return y;
    }
}

// The state tau seconds after x under jerk j.
template <typename S>
KinState<S> advance(const KinState<S>& x, S j, S tau) {
    if constexpr (fx::kIsFixed<S>) {
        return advance_by(x, S::from_raw(fx::detail::mul_raw<S::kFracBits>(j.raw(), tau.raw())), tau);
    } else {
        return advance_by(x, S(j * tau), tau);
    }
}

// The time within a stretch when sampling: the scalar itself in floating
// point; in fixed point 8 more fraction bits than the scalar (Q8.24 for
// Q16.16: 60 ns), so that the instants of successive ticks are exact enough
// for the acceleration of a stretch of high jerk (a Q16.16 time of 15 us at
// 500 rad/s^3 would be 7.6e-3 rad/s^2).
template <typename S>
struct FineTime {
    using type = S;
};
template <int F>
struct FineTime<fx::Fixed<F>> {
    using type = fx::Fixed<(F + 8 < 30 ? F + 8 : 30)>;
};
template <typename S>
using FineTimeT = typename FineTime<S>::type;


// advance() with the time in the fine format, for sampling: four products,
// the halvings folded into them (one rounding each), as
//   a = a0 + j tau,  v = v0 + tau (2 a0 + j tau) / 2,
//   p = p0 + tau ((v0 + v) - j tau^2 / 6) / 2      (the mean velocity less the cubic term).
// Fixed point on the raw values, inlined: sampling calls it for every joint
// and tick, and the calls and SDIV roundings of -Os were half its cost.
template <typename S>
inline TAUQ_FX_INLINE KinState<S> advance_fine(const KinState<S>& x, S j, FineTimeT<S> tau) {
    if constexpr (fx::kIsFixed<S>) {
        using fx::detail::add_saturated;
        using fx::detail::divide_raw_by;
        using fx::detail::mul_raw;
        using fx::detail::sub_saturated;
        constexpr int kShift = FineTimeT<S>::kFracBits;
        const int32_t t = tau.raw();
        const int32_t jt = mul_raw<kShift>(t, j.raw());
        const int32_t a = add_saturated(x.a.raw(), jt);
        const int32_t v = add_saturated(
            x.v.raw(), mul_raw<kShift + 1>(t, add_saturated(add_saturated(x.a.raw(), x.a.raw()), jt)));
        const int32_t sixth = divide_raw_by<6>(mul_raw<kShift>(t, jt));
        const int32_t p = add_saturated(x.p.raw(), mul_raw<kShift + 1>(t, sub_saturated(add_saturated(x.v.raw(), v), sixth)));
        return {S::from_raw(p), S::from_raw(v), S::from_raw(a)};
    } else {
        const S jt = tau * j;
        KinState<S> y;
        y.a = x.a + jt;
        y.v = x.v + tau * (x.a + x.a + jt) / 2;
        y.p = x.p + tau * ((x.v + y.v) - tau * jt / 6) / 2;
        return y;
    }
}

}  // namespace tauq::traj
