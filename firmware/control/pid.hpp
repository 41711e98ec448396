// Per-joint PID with feedforward, parallel form, for N joints at once.
//
//   e   = q_ref - q
//   v   = filtered derivative of the measurement q (Tustin discretisation of
//         s / (T_f s + 1), dt = 1 / rate_hz):  v_k = a v_{k-1} + b (q_k - q_{k-1}),
//         a = (2 T_f - dt) / (2 T_f + dt),  b = 2 / (2 T_f + dt)
//   u   = kp e + I - kd v + ff_vel qd_ref + ff_acc qdd_ref + tau_ref [+ tau_f(qd_ref)]
//   tau = limit_torque(u, tau_max)                      (output clamp)
//   I  <- clamp(I + ki dt e [+ kt dt (tau - u)], +-i_max)  after the output
//
// kp e is formed from the state's fine angle where the format has one
// (control::p_term: a 2^24-count encoder's resolution); I integrates e.
//
// tau_f: the friction model's torque at the reference velocity, when one
// is given (control/friction.hpp): a feedforward, free of measurement noise.
//
// Derivative on the measurement: a step in q_ref gives no derivative kick.
// (Setting ff_vel = kd adds kd qd_ref and so recovers kd d(e)/dt for a
// smooth reference.) The first update after reset() takes q as the previous
// sample (v starts at 0). I is held in torque units (ki already applied).
//
// Anti-windup (AntiWindup):
//   kBackCalculation: I gets kt dt (tau - u) each tick, tau - u being what the
//                     output clamp removed (kt = 1/T_t; kt = 0 disables it);
//   kConditional:     I integrates only while the joint is unsaturated or
//                     its error drives the output back out of saturation.
// Both clamp |I| <= i_max.
//
// Bumpless gain change: configure() on a running controller moves I by
// (kp_old - kp_new) e_last + (kd_new - kd_old) v_last (then clamps it), so
// that the output for the last sample is unchanged by the new kp, kd.
//
// Fixed point: the sample time is an integer rate (1 ms is not a Q16.16
// number: 66 LSB is 0.7 % off). ki dt and kt dt are kept as int64 with 8
// guard bits below the LSB (ki / rate_hz rounded once, at configure), and so
// is I, so per-tick rounding stays below one LSB of the torque. Measured
// against double in tests/unit/test_control_pid.cpp (test_q16_vs_double).
#pragma once

#include <cstdint>

#include "control/friction.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "fx/fixed.hpp"

