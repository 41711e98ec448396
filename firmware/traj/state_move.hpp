// N joints from any state to any state, jerk-limited, all finishing on the
// same tick (time synchronisation), or each joint to a velocity (jogging).
//
// Each joint's minimum time is planned (traj/state_planner.hpp); the move
// lasts the longest, rounded up to a whole tick, and every joint is
// re-planned to exactly that duration. Phase synchronisation, one profile
// scaled onto every joint (a straight line in joint space), exists when
// every joint starts and ends at rest: then the joint with the largest
// travel carries the profile under the tightest of the joints' limits scaled
// to its travel, as traj::JointMove does.
//
// Blocked intervals: the profile family has, for some moves, durations it
// cannot take (near the minimum, an island of durations, then a gap). When a
// joint cannot take the common duration, the end moves up to kExtraTicks
// after the optimum's tick (in fixed point: that of the minimum time less its
// rounding, detail::min_time_rounding); beyond that the joints that can take it do, and each other one
// takes its own minimum time, ends between two ticks, and then continues
// from its target at the target's acceleration (a target at rest: it holds
// it); synchronized() is then false. From the last tick on, a synchronised
// joint's sample is its target exactly.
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
    static constexpr int kExtraTicks = 2;  // later ends tried when a duration is blocked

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
        // Nothing below fails (every joint's states and limits passed its minimum time), so the
        // profiles are planned in place: a copy of N profiles cost ~500 instructions a joint on the M3.
        StateProfile<S>(&p)[N] = profile_;
        Tick own_ticks[N];
        bool synced = false;
        phase_ = at_rest && ticks > 0 && phase_synchronise(x0, xf, lim, rounded_duration(ticks, rate_hz, longest), p);
        synced = phase_;
        // Every joint re-planned to the common duration; one that falls in a
        // blocked interval moves the common end a tick later, up to kExtraTicks
        // after the optimum's tick. In fixed point the optimum is counted from
        // the minimum time less its rounding (which alone can cost a tick).
        int64_t last_end = ticks + kExtraTicks;
        if constexpr (fx::kIsFixed<S>) {
            int64_t optimum = 0;
            if (detail::to_ticks(S(longest - detail::min_time_rounding<S>()), rate_hz, optimum))
                last_end = optimum + kExtraTicks;
        }
        // The joint that could not take an end is tried first at the next one (it likely cannot either).
        int blocker = 0;
        for (int64_t end = ticks; !synced && end <= last_end; ++end) {
            const S stretched = rounded_duration(end, rate_hz, longest);
            synced = true;
            for (int k = 0; synced && k < N; ++k) {
                const int i = (blocker + k) % N;
                synced = plan_state_duration(x0[i], xf[i], lim[i], timing[i], stretched, p[i]) == TrajError::kOk;
                if (!synced) blocker = i;
            }
            if (synced) ticks = end;
        }
        if (!synced) {
            // Blocked: the joints that fit the common duration take it; the
            // others their own minimum time, ending between ticks and then
            // continuing from their target at its acceleration (at rest: holding it).
            for (int i = 0; i < N; ++i) {
                own_ticks[i] = static_cast<Tick>(ticks);
                if (plan_state_duration(x0[i], xf[i], lim[i], timing[i], rounded_duration(ticks, rate_hz, longest),
                                        p[i]) == TrajError::kOk)
                    continue;
                own_ticks[i] = 0;
                // Fails only on the states and limits, which the joint's minimum time accepted.
                (void)plan_state_min_profile(x0[i], xf[i], lim[i], timing[i], p[i]);
            }
        } else {
            for (Tick& t : own_ticks) t = static_cast<Tick>(ticks);
        }
        for (int i = 0; i < N; ++i) {
            joint_ticks_[i] = own_ticks[i];
            profile_[i].sample_in(own_ticks[i], rate_hz);
            if (inside(x0[i], lim[i])) profile_[i].clamp_to(lim[i]);
        }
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
        for (int i = 0; i < N; ++i) {
            profile_[i] = p[i];
            joint_ticks_[i] = 0;
            profile_[i].sample_in(0, rate_hz);
            if (inside(x0[i], lim[i])) profile_[i].clamp_to(lim[i]);
        }
        ticks_ = 0;
        rate_ = rate_hz;
        synced_ = false;
        phase_ = false;
        return TrajError::kOk;
    }

    // Ticks to the target (0 for a velocity target: it never ends).
    Tick duration() const { return ticks_; }
    bool synchronized() const { return synced_; }
    // False for a joint that ends between ticks (blocked) or never (a velocity target).
    bool ends_on_tick(int i) const { return joint_ticks_[i] != 0; }
    bool phase_synchronized() const { return phase_; }
    const StateProfile<S>& profile(int i) const { return profile_[i]; }

    KinState<S> joint_at(int i, Tick k) const {
        if (joint_ticks_[i] != 0 && k >= joint_ticks_[i]) return profile_[i].target();
        return profile_[i].at_tick(k);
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

    static bool inside(const KinState<S>& x, const JerkLimits<S>& l) {
        return !(x.v > l.vmax) && !(x.v < l.vmin) && !(x.a > l.amax) && !(x.a < l.amin);
    }
    static S abs_of(S x) { return x < S(0) ? S(-x) : x; }
    static void tighten(S& shared, S lim, S dmax, S d, bool first) {
        if (first || fx::product_less(lim, dmax, shared, d)) shared = fx::mul_div(lim, dmax, d);
    }

    StateProfile<S> profile_[N];
    Tick ticks_ = 0;
    Tick joint_ticks_[N] = {};  // ticks_, or 0: the joint's own end between ticks (blocked; velocity targets)
    uint32_t rate_ = 1000;
    bool synced_ = true, phase_ = false;
};

}  // namespace tauq::traj
