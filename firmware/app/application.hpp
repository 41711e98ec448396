// The firmware application: commands from the host, and the control tick.
//
// handle(): one message from the host (HELLO, CONFIGURE, TRAJECTORY, START,
// STOP, RESET) -> the reply to send (HELLO back, ACK or NACK with an error
// code). A refused command changes nothing.
//
// tick(): encoders -> joint estimate (filtered difference, or the plant's
// rates with ideal sensors) -> supervisor's sensor checks -> in RUN:
// reference sample -> controller -> effort limits -> motion and tracking
// checks -> motors; otherwise zero torque.
//
// States (docs/safety.md): BOOT until the first valid encoder sample, then
// IDLE -> START -> RUN. STOP category 0 (or a category-0 fault): torque off
// and brake on at once -> STOPPED (FAULT). STOP category 1 (or a category-1
// fault): STOPPING, a controlled deceleration to rest (app/stop_ramp.hpp)
// under the active controller, then torque off and brake on -> STOPPED
// (FAULT); if the arm leaves the ramp or is not at rest in time, category 0. With a
// stop jerk configured (CONFIGURE stop_jerk) the ramp is jerk-limited. TRAJECTORY in
// RUN: a joint move or joint velocities replanned from the current reference. Faults latch
// (app/supervisor.hpp) and only RESET, in STOPPED or FAULT, clears them.
//
// Everything is fixed-size; nothing allocates; the same code runs in SIL
// (host HAL bound to the plant) and on the board.
#pragma once

#include <cstdint>

#include "app/commands.hpp"
#include "app/controller_bank.hpp"
#include "app/joint_estimator.hpp"
#include "app/reference_source.hpp"
#include "app/stop_ramp.hpp"
#include "app/supervisor.hpp"
#include "fx/generic.hpp"
#include "proto/error.hpp"
#include "proto/messages.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::app {

constexpr uint8_t kProtocolVersion = 1;

template <typename S, int N>
class Application {
public:
    using Vec = model::VecN<S, N>;

    Application(const model::ChainParams<S, N>& robot, uint32_t rate_hz, uint32_t robot_id)
        : robot_(robot),
          rate_(rate_hz),
          robot_id_(robot_id),
          bank_(robot, rate_hz),
          reference_(robot, rate_hz),
          supervisor_(default_limits(robot, rate_hz)) {
        for (int i = 0; i < N; ++i) scale_[i].revolute = robot.joints[i].type != model::JointType::kPrismatic;
        cutoff_ = S(rate_hz >= 800 ? 200 : static_cast<int>(rate_hz / 4));  // default: 200 Hz, below Nyquist
        estimator_.configure(scale_, cutoff_, rate_hz);
    }

    State state() const { return state_; }
    uint16_t faults() const { return supervisor_.latched(); }
    const SupervisorLimits<S, N>& supervisor_limits() const { return supervisor_.limits(); }
    const CommandCounters& command_counters() const { return counters_; }

    // The main loop's own findings (the target's tick timer and link watch):
    // kFaultDeadline, kFaultCommLoss. They act at the next tick.
    void report_fault(uint16_t bits) { supervisor_.latch(bits); }

    // --- commands ------------------------------------------------------------
    // Fills *reply (type, payload; the endpoint stamps seq) for message `in`.
    void handle(const proto::Message& in, proto::Message* reply) {
        proto::Error e = proto::Error::kNone;
        switch (in.type) {
            case proto::MsgType::kHello:
                reply->type = proto::MsgType::kHello;
                reply->hello = {kProtocolVersion, static_cast<uint8_t>(N), rate_, robot_id_};
                return;
            case proto::MsgType::kConfigure: e = configure(in.configure.params); break;
            case proto::MsgType::kTrajectory: e = trajectory(in.trajectory.params); break;
            case proto::MsgType::kStart: e = start(); break;
            case proto::MsgType::kStop: e = stop(in.stop.category); break;
            case proto::MsgType::kReset: e = reset(); break;
            default: e = proto::Error::kUnknownKind; break;  // not a command
        }
        count_answer(e);
        if (e == proto::Error::kNone) {
            reply->type = proto::MsgType::kAck;
            reply->ack.acked_seq = in.seq;
        } else {
            reply->type = proto::MsgType::kNack;
            reply->nack.acked_seq = in.seq;
            reply->nack.error = static_cast<uint8_t>(e);
        }
    }

