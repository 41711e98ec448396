// The trajectory cases of the firmware self-test, for any scalar: the host
// generator evaluates them in Q16.16 (the values the image must reproduce bit
// for bit) and in double (the reference), the self-test in Q16.16. Inputs
// are exact binary fractions, so both scalars plan the same ticks.
#pragma once

#include "fx/generic.hpp"
#include "traj/cartesian_path.hpp"
#include "traj/joint_move.hpp"

namespace tauq::app::traj_cases {

constexpr traj::Tick kSampleTicks[] = {0, 1, 249, 250, 777, 1375, 2600, 2749, 2750, 4000};
constexpr int kSamples = sizeof(kSampleTicks) / sizeof(kSampleTicks[0]);

// S-curve joint move (0, 0, 0) -> (2, -1, 1/2): v 1, a 2, j 8 -> Kj = Ka = 250, Kv = 1250 ticks at 1 kHz.
template <typename S>
traj::JointMove<S, 3> scurve_move() {
    traj::JointLimits<S, 3> lim;
    for (int i = 0; i < 3; ++i) lim.v[i] = S(1), lim.a[i] = S(2), lim.j[i] = S(8);
    traj::JointMove<S, 3> m;
    m.configure(model::VecN<S, 3>::Zero(), model::VecN<S, 3>(S(2), S(-1), fx::ratio<S>(1, 2)), lim,
                traj::ProfileKind::kSCurve, 1000);
    return m;
}

// Seed 000's circle: p0 = (1/2, 0, 1/2), r = 1/8, trapezoid 4 s with tc = 1 s.
template <typename S>
traj::CartesianMove<S> seed_circle() {
    traj::CartesianMove<S> m;
    m.path.configure_circle(model::Vec3<S>(fx::ratio<S>(1, 2), S(0), fx::ratio<S>(1, 2)), fx::ratio<S>(1, 8));
    m.profile.set_trapezoid(4000, 1000);
    return m;
}

// The 9 values compared per sample: q, qd, qdd (joint) or p, v, a (circle).
template <typename S>
void joint_values(const traj::JointMove<S, 3>& m, traj::Tick k, S (&out)[9]) {
    const traj::JointSample<S, 3> s = m.sample(k);
    for (int i = 0; i < 3; ++i) out[i] = s.q(i), out[3 + i] = s.qd(i), out[6 + i] = s.qdd(i);
}

template <typename S>
void circle_values(const traj::CartesianMove<S>& m, traj::Tick k, S (&out)[9]) {
    const traj::CartesianSample<S> s = m.sample(k);
    for (int i = 0; i < 3; ++i) out[i] = s.p(i), out[3 + i] = s.v(i), out[6 + i] = s.a(i);
}

}  // namespace tauq::app::traj_cases
