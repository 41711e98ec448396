// x += rate / rate_hz once per control tick, with nothing lost to rounding.
//
// In Q16.16 one tick's increment of a slow rate is below the format's LSB
// (0.01 rad/s at 1 kHz is 0.66 LSB per tick), so x + rate * dt stalls or
// drifts: a task-space loop that integrates its velocity command stops
// 1 cm short of the target, open-loop IK drifts. Fixed point therefore adds
// the raw rate to a remainder and divides by rate_hz with the remainder
// carried: after k ticks x is exactly x0 + (sum of raw rates) / rate_hz,
// rounded once. Floating scalars add rate / rate_hz.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"
#include "model/spatial.hpp"  // VecN

namespace tauq::control {

template <typename S, int N>
class TickIntegrator {
public:
    using Vec = model::VecN<S, N>;

    // rate_hz > 0 (the caller validates it; anything else counts as 1 Hz, never a division by zero).
    void reset(const Vec& x, int32_t rate_hz) {
        x_ = x;
        hz_ = rate_hz > 0 ? rate_hz : 1;
        for (int i = 0; i < N; ++i) rem_[i] = 0;
    }

    void step(const Vec& rate) {
        for (int i = 0; i < N; ++i) {
            if constexpr (fx::kIsFixed<S>) {
                const int64_t num = int64_t{rate(i).raw()} + rem_[i];
                const int64_t inc = num / hz_;  // toward zero; the rest stays in rem_
                rem_[i] = num - inc * hz_;
                x_(i) = S::from_raw(fx::detail::saturate(int64_t{x_(i).raw()} + inc));
            } else {
                x_(i) = x_(i) + rate(i) / S(hz_);
            }
        }
    }

    const Vec& value() const { return x_; }

private:
    Vec x_ = Vec::Zero();
    int64_t rem_[N] = {};
    int64_t hz_ = 1;
};

}  // namespace tauq::control