namespace tauq::control {

enum class AntiWindup : uint8_t { kBackCalculation = 0, kConditional = 1 };

template <typename S, int N>
struct PidConfig {
    model::VecN<S, N> kp;       // N m / rad, >= 0
    model::VecN<S, N> ki;       // N m / (rad s), >= 0
    model::VecN<S, N> kd;       // N m s / rad, >= 0
    model::VecN<S, N> tf;       // derivative filter time constant, s, > 0
    int32_t rate_hz;            // sample rate (1 / dt), Hz, > 0
    AntiWindup anti_windup;
    model::VecN<S, N> kt;       // back-calculation gain 1/T_t, 1/s, >= 0
    model::VecN<S, N> i_max;    // integrator clamp, N m, >= 0
    model::VecN<S, N> tau_max;  // output clamp (effort limit), N m, > 0
    model::VecN<S, N> ff_vel;   // N m per rad/s of reference velocity (any finite value)
    model::VecN<S, N> ff_acc;   // N m per rad/s^2 of reference acceleration (any finite value)
    const FrictionModel<S, N>* friction = nullptr;  // feedforward at qd_ref when given; must outlive the controller
};

// Zero gains, T_f = 2 dt, conditional integration, kt = 0, i_max = tau_max =
// `limit`, no feedforward.
template <typename S, int N>
PidConfig<S, N> pid_defaults(int32_t rate_hz, S limit) {
    const model::VecN<S, N> zero = model::VecN<S, N>::Zero();
    const model::VecN<S, N> lim = model::VecN<S, N>::Constant(limit);
    const S tf = rate_hz > 0 ? S(2) / S(rate_hz) : S(0);
    return {zero, zero, zero, model::VecN<S, N>::Constant(tf), rate_hz, AntiWindup::kConditional,
            zero, lim, lim, zero, zero};
}

namespace detail {

// A running sum of c*e with c = k / rate: plain for floating scalars, int64
// with 8 guard bits (c and the sum) for Fixed<F>.
template <typename S>
struct Integrator {
    using Coef = S;
    static Coef coef(S k, int32_t rate_hz) { return k / S(rate_hz); }
    S sum = S(0);
    void add(Coef c, S e) { sum = sum + c * e; }
    void set(S v) { sum = v; }
    S get() const { return sum; }
};

template <int F>
struct Integrator<fx::Fixed<F>> {
    static constexpr int kGuard = 8;
    using Coef = int64_t;  // value * 2^(F + kGuard), 0 .. 2^31
    static Coef coef(fx::Fixed<F> k, int32_t rate_hz) {  // k >= 0, rate_hz > 0
        const int64_t c = ((int64_t{k.raw()} << kGuard) + rate_hz / 2) / rate_hz;
        return c > int64_t{fx::detail::kRawMax} ? int64_t{fx::detail::kRawMax} : c;
    }
    int64_t sum = 0;  // value * 2^(F + kGuard)
    void add(Coef c, fx::Fixed<F> e) {
        sum += fx::detail::round_shift(c * e.raw(), F);
        const int64_t cap = int64_t{fx::detail::kRawMax} << kGuard;
        if (sum > cap) sum = cap;
        if (sum < -cap) sum = -cap;
    }
    void set(fx::Fixed<F> v) { sum = int64_t{v.raw()} * (int64_t{1} << kGuard); }
    fx::Fixed<F> get() const {
        return fx::Fixed<F>::from_raw(fx::detail::saturate(fx::detail::round_shift(sum, kGuard)));
    }
};

template <typename S>
S clamp_abs(S v, S limit) {
    return v > limit ? limit : (v < -limit ? S(-limit) : v);
}

}  // namespace detail

template <typename S, int N>
class Pid {
public:
    using Vec = model::VecN<S, N>;

    // Validates everything before touching anything.
    ControlStatus configure(const PidConfig<S, N>& c) {
        if (!detail::all_nonnegative(c.kp) || !detail::all_nonnegative(c.ki) || !detail::all_nonnegative(c.kd) ||
            !detail::all_nonnegative(c.kt))
            return ControlStatus::kInvalidGain;
        if (!detail::all_finite(c.kp) || !detail::all_finite(c.ki) || !detail::all_finite(c.kd) ||
            !detail::all_finite(c.kt) || !detail::all_finite(c.ff_vel) || !detail::all_finite(c.ff_acc))
            return ControlStatus::kInvalidGain;
        if (c.rate_hz <= 0) return ControlStatus::kInvalidTimeStep;
        if (!detail::all_positive(c.tf) || !detail::all_finite(c.tf)) return ControlStatus::kInvalidFilter;
        if (!detail::all_positive(c.tau_max) || !detail::all_nonnegative(c.i_max)) return ControlStatus::kInvalidLimit;
        if (configured_ && primed_) {  // bumpless: keep the last output under the changed kp, kd
            for (int i = 0; i < N; ++i) {
                S shifted = integ_[i].get() + (cfg_.kp(i) - c.kp(i)) * e_(i) + (c.kd(i) - cfg_.kd(i)) * v_(i);
                integ_[i].set(detail::clamp_abs(shifted, c.i_max(i)));
            }
        } else if (configured_) {
            for (int i = 0; i < N; ++i) integ_[i].set(detail::clamp_abs(integ_[i].get(), c.i_max(i)));
        }
        cfg_ = c;
        for (int i = 0; i < N; ++i) {  // a = (2 T_f rate - 1) / (2 T_f rate + 1), b = 2 rate / (2 T_f rate + 1)
            const S tf2 = S(2) * c.tf(i) * S(c.rate_hz);
            a_(i) = (tf2 - S(1)) / (tf2 + S(1));
            b_(i) = S(2) * S(c.rate_hz) / (tf2 + S(1));
            kidt_[i] = detail::Integrator<S>::coef(c.ki(i), c.rate_hz);
            ktdt_[i] = detail::Integrator<S>::coef(c.kt(i), c.rate_hz);
        }
        configured_ = true;
        return ControlStatus::kOk;
    }

