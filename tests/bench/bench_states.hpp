// Joint states for the benchmarks: a fixed ring of kStates pseudo-random
// states inside each robot's limits (the same numbers in every scalar and in
// the KDL run), so a benchmark cannot be folded to a constant and branches see
// varied inputs. Plain double arrays: usable from firmware-rule and host TUs.
#pragma once

#include <cstdint>

#include "model/chain_params.hpp"

namespace tauq::bench {

constexpr int kStates = 16;  // a power of two: the ring index is k & (kStates - 1)

template <int N>
struct StateRing {
    double q[kStates][N];
    double qd[kStates][N];
    double qdd[kStates][N];
};

// q within the middle 60 % of each joint's range, qd within +-25 % of its
// velocity limit, qdd within +-1 rad/s^2 (a fixed linear congruential sequence).
template <int N>
StateRing<N> make_states(const model::ChainParams<double, N>& p) {
    StateRing<N> s{};
    uint32_t x = 12345u;
    const auto unit = [&x]() {
        x = x * 1664525u + 1013904223u;
        return static_cast<double>(x >> 8) / static_cast<double>(1u << 24);
    };
    for (int k = 0; k < kStates; ++k)
        for (int i = 0; i < N; ++i) {
            const model::JointParams<double>& j = p.joints[i];
            s.q[k][i] = j.q_min + (j.q_max - j.q_min) * (0.2 + 0.6 * unit());
            s.qd[k][i] = (unit() - 0.5) * 0.5 * j.qd_max;
            s.qdd[k][i] = 2 * unit() - 1;
        }
    return s;
}

}  // namespace tauq::bench