    // --- the control tick --------------------------------------------------------
    // `elapsed`: control periods since the previous tick's sample, 1 unless
    // samples were lost on the link (the main loop counts them from the
    // SENSOR tick numbers). The reference and the stop ramp skip the lost
    // ticks, so they stay on the plant's clock; a gap longer than the
    // supervisor's comm timeout is a comm-loss fault.
    void tick(uint32_t elapsed = 1) {
        if (elapsed < 1) elapsed = 1;
        const uint32_t lost = elapsed - 1;
        if (state_ == State::kRun) run_ticks_ += lost;
        if (state_ == State::kStopping) stop_ticks_ += lost;
        int32_t counts[N];
        const bool encoders_ok = hal::read_encoders(counts, N) == hal::Status::kOk;
        if (encoders_ok) estimator_.update(counts, elapsed);
        q_ = estimator_.q();
        qd_ = estimator_.qd();
        if (ideal_rates_) {
            int32_t rates[N];
            if (hal::read_velocities(rates, N) == hal::Status::kOk)
                for (int i = 0; i < N; ++i) qd_(i) = fx::from_raw_q16<S>(rates[i]);
        }
        supervisor_.check_sensors(encoders_ok, counts, q_, hal::estop_active(), elapsed);
        if (state_ == State::kBoot && encoders_ok) state_ = State::kIdle;
        if (powered()) {
            control::TorqueCommand<S, N> cmd = state_ == State::kRun ? run_control() : stopping_control();
            supervisor_.check_motion(robot_, q_, qd_, cmd.saturated);
            const uint16_t fresh = static_cast<uint16_t>(supervisor_.latched() & ~handled_);
            if ((fresh & kCategory0Faults) != 0) {
                torque_off(State::kFault);
            } else if (powered()) {  // the stop may have just ended
                if (fresh != 0 && state_ == State::kRun) begin_stop(true);
                if (fresh != 0) stop_for_fault_ = true;
                tau_ = cmd.tau;
                saturated_ = cmd.saturated;
                for (int i = 0; i < N; ++i) tau_raw_[i] = fx::to_raw_q16(tau_(i));
                hal::command_torques(tau_raw_, N);
            }
            handled_ = supervisor_.latched();
        }
        if (!powered()) {
            // Torque off already; a fault latched now moves the state to FAULT.
            if ((supervisor_.latched() & ~handled_) != 0 && state_ != State::kFault) torque_off(State::kFault);
            handled_ = supervisor_.latched();
            ref_ = control::JointReference<S, N>::hold(q_);
            tau_.setZero();
            saturated_ = 0;
            for (int i = 0; i < N; ++i) tau_raw_[i] = 0;
            if (state_ == State::kIdle) hal::command_torques(tau_raw_, N);
        }
        hal::watchdog_kick();
        ticks_ += elapsed;
    }

    // TELEMETRY of the last tick when one is due (every `telemetry_every_` ticks).
    bool telemetry(proto::Message* out) const {
        if (telemetry_every_ == 0 || ticks_ % telemetry_every_ != 0) return false;
        out->type = proto::MsgType::kTelemetry;
        proto::Telemetry& t = out->telemetry;
        t.tick = ticks_;
        t.n = N;
        t.state = static_cast<uint8_t>(state_);
        t.fault = supervisor_.latched();
        S e2(0);
        for (int i = 0; i < N; ++i) {
            t.q[i] = fx::to_raw_q16(q_(i));
            t.qd[i] = fx::to_raw_q16(qd_(i));
            t.q_des[i] = fx::to_raw_q16(ref_.q(i));
            t.qd_des[i] = fx::to_raw_q16(ref_.qd(i));
            t.tau[i] = tau_raw_[i];
            const S e = ref_.q(i) - q_(i);
            e2 = e2 + e * e;
        }
        using std::sqrt;
        t.e_norm = fx::to_raw_q16(is_task_space(bank_.active()) ? e_task_ : S(sqrt(e2)));
        return true;
    }

