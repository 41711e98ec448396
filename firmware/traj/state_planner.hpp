// Planning of one axis from any state (p0, v0, a0) to any target
// (pf, vf, af) under traj::JerkLimits: the minimum time, and the profile of
// a given (longer) duration, both as a traj::StateProfile.
//
// The profile's velocity extremum vp, at zero acceleration, splits it into
// two closed-form velocity changes (traj/velocity_change.hpp) around a cruise
// at vp (Haschke, Weitnauer and Ritter 2008). For a given vp the changes fix
// the distance they cover, d(vp), and their time t(vp):
//   minimum time:  cruise at vmax (or vmin) if d(vp) leaves a distance of the
//                  right sign, else no cruise and d(vp) = D; the fastest
//                  candidate wins;
//   duration T:    d(vp) + vp (T - t(vp)) = D with t(vp) <= T.
// The roots are found from the shape of these functions (closed-form
// slopes, below): safeguarded Newton steps inside proven brackets, with a
// fixed cap on the evaluations of each root: no unbounded iteration. A start
// outside the limits is brought back inside first: the first change ramps an
// acceleration beyond amax (amin) back to it at jmax, and a velocity beyond
// vmax (vmin) is slowed to the cruise velocity, which lies inside; on the
// way back the limits are necessarily exceeded, as with Ruckig.
//
// Slopes. A velocity change to (w, 0) whose (signed) peak acceleration is p,
// plateau or not, has dT/dw = 1/p and dD/dw = w/p + |p|/(2 jmax). A ends at
// vp and B (time-reversed) at -vp, so, with their peaks pA and pB,
//   t'(vp) = 1/pA - 1/pB,   d'(vp) = vp t'(vp) + (|pA| + |pB|) / (2 jmax),
// and the duration's residual r = d + vp (T - t) - D has the slope
// (|pA| + |pB|) / (2 jmax) + T - t: r increases wherever t(vp) <= T.
// With sA (A's switch, vs) and sB (B's), pA > 0 above sA and pB < 0 above
// sB: above both, t increases (and d too where vp >= 0); below both, t
// decreases (and d increases where vp <= 0); between them pA and pB have one
// sign and t' falls: t is concave there, peaking where |pA| = |pB|.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"
#include "traj/jerk_limits.hpp"
#include "traj/state_profile.hpp"
#include "traj/status.hpp"
#include "traj/velocity_change.hpp"

namespace tauq::traj {

namespace detail {

constexpr int kGrid = 16;  // grid intervals over [vmin, vmax]: their points between the switches bracket d's roots

// The cap on the evaluations of one root: enough halvings to resolve vp to
// the scalar's resolution (Newton steps end sooner).
template <typename S>
constexpr int bisections() {
    if constexpr (fx::kIsFixed<S>) {
        return 24;
    } else if constexpr (sizeof(S) <= 4) {
        return 28;
    } else {
        return 56;
    }
}

// A Newton step this small has converged: below half an LSB in fixed point
// (it rounds to 0), far below the plans' tolerances in floating point.
template <typename S>
S root_resolution() {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_raw(0);
    } else if constexpr (sizeof(S) <= 4) {
        return S(1e-6f);
    } else {
        return S(1e-12);
    }
}

// A distance residual that is only the scalar's rounding: 4 LSB in fixed
// point, 1e-9 in double, 1e-4 in float.
template <typename S>
S residual_tolerance() {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_raw(4);
    } else if constexpr (sizeof(S) <= 4) {
        return S(1e-4f);
    } else {
        return S(1e-9);
    }
}

// The largest jump of d(vp) between a switch and its neighbour below from
// the rounding of the switch (fixed point: tens of LSB seen; 2^12 LSB is
// generous and rarely reached by |d - D| at a switch).
template <typename S>
S kink_jump() {
    return S::from_raw(1 << 12);
}

// How far d(vp) may stray from monotone on a piece where it increases: in
// fixed point the jumps at the switches (kink_jump), in floating point the
// last bits (residual_tolerance).
template <typename S>
S monotone_margin() {
    if constexpr (fx::kIsFixed<S>) {
        return kink_jump<S>();
    } else {
        return residual_tolerance<S>();
    }
}

// What the rounding of a fixed-point minimum time adds to the exact one:
// each of the up to four ramps rounded up by less than 1 LSB (so that
// |jerk| <= jmax), the plateaus' and the cruise's quotients. (Beside a kink
// where t(vp) grows as a square root the last bit of vp can cost more; the
// blocked-duration rule of traj/state_move.hpp then ends the joint between ticks.)
template <typename S>
S min_time_rounding() {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_raw(6);
    } else {
        return S(0);
    }
}

// The two velocity changes of cruise velocity vp and what they cover.
template <typename S>
struct Shape {
    VelocityChange<S> a, b_rev;
    S distance{0};  // d(vp): p after A plus p covered by B
    S time{0};      // t(vp)
};

