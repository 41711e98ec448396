// The random set of jerk-limited moves from any state (firmware/traj/state_*.hpp),
// shared by test_traj_state (host, against the long-double reference) and
// the Cortex-M3 cost bench (tests/target/traj_bench_main.cpp): one
// std::mt19937_64 stream draws the same moves on both.
//
// A joint: asymmetric limits (vmax 0.5-3 rad/s, vmin -0.5..-1.5 vmax, amax
// 1-20 rad/s^2, amin likewise, jmax 10-500 rad/s^3), a start from which a
// stop stays inside them, a target at rest, with a velocity, or with
// velocity and acceleration, travel up to +-3 rad.
#pragma once

#include <cmath>
#include <random>

#include "support/traj_samples.hpp"
#include "traj/jerk_limits.hpp"
#include "traj/jerk_segment.hpp"

namespace tauq::test {

template <typename S>
struct RandomJoint {
    traj::KinState<S> x0, xf;
    traj::JerkLimits<S> l;
};

// The stream of a move set of N joints (each set its own seed).
inline std::mt19937_64 random_moves_stream(int joints) { return std::mt19937_64(0x7a0c25 + joints); }

template <typename S>
RandomJoint<S> random_joint(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double vmax = 0.5 + 2.5 * u(rng), vmin = -vmax * (0.5 + u(rng));
    const double amax = 1.0 + 19.0 * u(rng), amin = -amax * (0.5 + u(rng));
    const double j = 10.0 + 490.0 * u(rng);
    const auto inside = [&](double v, double a, double sign) {
        const double vs = v + sign * a * std::fabs(a) / (2 * j);
        return vs <= vmax && vs >= vmin;
    };
    double v0 = vmin + (vmax - vmin) * u(rng), a0 = amin + (amax - amin) * u(rng);
    while (!inside(v0, a0, 1)) a0 *= 0.5;
    const int kind = static_cast<int>(u(rng) * 3);
    double vf = kind == 0 ? 0.0 : vmin + (vmax - vmin) * u(rng), af = kind == 2 ? amin + (amax - amin) * u(rng) : 0.0;
    while (!inside(vf, af, -1)) af *= 0.5;
    const double p0 = -1.0 + 2.0 * u(rng), pf = p0 - 3.0 + 6.0 * u(rng);
    RandomJoint<S> c;
    c.x0 = {from_d<S>(p0), from_d<S>(v0), from_d<S>(a0)};
    c.xf = {from_d<S>(pf), from_d<S>(vf), from_d<S>(af)};
    c.l = {from_d<S>(vmax), from_d<S>(vmin), from_d<S>(amax), from_d<S>(amin), from_d<S>(j)};
    if (!(c.xf.v <= c.l.vmax && c.xf.v >= c.l.vmin)) c.xf.v = S(0);
    if (!(c.xf.a <= c.l.amax && c.xf.a >= c.l.amin)) c.xf.a = S(0);
    return c;
}

}  // namespace tauq::test