    // For the SIL runner's log (the firmware itself only sends telemetry).
    const Vec& q() const { return q_; }
    const Vec& qd() const { return qd_; }
    const control::JointReference<S, N>& reference() const { return ref_; }
    const Vec& tau() const { return tau_; }
    const int32_t (&tau_raw() const)[N] { return tau_raw_; }
    uint32_t saturated() const { return saturated_; }
    uint32_t ticks() const { return ticks_; }

private:
    // app::CommandCounters: every command once, by its answer.
    void count_answer(proto::Error e) {
        switch (e) {
            case proto::Error::kNone: ++counters_.acked; break;
            case proto::Error::kBadPayload: ++counters_.bad_payload; break;
            case proto::Error::kBadState: ++counters_.bad_state; break;
            case proto::Error::kBadValue: ++counters_.bad_value; break;
            case proto::Error::kBusy: ++counters_.busy; break;
            default: ++counters_.unknown_kind; break;  // the handler gives no other code
        }
    }

    static bool read_vec(const proto::ParamBlock& b, int offset, Vec& out) {
        if (b.count < offset + N) return false;
        for (int i = 0; i < N; ++i) out(i) = fx::from_raw_q16<S>(b.values[offset + i]);
        return true;
    }
    // Move limits v, a, j: each > 0 (refused when staged, not only at START).
    static bool read_limits(const proto::ParamBlock& b, int offset, traj::JointLimits<S, N>& lim) {
        if (b.count != offset + 3 * N) return false;
        for (int i = 0; i < N; ++i) {
            if (b.values[offset + i] <= 0 || b.values[offset + N + i] <= 0 || b.values[offset + 2 * N + i] <= 0)
                return false;
            lim.v[i] = fx::from_raw_q16<S>(b.values[offset + i]);
            lim.a[i] = fx::from_raw_q16<S>(b.values[offset + N + i]);
            lim.j[i] = fx::from_raw_q16<S>(b.values[offset + 2 * N + i]);
        }
        return true;
    }
    // A joint target inside the robot's position limits.
    bool inside_limits(const Vec& q) const {
        for (int i = 0; i < N; ++i)
            if (q(i) < robot_.joints[i].q_min || q(i) > robot_.joints[i].q_max) return false;
        return true;
    }
    // Staging and configuration: not while the motors are powered, nor after a fault (RESET first).
    bool staging_allowed() const { return state_ == State::kIdle || state_ == State::kStopped || state_ == State::kBoot; }
    // RUN and STOPPING drive the motors.
    bool powered() const { return state_ == State::kRun || state_ == State::kStopping; }

    // RUN: the reference, the controller, and the tracking checks.
    control::TorqueCommand<S, N> run_control() {
        fx::clear_status();
        control::TorqueCommand<S, N> cmd;
        const bool task = is_task_space(bank_.active());
        if (task) {
            const control::PoseReference<S> pose = reference_.sample_pose(run_ticks_);
            model::Vec3<S> ee = model::Vec3<S>::Zero();  // at q_, from the controller when it has it
            bool has_ee = false;
            cmd = bank_.update_task({q_, qd_}, pose, &ee, &has_ee);
            const bool joint_ref = bank_.active() == ControllerKind::kIkComputedTorque ||
                                   bank_.active() == ControllerKind::kTaskKinematic;
            ref_ = joint_ref ? bank_.ik_reference() : control::JointReference<S, N>::hold(q_);
            if (!has_ee) ee = model::forward_kinematics(robot_, q_).ee_pos;
            const model::Vec3<S> e = pose.p - ee;
            using std::sqrt;
            e_task_ = sqrt(e.dot(e));
        } else {
            ref_ = reference_.sample(run_ticks_);
            cmd = bank_.update({q_, qd_}, ref_);
        }
        const bool arithmetic = (fx::status() & (fx::kSaturated | fx::kDivByZero)) != 0;
        supervisor_.check_tracking(ref_, q_, task, e_task_, arithmetic);
        ++run_ticks_;
        return cmd;
    }

