// The supervisor's monitors: each compares one quantity of the tick with its
// configured limit and latches a fault bit (app/fault_codes.hpp) that only
// clear() (the RESET command) removes. The application decides what a new
// fault does (app/application.hpp: the stop categories); the monitors only
// detect. A limit of 0 switches its monitor off (position: a negative margin).
//
// Detection latency, in ticks after the sample that shows the fault:
// encoder status, jump, position, velocity, following error, arithmetic: the
// same tick; encoder stuck: stuck_ticks; saturation: saturation_ticks; comm
// loss: the first sample after the gap (a lockstep firmware ticks only when a
// sample arrives, so a gap is seen when it ends).
#pragma once

#include <cmath>
#include <cstdint>

#include "app/fault_codes.hpp"
#include "control/types.hpp"
#include "fx/generic.hpp"
#include "model/chain_params.hpp"
#include "model/spatial.hpp"

namespace tauq::app {

template <typename S, int N>
struct SupervisorLimits {
    using Vec = model::VecN<S, N>;
    Vec qd_max;                   // |qd| allowed, rad/s (m/s)
    S position_margin;            // allowed beyond [q_min, q_max], rad (m); < 0: off
    Vec follow_max;               // |q_des - q| allowed, rad (m)
    S task_follow_max;            // end-effector error allowed, m
    uint32_t saturation_ticks;    // consecutive ticks with a clamped joint allowed
    Vec jump_max;                 // |q_k - q_(k-1)| possible in one tick, rad (m)
    uint32_t stuck_ticks;         // ticks of frozen counts allowed while |qd_des| > stuck_speed
    Vec stuck_speed;              // rad/s (m/s)
    Vec stop_decel;               // category-1 deceleration, rad/s^2 (> 0)
    Vec stop_jerk;                // category-1 jerk limit, rad/s^3 (all > 0: jerk-limited stop; 0: constant deceleration)
    uint32_t stop_timeout_ticks;  // a category-1 stop must reach rest within this (> 0)
    Vec rest_speed;               // at rest when every |qd| is below, rad/s (> 0)
    bool arithmetic = true;       // fixed-point saturation in the control path is a fault
    uint32_t comm_timeout_ticks;  // a sample more than this many ticks after the previous one: comm loss
};

// Defaults from the robot's limits (v = its velocity limit per joint):
// |qd| <= 1.25 v; 0.05 rad (m) beyond the position limits; clamped torque
// for at most 0.1 s; a jump of more than 10 v per tick is implausible;
// counts frozen for 20 ms while the reference moves faster than v / 20;
// category 1 decelerates at 5 v per second (full speed to rest in 0.2 s),
// is at rest below v / 50 and must get there within 0.5 s (else category 0:
// a stop with time monitoring, IEC 61800-5-2 SS1); up to 5 ms between two
// sensor samples (4 lost in a row at 1 kHz) is ridden through. Following errors
// are not monitored until configured: tracking errors are the controller's
// business, and the seed experiments show errors of whole radians on purpose.
template <typename S, int N>
SupervisorLimits<S, N> default_limits(const model::ChainParams<S, N>& robot, uint32_t rate_hz) {
    SupervisorLimits<S, N> l;
    const S rate(static_cast<int>(rate_hz));
    for (int i = 0; i < N; ++i) {
        const S v = robot.joints[i].qd_max;
        l.qd_max(i) = v + v / S(4);
        l.jump_max(i) = S(10) * v / rate;
        l.stuck_speed(i) = v / S(20);
        l.stop_decel(i) = S(5) * v;
        l.rest_speed(i) = v / S(50);
    }
    l.position_margin = fx::ratio<S>(1, 20);
    l.follow_max.setZero();
    l.stop_jerk.setZero();
    l.task_follow_max = S(0);
    l.saturation_ticks = rate_hz / 10 > 0 ? rate_hz / 10 : 1;
    l.stuck_ticks = rate_hz / 50 > 2 ? rate_hz / 50 : 2;
    l.stop_timeout_ticks = rate_hz / 2 > 0 ? rate_hz / 2 : 1;
    l.comm_timeout_ticks = rate_hz / 200 > 2 ? rate_hz / 200 : 2;
    return l;
}

template <typename S, int N>
class Supervisor {
public:
    using Vec = model::VecN<S, N>;

    explicit Supervisor(const SupervisorLimits<S, N>& limits) : limits_(limits) {}

    SupervisorLimits<S, N>& limits() { return limits_; }
    const SupervisorLimits<S, N>& limits() const { return limits_; }
    uint16_t latched() const { return latched_; }
    void latch(uint16_t bits) { latched_ = static_cast<uint16_t>(latched_ | bits); }
    // The encoders' scale changed: the last sample's q is in the old one, so
    // the next sample starts the jump and stuck monitors afresh.
    void forget_sensors() { primed_ = false; }
    // RESET: the faults and the monitors' history go.
    void clear() {
        latched_ = 0;
        primed_ = false;
        saturated_run_ = 0;
        for (int i = 0; i < N; ++i) frozen_[i] = 0;
    }