// The starts of both changes (A from x0, B time-reversed from xf), shared by
// every candidate vp of a plan.
template <typename S>
struct ShapeStarts {
    ChangeStart<S> a, b_rev;
};

template <typename S>
ShapeStarts<S> shape_starts(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l) {
    const ChangeLimits<S> k = change_limits(l.amax, l.amin, l.jmax);
    return {change_start(x0.v, x0.a, k, l.jmax), change_start(S(-xf.v), xf.a, k, l.jmax)};
}

template <typename S>
Shape<S> shape(const ShapeStarts<S>& c, const KinState<S>& x0, const KinState<S>& xf, S vp) {
    Shape<S> s;
    s.a = velocity_change(c.a, vp);
    s.b_rev = velocity_change(c.b_rev, S(-vp));
    const KinState<S> ea = covered(s.a, KinState<S>{S(0), x0.v, x0.a});
    const KinState<S> eb = covered(s.b_rev, KinState<S>{S(0), S(-xf.v), xf.a});
    s.distance = ea.p - eb.p;
    s.time = s.a.duration + s.b_rev.duration;
    return s;
}

// The switches of the two changes as velocities of vp: A speeds up (pA > 0)
// from sA on, B's time-reversed change slows down (pB < 0) above sB.
template <typename S>
S switch_a(const ShapeStarts<S>& c) {
    return c.a.vs;
}
template <typename S>
S switch_b(const ShapeStarts<S>& c) {
    return -c.b_rev.vs;
}

template <typename S>
S magnitude(S x) {
    return x < S(0) ? S(-x) : x;
}
template <typename S>
S clamp_to(S x, S lo, S hi) {
    return x < lo ? lo : (x > hi ? hi : x);
}

// Arithmetic that only steers a search (a Newton step, a split point): its
// fixed-point flags are not the plan's (a step that saturates is simply not
// taken), so they are set aside and the plan's flags restored.
class QuietFlags {
public:
    QuietFlags() : saved_(fx::status()) { fx::clear_status(); }
    ~QuietFlags() {
        fx::clear_status();
        fx::raise(saved_);
    }
    QuietFlags(const QuietFlags&) = delete;
    QuietFlags& operator=(const QuietFlags&) = delete;
    bool clean() const { return fx::status() == 0; }

private:
    uint32_t saved_;
};

// (|pA| + |pB|) / (2 jmax), the part of d'(vp) that does not depend on vp (see the top).
template <typename S>
S peak_slope(const Shape<S>& s, S jmax) {
    return fx::divide(S(magnitude(s.a.knot[0]) + magnitude(s.b_rev.knot[0])), S(jmax + jmax));
}

// t'(vp) = 1/pA - 1/pB; false where a peak is 0 (a square-root kink: unbounded).
template <typename S>
bool time_slope(const Shape<S>& s, S& out) {
    const S pa = s.a.knot[0], pb = s.b_rev.knot[0];
    if (pa == S(0) || pb == S(0)) return false;
    out = fx::divide(S(1), pa) - fx::divide(S(1), pb);
    return true;
}

// One evaluation of a bracketed search: which side of the root the point
// lies on (`near`: the side of the bracket's first end; `across`: beyond the
// root itself, not merely outside the feasible durations) and, for a Newton
// step, a value and its slope (`on_residual`: the value is the residual, so
// that a converged step is a root; otherwise it steers toward an edge of
// feasibility). `payload`: what the caller keeps of the point.
template <typename S, typename P>
struct Probe {
    bool near = false, across = false;
    bool newton = false, on_residual = false;
    S value{0}, slope{0};
    P payload{};
};

// A midpoint on an end of its bracket (adjacent values of the scalar): no
// point is left between the ends.
template <typename S>
bool at_an_end(S mid, S a, S b) {
    return mid == a || mid == b;
}

template <typename S, typename P>
struct Root {
    S x{0};
    bool found = false;
    P payload{};
    S far{0};  // the other end of the last bracket, and what the caller keeps of it
    P far_payload{};
};