    // STOPPING: the active controller brings the arm to rest along the stop
    // ramp (joint space) or holds the end effector where the stop began; at
    // rest (or after the timeout: category 0) torque off.
    control::TorqueCommand<S, N> stopping_control() {
        control::TorqueCommand<S, N> cmd;
        if (bank_.tracks_joints()) {
            ref_ = stop_ramp_.sample(stop_ticks_);
            cmd = bank_.update_stopping({q_, qd_}, ref_);
            supervisor_.check_stop(ref_, q_);
        } else {
            ref_ = control::JointReference<S, N>::hold(q_);
            cmd = bank_.update_task({q_, qd_}, stop_pose_);
        }
        ++stop_ticks_;
        if (stop_ramp_.done(stop_ticks_) && supervisor_.at_rest(qd_)) {
            torque_off(stop_for_fault_ ? State::kFault : State::kStopped);
        } else if (stop_ticks_ >= supervisor_.limits().stop_timeout_ticks) {
            supervisor_.latch(kFaultStopFailed);
        }
        return cmd;
    }

    void begin_stop(bool for_fault) {
        stop_for_fault_ = for_fault;
        stop_ticks_ = 0;
        const SupervisorLimits<S, N>& l = supervisor_.limits();
        bool jerk = true;
        for (int i = 0; i < N; ++i) jerk = jerk && l.stop_jerk(i) > S(0);
        // Jerk-limited where configured, from the reference's acceleration; else (or if it
        // cannot be planned) the constant-deceleration ramp.
        if (!jerk || !stop_ramp_.begin_jerk(q_, qd_, ref_.qdd, l.stop_decel, l.stop_jerk, rate_))
            stop_ramp_.begin(q_, qd_, l.stop_decel, rate_);
        const model::ChainPoses<S, N> fk = model::forward_kinematics(robot_, q_);
        stop_pose_ = {fk.ee_pos, fk.ee_rot, control::Vec6<S>::Zero(), control::Vec6<S>::Zero()};
        state_ = State::kStopping;
    }

    // Category 0: zero torque, power stage open, brake on.
    void torque_off(State next) {
        hal::motors_disable();
        hal::set_brake(true);
        state_ = next;
    }

