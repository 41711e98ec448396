// The curvilinear abscissa s in [0, 1] of a move sampled at an integer tick,
// and how a sample turns into a quantity and its time derivatives.
//
// Time is a tick count: a profile is a sequence of segments whose lengths are
// whole ticks, and a sample carries s and its derivatives with respect to the
// segment's normalised time tau in [0, 1] (d1 = ds/dtau, d2 = d^2s/dtau^2),
// plus the segment length. The physical rates are formed only at the end, at
// the magnitude of the output (delta * d1 * rate / L), so a day-long move in
// Q16.16 still has exact velocities, and s itself is held in a finer format
// (Precise) so that positions of long moves do not stair-step.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"

namespace tauq::traj {

using Tick = uint32_t;

// The longest move, in ticks (24 h at 1 kHz is 86.4 million).
constexpr Tick kMaxTicks = Tick{1} << 31;
constexpr bool valid_duration(uint64_t ticks) { return ticks != 0 && ticks <= kMaxTicks; }

// The format of s, d1 and d2: the scalar itself for double and float; Q5.27
// for fixed point (s, d1, d2 stay within +-16 for every profile of traj/).
template <typename S>
using PreciseT = fx::FinerT<S, 27>;

template <typename S>
struct AbscissaSample {
    PreciseT<S> s{0};
    PreciseT<S> d1{0};  // ds/dtau over the current segment
    PreciseT<S> d2{0};  // d^2s/dtau^2
    Tick segment = 0;   // segment length in ticks; 0 when at rest (before/after the move)
};

// Outside a move of `total` ticks a sample is at rest: s = 0 while nothing is
// configured (total 0), s = 1 from the last tick on. False inside the move.
template <typename S>
bool sample_at_rest(Tick k, Tick total, AbscissaSample<S>& out) {
    out = AbscissaSample<S>{};
    if (total != 0 && k < total) return false;
    if (total != 0) out.s = PreciseT<S>(1);
    return true;
}

// from + s * delta
template <typename S>
S along(const AbscissaSample<S>& a, S from, S delta) {
    return from + fx::mul_as<S>(a.s, delta);
}

namespace detail {

// d * delta * (rate / segment)^order with a single final rounding to S: in
// fixed point the product keeps 8 bits below S's LSB while it is scaled, so
// short segments (rate / segment > 1) do not magnify a rounding of d * delta.
template <typename S>
S scaled_product(PreciseT<S> d, S delta, uint32_t rate_hz, Tick segment, int order) {
    if constexpr (fx::kIsFixed<S>) {
        constexpr int kGuard = 8;
        constexpr int kShift = PreciseT<S>::kFracBits + S::kFracBits - (S::kFracBits + kGuard);
        constexpr int64_t kLimit = int64_t{1} << 46;  // |x| * rate stays inside int64
        int64_t x = fx::detail::round_shift(int64_t{d.raw()} * delta.raw(), kShift);
        for (int i = 0; i < order; ++i) {
            if (x > kLimit || x < -kLimit) return fx::detail::saturate(x) < 0 ? S::min() : S::max();
            x = fx::detail::div_round(x * rate_hz, segment);
        }
        return S::from_raw(fx::detail::saturate(fx::detail::round_shift(x, kGuard)));
    } else {
        S x = static_cast<S>(d * delta);
        for (int i = 0; i < order; ++i) x = x * static_cast<S>(rate_hz) / static_cast<S>(segment);
        return x;
    }
}

}  // namespace detail

// d/dt (s * delta) in delta's unit per second
template <typename S>
S rate1(const AbscissaSample<S>& a, S delta, uint32_t rate_hz) {
    if (a.segment == 0) return S(0);
    return detail::scaled_product(a.d1, delta, rate_hz, a.segment, 1);
}

// d^2/dt^2 (s * delta) in delta's unit per second squared
template <typename S>
S rate2(const AbscissaSample<S>& a, S delta, uint32_t rate_hz) {
    if (a.segment == 0) return S(0);
    return detail::scaled_product(a.d2, delta, rate_hz, a.segment, 2);
}

}  // namespace tauq::traj