// The root between `near` and `far` (probes at_near and at_far, on opposite
// sides): Newton steps x - value / slope from the last point probed where
// they fall strictly inside the bracket and at most halve the previous step
// (rtsafe, Numerical Recipes 9.4), halvings otherwise; at most bisections<S>()
// evaluations, ending at a converged Newton step on the residual, or when
// the bracket's ends are adjacent values of the scalar (then the root lies
// between them if `far` is across it). Returns the near end otherwise.
template <typename S, typename P, typename F>
Root<S, P> bracketed_root(S near, S far, const Probe<S, P>& at_near, const Probe<S, P>& at_far, F probe) {
    // Newton's first base: the end of smaller value (both on the residual), else the near end.
    const bool from_far = at_far.newton && at_far.on_residual && at_near.on_residual &&
                          (!at_near.newton || magnitude(at_far.value) < magnitude(at_near.value));
    S x = from_far ? far : near;
    Probe<S, P> px = from_far ? at_far : at_near;
    P near_payload = at_near.payload, far_payload = at_far.payload;
    bool far_across = at_far.across;
    S last_step = magnitude(S(far - near));
    for (int i = 0; i < bisections<S>(); ++i) {
        S next = near + fx::divide_by(S(far - near), 2);
        bool newton = false;
        if (px.newton) {
            const QuietFlags quiet;
            const S step = fx::divide(px.value, px.slope);
            const S target = x - step;
            const S lo = near < far ? near : far, hi = near < far ? far : near;
            if (quiet.clean()) {
                if (!(magnitude(step) > root_resolution<S>())) {
                    if (px.on_residual) return {x, true, px.payload, x, px.payload};
                } else if (target > lo && target < hi && !(magnitude(S(step + step)) > last_step)) {
                    next = target;
                    newton = true;
                }
            }
        }
        if (!newton && at_an_end(next, near, far)) break;  // adjacent ends: nothing left between them
        last_step = magnitude(S(next - x));
        const Probe<S, P> pn = probe(next);
        if (pn.near) {
            near = next;
            near_payload = pn.payload;
        } else {
            far = next;
            far_across = pn.across;
            far_payload = pn.payload;
        }
        x = next;
        px = pn;
    }
    return {near, far_across, near_payload, far, far_payload};
}

template <typename S>
S grid_velocity(const JerkLimits<S>& l, int i) {
    return l.vmin + fx::scale_ratio(S(l.vmax - l.vmin), i, kGrid);
}

constexpr int kBreaks = 6;                         // kinks of d(vp): see velocity_breaks()
constexpr int kSearchPoints = kGrid - 1 + kBreaks;  // a piece's inner grid points and kinks

// a |a| / (2 jmax), the velocity gained by bringing a to zero at once; in
// fixed point its magnitude rounded up. Beside vs = v + that, on the side
// toward v, the change's peak acceleration is the root of a small number and
// d(vp) and t(vp) grow as the square root of the distance to vs: half an LSB
// of vp there moves d(vp) by tens of LSB (a root at vs, where the minimum
// time often lies, escaped the search). Rounded away from v, the kink lies
// on the side where d(vp) is smooth.
template <typename S>
S zero_acceleration_gain(S a, S abs_a, S two_j) {
    if constexpr (fx::kIsFixed<S>) {
        const int64_t num = int64_t{abs_a.raw()} * abs_a.raw(), den = two_j.raw();
        const int64_t mag = (num + den - 1) / den;
        return S::from_raw(fx::detail::saturate(a < S(0) ? -mag : mag));
    } else {
        return a * abs_a / two_j;
    }
}

// The velocities where a change switches branch, at which d(vp) and t(vp)
// have kinks (two roots can hide between grid points around one): the
// velocity vs reached by bringing the acceleration to zero at once, and the
// velocities beyond which the change holds amax or amin.
template <typename S>
void velocity_breaks(S v, S a, S sign, const JerkLimits<S>& l, S* out) {
    const S abs_a = a < S(0) ? S(-a) : a;
    const S two_j = l.jmax + l.jmax;
    const S half_a2 = mul_div_fast(a, a, two_j);
    out[0] = v + sign * zero_acceleration_gain(a, abs_a, two_j);
    out[1] = v + sign * (mul_div_fast(l.amax, l.amax, l.jmax) - half_a2);
    out[2] = v - sign * (mul_div_fast(l.amin, l.amin, l.jmax) - half_a2);
}

// The grid points and kinks of both changes strictly inside (lo, hi), in
// increasing order (a fixed-size insertion sort): the dense search of a
// piece of d(vp) whose shape alone does not settle its roots.
template <typename S>
int piece_velocities(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l, S lo, S hi,
                     S (&out)[kSearchPoints]) {
    S breaks[kBreaks];
    velocity_breaks(x0.v, x0.a, S(1), l, breaks);
    velocity_breaks(xf.v, xf.a, S(-1), l, breaks + 3);
    int n = 0;
    for (int i = 1; i < kGrid; ++i) {
        const S v = grid_velocity(l, i);
        if (v > lo && v < hi) out[n++] = v;
    }
    for (const S b : breaks)
        if (b > lo && b < hi) out[n++] = b;
    for (int i = 1; i < n; ++i)
        for (int k = i; k > 0 && out[k] < out[k - 1]; --k) {
            const S t = out[k];
            out[k] = out[k - 1], out[k - 1] = t;
        }
    return n;
}

