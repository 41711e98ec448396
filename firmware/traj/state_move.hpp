// N joints from any state to any state, jerk-limited, all finishing on the
// same tick (time synchronisation), or each joint to a velocity (jogging).
//
// Each joint's minimum time is planned (traj/state_planner.hpp); the move
// lasts the longest, rounded up to a whole tick, and every joint is
// re-planned to exactly that duration. Phase synchronisation, one profile
// scaled onto every joint (a straight line in joint space), exists when
// every joint starts and ends at rest: then the joint with the largest
// travel carries the profile under the tightest of the joints' limits scaled
// to its travel, as traj::JointMove does. A joint that cannot be re-planned
// to the common duration (a blocked interval of its profile family) keeps
// its own minimum-time profile and holds its target from its own end: the
// move then reports synchronized() false. From the last tick on the sample
// is the target exactly.
#pragma once

#include <cstdint>

#include "model/spatial.hpp"
#include "traj/abscissa.hpp"
#include "traj/joint_move.hpp"
#include "traj/jerk_limits.hpp"
#include "traj/state_planner.hpp"
#include "traj/state_profile.hpp"

namespace tauq::traj {

template <typename S, int N>
class StateMove {
public:
    using Vec = model::VecN<S, N>;
    using States = KinState<S>[N];
    using Limits = JerkLimits<S>[N];

    TrajError configure(const States& x0, const States& xf, const Limits& lim, uint32_t rate_hz) {
        if (rate_hz == 0) return TrajError::kBadRate;
        StateTiming<S> timing[N];
        S longest(0);
        bool at_rest = true;
        for (int i = 0; i < N; ++i) {
            if (const TrajError e = plan_state_min_time(x0[i], xf[i], lim[i], timing[i]); e != TrajError::kOk)
                return e;
            if (timing[i].duration > longest) longest = timing[i].duration;
            at_rest = at_rest && x0[i].v == S(0) && x0[i].a == S(0) && xf[i].v == S(0) && xf[i].a == S(0);
        }
        int64_t ticks = 0;
        if (!detail::to_ticks(longest, rate_hz, ticks) || ticks > int64_t{kMaxTicks}) return TrajError::kOutOfRange;
        const S duration = rounded_duration(ticks, rate_hz, longest);
        StateProfile<S> p[N];
        bool synced = true;
        if (at_rest && ticks > 0 && phase_synchronise(x0, xf, lim, duration, p)) {
            phase_ = true;
        } else {
            phase_ = false;
            for (int i = 0; i < N; ++i) {
                if (plan_state_duration(x0[i], xf[i], lim[i], timing[i], duration, p[i]) == TrajError::kOk) continue;
                synced = false;  // blocked: its own minimum time, rounded up to a tick
                int64_t own = 0;
                detail::to_ticks(timing[i].duration, rate_hz, own);
                const TrajError e = plan_state_duration(x0[i], xf[i], lim[i], timing[i],
                                                        rounded_duration(own, rate_hz, timing[i].duration), p[i]);
                if (e != TrajError::kOk) return e;
            }
        }
        for (int i = 0; i < N; ++i) profile_[i] = p[i];
        ticks_ = static_cast<Tick>(ticks);
        rate_ = rate_hz;
        synced_ = synced;
        return TrajError::kOk;
    }

    // Each joint to velocity v_i (at zero acceleration), then v_i for ever.
    TrajError configure_velocity(const States& x0, const Vec& v, const Limits& lim, uint32_t rate_hz) {
        if (rate_hz == 0) return TrajError::kBadRate;
        StateProfile<S> p[N];
        for (int i = 0; i < N; ++i)
            if (const TrajError e = plan_state_velocity(x0[i], v(i), lim[i], p[i]); e != TrajError::kOk) return e;
        for (int i = 0; i < N; ++i) profile_[i] = p[i];
        ticks_ = 0;
        rate_ = rate_hz;
        synced_ = false;
        phase_ = false;
        return TrajError::kOk;
    }

