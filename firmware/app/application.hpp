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
// (FAULT); if the arm leaves the ramp or is not at rest in time, category 0. Faults latch
// (app/supervisor.hpp) and only RESET, in STOPPED or FAULT, clears them.
//
// Everything is fixed-size; nothing allocates; the same code runs in SIL
// (host HAL bound to the plant) and on the board.
#pragma once

#include <cstdint>

#include "app/commands.hpp"
#include "app/controller_bank.hpp"
#include "app/joint_estimator.hpp"
#include "app/online_trajectories.hpp"
#include "app/reference_source.hpp"
#include "app/stop_ramp.hpp"
#include "app/supervisor.hpp"
#include "fx/generic.hpp"
#include "proto/error.hpp"
#include "proto/configure_items.hpp"
#include "proto/messages.hpp"
#include "proto/trajectory_items.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::app {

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
                reply->hello = {proto::kProtocolVersion, static_cast<uint8_t>(N), rate_, robot_id_};
                return;
            case proto::MsgType::kConfigure:
                e = in_range(in.configure.params) ? configure(in.configure.params) : proto::Error::kBadValue;
                break;
            case proto::MsgType::kTrajectory:
                e = in_range(in.trajectory.params) ? trajectory(in.trajectory.params) : proto::Error::kBadValue;
                break;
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
    void tick(uint32_t elapsed = 1) { tick(elapsed, elapsed, true); }
    // Free-running (app/control_loop.hpp): `elapsed` periods of the firmware's
    // own clock since the last tick; `gap` periods of the samples' clock since
    // the sample the estimator and the sensor checks saw last, and whether this
    // tick has a new one (without, the estimate and the sensor checks hold and
    // the next new sample is judged over the whole gap).
    void tick(uint32_t elapsed, uint32_t gap, bool sampled) {
        if (elapsed < 1) elapsed = 1;
        if (gap < 1) gap = 1;
        const uint32_t lost = elapsed - 1;
        if (state_ == State::kRun) run_ticks_ += lost;
        if (state_ == State::kStopping) stop_ticks_ += lost;
        if (sampled) {
            int32_t counts[N];
            const bool encoders_ok = hal::read_encoders(counts, N) == hal::Status::kOk;
            if (encoders_ok) estimator_.update(counts, gap);
            q_ = estimator_.q();
            qd_ = estimator_.qd();
            if (ideal_rates_) {
                int32_t rates[N];
                if (hal::read_velocities(rates, N) == hal::Status::kOk)
                    for (int i = 0; i < N; ++i) qd_(i) = fx::from_raw_q16<S>(rates[i]);
            }
            supervisor_.check_sensors(encoders_ok, counts, q_, hal::estop_active(), gap);
            if (state_ == State::kBoot && encoders_ok) state_ = State::kIdle;
        }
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
            case proto::Error::kBadValue:
            case proto::Error::kInfeasibleMove:  // the refinements of bad value
            case proto::Error::kBadGain:
            case proto::Error::kLimitOutOfRange: ++counters_.bad_value; break;
            case proto::Error::kBusy: ++counters_.busy; break;
            default: ++counters_.unknown_kind; break;  // the handler gives no other code
        }
    }

    // A wire vector (raw Q16.16, the robot's N values) in S.
    static Vec vec(const int32_t (&raw)[proto::kMaxJoints]) {
        Vec v;
        for (int i = 0; i < N; ++i) v(i) = fx::from_raw_q16<S>(raw[i]);
        return v;
    }
    // A wire 3-vector (raw Q?.G: Q16.16, or Q11.20 for a path's geometry) in S.
    template <int G = 16>
    static model::Vec3<S> vec3(const int32_t (&raw)[3]) {
        return model::Vec3<S>(fx::from_raw_q<G, S>(raw[0]), fx::from_raw_q<G, S>(raw[1]), fx::from_raw_q<G, S>(raw[2]));
    }
    // Every one of the N raw values >= 0 (> 0 when `positive`).
    static bool all_at_least(const int32_t (&raw)[proto::kMaxJoints], bool positive) {
        for (int i = 0; i < N; ++i)
            if (raw[i] < 0 || (positive && raw[i] == 0)) return false;
        return true;
    }
    // Move limits v, a, j: each > 0 (refused when staged, not only at START).
    static bool read_limits(const proto::trajectory::MoveLimits& m, traj::JointLimits<S, N>& lim) {
        if (!all_at_least(m.vmax, true) || !all_at_least(m.amax, true) || !all_at_least(m.jmax, true)) return false;
        for (int i = 0; i < N; ++i) {
            lim.v[i] = fx::from_raw_q16<S>(m.vmax[i]);
            lim.a[i] = fx::from_raw_q16<S>(m.amax[i]);
            lim.j[i] = fx::from_raw_q16<S>(m.jmax[i]);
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
    // The measured state for the joint-space controllers, with q at the
    // encoder's resolution in fixed point (control::p_term).
    TAUQ_FX_INLINE control::JointState<S, N> joint_state() {
        if constexpr (control::kFineJointError<S>) {
            return {q_, qd_, &estimator_.q_fine()};
        } else {
            return {q_, qd_};
        }
    }

    // The measured state for the task-space controllers: with the fine angles
    // for the pose controller (its end-effector position, model/fine_kinematics.hpp)
    // only; the IK kinds' inner computed torque keeps q_.
    control::JointState<S, N> task_state() {
        if (bank_.active() == ControllerKind::kOpSpace) return joint_state();
        return {q_, qd_};
    }

    // The encoder's fine angles of q_ (fixed point), else none.
    const uint32_t* fine_frac() const {
        if constexpr (control::kFineJointError<S>) {
            return estimator_.q_fine().frac;
        } else {
            return nullptr;
        }
    }

    control::TorqueCommand<S, N> run_control() {
        fx::clear_status();
        control::TorqueCommand<S, N> cmd;
        const bool task = is_task_space(bank_.active());
        if (task) {
            const control::PoseReference<S> pose = reference_.sample_pose(run_ticks_);
            model::Vec3<S> ee = model::Vec3<S>::Zero();  // at q_, from the controller when it has it
            bool has_ee = false;
            cmd = bank_.update_task(task_state(), pose, &ee, &has_ee);
            ref_ = has_ik_reference(bank_.active()) ? bank_.ik_reference() : control::JointReference<S, N>::hold(q_);
            if (!has_ee) ee = model::forward_kinematics(robot_, q_).ee_pos;
            const model::Vec3<S> e = pose.p - ee;
            using std::sqrt;
            e_task_ = sqrt(e.dot(e));
        } else {
            ref_ = reference_.sample(run_ticks_);
            cmd = bank_.update(joint_state(), ref_);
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
            cmd = bank_.update_stopping(joint_state(), ref_);
            supervisor_.check_stop(ref_, q_);
        } else {
            ref_ = control::JointReference<S, N>::hold(q_);
            cmd = bank_.update_task(task_state(), stop_pose_);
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
        bool planned = false;
        if constexpr (kOnlineTrajectories) {
            if (jerk) planned = stop_ramp_.begin_jerk(q_, qd_, ref_.qdd, l.stop_decel, l.stop_jerk, rate_);
        }
        if (!planned) stop_ramp_.begin(q_, qd_, l.stop_decel, rate_);
        const model::ChainPoses<S, N> fk = model::forward_kinematics(robot_, q_);
        stop_pose_ = {reference_.ee_position(q_, fine_frac(), fk.ee_pos), fk.ee_rot, control::Vec6<S>::Zero(),
                      control::Vec6<S>::Zero()};
        state_ = State::kStopping;
    }

    // Category 0: zero torque, power stage open, brake on.
    void torque_off(State next) {
        hal::motors_disable();
        hal::set_brake(true);
        state_ = next;
    }

    // Every value of a block inside the scalar's range. A format finer than
    // the wire's Q16.16 (Q11.20 holds +-2048) refuses a larger value, the
    // whole command and before anything is staged, instead of clamping it;
    // the int fields (ticks, counts) stay far below that bound wherever a
    // limit admits them (2^27 ticks: 37 h at 1 kHz).
    static bool in_range(const proto::ParamBlock& b) {
        if constexpr (fx::kIsFixed<S>) {
            if constexpr (S::kFracBits > 16) {
                constexpr int32_t kMax = fx::detail::kRawMax >> (S::kFracBits - 16);
                for (unsigned i = 0; i < b.count && i < proto::kMaxParams; ++i)
                    if (b.values[i] > kMax || b.values[i] < -kMax) return false;
            }
        }
        return true;
    }

    // --- CONFIGURE: one handler per item of proto::config::ConfigureItems --------
    proto::Error configure(const proto::ParamBlock& b) {
        return proto::dispatch_item<proto::config::ConfigureItems>(b, N,
                                                                   [&](const auto& item) { return apply(item); });
    }
    template <uint8_t K>
    proto::Error stage(const proto::config::JointVector<K>& x, Vec& dst) {
        dst = vec(x.v);
        return proto::Error::kNone;
    }
    StagedGains<S, N>& staged() { return bank_.staged(); }
    proto::Error apply(const proto::config::Kp& x) { return stage(x, staged().kp); }
    proto::Error apply(const proto::config::Ki& x) { return stage(x, staged().ki); }
    proto::Error apply(const proto::config::Kd& x) { return stage(x, staged().kd); }
    proto::Error apply(const proto::config::FilterTime& x) { return stage(x, staged().filter_time); }
    proto::Error apply(const proto::config::TauMax& x) {
        // Within (0, the robot's effort limit]: the host may lower the torque limit, never raise it.
        const Vec v = vec(x.v), effort = control::effort_limits(robot_);
        for (int i = 0; i < N; ++i)
            if (!(v(i) > S(0)) || v(i) > effort(i)) return proto::Error::kLimitOutOfRange;
        staged().tau_max = v;
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::FfVel& x) { return stage(x, staged().ff_vel); }
    proto::Error apply(const proto::config::FfAcc& x) { return stage(x, staged().ff_acc); }
    proto::Error apply(const proto::config::MassDiag& x) { return stage(x, staged().mass_diag); }
    proto::Error apply(const proto::config::BackCalc& x) { return stage(x, staged().back_calc); }
    proto::Error apply(const proto::config::IntegratorMax& x) { return stage(x, staged().integrator_max); }
    proto::Error apply(const proto::config::Friction& x) {
        if (x.on < 0 || x.on > 1) return proto::Error::kBadValue;
        if (x.on == 0) {
            staged().friction = false;
            return proto::Error::kNone;
        }
        const control::JointFriction<S, N> f{vec(x.viscous), vec(x.coulomb), vec(x.offset), vec(x.band)};
        control::FrictionModel<S, N> probe;  // coulomb / band must fit the scalar
        if (probe.configure(f) != control::ControlStatus::kOk) return proto::Error::kBadGain;
        staged().friction = true;
        staged().friction_params = f;
        return proto::Error::kNone;
    }
    template <uint8_t K>
    static void task_gains(const proto::config::TaskGains<K>& x, control::Vec6<S>& dst) {
        for (int i = 0; i < 6; ++i) dst(i) = fx::from_raw_q16<S>(x.v[x.count == 6 ? i : i % 3]);
    }
    proto::Error apply(const proto::config::TaskKp& x) {
        task_gains(x, staged().task_kp);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::TaskKd& x) {
        task_gains(x, staged().task_kd);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::TaskVmax& x) {
        staged().task_vmax = fx::from_raw_q16<S>(x.v);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::TaskMd& x) {
        staged().task_md = vec3(x.md);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::NullDamping& x) {
        staged().null_damping = fx::from_raw_q16<S>(x.kn);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::RestPose& x) { return stage(x, staged().rest_pose); }
    proto::Error apply(const proto::config::RestGain& x) {
        staged().rest_gain = fx::from_raw_q16<S>(x.k);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::TaskDamping& x) {
        const control::DampingConfig<S> d{fx::from_raw_q16<S>(x.w0), fx::from_raw_q16<S>(x.lambda_max),
                                          fx::from_raw_q16<S>(x.lambda_min)};
        if (!control::detail::valid_damping(d)) return proto::Error::kBadGain;
        staged().damping = d;
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::TaskAxes& x) {
        if (x.mask < 1 || x.mask > 7) return proto::Error::kBadValue;
        staged().task_free_axes = static_cast<uint8_t>(7 & ~x.mask);
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::Encoders& x) {
        if (!staging_allowed()) return proto::Error::kBadState;
        EncoderScale scale[N];
        for (int i = 0; i < N; ++i) scale[i] = {x.v[i], scale_[i].revolute};
        if (estimator_.configure(scale, cutoff_, rate_) != EstimatorStatus::kOk) return proto::Error::kBadValue;
        for (int i = 0; i < N; ++i) scale_[i] = scale[i];
        // Not an encoder jump: the first sample in the new scale restarts the monitors
        // (a 2^22-count encoder at 0.6 rad read 2.4 rad in the default 2^20 scale).
        supervisor_.forget_sensors();
        q_ = estimator_.q();
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::Sensors& x) {
        if (!staging_allowed()) return proto::Error::kBadState;
        if (x.mode < 0 || x.mode > 1) return proto::Error::kBadValue;
        const S cutoff = fx::from_raw_q16<S>(x.cutoff_hz);
        if (estimator_.configure(scale_, cutoff, rate_) != EstimatorStatus::kOk) return proto::Error::kBadValue;
        cutoff_ = cutoff;
        ideal_rates_ = x.mode == 1;
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::Telemetry& x) {
        if (x.every < 0) return proto::Error::kBadValue;
        telemetry_every_ = static_cast<uint32_t>(x.every);
        return proto::Error::kNone;
    }
    // The control loop answers it (app/control_loop.hpp): an application alone has no timer.
    proto::Error apply(const proto::config::Timing&) { return proto::Error::kUnknownKind; }
    proto::Error apply(const proto::config::Controller& x) {
        if (!staging_allowed()) return proto::Error::kBadState;
        for (int32_t v : {x.kind, x.variant, x.anti_windup})
            if (v < 0 || v > 255) return proto::Error::kBadValue;
        if (!is_controller_kind(x.kind)) return proto::Error::kUnknownKind;
        return bank_.apply(static_cast<ControllerKind>(x.kind), static_cast<uint8_t>(x.variant),
                           static_cast<uint8_t>(x.anti_windup)) == control::ControlStatus::kOk
                   ? proto::Error::kNone
                   : proto::Error::kBadGain;
    }

    // Supervisor limits: only while unpowered; refused as a whole (state
    // unchanged) if any value is out of range.
    template <typename F>
    proto::Error set_limit(F&& change) {
        if (!staging_allowed()) return proto::Error::kBadState;
        SupervisorLimits<S, N> l = supervisor_.limits();
        if (!change(l)) return proto::Error::kLimitOutOfRange;
        supervisor_.limits() = l;
        return proto::Error::kNone;
    }
    // A per-joint limit, every value >= 0 (> 0 when `positive`).
    template <uint8_t K>
    proto::Error set_limit(const proto::config::JointVector<K>& x, Vec SupervisorLimits<S, N>::*field, bool positive) {
        return set_limit([&](SupervisorLimits<S, N>& l) {
            if (!all_at_least(x.v, positive)) return false;
            l.*field = vec(x.v);
            return true;
        });
    }
    // A tick count >= 0 (> 0 when `positive`).
    proto::Error set_limit(const proto::config::Ticks& x, uint32_t SupervisorLimits<S, N>::*field, bool positive) {
        return set_limit([&](SupervisorLimits<S, N>& l) {
            if (x.ticks < 0 || (positive && x.ticks == 0)) return false;
            l.*field = static_cast<uint32_t>(x.ticks);
            return true;
        });
    }
    using Limits = SupervisorLimits<S, N>;
    proto::Error apply(const proto::config::LimitVelocity& x) { return set_limit(x, &Limits::qd_max, false); }
    proto::Error apply(const proto::config::LimitPositionMargin& x) {
        return set_limit([&](Limits& l) {
            l.position_margin = fx::from_raw_q16<S>(x.margin);
            return true;
        });
    }
    proto::Error apply(const proto::config::LimitFollowing& x) { return set_limit(x, &Limits::follow_max, false); }
    proto::Error apply(const proto::config::LimitTaskFollowing& x) {
        return set_limit([&](Limits& l) {
            if (x.e < 0) return false;
            l.task_follow_max = fx::from_raw_q16<S>(x.e);
            return true;
        });
    }
    proto::Error apply(const proto::config::LimitSaturation& x) { return set_limit(x, &Limits::saturation_ticks, false); }
    proto::Error apply(const proto::config::LimitEncoderJump& x) { return set_limit(x, &Limits::jump_max, false); }
    proto::Error apply(const proto::config::LimitEncoderStuck& x) {
        return set_limit([&](Limits& l) {
            if (x.ticks < 0 || !all_at_least(x.speed, false)) return false;
            l.stuck_ticks = static_cast<uint32_t>(x.ticks);
            l.stuck_speed = vec(x.speed);
            return true;
        });
    }
    proto::Error apply(const proto::config::StopDecel& x) { return set_limit(x, &Limits::stop_decel, true); }
    proto::Error apply(const proto::config::StopTimeout& x) { return set_limit(x, &Limits::stop_timeout_ticks, true); }
    proto::Error apply(const proto::config::RestSpeed& x) { return set_limit(x, &Limits::rest_speed, true); }
    proto::Error apply(const proto::config::ArithmeticMonitor& x) {
        if (!staging_allowed()) return proto::Error::kBadState;
        if (x.on < 0 || x.on > 1) return proto::Error::kBadValue;
        supervisor_.limits().arithmetic = x.on == 1;
        return proto::Error::kNone;
    }
    proto::Error apply(const proto::config::LimitCommTimeout& x) {
        return set_limit(x, &Limits::comm_timeout_ticks, false);
    }
    proto::Error apply(const proto::config::StopJerk& x) {
        if (!kOnlineTrajectories) return proto::Error::kUnknownKind;
        return set_limit(x, &Limits::stop_jerk, false);
    }

    // --- TRAJECTORY: one handler per kind of proto::trajectory::TrajectoryItems --
    proto::Error trajectory(const proto::ParamBlock& b) {
        if (!staging_allowed() && state_ != State::kRun) return proto::Error::kBadState;
        return proto::dispatch_item<proto::trajectory::TrajectoryItems>(b, N, [&](const auto& item) {
            return state_ == State::kRun ? replan_reference(item) : stage_reference(item);
        });
    }
    // RUN: a joint move (S-curve, minimum time) or joint velocities, planned
    // from the current reference state and followed from the next tick on,
    // under a joint-space controller; every other kind waits for IDLE (bad state).
    template <class Item>
    proto::Error replan_reference(const Item&) {
        return proto::Error::kBadState;
    }
    proto::Error replan_reference(const proto::trajectory::JointMove& x) {
        const Vec q = vec(x.q1);
        // Other profiles or a set duration are rest-to-rest moves: they wait for IDLE.
        if (x.profile != static_cast<int32_t>(traj::ProfileKind::kSCurve) || x.duration_ticks != 0)
            return proto::Error::kBadState;
        if (!inside_limits(q)) return proto::Error::kBadValue;
        return replan(x.limits, &q, q);
    }
    proto::Error replan_reference(const proto::trajectory::JointVelocity& x) {
        const Vec v = vec(x.v);
        return replan(x.limits, nullptr, v);
    }
    proto::Error replan(const proto::trajectory::MoveLimits& m, const Vec* q1, const Vec& v) {
        if (!kOnlineTrajectories || !bank_.tracks_joints() || is_task_space(bank_.active())) return proto::Error::kBadState;
        traj::JointLimits<S, N> lim;
        if (!read_limits(m, lim)) return proto::Error::kLimitOutOfRange;
        if (q1 == nullptr)
            for (int i = 0; i < N; ++i)
                if (v(i) > lim.v[i] || v(i) < S(-lim.v[i])) return proto::Error::kBadValue;
        // ref_ is the reference of tick run_ticks_ - 1: the plan's tick 0.
        const uint64_t now = run_ticks_ > 0 ? run_ticks_ - 1 : 0;
        if constexpr (kOnlineTrajectories) {
            if (reference_.replan(ref_, now, q1, v, lim) == traj::TrajError::kOk) return proto::Error::kNone;
        }
        return proto::Error::kInfeasibleMove;
    }
    static bool joint_profile(int32_t p) { return p >= 0 && p <= 3; }
    proto::Error stage_reference(const proto::trajectory::Hold& x) {
        const Vec q = vec(x.q);
        if (!inside_limits(q)) return proto::Error::kBadValue;
        reference_.stage_hold(q);
        return proto::Error::kNone;
    }
    proto::Error stage_reference(const proto::trajectory::JointMove& x) {
        const Vec q = vec(x.q1);
        traj::JointLimits<S, N> lim;
        if (!joint_profile(x.profile) || x.duration_ticks < 0 || !inside_limits(q)) return proto::Error::kBadValue;
        if (!read_limits(x.limits, lim)) return proto::Error::kLimitOutOfRange;
        return reference_.stage_joint_move(static_cast<traj::ProfileKind>(x.profile),
                                           static_cast<traj::Tick>(x.duration_ticks), q, lim)
                   ? proto::Error::kNone
                   : proto::Error::kInfeasibleMove;
    }
    proto::Error stage_reference(const proto::trajectory::Sinusoid& x) {
        traj::SineParams<S, N> p;
        for (int i = 0; i < N; ++i) {
            p.offset[i] = fx::from_raw_q16<S>(x.offset[i]);
            p.amplitude[i] = fx::from_raw_q16<S>(x.amplitude[i]);
            p.freq_hz[i] = fx::from_raw_q16<S>(x.freq_hz[i]);
            p.phase[i] = fx::from_raw_q16<S>(x.phase[i]);
        }
        for (int i = 0; i < N; ++i) {
            if (p.freq_hz[i] < S(0)) return proto::Error::kBadValue;
            const S a = p.amplitude[i] < S(0) ? S(-p.amplitude[i]) : p.amplitude[i];
            if (p.offset[i] - a < robot_.joints[i].q_min || p.offset[i] + a > robot_.joints[i].q_max)
                return proto::Error::kBadValue;
        }
        return reference_.stage_sinusoid(p) ? proto::Error::kNone : proto::Error::kInfeasibleMove;
    }
    proto::Error stage_reference(const proto::trajectory::WaypointsBegin& x) {
        traj::JointLimits<S, N> lim;
        if (!joint_profile(x.profile) || x.start_hold_ticks < 0) return proto::Error::kBadValue;
        if (!read_limits(x.limits, lim)) return proto::Error::kLimitOutOfRange;
        return reference_.stage_waypoints_begin(static_cast<traj::ProfileKind>(x.profile),
                                                static_cast<traj::Tick>(x.start_hold_ticks), lim)
                   ? proto::Error::kNone
                   : proto::Error::kBadValue;
    }
    proto::Error stage_reference(const proto::trajectory::Waypoint& x) {
        const Vec q = vec(x.q);
        if (x.hold_ticks < 0 || x.duration_ticks < 0 || !inside_limits(q)) return proto::Error::kBadValue;
        return reference_.stage_waypoint(static_cast<traj::Tick>(x.hold_ticks),
                                         static_cast<traj::Tick>(x.duration_ticks), q)
                   ? proto::Error::kNone
                   : proto::Error::kBadValue;  // no WAYPOINTS_BEGIN, or too many points
    }
    proto::Error stage_reference(const proto::trajectory::WaypointsEnd&) {
        if (!reference_.waypoints_staged()) return proto::Error::kBadValue;
        return reference_.stage_waypoints_end(q_) ? proto::Error::kNone : proto::Error::kInfeasibleMove;
    }
    proto::Error stage_reference(const proto::trajectory::JointVelocity& x) {
        if (!kOnlineTrajectories) return proto::Error::kUnknownKind;
        traj::JointLimits<S, N> lim;
        if (!read_limits(x.limits, lim)) return proto::Error::kLimitOutOfRange;
        return reference_.stage_joint_velocity(vec(x.v), lim) ? proto::Error::kNone : proto::Error::kBadValue;
    }
    proto::Error stage_reference(const proto::trajectory::StartDelay& x) {
        if (x.ticks < 0) return proto::Error::kBadValue;
        reference_.set_start_delay(static_cast<traj::Tick>(x.ticks));
        return proto::Error::kNone;
    }
    proto::Error stage_reference(const proto::trajectory::FourierBegin& x) {
        if (x.period_ticks < 2) return proto::Error::kBadValue;
        return reference_.stage_fourier_begin(static_cast<uint32_t>(x.period_ticks), x.harmonics, vec(x.q0))
                   ? proto::Error::kNone
                   : proto::Error::kBadValue;
    }
    proto::Error stage_reference(const proto::trajectory::FourierHarmonic& x) {
        if (x.l < 0 || x.l >= reference_.fourier_harmonics()) return proto::Error::kBadValue;
        return reference_.stage_fourier_harmonic(x.l, vec(x.a), vec(x.b)) ? proto::Error::kNone
                                                                            : proto::Error::kBadValue;
    }
    proto::Error stage_reference(const proto::trajectory::EeHold& x) {
        reference_.stage_ee_hold(vec3<20>(x.x));
        return proto::Error::kNone;
    }
    proto::Error stage_path(const proto::trajectory::PathProfile& p, bool circle, const model::Vec3<S>& to, S radius,
                            const model::Vec3<S>& centre, const model::Vec3<S>& normal) {
        if (p.profile < 0 || p.profile > 2 || p.duration_ticks <= 0 || p.accel_ticks < 0) return proto::Error::kBadValue;
        return reference_.stage_path(circle, static_cast<traj::ProfileKind>(p.profile),
                                     static_cast<traj::Tick>(p.duration_ticks), static_cast<traj::Tick>(p.accel_ticks),
                                     fx::from_raw_q16<S>(p.amax), to, radius, centre, normal)
                   ? proto::Error::kNone
                   : proto::Error::kBadValue;
    }
    proto::Error stage_reference(const proto::trajectory::Line& x) {
        const model::Vec3<S> zero = model::Vec3<S>::Zero();
        return stage_path(x, false, vec3<20>(x.to), S(0), zero, zero);
    }
    proto::Error stage_reference(const proto::trajectory::Circle& x) {
        return stage_path(x, true, model::Vec3<S>::Zero(), fx::from_raw_q<20, S>(x.radius), vec3<20>(x.centre),
                          vec3<20>(x.normal));
    }

    proto::Error start() {
        if (!staging_allowed() || bank_.active() == ControllerKind::kNone) return proto::Error::kBadState;
        // A task-space controller follows an end-effector reference, a joint-space one a joint reference.
        const bool task = is_task_space(bank_.active());
        if (reference_.requested() != ReferenceSource<S, N>::Kind::kNone && task != reference_.cartesian())
            return proto::Error::kBadState;
        if (reference_.begin(q_, fine_frac()) != traj::TrajError::kOk) return proto::Error::kInfeasibleMove;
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