// Whether a concave g, below zero at both ends of [a, b] (values ga, gb and,
// where finite, slopes), stays below -tol throughout: a concave function
// lies below its tangents, so the lower of the two tangent lines bounds it.
template <typename S>
bool tangents_below(S a, S b, S ga, S gb, bool has_sa, S sa, bool has_sb, S sb, S tol) {
    const QuietFlags quiet;
    const S width = b - a;
    S bound(0);
    if (has_sa && !(sa > S(0))) {
        bound = ga;  // falling from a
    } else if (has_sb && !(sb < S(0))) {
        bound = gb;  // rising to b
    } else if (has_sa && has_sb) {  // sa > 0 > sb: the tangents meet at a + u
        const S u = clamp_to(fx::divide(S(gb - ga - sb * width), S(sa - sb)), S(0), width);
        bound = ga + sa * u;
    } else if (has_sa) {
        bound = ga + sa * width;
    } else if (has_sb) {
        bound = gb - sb * width;
    } else {
        return false;
    }
    return quiet.clean() && bound < S(-tol);
}

template <typename S>
TrajError check_states(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l) {
    if (const TrajError e = check_limits(l); e != TrajError::kOk) return e;
    if (!fx::is_finite(x0.p) || !fx::is_finite(x0.v) || !fx::is_finite(x0.a) || !fx::is_finite(xf.p) ||
        !fx::is_finite(xf.v) || !fx::is_finite(xf.a))
        return TrajError::kNotFinite;
    // The target must lie inside the limits (a start may not: it is brought back).
    if (xf.v > l.vmax || xf.v < l.vmin || xf.a > l.amax || xf.a < l.amin) return TrajError::kBadTarget;
    return TrajError::kOk;
}

// Where t(vp) peaks between the switches m1 <= m2 (see the top: t decreases
// below m1, increases above m2 and is concave between them): where
// |pA| = |pB|, with both changes speeding up there (sA < sB)
// J (vp - v0) + a0^2 / 2 = J (vf - vp) + af^2 / 2, slowing down the mirror
// (plateaus, of equal caps, flatten the peak around it). Only a split
// point: its rounding moves it where t' is near 0 and d increases.
template <typename S>
S time_peak(const KinState<S>& x0, const KinState<S>& xf, S jmax, S lo, S hi, bool speeding_up) {
    const QuietFlags quiet;
    const S mean = x0.v + fx::divide_by(S(xf.v - x0.v), 2);
    const S shift = fx::divide_by(mul_div_fast(S(xf.a - x0.a), S(xf.a + x0.a), S(jmax + jmax)), 2);
    const S v = speeding_up ? S(mean + shift) : S(mean - shift);
    return quiet.clean() ? clamp_to(v, lo, hi) : lo + fx::divide_by(S(hi - lo), 2);
}

// What the duration's search takes over from the minimum time's shape: t,
// d and (|pA| + |pB|) / (2 jmax) at the optimum.
template <typename S>
struct ShapeSummary {
    S time{0}, distance{0}, peak_slope{0};
};

// d(vp) - D at vp for the minimum time's search: below zero on the near
// side; a Newton step from d'(vp) (none at a square-root kink).
template <typename S>
Probe<S, ShapeSummary<S>> distance_probe(const Shape<S>& s, S vp, S d, S jmax) {
    Probe<S, ShapeSummary<S>> p;
    p.value = s.distance - d;
    p.near = p.value < S(0);
    p.across = !p.near;
    p.on_residual = true;
    const QuietFlags quiet;
    p.payload = {s.time, s.distance, peak_slope(s, jmax)};
    S t_slope(0);
    if (time_slope(s, t_slope)) {
        p.slope = vp * t_slope + p.payload.peak_slope;
        p.newton = quiet.clean();
    }
    return p;
}

}  // namespace detail

// The minimum-time plan: its duration (s) and its cruise velocity.
template <typename S>
struct StateTiming {
    S duration{0};
    S vp{0};
    S cruise{0};  // seconds at vp
    detail::ShapeSummary<S> shape;  // of the changes at vp (plan_state_duration starts from it)
    // The changes' starts of this move (x0, xf, limits), shared by every later plan of
    // it (each plan_state_duration of a blocked move's ends, the own profile): two
    // ChangeStarts are ~1,800 instructions on the M3.
    detail::ShapeStarts<S> starts;
};