    // Ticks to the target (0 for a velocity target: it never ends).
    Tick duration() const { return ticks_; }
    bool synchronized() const { return synced_; }
    bool phase_synchronized() const { return phase_; }
    const StateProfile<S>& profile(int i) const { return profile_[i]; }

    KinState<S> joint_at(int i, Tick k) const {
        if (ticks_ != 0 && k >= ticks_) return profile_[i].target();
        return profile_[i].at(fx::ratio<S>(k, rate_));
    }

    JointSample<S, N> sample(Tick k) const {
        JointSample<S, N> out;
        for (int i = 0; i < N; ++i) {
            const KinState<S> x = joint_at(i, k);
            out.q(i) = x.p, out.qd(i) = x.v, out.qdd(i) = x.a;
        }
        return out;
    }

private:
    // ticks / rate, never below the continuous minimum (fixed point rounds 1/rate).
    static S rounded_duration(int64_t ticks, uint32_t rate_hz, S at_least) {
        const S t = fx::ratio<S>(ticks, rate_hz);
        return t < at_least ? at_least : t;
    }

    // Rest to rest: one profile on the joint of largest travel, scaled onto the others.
    bool phase_synchronise(const States& x0, const States& xf, const Limits& lim, S duration, StateProfile<S> (&p)[N]) {
        int ref = 0;
        S dmax(0);
        for (int i = 0; i < N; ++i) {
            const S d = abs_of(S(xf[i].p - x0[i].p));
            if (d > dmax) dmax = d, ref = i;
        }
        if (dmax == S(0)) return false;
        // The shared axis moves forward over dmax; joint i's limits in its direction, scaled by dmax / d_i.
        S v(0), a_up(0), a_down(0), j(0);
        bool first = true;
        for (int i = 0; i < N; ++i) {
            const S delta = xf[i].p - x0[i].p;
            const S d = abs_of(delta);
            if (d == S(0)) continue;
            const bool fwd = delta > S(0);
            const JerkLimits<S>& l = lim[i];
            tighten(v, fwd ? l.vmax : S(-l.vmin), dmax, d, first);
            tighten(a_up, fwd ? l.amax : S(-l.amin), dmax, d, first);
            tighten(a_down, fwd ? S(-l.amin) : l.amax, dmax, d, first);
            tighten(j, l.jmax, dmax, d, first);
            first = false;
        }
        const JerkLimits<S> shared{v, S(-v), a_up, S(-a_down), j};
        const KinState<S> s0{S(0), S(0), S(0)}, s1{dmax, S(0), S(0)};
        StateTiming<S> t;
        StateProfile<S> axis;
        if (plan_state_min_time(s0, s1, shared, t) != TrajError::kOk ||
            plan_state_duration(s0, s1, shared, t, duration, axis) != TrajError::kOk)
            return false;
        for (int i = 0; i < N; ++i) p[i] = scaled(axis, x0[i].p, xf[i], dmax, ref == i);
        return true;
    }

    // The shared-axis profile mapped onto q0 + x delta / dmax (exact on the reference joint).
    static StateProfile<S> scaled(const StateProfile<S>& axis, S q0, const KinState<S>& target, S dmax, bool exact) {
        const S delta = target.p - q0;
        StateProfile<S> out = axis;
        out.map([&](const KinState<S>& x, S j, KinState<S>& y, S& jy) {
            if (exact) {
                y = {q0 + x.p, x.v, x.a}, jy = j;
            } else {
                y = {q0 + fx::mul_div(x.p, delta, dmax), fx::mul_div(x.v, delta, dmax), fx::mul_div(x.a, delta, dmax)};
                jy = fx::mul_div(j, delta, dmax);
            }
        }, target);
        return out;
    }

    static S abs_of(S x) { return x < S(0) ? S(-x) : x; }
    static void tighten(S& shared, S lim, S dmax, S d, bool first) {
        if (first || fx::product_less(lim, dmax, shared, d)) shared = fx::mul_div(lim, dmax, d);
    }

    StateProfile<S> profile_[N];
    Tick ticks_ = 0;
    uint32_t rate_ = 1000;
    bool synced_ = true, phase_ = false;
};

}  // namespace tauq::traj