    // Every tick, powered or not: what the encoders delivered, the joint
    // positions the estimator made of them, and how many ticks passed since
    // the previous sample (1, or more when samples were lost on the link).
    void check_sensors(bool encoders_ok, const int32_t (&counts)[N], const Vec& q, bool estop, uint32_t elapsed = 1) {
        using std::abs;  // fx::abs by ADL for fixed point
        if (estop) latch(kFaultEstop);
        if (limits_.comm_timeout_ticks != 0 && elapsed > limits_.comm_timeout_ticks) latch(kFaultCommLoss);
        if (!encoders_ok) {
            latch(kFaultEncoderStatus);
            primed_ = false;
            return;
        }
        // A joint covers up to `elapsed` ticks' worth between two samples (the
        // cap keeps the product in range; a gap that long is comm loss anyway).
        const S span(static_cast<int>(elapsed < 1 ? 1 : (elapsed > 1000 ? 1000 : elapsed)));
        for (int i = 0; i < N; ++i) {
            unchanged_[i] = primed_ && counts[i] == last_counts_[i];
            if (primed_ && limits_.jump_max(i) > S(0) &&
                abs(q(i) - last_q_(i)) > (elapsed > 1 ? limits_.jump_max(i) * span : limits_.jump_max(i)))
                latch(kFaultEncoderJump);
            last_counts_[i] = counts[i];
        }
        last_q_ = q;
        primed_ = true;
    }

    // While the motors are powered (RUN, STOPPING): where the joints are and how fast they move.
    void check_motion(const model::ChainParams<S, N>& robot, const Vec& q, const Vec& qd, uint32_t saturated) {
        using std::abs;  // fx::abs by ADL for fixed point
        for (int i = 0; i < N; ++i) {
            const S m = limits_.position_margin;
            if (!(m < S(0)) && (q(i) < robot.joints[i].q_min - m || q(i) > robot.joints[i].q_max + m))
                latch(kFaultPositionLimit);
            if (limits_.qd_max(i) > S(0) && abs(qd(i)) > limits_.qd_max(i)) latch(kFaultVelocityLimit);
        }
        saturated_run_ = saturated != 0 ? saturated_run_ + 1 : 0;
        if (limits_.saturation_ticks != 0 && saturated_run_ > limits_.saturation_ticks) latch(kFaultTorqueSaturation);
    }

    // In RUN: how well the reference is followed, and whether the control
    // path's arithmetic saturated (fx status flags of this tick).
    void check_tracking(const control::JointReference<S, N>& ref, const Vec& q, bool task_space, S task_error,
                        bool arithmetic_saturated) {
        using std::abs;  // fx::abs by ADL for fixed point
        if (arithmetic_saturated && limits_.arithmetic) latch(kFaultArithmetic);
        if (task_space && limits_.task_follow_max > S(0) && task_error > limits_.task_follow_max)
            latch(kFaultTaskFollowingError);
        for (int i = 0; i < N; ++i) {
            if (!task_space && limits_.follow_max(i) > S(0) && abs(ref.q(i) - q(i)) > limits_.follow_max(i))
                latch(kFaultFollowingError);
            const bool should_move = limits_.stuck_speed(i) > S(0) && abs(ref.qd(i)) > limits_.stuck_speed(i);
            frozen_[i] = should_move && unchanged_[i] ? frozen_[i] + 1 : 0;
            if (limits_.stuck_ticks != 0 && frozen_[i] > limits_.stuck_ticks) latch(kFaultEncoderStuck);
        }
    }

    // In a category-1 stop along a joint ramp: the arm must follow the ramp
    // within the following-error limit (where one is set), else the stop failed.
    void check_stop(const control::JointReference<S, N>& ramp, const Vec& q) {
        using std::abs;  // fx::abs by ADL for fixed point
        for (int i = 0; i < N; ++i)
            if (limits_.follow_max(i) > S(0) && abs(ramp.q(i) - q(i)) > limits_.follow_max(i)) latch(kFaultStopFailed);
    }

    // At rest: every joint slower than its rest speed.
    bool at_rest(const Vec& qd) const {
        using std::abs;  // fx::abs by ADL for fixed point
        for (int i = 0; i < N; ++i)
            if (!(abs(qd(i)) < limits_.rest_speed(i))) return false;
        return true;
    }

private:
    SupervisorLimits<S, N> limits_;
    uint16_t latched_ = 0;
    bool primed_ = false;
    int32_t last_counts_[N] = {};
    bool unchanged_[N] = {};
    uint32_t frozen_[N] = {};
    Vec last_q_ = Vec::Zero();
    uint32_t saturated_run_ = 0;
};

}  // namespace tauq::app
