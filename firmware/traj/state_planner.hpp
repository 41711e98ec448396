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
// The roots are bracketed on a fixed grid of kGrid velocities over
// [vmin, vmax] (plus the bracket [vp_opt, 0] for a duration) and refined by
// a fixed number of bisections: no unbounded iteration. A start outside the
// limits is brought back inside first: the first change ramps an
// acceleration beyond amax (amin) back to it at jmax, and a velocity beyond
// vmax (vmin) is slowed to the cruise velocity, which lies inside; on the
// way back the limits are necessarily exceeded, as with Ruckig.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"
#include "traj/jerk_limits.hpp"
#include "traj/state_profile.hpp"
#include "traj/status.hpp"
#include "traj/velocity_change.hpp"

namespace tauq::traj {

namespace detail {

constexpr int kGrid = 16;  // grid intervals over [vmin, vmax] that bracket the roots

// Bisections: enough to resolve vp to the scalar's resolution.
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

// A distance residual that is only the scalar's rounding (of the roots'
// bisection included): 4 LSB in fixed point, 1e-9 in double, 1e-4 in float.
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
    return {change_start(x0.v, x0.a, l.amax, l.amin, l.jmax), change_start(S(-xf.v), xf.a, l.amax, l.amin, l.jmax)};
}

template <typename S>
Shape<S> shape(const ShapeStarts<S>& c, const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l, S vp) {
    Shape<S> s;
    s.a = velocity_change(c.a, vp);
    s.b_rev = velocity_change(c.b_rev, S(-vp));
    const KinState<S> ea = after(s.a, KinState<S>{S(0), x0.v, x0.a}, l.jmax);
    const KinState<S> eb = after(s.b_rev, KinState<S>{S(0), S(-xf.v), xf.a}, l.jmax);
    s.distance = ea.p - eb.p;
    s.time = s.a.duration + s.b_rev.duration;
    return s;
}

template <typename S>
S grid_velocity(const JerkLimits<S>& l, int i) {
    return l.vmin + fx::scale_ratio(S(l.vmax - l.vmin), i, kGrid);
}

constexpr int kBreaks = 6;                   // kinks of d(vp): see velocity_breaks()
constexpr int kSearchPoints = kGrid + 2 + kBreaks;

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

// The search velocities in increasing order: the grid over [vmin, vmax],
// the kinks of both changes and `extra` inside it (a fixed-size insertion sort).
template <typename S>
int search_velocities(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l, S extra,
                      S (&out)[kSearchPoints]) {
    S breaks[kBreaks];
    velocity_breaks(x0.v, x0.a, S(1), l, breaks);
    velocity_breaks(xf.v, xf.a, S(-1), l, breaks + 3);
    int n = 0;
    for (int i = 0; i <= kGrid; ++i) out[n++] = i == kGrid ? l.vmax : grid_velocity(l, i);
    for (const S b : breaks)
        if (b > l.vmin && b < l.vmax) out[n++] = b;
    if (extra > l.vmin && extra < l.vmax) out[n++] = extra;
    for (int i = 1; i < n; ++i)
        for (int k = i; k > 0 && out[k] < out[k - 1]; --k) {
            const S t = out[k];
            out[k] = out[k - 1], out[k - 1] = t;
        }
    return n;
}

// A midpoint on an end of its bracket (adjacent values of the scalar): the
// halving that evaluates it is the last that can change the bracket (every
// later one would compute the same midpoint and keep the same ends), so the
// loops stop there with the result of all bisections<S>() halvings.
template <typename S>
bool at_an_end(S mid, S a, S b) {
    return mid == a || mid == b;
}

// The root of f on [lo, hi] with f(lo) and f(hi) of opposite signs (or zero),
// after bisections<S>() halvings; `f` returns the residual.
// (f_lo: f(lo), known to the caller.)
template <typename S, typename F>
S bisect(S lo, S hi, S f_lo, F f) {
    const bool lo_negative = f_lo < S(0);
    for (int i = 0; i < bisections<S>(); ++i) {
        const S mid = lo + fx::divide_by(S(hi - lo), 2);
        const bool last = at_an_end(mid, lo, hi);
        if ((f(mid) < S(0)) == lo_negative) {
            lo = mid;
        } else {
            hi = mid;
        }
        if (last) break;
    }
    return lo + fx::divide_by(S(hi - lo), 2);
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

}  // namespace detail

// The minimum-time plan: its duration (s) and its cruise velocity.
template <typename S>
struct StateTiming {
    S duration{0};
    S vp{0};
    S cruise{0};  // seconds at vp
};

template <typename S>
TrajError plan_state_min_time(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                              StateTiming<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    const S d = xf.p - x0.p;
    bool found = false;
    StateTiming<S> best;
    const auto consider = [&](S vp, S time, S cruise) {
        if (!found || time + cruise < best.duration) best = {time + cruise, vp, cruise};
        found = true;
    };
    const detail::ShapeStarts<S> starts = detail::shape_starts(x0, xf, l);
    // Cruise at a velocity limit; their residuals are also the grid's ends (vmin, vmax).
    const detail::Shape<S> up = detail::shape(starts, x0, xf, l, l.vmax);
    if (!(up.distance > d)) consider(l.vmax, up.time, fx::divide(S(d - up.distance), l.vmax));
    const detail::Shape<S> down = detail::shape(starts, x0, xf, l, l.vmin);
    if (!(down.distance < d)) consider(l.vmin, down.time, fx::divide(S(d - down.distance), l.vmin));
    const auto residual = [&](S vp) { return detail::shape(starts, x0, xf, l, vp).distance - d; };
    const auto residual_at = [&](S vp) {
        return vp == l.vmax ? S(up.distance - d) : (vp == l.vmin ? S(down.distance - d) : residual(vp));
    };
    S grid[detail::kSearchPoints];
    const int n = detail::search_velocities(x0, xf, l, l.vmax, grid);
    S prev_v = grid[0];
    S prev_r = residual_at(prev_v);
    for (int i = 1; i < n; ++i) {
        const S v = grid[i];
        const S r = residual_at(v);
        if ((prev_r < S(0)) != (r < S(0)) || r == S(0)) {
            const S vp = detail::bisect(prev_v, v, prev_r, residual);
            consider(vp, detail::shape(starts, x0, xf, l, vp).time, S(0));
        }
        prev_v = v;
        prev_r = r;
    }
    if (!found) return TrajError::kInfeasible;
    out = best;
    return TrajError::kOk;
}

namespace detail {

// d(vp) + vp (T - t(vp)) - D; t(vp) > T reads as "vp too far from zero".
template <typename S>
struct DurationResidual {
    const KinState<S>& x0;
    const KinState<S>& xf;
    const JerkLimits<S>& l;
    S d, duration;
    ShapeStarts<S> starts;
    struct Value {
        bool feasible;
        S residual;
    };
    // Both from one shape (the planner's unit of cost).
    Value at(S vp) const {
        const Shape<S> s = shape(starts, x0, xf, l, vp);
        return {!(s.time > duration), S(s.distance + vp * (duration - s.time) - d)};
    }
    bool feasible(S vp) const { return at(vp).feasible; }
    S operator()(S vp) const { return at(vp).residual; }
};

// Bisection of r on [near, far] (near: feasible), an infeasible midpoint
// moving `far` in; r_near: r(near).
template <typename S>
S bisect_feasible(S near, S far, S r_near, const DurationResidual<S>& r) {
    const bool near_negative = r_near < S(0);
    for (int i = 0; i < bisections<S>(); ++i) {
        const S mid = near + fx::divide_by(S(far - near), 2);
        const bool last = at_an_end(mid, near, far);
        const typename DurationResidual<S>::Value m = r.at(mid);
        if (!m.feasible || (m.residual < S(0)) != near_negative) {
            far = mid;
        } else {
            near = mid;
        }
        if (last) break;
    }
    return near;
}

// A root of r between u and w, at least one of them feasible: both
// feasible, a sign change; one feasible, first the edge of feasibility
// between them, then a sign change between the edge and the feasible end.
// (at_u, at_w: r at u and w, known to the caller.)
template <typename S>
bool solve_pair(S u, S w, const typename DurationResidual<S>::Value& at_u, const typename DurationResidual<S>::Value& at_w,
                const DurationResidual<S>& r, S& vp) {
    const bool fu = at_u.feasible, fw = at_w.feasible;
    if (!fu && !fw) return false;
    const S ok = fu ? u : w;
    const S r_ok = fu ? at_u.residual : at_w.residual;
    S edge = fu ? (fw ? w : u) : w;
    S r_edge = fu ? (fw ? at_w.residual : at_u.residual) : at_w.residual;
    if (!(fu && fw)) {  // the feasibility edge, from the feasible side
        S bad = fu ? w : u;
        edge = ok;
        r_edge = r_ok;
        for (int i = 0; i < bisections<S>(); ++i) {
            const S mid = edge + fx::divide_by(S(bad - edge), 2);
            const bool last = at_an_end(mid, edge, bad);
            const typename DurationResidual<S>::Value m = r.at(mid);
            if (m.feasible) {
                edge = mid, r_edge = m.residual;
            } else {
                bad = mid;
            }
            if (last) break;
        }
    }
    if (r_ok == S(0)) {
        vp = ok;
        return true;
    }
    if (r_edge == S(0)) {
        vp = edge;
        return true;
    }
    if ((r_ok < S(0)) == (r_edge < S(0))) return false;
    vp = bisect_feasible(ok, edge, r_ok, r);
    return true;
}

}  // namespace detail

// The profile from x0 to xf lasting exactly `duration` seconds (>= the
// minimum time; `min_time` from plan_state_min_time). kInfeasible when no
// profile of this family has that duration (a blocked interval).
template <typename S>
TrajError plan_state_duration(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                              const StateTiming<S>& min_time, S duration, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    if (duration < min_time.duration) return TrajError::kInfeasible;
    const detail::DurationResidual<S> r{x0, xf, l, S(xf.p - x0.p), duration, detail::shape_starts(x0, xf, l)};
    // The optimum's cruise velocity stretched toward zero velocity first,
    // then the grid's neighbours of the optimum, then the whole grid.
    const S opt = min_time.vp;
    S vp(0);
    // The optimum itself when its residual is rounding (the duration within
    // rounding of the minimum): the cruise, or a jump of that size, takes it.
    using Value = typename detail::DurationResidual<S>::Value;
    const Value at_opt = r.at(opt);
    const S r_opt = at_opt.residual;
    bool found = !(r_opt > detail::residual_tolerance<S>()) && !(r_opt < S(-detail::residual_tolerance<S>()));
    if (found) vp = opt;
    if (!found) found = detail::solve_pair(S(0), opt, r.at(S(0)), at_opt, r, vp);
    if (!found) {
        S grid[detail::kSearchPoints];
        const int n = detail::search_velocities(x0, xf, l, opt, grid);
        int at = 0;
        while (at < n - 1 && grid[at] < opt) ++at;
        // grid[at] is opt whenever opt lies inside (vmin, vmax) (search_velocities adds it).
        const Value at_mid = grid[at] == opt ? at_opt : r.at(grid[at]);
        if (!found && at > 0) found = detail::solve_pair(grid[at - 1], grid[at], r.at(grid[at - 1]), at_mid, r, vp);
        if (!found && at < n - 1) found = detail::solve_pair(grid[at], grid[at + 1], at_mid, r.at(grid[at + 1]), r, vp);
        Value prev = r.at(grid[0]);
        for (int i = 1; !found && i < n; ++i) {
            const Value next = r.at(grid[i]);
            found = detail::solve_pair(grid[i - 1], grid[i], prev, next, r, vp);
            prev = next;
        }
    }
    if (!found) return TrajError::kInfeasible;
    // Every root solve_pair returns is feasible (an end it found feasible, or the
    // bisection's feasible side); the shape's own time checks it once more.
    const detail::Shape<S> s = detail::shape(r.starts, x0, xf, l, vp);
    if (s.time > duration) return TrajError::kInfeasible;
    StateProfile<S> p;
    p.configure(x0, s.a, vp, duration - s.time, s.b_rev, xf, l.jmax);
    out = p;
    return TrajError::kOk;
}

// The minimum-time profile itself (its duration not rounded to ticks).
template <typename S>
TrajError plan_state_min_profile(const KinState<S>& x0, const KinState<S>& xf, const JerkLimits<S>& l,
                                 const StateTiming<S>& min_time, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, xf, l); e != TrajError::kOk) return e;
    const detail::Shape<S> s = detail::shape(detail::shape_starts(x0, xf, l), x0, xf, l, min_time.vp);
    StateProfile<S> p;
    p.configure(x0, s.a, min_time.vp, min_time.cruise, s.b_rev, xf, l.jmax);
    out = p;
    return TrajError::kOk;
}

// Velocity target (jogging): the time-optimal change to velocity v at zero
// acceleration (v inside [vmin, vmax]), then v for ever.
template <typename S>
TrajError plan_state_velocity(const KinState<S>& x0, S v, const JerkLimits<S>& l, StateProfile<S>& out) {
    if (const TrajError e = detail::check_states(x0, KinState<S>{S(0), v, S(0)}, l); e != TrajError::kOk) return e;
    StateProfile<S> p;
    p.configure_open(x0, velocity_change(x0.v, x0.a, v, l.amax, l.amin, l.jmax), v, l.jmax);
    out = p;
    return TrajError::kOk;
}

}  // namespace tauq::traj
