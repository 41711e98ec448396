// The joint reference of a category-1 stop: from the measured position and
// rate at the moment the stop begins, each joint decelerates at its own
// constant rate to zero velocity and then holds. Closed form in the ticks
// since the start (nothing accumulates):
//   t < T:  q = q0 + v0 t - s a t^2 / 2,  qd = v0 - s a t,  qdd = -s a
//   t >= T: q = q0 + s v0^2 / (2 a),      qd = qdd = 0
// with s = sign(v0), T = |v0| / a.
//
// Jerk-limited (begin_jerk, where a stop jerk is configured): from the
// measured position and rate and the reference's acceleration, each joint
// makes the time-optimal velocity change to rest under +-decel and the jerk
// limit (traj/state_move.hpp, velocity target 0), an acceleration beyond
// decel first ramped back to it; q, qd and qdd continuous, then holding.
#pragma once

#include <cmath>
#include <cstdint>

#include "control/types.hpp"
#include "app/online_trajectories.hpp"
#include "model/spatial.hpp"
#include "traj/state_move.hpp"

namespace tauq::app {

template <typename S, int N>
class StopRamp {
public:
    using Vec = model::VecN<S, N>;

    // decel: > 0 per joint, rad/s^2 (m/s^2).
    void begin(const Vec& q0, const Vec& qd0, const Vec& decel, uint32_t rate_hz) {
        using std::abs;  // fx::abs by ADL for fixed point
        jerk_limited_ = false;
        q0_ = q0;
        v0_ = qd0;
        a_ = decel;
        rate_ = S(static_cast<int>(rate_hz));
        for (int i = 0; i < N; ++i) t_stop_(i) = abs(qd0(i)) / decel(i);
    }

    // jerk: > 0 per joint, rad/s^3; false (and the constant-deceleration
    // ramp begun instead) if the stop cannot be planned.
    bool begin_jerk(const Vec& q0, const Vec& qd0, const Vec& qdd0, const Vec& decel, const Vec& jerk,
                    uint32_t rate_hz) {
        using std::abs;
        typename traj::StateMove<S, N>::States x0;
        typename traj::StateMove<S, N>::Limits lim;
        for (int i = 0; i < N; ++i) {
            x0[i] = {q0(i), qd0(i), qdd0(i)};
            const S v = abs(qd0(i)) + S(1);  // a band around the start: only the target 0 must lie inside
            lim[i] = {v, S(-v), decel(i), S(-decel(i)), jerk(i)};
        }
        begin(q0, qd0, decel, rate_hz);
        if (jerked_.configure_velocity(x0, Vec::Zero(), lim, rate_hz) != traj::TrajError::kOk) return false;
        done_ticks_ = 0;
        for (int i = 0; i < N; ++i) {
            int64_t k = 0;
            if (!traj::detail::to_ticks(jerked_.profile(i).duration(), rate_hz, k) || k > 0x7FFFFFFF) return false;
            if (k > int64_t{done_ticks_}) done_ticks_ = static_cast<uint32_t>(k);
        }
        jerk_limited_ = true;
        return true;
    }

    // Ticks since begin(); beyond 32767 (32 s at 1 kHz) every joint holds.
    control::JointReference<S, N> sample(uint32_t k) const {
        if constexpr (kOnlineTrajectories) {
            if (jerk_limited_) {
                const traj::JointSample<S, N> s = jerked_.sample(k < done_ticks_ ? k : done_ticks_);
                return {s.q, s.qd, s.qdd, Vec::Zero()};
            }
        }
        control::JointReference<S, N> r = control::JointReference<S, N>::hold(q0_);
        const S t = k < 32768 ? S(static_cast<int>(k)) / rate_ : S(32767);
        for (int i = 0; i < N; ++i) {
            const S sa = v0_(i) < S(0) ? S(-a_(i)) : a_(i);
            const S tt = t < t_stop_(i) ? t : t_stop_(i);
            r.q(i) = q0_(i) + v0_(i) * tt - sa * tt * tt / S(2);
            r.qd(i) = t < t_stop_(i) ? S(v0_(i) - sa * t) : S(0);
            r.qdd(i) = t < t_stop_(i) ? S(-sa) : S(0);
        }
        return r;
    }

    // Every joint's ramp has ended.
    bool done(uint32_t k) const {
        if (jerk_limited_) return k >= done_ticks_;
        const S t = k < 32768 ? S(static_cast<int>(k)) / rate_ : S(32767);
        for (int i = 0; i < N; ++i)
            if (t < t_stop_(i)) return false;
        return true;
    }

private:
    Vec q0_ = Vec::Zero(), v0_ = Vec::Zero(), a_ = Vec::Ones(), t_stop_ = Vec::Zero();
    S rate_{1000};
    bool jerk_limited_ = false;
    IfOnline<traj::StateMove<S, N>> jerked_;
    uint32_t done_ticks_ = 0;
};

}  // namespace tauq::app