// Candidates: a cruise at vmax (vmin) where d(vp) leaves a distance of the
// right sign, else the roots of d(vp) = D. Only the roots where d crosses D
// upward can be fastest: with a cruise, the duration
// tau(vp) = t(vp) + (D - d(vp)) / vp has tau' = -((|pA| + |pB|) / (2 jmax) + tc) / vp,
// so over vp > 0 (vp < 0) every stretch of cruises is fastest at its right
// (left) end, where d rises through D or at vmax (vmin). d(vp) is searched
// by pieces between vmin, m1 = min(sA, sB), t's peak, m2 = max(sA, sB), 0
// and vmax. On each piece t' and vp keep their signs, and d'(vp) =
// vp t' + (|pA| + |pB|) / (2 jmax) makes d increasing where vp t' >= 0,
// concave where vp > 0 > t' and convex where vp < 0 < t' (|p| and 1/p are
// monotone in vp there, with or without plateaus): each piece has at most
// one upward crossing, bracketed by its ends, except a concave (convex)
// piece with both ends below (above) D, where the crossing pair is excluded
// by the ends' tangents or else searched on the grid points and kinks
// inside the piece.
template <typename S>
TrajError plan_state_min_time(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                              StateTiming<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    const S d = xf.p - x0.p;
    using Summary = detail::ShapeSummary<S>;
    using Probe = detail::Probe<S, Summary>;
    bool found = false;
    StateTiming<S> best;
    const auto consider = [&](S vp, const Summary& s, S cruise) {
        if (!found || s.time + cruise < best.duration)
            best.duration = s.time + cruise, best.vp = vp, best.cruise = cruise, best.shape = s;
        found = true;
    };
    const detail::ShapeStarts<S> starts = detail::shape_starts(x0, xf, l);
    // The pieces of d(vp): their ends vmin, m1, the peak of t, m2 and 0 (see the top), vmax.
    const S sa = detail::switch_a(starts), sb = detail::switch_b(starts);
    const S m1 = detail::clamp_to(sa < sb ? sa : sb, l.vmin, l.vmax);
    const S m2 = detail::clamp_to(sa < sb ? sb : sa, l.vmin, l.vmax);
    const S peak = detail::time_peak(x0, xf, l.jmax, m1, m2, sa < sb);
    S ends[6];
    int n = 0;
    ends[n++] = l.vmin;
    bool zero_placed = false;
    const S inner[3] = {m1, peak, m2};
    int k_peak = 0;  // the peak's index among the ends, 0 if it is none of them
    for (int j = 0; j < 3; ++j) {
        const S v = inner[j];
        if (!zero_placed && !(v < S(0))) {
            if (S(0) > ends[n - 1]) ends[n++] = S(0);
            zero_placed = true;
        }
        if (v > ends[n - 1] && v < l.vmax) {
            if (j == 1) k_peak = n;
            ends[n++] = v;
        }
    }
    if (!zero_placed && S(0) > ends[n - 1]) ends[n++] = S(0);
    ends[n++] = l.vmax;
    const auto probe = [&](S vp) {
        return detail::distance_probe(detail::shape(starts, x0, xf, vp), vp, d, l.jmax);
    };
    Probe at_end[6];
    for (int i = 1; i + 1 < n; ++i)
        if (i != k_peak) at_end[i] = probe(ends[i]);
    // Cruise at a velocity limit; their shapes are also the search's ends (vmin, vmax). The
    // outer pieces [vmin, e1] (vp <= 0, t falling) and [e, vmax] (vp >= 0, t rising), where
    // they are pieces of their own, have d increasing: with d(e1) below D (d(e) above it)
    // by more than d's rounding, d(vmin) < D (d(vmax) > D), so that the limit has no cruise
    // and the piece no root: the limit is not probed.
    const S margin = detail::monotone_margin<S>();
    const bool skip_vmin = n > 2 && !(ends[1] > m1) && !(ends[1] > S(0)) && at_end[1].value < S(-margin);
    const bool skip_vmax = n > 2 && !(ends[n - 2] < m2) && !(ends[n - 2] < S(0)) && at_end[n - 2].value > margin;
    if (!skip_vmax) {
        const detail::Shape<S> up = detail::shape(starts, x0, xf, l.vmax);
        at_end[n - 1] = detail::distance_probe(up, l.vmax, d, l.jmax);
        if (!(up.distance > d)) consider(l.vmax, at_end[n - 1].payload, fx::divide(S(d - up.distance), l.vmax));
    }
    if (!skip_vmin) {
        const detail::Shape<S> down = detail::shape(starts, x0, xf, l.vmin);
        at_end[0] = detail::distance_probe(down, l.vmin, d, l.jmax);
        if (!(down.distance < d)) consider(l.vmin, at_end[0].payload, fx::divide(S(d - down.distance), l.vmin));
    }
    // Across the peak t rises, then falls; where vp keeps one sign over the span [L, R] of
    // the peak's neighbours, d increases and then is concave there (vp > 0), or is convex and
    // then increases (vp < 0). Such a span has one upward crossing at most, and then exactly
    // where its ends' signs differ, unless both ends lie below D (vp > 0) or both at or
    // above it (vp < 0), where a crossing pair may hide: only then is the peak probed;
    // otherwise [L, R] is searched as one piece (`merged`). (A peak clamped to m2 has t
    // rising on both sides: it is always probed.)
    int merged = -1;
    if (k_peak > 0 && peak < m2) {
        const Probe &at_l = at_end[k_peak - 1], &at_r = at_end[k_peak + 1];
        const bool positive = !(ends[k_peak - 1] < S(0)), negative = !(ends[k_peak + 1] > S(0));
        if ((positive && !(at_l.near && at_r.near)) || (negative && !(at_l.across && at_r.across))) {
            for (int i = k_peak; i + 1 < n; ++i) ends[i] = ends[i + 1], at_end[i] = at_end[i + 1];
            --n;
            merged = k_peak - 1;
        } else {
            at_end[k_peak] = probe(ends[k_peak]);
        }
    } else if (k_peak > 0) {
        at_end[k_peak] = probe(ends[k_peak]);
    }
    // A root vp without a cruise, or with the short cruise (D - d) / vp that absorbs its
    // residual where that is not negative (the side of the root with D - d of vp's sign).
    const auto consider_root = [&](S vp, const Summary& s) {
        const S rest = d - s.distance;
        const bool absorbed = vp != S(0) && rest != S(0) && (rest < S(0)) == (vp < S(0));
        consider(vp, s, absorbed ? fx::divide(rest, vp) : S(0));
    };
    const auto root = [&](S u, S w, const Probe& at_u, const Probe& at_w) {
        const detail::Root<S, Summary> r = detail::bracketed_root(u, w, at_u, at_w, probe);
        // The near side has d < D (absorbed for vp > 0), the far side d >= D (for vp < 0).
        if (r.found && r.x < S(0)) {
            consider_root(r.far, r.far_payload);
        } else {
            consider_root(r.x, r.payload);
        }
    };
    // The grid points and kinks inside a piece, where its shape leaves a root possible.
    const auto dense = [&](S a, S b, const Probe& at_a, const Probe& at_b) {
        S pts[detail::kSearchPoints];
        const int m = detail::piece_velocities(x0, xf, l, a, b, pts);
        S prev_v = a;
        Probe prev = at_a;
        for (int k = 0; k <= m; ++k) {
            const S v = k < m ? pts[k] : b;
            const Probe next = k < m ? probe(v) : at_b;
            if (next.value == S(0)) {
                consider(v, next.payload, S(0));
            } else if (prev.near && next.across) {
                root(prev_v, v, prev, next);
            }
            prev_v = v, prev = next;
        }
    };
    // Fixed point: at a switch the side toward v computes d(vp) from the root of a small
    // number (d grows as the square root of vp - vs there), so the rounding of vs leaves a
    // jump of tens of LSB between the switch and its neighbour below, where a root at the
    // switch (the minimum time often lies there) shows as a sign change in either direction.
    if constexpr (fx::kIsFixed<S>) {
        const S switches[2] = {sa, sb};
        for (const S m : switches) {
            const S below = S::from_raw(m.raw() - 1);
            if (!(below > l.vmin) || !(m < l.vmax)) continue;
            int k = 1;
            while (k + 1 < n && ends[k] != m) ++k;
            const Probe at_m = k + 1 < n ? at_end[k] : probe(m);  // mostly a piece's end already
            if (detail::magnitude(at_m.value) > detail::kink_jump<S>()) continue;
            const Probe at_below = probe(below);
            if (at_m.value == S(0) || at_m.near != at_below.near) {
                const bool m_absorbed = (at_m.value < S(0)) == (S(0) < m);  // D - d of m's sign
                if (m_absorbed || at_m.value == S(0)) {
                    consider_root(m, at_m.payload);
                } else {
                    consider_root(below, at_below.payload);
                }
            }
        }
    }
    const S tol = detail::residual_tolerance<S>();
    for (int i = 0; i + 1 < n; ++i) {
        const S a = ends[i], b = ends[i + 1];
        const Probe &pa = at_end[i], &pb = at_end[i + 1];
        if (i > 0 && pa.value == S(0)) consider(a, pa.payload, S(0));
        if ((i == 0 && skip_vmin) || (i + 2 == n && skip_vmax)) continue;  // no root (above)
        if (i == merged) {  // the span across the peak: a root where its ends' signs differ
            if (pa.near && pb.across) root(a, b, pa, pb);
            continue;
        }
        const S mid = a + fx::divide_by(S(b - a), 2);
        const bool rising_t = mid < m1 ? false : (mid < peak ? true : !(mid < m2));
        const bool positive = mid > S(0);
        if (positive == rising_t) {  // vp t' >= 0: d increases, one root at most
            if (pa.near && pb.across) root(a, b, pa, pb);
        } else if (positive) {  // concave: one upward crossing at most, none after g >= 0
            if (!pa.near) continue;
            if (pb.across) {
                root(a, b, pa, pb);
            } else if (!detail::tangents_below(a, b, pa.value, pb.value, pa.newton, pa.slope, pb.newton, pb.slope, tol)) {
                dense(a, b, pa, pb);
            }
        } else {  // convex: one upward crossing at most, none before g < 0
            if (!pb.across) continue;
            if (pa.near) {
                root(a, b, pa, pb);
            } else if (!detail::tangents_below(a, b, S(-pa.value), S(-pb.value), pa.newton, S(-pa.slope), pb.newton,
                                               S(-pb.slope), tol)) {
                dense(a, b, pa, pb);
            }
        }
    }
    if (!found) return TrajError::kInfeasible;
    out = best;
    out.starts = starts;
    return TrajError::kOk;
}

