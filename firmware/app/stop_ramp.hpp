// The joint reference of a category-1 stop: from the measured position and
// rate at the moment the stop begins, each joint decelerates at its own
// constant rate to zero velocity and then holds. Closed form in the ticks
// since the start (nothing accumulates):
//   t < T:  q = q0 + v0 t - s a t^2 / 2,  qd = v0 - s a t,  qdd = -s a
//   t >= T: q = q0 + s v0^2 / (2 a),      qd = qdd = 0
// with s = sign(v0), T = |v0| / a.
#pragma once

#include <cmath>
#include <cstdint>

#include "control/types.hpp"
#include "model/spatial.hpp"

namespace tauq::app {

template <typename S, int N>
class StopRamp {
public:
    using Vec = model::VecN<S, N>;

    // decel: > 0 per joint, rad/s^2 (m/s^2).
    void begin(const Vec& q0, const Vec& qd0, const Vec& decel, uint32_t rate_hz) {
        using std::abs;  // fx::abs by ADL for fixed point
        q0_ = q0;
        v0_ = qd0;
        a_ = decel;
        rate_ = S(static_cast<int>(rate_hz));
        for (int i = 0; i < N; ++i) t_stop_(i) = abs(qd0(i)) / decel(i);
    }

    // Ticks since begin(); beyond 32767 (32 s at 1 kHz) every joint holds.
    control::JointReference<S, N> sample(uint32_t k) const {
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
        const S t = k < 32768 ? S(static_cast<int>(k)) / rate_ : S(32767);
        for (int i = 0; i < N; ++i)
            if (t < t_stop_(i)) return false;
        return true;
    }

private:
    Vec q0_ = Vec::Zero(), v0_ = Vec::Zero(), a_ = Vec::Ones(), t_stop_ = Vec::Zero();
    S rate_{1000};
};

}  // namespace tauq::app