    proto::Error configure(const proto::ParamBlock& b) {
        StagedGains<S, N>& g = bank_.staged();
        Vec v;
        const auto stage = [&](Vec& dst) {
            if (b.count != N || !read_vec(b, 0, v)) return proto::Error::kBadPayload;
            dst = v;
            return proto::Error::kNone;
        };
        switch (static_cast<ConfigItem>(b.kind)) {
            case ConfigItem::kKp: return stage(g.kp);
            case ConfigItem::kKi: return stage(g.ki);
            case ConfigItem::kKd: return stage(g.kd);
            case ConfigItem::kFilterTime: return stage(g.filter_time);
            case ConfigItem::kTauMax: {
                // Within (0, the robot's effort limit]: the host may lower the torque limit, never raise it.
                if (b.count != N || !read_vec(b, 0, v)) return proto::Error::kBadPayload;
                const Vec effort = control::effort_limits(robot_);
                for (int i = 0; i < N; ++i)
                    if (!(v(i) > S(0)) || v(i) > effort(i)) return proto::Error::kBadValue;
                g.tau_max = v;
                return proto::Error::kNone;
            }
            case ConfigItem::kFfVel: return stage(g.ff_vel);
            case ConfigItem::kFfAcc: return stage(g.ff_acc);
            case ConfigItem::kMassDiag: return stage(g.mass_diag);
            case ConfigItem::kBackCalc: return stage(g.back_calc);
            case ConfigItem::kIntegratorMax: return stage(g.integrator_max);
            case ConfigItem::kTaskKp:
            case ConfigItem::kTaskKd: {
                if (b.count != 3 && b.count != 6) return proto::Error::kBadPayload;
                control::Vec6<S>& dst = static_cast<ConfigItem>(b.kind) == ConfigItem::kTaskKp ? g.task_kp : g.task_kd;
                for (int i = 0; i < 6; ++i) dst(i) = fx::from_raw_q16<S>(b.values[b.count == 6 ? i : i % 3]);
                return proto::Error::kNone;
            }
            case ConfigItem::kTaskVmax:
                if (b.count != 1) return proto::Error::kBadPayload;
                g.task_vmax = fx::from_raw_q16<S>(b.values[0]);
                return proto::Error::kNone;
            case ConfigItem::kTaskMd:
                if (b.count != 3) return proto::Error::kBadPayload;
                for (int i = 0; i < 3; ++i) g.task_md(i) = fx::from_raw_q16<S>(b.values[i]);
                return proto::Error::kNone;
            case ConfigItem::kRestPose: return stage(g.rest_pose);
            case ConfigItem::kRestGain:
                if (b.count != 1) return proto::Error::kBadPayload;
                g.rest_gain = fx::from_raw_q16<S>(b.values[0]);
                return proto::Error::kNone;
            case ConfigItem::kTaskDamping: {
                if (b.count != 3) return proto::Error::kBadPayload;
                const control::DampingConfig<S> d{fx::from_raw_q16<S>(b.values[0]), fx::from_raw_q16<S>(b.values[1]),
                                                  fx::from_raw_q16<S>(b.values[2])};
                if (!control::detail::valid_damping(d)) return proto::Error::kBadValue;
                g.damping = d;
                return proto::Error::kNone;
            }
            case ConfigItem::kTaskAxes:
                if (b.count != 1) return proto::Error::kBadPayload;
                if (b.values[0] < 1 || b.values[0] > 7) return proto::Error::kBadValue;
                g.task_free_axes = static_cast<uint8_t>(7 & ~b.values[0]);
                return proto::Error::kNone;
            case ConfigItem::kNullDamping:
                if (b.count != 1) return proto::Error::kBadPayload;
                g.null_damping = fx::from_raw_q16<S>(b.values[0]);
                return proto::Error::kNone;
            case ConfigItem::kEncoders: {
                if (!staging_allowed()) return proto::Error::kBadState;
                if (b.count != N) return proto::Error::kBadPayload;
                EncoderScale scale[N];
                for (int i = 0; i < N; ++i) scale[i] = {b.values[i], scale_[i].revolute};
                if (estimator_.configure(scale, cutoff_, rate_) != EstimatorStatus::kOk) return proto::Error::kBadValue;
                for (int i = 0; i < N; ++i) scale_[i] = scale[i];
                return proto::Error::kNone;
            }
            case ConfigItem::kSensors: {
                if (!staging_allowed()) return proto::Error::kBadState;
                if (b.count != 2 || b.values[0] < 0 || b.values[0] > 1) return proto::Error::kBadValue;
                const S cutoff = fx::from_raw_q16<S>(b.values[1]);
                if (estimator_.configure(scale_, cutoff, rate_) != EstimatorStatus::kOk) return proto::Error::kBadValue;
                cutoff_ = cutoff;
                ideal_rates_ = b.values[0] == 1;
                return proto::Error::kNone;
            }
            case ConfigItem::kTelemetry:
                if (b.count != 1 || b.values[0] < 0) return proto::Error::kBadValue;
                telemetry_every_ = static_cast<uint32_t>(b.values[0]);
                return proto::Error::kNone;
            case ConfigItem::kLimitVelocity:
            case ConfigItem::kLimitPositionMargin:
            case ConfigItem::kLimitFollowing:
            case ConfigItem::kLimitTaskFollowing:
            case ConfigItem::kLimitSaturation:
            case ConfigItem::kLimitEncoderJump:
            case ConfigItem::kLimitEncoderStuck:
            case ConfigItem::kStopDecel:
            case ConfigItem::kStopTimeout:
            case ConfigItem::kRestSpeed:
            case ConfigItem::kArithmeticMonitor:
            case ConfigItem::kLimitCommTimeout:
            case ConfigItem::kStopJerk:
                return configure_limit(static_cast<ConfigItem>(b.kind), b);
            case ConfigItem::kController: {
                if (!staging_allowed()) return proto::Error::kBadState;
                if (b.count != 3 || b.values[0] < 0 || b.values[0] > 255 || b.values[1] < 0 || b.values[1] > 255 ||
                    b.values[2] < 0 || b.values[2] > 255)
                    return proto::Error::kBadValue;
                const auto kind = static_cast<ControllerKind>(b.values[0]);
                if (b.values[0] > static_cast<int32_t>(ControllerKind::kTaskKinematic)) return proto::Error::kUnknownKind;
                return bank_.apply(kind, static_cast<uint8_t>(b.values[1]), static_cast<uint8_t>(b.values[2])) ==
                               control::ControlStatus::kOk
                           ? proto::Error::kNone
                           : proto::Error::kBadValue;
            }
        }
        return proto::Error::kUnknownKind;
    }