namespace detail {

// d(vp) + vp (T - t(vp)) - D; t(vp) > T is infeasible. Feasible points are
// on the near side when their residual has the sign of the search's start;
// r increases on the feasible points (see the top). The Newton step is on r
// at feasible points and on t(vp) - T (toward the edge) at infeasible ones.
template <typename S>
struct DurationResidual {
    const KinState<S>& x0;
    const KinState<S>& xf;
    const JerkLimits<S>& l;
    S d, duration;
    ShapeStarts<S> starts;

    Probe<S, Shape<S>> at(S vp, bool near_negative) const {
        Probe<S, Shape<S>> p;
        p.payload = shape(starts, x0, xf, vp);
        const Shape<S>& s = p.payload;
        if (!(s.time > duration)) {
            p.value = s.distance + vp * (duration - s.time) - d;
            p.on_residual = true;
            p = sided(p, near_negative);
            const QuietFlags quiet;
            p.slope = peak_slope(s, l.jmax) + (duration - s.time);
            p.newton = quiet.clean();
        } else {
            const QuietFlags quiet;
            p.value = s.time - duration;
            p.newton = time_slope(s, p.slope) && quiet.clean();
        }
        return p;
    }
    // at(vp, true) from a summary of vp's shape, without its payload.
    Probe<S, Shape<S>> summarised(S vp, const ShapeSummary<S>& s) const {
        Probe<S, Shape<S>> p;
        if (!(s.time > duration)) {
            p.value = s.distance + vp * (duration - s.time) - d;
            p.on_residual = true;
            p = sided(p, true);
            const QuietFlags quiet;
            p.slope = s.peak_slope + (duration - s.time);
            p.newton = quiet.clean();
        }
        return p;
    }
    static bool feasible(const Probe<S, Shape<S>>& p) { return p.on_residual; }
    // The sides of a feasible probe for a search starting where r has the sign near_negative.
    static Probe<S, Shape<S>> sided(Probe<S, Shape<S>> p, bool near_negative) {
        if (feasible(p)) {
            p.near = (p.value < S(0)) == near_negative;
            p.across = !p.near;
        }
        return p;
    }
};

constexpr int kNewtonFirst = 5;  // Newton steps of root_from before the half's end is probed

// The root of r from `start` (feasible, probe at_start) toward `end`: r
// increases on the feasible points, so a root lies toward larger vp when
// r(start) < 0; `lower`/`upper` are the ends of the half of [vmin, vmax]
// searched. False if there is none on that side (an end of the same sign,
// or an edge of feasibility first).
template <typename S>
bool root_from(const DurationResidual<S>& r, S start, const Probe<S, Shape<S>>& at_start, S lower, S upper,
               Root<S, Shape<S>>& out) {
    if (at_start.value == S(0)) {
        out = {start, true, at_start.payload};
        return true;
    }
    const bool negative = at_start.value < S(0);
    const S end = negative ? upper : lower;
    if (end == start) return false;
    const auto probe = [&](S vp) { return r.at(vp, negative); };
    // Newton steps from the start first (at most kNewtonFirst). Landing across the root, or
    // beyond the edge of feasibility (the feasible points are one interval holding the start,
    // so the edge and any root on this side lie before it), a step brackets the root without
    // probing the end; landing short, it is the nearer start, and a step that rounds to
    // nothing there is the root (as in bracketed_root).
    S from = start;
    Probe<S, Shape<S>> at_from = at_start;
    for (int k = 0; k < kNewtonFirst && at_from.newton; ++k) {
        S target = from, step = S(0);
        bool inside = false;
        {
            const QuietFlags quiet;
            step = fx::divide(at_from.value, at_from.slope);
            target = from - step;
            inside = quiet.clean() && (from < end ? (target > from && target < end) : (target < from && target > end));
            if (quiet.clean() && !(magnitude(step) > root_resolution<S>())) {
                out = {from, true, at_from.payload};
                return true;
            }
        }
        if (!inside) break;
        const Probe<S, Shape<S>> at_target = probe(target);
        if (at_target.across && at_target.value == S(0)) {
            out = {target, true, at_target.payload};
            return true;
        }
        if (!at_target.near) {
            out = bracketed_root(from, target, at_from, at_target, probe);
            return out.found;
        }
        from = target, at_from = at_target;
    }
    const Probe<S, Shape<S>> at_end = r.at(end, negative);
    if (at_end.near) return false;  // feasible, r of the same sign: r increases, no root between
    if (at_end.across && at_end.value == S(0)) {
        out = {end, true, at_end.payload};
        return true;
    }
    out = bracketed_root(from, end, at_from, at_end, probe);
    return out.found;
}

}  // namespace detail