    // Integrator and derivative filter to zero; the next update primes.
    void reset() {
        for (int i = 0; i < N; ++i) integ_[i].set(S(0));
        v_ = Vec::Zero();
        e_ = Vec::Zero();
        q_prev_ = Vec::Zero();
        primed_ = false;
    }

    // Uses the measured position only (the velocity is estimated by the filter).
    TorqueCommand<S, N> update(const JointState<S, N>& s, const JointReference<S, N>& r) {
        if (!primed_) {
            q_prev_ = s.q;
            v_ = Vec::Zero();
            primed_ = true;
        }
        Vec u;
        const Vec ff = cfg_.friction != nullptr ? cfg_.friction->torque(r.qd) : Vec::Zero().eval();
        for (int i = 0; i < N; ++i) {
            v_(i) = a_(i) * v_(i) + b_(i) * (s.q(i) - q_prev_(i));
            e_(i) = r.q(i) - s.q(i);  // the integrator's; K_P's from the fine angle where there is one
            S p;
            if constexpr (kFineJointError<S>) {
                p = p_term(cfg_.kp, r.q, s, i);
            } else {
                p = cfg_.kp(i) * e_(i);
            }
            u(i) = p + integ_[i].get() - cfg_.kd(i) * v_(i) + cfg_.ff_vel(i) * r.qd(i) +
                   cfg_.ff_acc(i) * r.qdd(i) + r.tau(i) + ff(i);
        }
        q_prev_ = s.q;
        TorqueCommand<S, N> out = limit_torque(u, cfg_.tau_max);  // not const: returned by move
        for (int i = 0; i < N; ++i) {
            if (cfg_.anti_windup == AntiWindup::kBackCalculation) {
                integ_[i].add(kidt_[i], e_(i));
                integ_[i].add(ktdt_[i], out.tau(i) - u(i));
            } else {
                const bool saturated = (out.saturated >> i) & 1u;
                const bool unwinds = (u(i) > out.tau(i) && e_(i) < S(0)) || (u(i) < out.tau(i) && e_(i) > S(0));
                if (!saturated || unwinds) integ_[i].add(kidt_[i], e_(i));
            }
            const S iv = integ_[i].get();  // set() only when clamping: it drops the guard bits
            if (iv > cfg_.i_max(i) || iv < -cfg_.i_max(i)) integ_[i].set(detail::clamp_abs(iv, cfg_.i_max(i)));
        }
        return out;
    }

    const PidConfig<S, N>& config() const { return cfg_; }
    bool configured() const { return configured_; }
    // The integral term I (torque units) and the filtered velocity of joint i.
    S integral(int i) const { return integ_[i].get(); }
    S filtered_velocity(int i) const { return v_(i); }

private:
    PidConfig<S, N> cfg_{};
    using Coef = typename detail::Integrator<S>::Coef;
    Vec a_ = Vec::Zero(), b_ = Vec::Zero();
    Coef kidt_[N] = {}, ktdt_[N] = {};
    detail::Integrator<S> integ_[N];
    Vec v_ = Vec::Zero(), e_ = Vec::Zero(), q_prev_ = Vec::Zero();
    bool configured_ = false;
    bool primed_ = false;
};

}  // namespace tauq::control