    // One supervisor limit; refused as a whole (state unchanged) if any value is out of range.
    proto::Error configure_limit(ConfigItem item, const proto::ParamBlock& b) {
        if (!staging_allowed()) return proto::Error::kBadState;
        SupervisorLimits<S, N> l = supervisor_.limits();
        const auto vec = [&](int offset, Vec& dst, bool positive) {
            if (b.count != offset + N) return proto::Error::kBadPayload;
            for (int i = 0; i < N; ++i)
                if (b.values[offset + i] < 0 || (positive && b.values[offset + i] == 0)) return proto::Error::kBadValue;
            read_vec(b, offset, dst);
            return proto::Error::kNone;
        };
        const auto count = [&](uint32_t& dst, bool positive) {
            if (b.count < 1) return proto::Error::kBadPayload;
            if (b.values[0] < 0 || (positive && b.values[0] == 0)) return proto::Error::kBadValue;
            dst = static_cast<uint32_t>(b.values[0]);
            return proto::Error::kNone;
        };
        proto::Error e = proto::Error::kNone;
        switch (item) {
            case ConfigItem::kLimitVelocity: e = vec(0, l.qd_max, false); break;
            case ConfigItem::kLimitPositionMargin:
                if (b.count != 1) return proto::Error::kBadPayload;
                l.position_margin = fx::from_raw_q16<S>(b.values[0]);
                break;
            case ConfigItem::kLimitFollowing: e = vec(0, l.follow_max, false); break;
            case ConfigItem::kLimitTaskFollowing:
                if (b.count != 1) return proto::Error::kBadPayload;
                if (b.values[0] < 0) return proto::Error::kBadValue;
                l.task_follow_max = fx::from_raw_q16<S>(b.values[0]);
                break;
            case ConfigItem::kLimitSaturation:
                e = b.count == 1 ? count(l.saturation_ticks, false) : proto::Error::kBadPayload;
                break;
            case ConfigItem::kLimitEncoderJump: e = vec(0, l.jump_max, false); break;
            case ConfigItem::kLimitEncoderStuck:
                e = count(l.stuck_ticks, false);
                if (e == proto::Error::kNone) e = vec(1, l.stuck_speed, false);
                break;
            case ConfigItem::kStopDecel: e = vec(0, l.stop_decel, true); break;
            case ConfigItem::kStopJerk: e = vec(0, l.stop_jerk, false); break;
            case ConfigItem::kStopTimeout:
                e = b.count == 1 ? count(l.stop_timeout_ticks, true) : proto::Error::kBadPayload;
                break;
            case ConfigItem::kRestSpeed: e = vec(0, l.rest_speed, true); break;
            case ConfigItem::kArithmeticMonitor:
                if (b.count != 1) return proto::Error::kBadPayload;
                if (b.values[0] < 0 || b.values[0] > 1) return proto::Error::kBadValue;
                l.arithmetic = b.values[0] == 1;
                break;
            case ConfigItem::kLimitCommTimeout:
                e = b.count == 1 ? count(l.comm_timeout_ticks, false) : proto::Error::kBadPayload;
                break;
            default: return proto::Error::kUnknownKind;
        }
        if (e == proto::Error::kNone) supervisor_.limits() = l;
        return e;
    }

    // The parameter count of each TRAJECTORY kind (commands.hpp); -1: no such kind.
    static int trajectory_count(TrajItem kind) {
        switch (kind) {
            case TrajItem::kHold: return N;
            case TrajItem::kJointMove: return 2 + 4 * N;
            case TrajItem::kSinusoid: return 4 * N;
            case TrajItem::kWaypointsBegin: return 2 + 3 * N;
            case TrajItem::kWaypoint: return 2 + N;
            case TrajItem::kWaypointsEnd: return 0;
            case TrajItem::kStartDelay: return 1;
            case TrajItem::kEeHold: return 3;
            case TrajItem::kLine: return 7;
            case TrajItem::kCircle: return 11;
            case TrajItem::kJointVelocity: return 4 * N;
        }
        return -1;
    }