// The profile from x0 to xf lasting exactly `duration` seconds (>= the
// minimum time; `min_time` from plan_state_min_time). kInfeasible when no
// profile of this family has that duration (a blocked interval). On
// [vmin, peak] and on [peak, vmax] t is quasi-convex (lowest at m1, m2), so
// its feasible points form one interval, on which r increases: at most one
// root per half, and an end of the half (or an edge of feasibility) with the
// start's sign of r proves there is none. The optimum itself when its
// residual is rounding (the duration within rounding of the minimum); else
// the root of the optimum's half, searched from it (toward zero velocity
// when the duration is longer), else the other half's, from its lowest t.
template <typename S>
TrajError plan_state_duration(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                              const StateTiming<S>& min_time, S duration, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    if (duration < min_time.duration) return TrajError::kInfeasible;
    using Residual = detail::DurationResidual<S>;
    const Residual r{x0, xf, l, S(xf.p - x0.p), duration, min_time.starts};
    const S opt = min_time.vp;
    // r and its slope at the optimum from the minimum time's summary of its shape (its
    // payload, the shape itself, is computed only if the optimum is the root).
    const detail::Probe<S, detail::Shape<S>> at_opt = r.summarised(opt, min_time.shape);
    detail::Root<S, detail::Shape<S>> root;
    const S tol = detail::residual_tolerance<S>();
    bool found = Residual::feasible(at_opt) && !(at_opt.value > tol) && !(at_opt.value < S(-tol));
    if (found) root = {opt, true, {}};
    const S sa = detail::switch_a(r.starts), sb = detail::switch_b(r.starts);
    const S m1 = detail::clamp_to(sa < sb ? sa : sb, l.vmin, l.vmax), m2 = detail::clamp_to(sa < sb ? sb : sa, l.vmin, l.vmax);
    const S peak = detail::time_peak(x0, xf, l.jmax, m1, m2, sa < sb);
    const bool opt_lower = !(opt > peak);
    if (!found && Residual::feasible(at_opt))
        found = opt_lower ? detail::root_from(r, opt, at_opt, l.vmin, peak, root)
                          : detail::root_from(r, opt, at_opt, peak, l.vmax, root);
    if (!found) {  // the other half, from its lowest t
        const S m = opt_lower ? m2 : m1;
        const detail::Probe<S, detail::Shape<S>> at_m = r.at(m, true);
        if (Residual::feasible(at_m)) {
            const detail::Probe<S, detail::Shape<S>> start = Residual::sided(at_m, at_m.value < S(0));
            found = opt_lower ? detail::root_from(r, m, start, peak, l.vmax, root)
                              : detail::root_from(r, m, start, l.vmin, peak, root);
        }
    }
    if (!found) return TrajError::kInfeasible;
    if (root.x == opt) root.payload = detail::shape(r.starts, x0, xf, opt);
    // Every root returned is feasible (a converged step on the residual, or the search's near side).
    const detail::Shape<S>& s = root.payload;
    if (s.time > duration) return TrajError::kInfeasible;
    out.configure(x0, s.a, root.x, duration - s.time, s.b_rev, xf, l.jmax);
    return TrajError::kOk;
}

// The minimum-time profile itself (its duration not rounded to ticks).
template <typename S>
TrajError plan_state_min_profile(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                                 const StateTiming<S>& min_time, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    const detail::Shape<S> s = detail::shape(min_time.starts, x0, xf, min_time.vp);
    out.configure(x0, s.a, min_time.vp, min_time.cruise, s.b_rev, xf, l.jmax);
    return TrajError::kOk;
}

// Velocity target (jogging): the time-optimal change to velocity v at zero
// acceleration (v inside [vmin, vmax]), then v for ever.
template <typename S>
TrajError plan_state_velocity(const KinState<S>& x0, S v, const JerkLimits<S>& l, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, KinState<S>{S(0), v, S(0)}, l); e != TrajError::kOk) return e;
    out.configure_open(x0, velocity_change(x0.v, x0.a, v, l.amax, l.amin, l.jmax), v, l.jmax);
    return TrajError::kOk;
}

}  // namespace tauq::traj
