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

#include "fx/generic.hpp"
#include "fx/sqrt.hpp"
#include "traj/jerk_segment.hpp"

namespace tauq::traj {

template <typename S>
struct VelocityChange {
    JerkSegment<S> seg[3];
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

}  // namespace detail

template <typename S>
VelocityChange<S> velocity_change(S v0, S a0, S v1, S amax, S amin, S jmax) {
    const S abs_a0 = a0 < S(0) ? S(-a0) : a0;
    const S vs = v0 + fx::mul_div(a0, abs_a0, S(jmax + jmax));
    const bool up = !(v1 < vs);
    // Mirrored so that the change speeds up: w = +-v, b = +-a, cap = the limit ahead.
    const S dw = up ? S(v1 - v0) : S(v0 - v1);
    const S b0 = up ? a0 : S(-a0);
    const S cap = up ? amax : S(-amin);
    const S ap2 = detail::nonneg(S(dw * jmax + fx::scale_ratio(b0 * b0, 1, 2)));
    const S ap = detail::root(ap2);
    VelocityChange<S> out;
    if (!(ap > cap)) {
        out.seg[0] = {detail::nonneg(S((ap - b0) / jmax)), jmax};
        out.seg[1] = {S(0), S(0)};
        out.seg[2] = {ap / jmax, S(-jmax)};
    } else {
        const bool falling = b0 > cap;  // start acceleration beyond the limit
        const S ramp = (falling ? S(b0 - cap) : S(cap - b0)) / jmax;
        // Velocity gained on the two ramps: (cap^2 - b0^2) / (2 J) and cap^2 / (2 jmax).
        const S gained = fx::scale_ratio(ramp * (b0 + cap), 1, 2) + fx::mul_div(cap, cap, S(jmax + jmax));
        out.seg[0] = {ramp, falling ? S(-jmax) : jmax};
        out.seg[1] = {detail::nonneg(S((dw - gained) / cap)), S(0)};
        out.seg[2] = {cap / jmax, S(-jmax)};
    }
    if (!up)
        for (JerkSegment<S>& s : out.seg) s.j = -s.j;
    out.duration = out.seg[0].t + out.seg[1].t + out.seg[2].t;
    return out;
}

// The state after the change from x.
template <typename S>
KinState<S> after(const VelocityChange<S>& c, KinState<S> x) {
    for (const JerkSegment<S>& s : c.seg) x = advance(x, s.j, s.t);
    return x;
}

}  // namespace tauq::traj