    proto::Error trajectory(const proto::ParamBlock& b) {
        if (!staging_allowed() && state_ != State::kRun) return proto::Error::kBadState;
        // A wrong parameter count is a malformed payload (as for CONFIGURE), not a bad value.
        const int want = trajectory_count(static_cast<TrajItem>(b.kind));
        if (want < 0) return proto::Error::kUnknownKind;
        if (b.count != want) return proto::Error::kBadPayload;
        if (state_ == State::kRun) return trajectory_online(b);
        Vec q;
        traj::JointLimits<S, N> lim;
        bool ok = false;
        switch (static_cast<TrajItem>(b.kind)) {
            case TrajItem::kHold:
                ok = read_vec(b, 0, q) && inside_limits(q) && reference_.stage_hold(q);
                break;
            case TrajItem::kJointMove:
                ok = b.values[0] >= 0 && b.values[0] <= 3 && b.values[1] >= 0 &&
                     read_vec(b, 2, q) && inside_limits(q) && read_limits(b, 2 + N, lim) &&
                     reference_.stage_joint_move(static_cast<traj::ProfileKind>(b.values[0]),
                                                 static_cast<traj::Tick>(b.values[1]), q, lim);
                break;
            case TrajItem::kSinusoid: {
                traj::SineParams<S, N> p;
                ok = true;
                for (int i = 0; i < N; ++i) {
                    p.offset[i] = fx::from_raw_q16<S>(b.values[i]);
                    p.amplitude[i] = fx::from_raw_q16<S>(b.values[N + i]);
                    p.freq_hz[i] = fx::from_raw_q16<S>(b.values[2 * N + i]);
                    p.phase[i] = fx::from_raw_q16<S>(b.values[3 * N + i]);
                }
                for (int i = 0; ok && i < N; ++i) {
                    const S a = p.amplitude[i] < S(0) ? S(-p.amplitude[i]) : p.amplitude[i];
                    ok = p.offset[i] - a >= robot_.joints[i].q_min && p.offset[i] + a <= robot_.joints[i].q_max;
                }
                ok = ok && reference_.stage_sinusoid(p);
                break;
            }
            case TrajItem::kWaypointsBegin:
                ok = b.values[0] >= 0 && b.values[0] <= 3 && b.values[1] >= 0 &&
                     read_limits(b, 2, lim) &&
                     reference_.stage_waypoints_begin(static_cast<traj::ProfileKind>(b.values[0]),
                                                      static_cast<traj::Tick>(b.values[1]), lim);
                break;
            case TrajItem::kWaypoint:
                ok = b.values[0] >= 0 && b.values[1] >= 0 && read_vec(b, 2, q) &&
                     inside_limits(q) && reference_.stage_waypoint(static_cast<traj::Tick>(b.values[0]),
                                               static_cast<traj::Tick>(b.values[1]), q);
                break;
            case TrajItem::kWaypointsEnd:
                ok = reference_.stage_waypoints_end(q_);
                break;
            case TrajItem::kEeHold: {
                model::Vec3<S> x;
                for (int i = 0; i < 3; ++i) x(i) = fx::from_raw_q16<S>(b.values[i]);
                ok = reference_.stage_ee_hold(x);
                break;
            }
            case TrajItem::kLine:
            case TrajItem::kCircle: {
                const bool circle = static_cast<TrajItem>(b.kind) == TrajItem::kCircle;
                ok = b.values[0] >= 0 && b.values[0] <= 2 && b.values[1] > 0 &&
                     b.values[2] >= 0;
                if (!ok) break;
                const auto v3 = [&](int at) {
                    return model::Vec3<S>(fx::from_raw_q16<S>(b.values[at]), fx::from_raw_q16<S>(b.values[at + 1]),
                                          fx::from_raw_q16<S>(b.values[at + 2]));
                };
                const model::Vec3<S> zero = model::Vec3<S>::Zero();
                ok = reference_.stage_path(circle, static_cast<traj::ProfileKind>(b.values[0]),
                                           static_cast<traj::Tick>(b.values[1]), static_cast<traj::Tick>(b.values[2]),
                                           fx::from_raw_q16<S>(b.values[3]), circle ? zero : v3(4),
                                           circle ? fx::from_raw_q16<S>(b.values[4]) : S(0), circle ? v3(5) : zero,
                                           circle ? v3(8) : zero);
                break;
            }
            case TrajItem::kJointVelocity:
                ok = read_vec(b, 0, q) && read_limits(b, N, lim) && reference_.stage_joint_velocity(q, lim);
                break;
            case TrajItem::kStartDelay:
                ok = b.values[0] >= 0;
                if (ok) reference_.set_start_delay(static_cast<traj::Tick>(b.values[0]));
                break;
            default: break;  // not reached: trajectory_count() refused unknown kinds
        }
        return ok ? proto::Error::kNone : proto::Error::kBadValue;
    }

