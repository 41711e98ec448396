// The time-optimal jerk-limited change of velocity from (v0, a0) to (v1, 0)
// under amin <= a <= amax and |jerk| <= jmax, in closed form (one square
// root): at most three stretches of jerk +-jmax, 0, +-jmax.
//
// With vs = v0 + a0 |a0| / (2 jmax), the velocity reached by bringing a0 to
// zero at once, the change speeds up when v1 >= vs and slows down otherwise;
// slowing down is speeding up mirrored (v, a and the limits negated). When
// speeding up, the peak acceleration ap solves (2 ap^2 - a0^2) / (2 jmax) =
// v1 - v0; beyond amax the profile holds amax (a plateau) instead. A start
// acceleration outside the band is first ramped back to the limit at jmax
// (the plateau branch, with a falling first ramp).
#pragma once

#include <cmath>

#include "fx/divide.hpp"
#include "fx/generic.hpp"
#include "fx/sqrt.hpp"
#include "fx/status.hpp"
#include "traj/jerk_segment.hpp"

namespace tauq::traj {

template <typename S>
struct VelocityChange {
    JerkSegment<S> seg[3];
    S knot[3] = {};  // the acceleration at the end of each stretch (exact: the profile's knots)
    S duration{0};
};

namespace detail {

template <typename S>
S nonneg(S x) {
    return x < S(0) ? S(0) : x;
}

template <typename S>
S root(S x) {
    using std::sqrt;  // fx::sqrt by argument-dependent lookup
    return sqrt(x);
}

// a b / c rounded to nearest: fx::mul_div bit for bit, the quotient by
// the hardware UDIV (fx::detail::divide_64_by_32, ~40 instructions) instead
// of the 64-bit division of libgcc (~100-350): the planner evaluates it a
// few hundred times per joint.
template <typename S>
S mul_div_fast(S a, S b, S c) {
    if constexpr (fx::kIsFixed<S>) {
        if (c.raw() == 0) return fx::mul_div(a, b, c);
        const int64_t num = int64_t{a.raw()} * b.raw();
        const bool negative = (num < 0) != (c.raw() < 0);
        const uint64_t n = num < 0 ? 0u - static_cast<uint64_t>(num) : static_cast<uint64_t>(num);
        const uint32_t d = c.raw() < 0 ? 0u - static_cast<uint32_t>(c.raw()) : static_cast<uint32_t>(c.raw());
        const uint64_t rounded = n + (d >> 1);  // |a b| <= 2^62: no carry out
        const uint32_t hi = static_cast<uint32_t>(rounded >> 32);
        const int64_t mag = hi >= d ? (int64_t{1} << 32) : fx::detail::divide_64_by_32(hi, static_cast<uint32_t>(rounded), d);
        return S::from_raw(fx::detail::saturate(negative ? -mag : mag));
    } else {
        return fx::mul_div(a, b, c);
    }
}

// da / jmax (da >= 0), rounded up in fixed point so that the ramp's jerk
// da / t never exceeds jmax.
//
// In fixed point that is ceil(da 2^F / jmax) on the raw values (the
// rounded quotient, one more LSB where its product falls short), so one
// UDIV-based division of da 2^F + jmax - 1 gives it, without the product's
// check; beyond the quotient's 31 bits (saturation) the rounded form.
template <typename S>
S ramp_time(S da, S jmax) {
    if constexpr (fx::kIsFixed<S>) {
        const uint32_t d = static_cast<uint32_t>(jmax.raw());
        if (da.raw() >= 0 && jmax.raw() > 0) {
            const uint64_t num = (uint64_t{static_cast<uint32_t>(da.raw())} << S::kFracBits) + (d - 1u);
            const uint32_t hi = static_cast<uint32_t>(num >> 32);
            if (hi < d) {
                const uint32_t q = fx::detail::divide_64_by_32(hi, static_cast<uint32_t>(num), d);
                if (q <= static_cast<uint32_t>(fx::detail::kRawMax)) return S::from_raw(static_cast<int32_t>(q));
            }
        }
    }
    const S t = fx::divide(da, jmax);
    if constexpr (fx::kIsFixed<S>) {
        if (fx::product_less(t, jmax, da, S(1))) return S::from_raw(t.raw() + 1);
    }
    return t;
}

}  // namespace detail

// What a velocity change from (v0, a0) under the limits shares for every
// target velocity: vs, and per direction (0 slowing down, 1 speeding up,
// mirrored) the start acceleration, the limit ahead and the plateau branch's
// ramps and gain. The planner evaluates changes from one start at a few
// hundred target velocities. The fixed-point flags (fx::status) each part
// raised are kept and raised again by the change that uses it, so that a
// plan flags exactly what computing every change in full would (a flag in
// RUN faults the robot as arithmetic).
template <typename S>
struct ChangeStart {
    S v0{0}, vs{0}, jmax{0};
    S b0[2] = {}, cap[2] = {}, half_b0_sq[2] = {};
    S ramp[2] = {}, gained[2] = {}, cap_ramp[2] = {};  // the plateau branch
    bool falling[2] = {};                              // start acceleration beyond the limit
    uint32_t flags[2] = {}, plateau_flags[2] = {};     // raised by each direction's parts
};

// What the changes of a plan take from the limits alone, per direction (0
// slowing down, 1 speeding up, mirrored): the limit ahead, its ramp from 0
// and cap^2 / (2 jmax); shared by both changes (A and B) of a plan. The
// fixed-point flags each part raised, kept as ChangeStart keeps its own.
template <typename S>
struct ChangeLimits {
    S cap[2] = {}, cap_ramp[2] = {}, cap_gain[2] = {};
    uint32_t cap_flags[2] = {}, plateau_flags[2] = {};
};

template <typename S>
ChangeLimits<S> change_limits(S amax, S amin, S jmax) {
    ChangeLimits<S> k;
    const uint32_t saved = fx::status();
    for (int up = 0; up < 2; ++up) {
        fx::clear_status();
        k.cap[up] = up ? amax : S(-amin);
        k.cap_flags[up] = fx::status();
        fx::clear_status();
        k.cap_gain[up] = detail::mul_div_fast(k.cap[up], k.cap[up], S(jmax + jmax));
        k.cap_ramp[up] = detail::ramp_time(k.cap[up], jmax);
        k.plateau_flags[up] = fx::status();
    }
    fx::clear_status();
    fx::raise(saved);
    return k;
}

template <typename S>
ChangeStart<S> change_start(S v0, S a0, const ChangeLimits<S>& k, S jmax) {
    ChangeStart<S> c;
    const S abs_a0 = a0 < S(0) ? S(-a0) : a0;
    c.v0 = v0, c.jmax = jmax;
    c.vs = v0 + detail::mul_div_fast(a0, abs_a0, S(jmax + jmax));
    const uint32_t saved = fx::status();
    for (int up = 0; up < 2; ++up) {
        fx::clear_status();
        // Mirrored so that the change speeds up: b = +-a, cap = the limit ahead.
        const S b0 = up ? a0 : S(-a0);
        const S cap = k.cap[up];
        c.b0[up] = b0, c.cap[up] = cap;
        c.half_b0_sq[up] = fx::divide_by(b0 * b0, 2);
        c.flags[up] = fx::status() | k.cap_flags[up];
        fx::clear_status();
        c.falling[up] = b0 > cap;
        c.ramp[up] = detail::ramp_time(c.falling[up] ? S(b0 - cap) : S(cap - b0), jmax);
        // Velocity gained on the two ramps: (cap^2 - b0^2) / (2 J) and cap^2 / (2 jmax).
        c.gained[up] = fx::divide_by(c.ramp[up] * (b0 + cap), 2) + k.cap_gain[up];
        c.cap_ramp[up] = k.cap_ramp[up];
        c.plateau_flags[up] = fx::status() | k.plateau_flags[up];
    }
    fx::clear_status();
    fx::raise(saved);
    return c;
}

template <typename S>
ChangeStart<S> change_start(S v0, S a0, S amax, S amin, S jmax) {
    return change_start(v0, a0, change_limits(amax, amin, jmax), jmax);
}

// The change from c's start to (v1, 0).
template <typename S>
VelocityChange<S> velocity_change(const ChangeStart<S>& c, S v1) {
    const S jmax = c.jmax;
    const int up = !(v1 < c.vs) ? 1 : 0;
    const S dw = up ? S(v1 - c.v0) : S(c.v0 - v1);
    const S b0 = c.b0[up], cap = c.cap[up];
    fx::raise(c.flags[up]);
    const S ap2 = detail::nonneg(S(dw * jmax + c.half_b0_sq[up]));
    // Exactly, ap >= b0 whenever the change speeds up (v1 >= vs); vs's
    // rounding can put v1 a fraction of an LSB below it, and the first ramp
    // would then start with a step of the acceleration (70 LSB seen).
    const S root_ap = detail::root(ap2);
    const S ap = root_ap < b0 ? b0 : root_ap;
    VelocityChange<S> out;
    if (!(ap > cap)) {
        out.seg[0] = {detail::ramp_time(detail::nonneg(S(ap - b0)), jmax), jmax};
        out.seg[1] = {S(0), S(0)};
        out.seg[2] = {detail::ramp_time(ap, jmax), S(-jmax)};
        out.knot[0] = out.knot[1] = ap;
    } else {
        fx::raise(c.plateau_flags[up]);
        out.seg[0] = {c.ramp[up], c.falling[up] ? S(-jmax) : jmax};
        out.seg[1] = {detail::nonneg(fx::divide(S(dw - c.gained[up]), cap)), S(0)};
        out.seg[2] = {c.cap_ramp[up], S(-jmax)};
        out.knot[0] = out.knot[1] = cap;
    }
    if (!up)
        for (int i = 0; i < 3; ++i) out.seg[i].j = -out.seg[i].j, out.knot[i] = -out.knot[i];
    out.duration = out.seg[0].t + out.seg[1].t + out.seg[2].t;
    return out;
}

template <typename S>
VelocityChange<S> velocity_change(S v0, S a0, S v1, S amax, S amin, S jmax) {
    return velocity_change(change_start(v0, a0, amax, amin, jmax), v1);
}

// The jerk of stretch i entered at acceleration a: the one that ends exactly
// on the stretch's knot (within +-jmax: it differs from seg[i].j only by the
// rounding of the stretch's duration).
template <typename S>
S knot_jerk(const VelocityChange<S>& c, int i, S a, S jmax) {
    if (!(c.seg[i].t > S(0))) return S(0);
    const S j = fx::divide(S(c.knot[i] - a), c.seg[i].t);
    return j > jmax ? jmax : (j < -jmax ? S(-jmax) : j);
}

// The state after stretch i from x, on the stretch's knot.
template <typename S>
KinState<S> after_stretch(const VelocityChange<S>& c, int i, const KinState<S>& x, S jmax) {
    KinState<S> y = advance(x, knot_jerk(c, i, x.a, jmax), c.seg[i].t);
    y.a = c.knot[i];
    return y;
}

// The state after the change from x.
template <typename S>
KinState<S> after(const VelocityChange<S>& c, KinState<S> x, S jmax) {
    for (int i = 0; i < 3; ++i) x = after_stretch(c, i, x, jmax);
    return x;
}

// after() for planning, without its three divisions: each stretch's jerk
// times its duration is the knot difference itself, which knot_jerk's
// quotient times the duration rounds (the ramps are rounded up, so the
// quotient is never clamped). Within an LSB or two of after() in fixed
// point, where the planner's roots tolerate a few.
// A stretch of no duration (the plateau of a change without one, a ramp
// from the peak itself) leaves p and v as they are, exactly as advance_by()
// of tau = 0 would: it is skipped.
template <typename S>
KinState<S> covered(const VelocityChange<S>& c, KinState<S> x) {
    for (int i = 0; i < 3; ++i) {
        if (c.seg[i].t != S(0)) x = advance_by(x, S(c.knot[i] - x.a), c.seg[i].t);
        x.a = c.knot[i];
    }
    return x;
}

}  // namespace tauq::traj
