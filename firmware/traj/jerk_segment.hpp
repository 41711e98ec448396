// The kinematic state of one axis (position, velocity, acceleration) and its
// motion under a constant jerk: the building block of the jerk-limited
// profiles from any state (traj/state_profile.hpp).
#pragma once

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

// The state tau seconds after x under jerk j (Horner form: each product stays
// near the size of its result, which keeps fixed point within a few LSB).
template <typename S>
KinState<S> advance(const KinState<S>& x, S j, S tau) {
    const S jt = j * tau;
    KinState<S> y;
    y.a = x.a + jt;
    y.v = x.v + tau * (x.a + fx::scale_ratio(jt, 1, 2));
    y.p = x.p + tau * (x.v + tau * (fx::scale_ratio(x.a, 1, 2) + fx::scale_ratio(jt, 1, 6)));
    return y;
}

}  // namespace tauq::traj