    // RUN: a joint move (S-curve, minimum time) or joint velocities, planned
    // from the current reference state and followed from the next tick on.
    // Joint-space controllers only; other items wait for IDLE.
    proto::Error trajectory_online(const proto::ParamBlock& b) {
        const auto kind = static_cast<TrajItem>(b.kind);
        if ((kind != TrajItem::kJointMove && kind != TrajItem::kJointVelocity) || !bank_.tracks_joints() ||
            is_task_space(bank_.active()))
            return proto::Error::kBadState;
        Vec q;
        traj::JointLimits<S, N> lim;
        const bool move = kind == TrajItem::kJointMove;
        const bool ok = move ? b.values[0] == static_cast<int32_t>(traj::ProfileKind::kSCurve) && b.values[1] == 0 &&
                                   read_vec(b, 2, q) && inside_limits(q) && read_limits(b, 2 + N, lim)
                             : read_vec(b, 0, q) && read_limits(b, N, lim);
        if (!ok) return proto::Error::kBadValue;
        // ref_ is the reference of tick run_ticks_ - 1: the plan's tick 0.
        const uint64_t now = run_ticks_ > 0 ? run_ticks_ - 1 : 0;
        return reference_.replan(ref_, now, move ? &q : nullptr, q, lim) == traj::TrajError::kOk
                   ? proto::Error::kNone
                   : proto::Error::kBadValue;
    }

    proto::Error start() {
        if (!staging_allowed() || bank_.active() == ControllerKind::kNone) return proto::Error::kBadState;
        // A task-space controller follows an end-effector reference, a joint-space one a joint reference.
        const bool task = is_task_space(bank_.active());
        if (reference_.requested() != ReferenceSource<S, N>::Kind::kNone && task != reference_.cartesian())
            return proto::Error::kBadState;
        if (reference_.begin(q_) != traj::TrajError::kOk) return proto::Error::kBadValue;
        bank_.start(q_);
        run_ticks_ = 0;
        hal::set_brake(false);
        hal::motors_enable();
        state_ = State::kRun;
        return proto::Error::kNone;
    }

    proto::Error stop(uint8_t category) {
        if (category > 1) return proto::Error::kBadValue;
        // STOP category 0 also cuts a category-1 stop short.
        if (state_ != State::kRun && !(state_ == State::kStopping && category == 0)) return proto::Error::kBadState;
        if (category == 0) {
            torque_off(state_ == State::kStopping && stop_for_fault_ ? State::kFault : State::kStopped);
        } else {
            begin_stop(false);
        }
        return proto::Error::kNone;
    }

    proto::Error reset() {
        if (state_ != State::kStopped && state_ != State::kFault && state_ != State::kIdle) return proto::Error::kBadState;
        supervisor_.clear();
        handled_ = 0;
        estimator_.reset();
        state_ = State::kIdle;
        return proto::Error::kNone;
    }

    const model::ChainParams<S, N>& robot_;
    uint32_t rate_;
    uint32_t robot_id_;
    ControllerBank<S, N> bank_;
    ReferenceSource<S, N> reference_;
    JointEstimator<S, N> estimator_;
    EncoderScale scale_[N];
    S cutoff_{200};
    bool ideal_rates_ = false;
    Supervisor<S, N> supervisor_;
    StopRamp<S, N> stop_ramp_;
    control::PoseReference<S> stop_pose_{};
    uint32_t stop_ticks_ = 0;
    CommandCounters counters_;
    bool stop_for_fault_ = false;
    uint16_t handled_ = 0;  // latched faults the state machine has acted on
    State state_ = State::kBoot;
    uint32_t ticks_ = 0;
    uint64_t run_ticks_ = 0;
    uint32_t telemetry_every_ = 1;
    Vec q_ = Vec::Zero(), qd_ = Vec::Zero(), tau_ = Vec::Zero();
    control::JointReference<S, N> ref_ = control::JointReference<S, N>::hold(Vec::Zero());
    int32_t tau_raw_[N] = {};
    uint32_t saturated_ = 0;
    S e_task_{0};
};

}  // namespace tauq::app
