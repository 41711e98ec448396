// The safety supervisor (firmware/app/supervisor.hpp, stop_ramp.hpp and the
// state machine of application.hpp), in double and Q16.16:
// - each monitor latches its fault at its limit and not below it;
// - the category-1 stop ramp against its closed form;
// - the application on unit-inertia joints: STOP 1 decelerates under control
//   then brakes, STOP 0 and category-0 faults cut torque in the same tick,
//   category-1 faults stop to FAULT, faults survive until RESET, limits
//   are validated (state unchanged on a NACK);
// - lost sensor samples: up to the comm timeout the tick rides through on
//   the plant's clock (rate estimate and reference as if nothing was lost),
//   beyond it comm loss stops the arm in category 1;
// - TRAJECTORY in RUN (three target changes, jogging) and the jerk-limited
//   category-1 stop: the reference's jerk bounded throughout.
#include <algorithm>
#include <cmath>
#include <vector>

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/application.hpp"
#include "model/params_convert.hpp"
#include "sil/sil.hpp"
#include "support/app_messages.hpp"
#include "support/count_allocations.hpp"
#include "support/robots.hpp"
#include "support/traj_samples.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using proto::MsgType;
using test::block;
using test::command;
using test::raw;
using test::raws;
using fx::q16;
using test::from_d;

template <typename S>
model::ChainParams<S, 3> rrr3() {
    return model::convert_params<S>(test::robot<3>("rrr3"), [](double v) { return from_d<S>(v); });
}

// --- the monitors -----------------------------------------------------------

template <typename S>
void monitors_latch_at_their_limits() {
    using Vec = model::VecN<S, 3>;
    const model::ChainParams<S, 3> p = rrr3<S>();
    app::SupervisorLimits<S, 3> l = app::default_limits(p, 1000);
    // rrr3: 15 rad/s -> |qd| <= 18.75, jump 0.15 rad per tick, margin 0.05 rad.
    assert_true(std::fabs(test::to_d(l.qd_max(0)) - 18.75) < 1e-3);
    assert_true(std::fabs(test::to_d(l.jump_max(0)) - 0.15) < 1e-3);
    int32_t c[3] = {0, 0, 0};
    const Vec zero = Vec::Zero();

    app::Supervisor<S, 3> sv(l);
    sv.check_sensors(true, c, zero, false);
    sv.check_sensors(true, c, Vec(from_d<S>(0.14), S(0), S(0)), false);  // below the jump limit
    assert_int_equal(sv.latched(), 0);
    sv.check_sensors(true, c, Vec(from_d<S>(0.30), S(0), S(0)), false);  // 0.16 rad in one tick
    assert_int_equal(sv.latched(), app::kFaultEncoderJump);
    sv.clear();
    sv.check_sensors(false, c, zero, false);
    assert_int_equal(sv.latched(), app::kFaultEncoderStatus);
    sv.clear();
    sv.check_sensors(true, c, zero, true);
    assert_int_equal(sv.latched(), app::kFaultEstop);
    // Lost samples: up to 5 ticks between two (default at 1 kHz) is no fault; the jump
    // limit then covers the whole gap (0.16 rad in 2 ticks is plausible, 0.31 is not).
    sv.clear();
    assert_int_equal(l.comm_timeout_ticks, 5);
    sv.check_sensors(true, c, zero, false, 5);
    assert_int_equal(sv.latched(), 0);
    sv.check_sensors(true, c, Vec(from_d<S>(0.16), S(0), S(0)), false, 2);
    assert_int_equal(sv.latched(), 0);
    sv.check_sensors(true, c, Vec(from_d<S>(0.47), S(0), S(0)), false, 2);
    assert_int_equal(sv.latched(), app::kFaultEncoderJump);
    sv.clear();
    sv.check_sensors(true, c, zero, false, 6);
    assert_int_equal(sv.latched(), app::kFaultCommLoss);
    sv.clear();
    sv.limits().comm_timeout_ticks = 0;  // off
    sv.check_sensors(true, c, zero, false, 1000);
    assert_int_equal(sv.latched(), 0);
    sv.limits().comm_timeout_ticks = 5;

    // Position: 2 pi + 0.04 is inside the margin, + 0.06 beyond it; off with a negative margin.
    sv.clear();
    const double qmax = test::to_d(p.joints[1].q_max);
    sv.check_motion(p, Vec(S(0), from_d<S>(qmax + 0.04), S(0)), zero, 0);
    assert_int_equal(sv.latched(), 0);
    sv.check_motion(p, Vec(S(0), from_d<S>(qmax + 0.06), S(0)), zero, 0);
    assert_int_equal(sv.latched(), app::kFaultPositionLimit);
    sv.clear();
    sv.limits().position_margin = S(-1);
    sv.check_motion(p, Vec(S(0), from_d<S>(qmax + 1), S(0)), zero, 0);
    assert_int_equal(sv.latched(), 0);
    // Velocity.
    sv.check_motion(p, zero, Vec(S(0), S(0), from_d<S>(18.7)), 0);
    assert_int_equal(sv.latched(), 0);
    sv.check_motion(p, zero, Vec(S(0), S(0), from_d<S>(-18.8)), 0);
    assert_int_equal(sv.latched(), app::kFaultVelocityLimit);

    // Saturation: 100 clamped ticks are allowed, the 101st is a fault; a free tick restarts the count.
    sv.clear();
    for (int k = 0; k < 100; ++k) sv.check_motion(p, zero, zero, 1);
    sv.check_motion(p, zero, zero, 0);
    for (int k = 0; k < 100; ++k) sv.check_motion(p, zero, zero, 4);
    assert_int_equal(sv.latched(), 0);
    sv.check_motion(p, zero, zero, 4);
    assert_int_equal(sv.latched(), app::kFaultTorqueSaturation);

    // Stuck: frozen counts are a fault only while the reference moves (> 0.75 rad/s), after 20 ticks.
    sv.clear();
    control::JointReference<S, 3> ref = control::JointReference<S, 3>::hold(zero);
    for (int k = 0; k < 200; ++k) {
        sv.check_sensors(true, c, zero, false);
        sv.check_tracking(ref, zero, false, S(0), false);
    }
    assert_int_equal(sv.latched(), 0);
    ref.qd(2) = from_d<S>(0.8);
    for (int k = 0; k < 20; ++k) {
        sv.check_sensors(true, c, zero, false);
        sv.check_tracking(ref, zero, false, S(0), false);
    }
    assert_int_equal(sv.latched(), 0);
    sv.check_sensors(true, c, zero, false);
    sv.check_tracking(ref, zero, false, S(0), false);
    assert_int_equal(sv.latched(), app::kFaultEncoderStuck);

    // Following errors: off by default; at 0.1 rad (joint) and 5 mm (task) once configured.
    sv.clear();
    ref = control::JointReference<S, 3>::hold(Vec(from_d<S>(0.5), S(0), S(0)));
    sv.check_tracking(ref, zero, false, S(0), false);
    assert_int_equal(sv.latched(), 0);
    sv.limits().follow_max = Vec::Constant(from_d<S>(0.1));
    sv.limits().task_follow_max = from_d<S>(0.005);
    ref.q(0) = from_d<S>(0.099);
    sv.check_tracking(ref, zero, false, S(0), false);
    sv.check_tracking(ref, zero, true, from_d<S>(0.0049), false);
    assert_int_equal(sv.latched(), 0);
    ref.q(0) = from_d<S>(-0.101);
    sv.check_tracking(ref, zero, false, S(0), false);
    assert_int_equal(sv.latched(), app::kFaultFollowingError);
    sv.check_tracking(ref, zero, true, from_d<S>(0.0051), true);
    assert_int_equal(sv.latched(), app::kFaultFollowingError | app::kFaultTaskFollowingError | app::kFaultArithmetic);
    sv.clear();
    assert_int_equal(sv.latched(), 0);
}

void test_monitors(void**) {
    monitors_latch_at_their_limits<double>();
    monitors_latch_at_their_limits<q16>();
}

// --- the stop ramp ---------------------------------------------------------------

template <typename S>
double ramp_error() {
    using Vec = model::VecN<S, 3>;
    app::StopRamp<S, 3> r;
    const double q0[3] = {0.5, -1, 0}, v0[3] = {2, -0.7, 0}, a[3] = {5, 10, 5};
    r.begin(Vec(from_d<S>(q0[0]), from_d<S>(q0[1]), from_d<S>(q0[2])), Vec(from_d<S>(v0[0]), from_d<S>(v0[1]), from_d<S>(v0[2])),
            Vec(from_d<S>(a[0]), from_d<S>(a[1]), from_d<S>(a[2])), 1000);
    double worst = 0;
    for (uint32_t k = 0; k < 600; ++k) {
        const control::JointReference<S, 3> ref = r.sample(k);
        const double t = k / 1000.0;
        for (int i = 0; i < 3; ++i) {
            const double sg = v0[i] > 0 ? 1 : (v0[i] < 0 ? -1 : 0), T = std::fabs(v0[i]) / a[i], tt = std::fmin(t, T);
            const double q = q0[i] + v0[i] * tt - sg * a[i] * tt * tt / 2, qd = t < T ? v0[i] - sg * a[i] * t : 0;
            worst = std::fmax(worst, std::fmax(std::fabs(test::to_d(ref.q(i)) - q), std::fabs(test::to_d(ref.qd(i)) - qd)));
        }
    }
    assert_false(r.done(399));  // joint 1: 0.4 s
    assert_true(r.done(401));
    return worst;
}

void test_stop_ramp(void**) {
    const double d = ramp_error<double>(), f = ramp_error<q16>();
    print_message("stop ramp against its closed form: worst error %.1e (double), %.1e (Q16)\n", d, f);
    assert_true(d < 1e-12);
    assert_true(f < 1e-3);
}

// --- the application on unit-inertia joints -----------------------------------

// q'' = tau per joint (symplectic Euler at 1 kHz), 2^20 counts per revolution,
// a brake that holds, a power stage, and a switch that flags the encoders invalid.
class UnitArm final : public hal::sil::Backend {
public:
    unsigned joint_count() const override { return 3; }
    bool read_encoders(int32_t* counts, unsigned n) const override {
        for (unsigned j = 0; j < n; ++j) counts[j] = static_cast<int32_t>(std::lround(q[j] * (1 << 20) / (2 * M_PI)));
        return encoders_ok;
    }
    void apply_torques(const int32_t* t, unsigned n) override {
        if (!enabled) return;
        for (unsigned j = 0; j < n; ++j) tau[j] = t[j] / 65536.0;
    }
    void disable() override {
        enabled = false;
        for (double& t : tau) t = 0;
    }
    void enable() override { enabled = true; }
    void set_brake(bool engaged) override { brake = engaged; }
    void step() {
        for (int j = 0; j < 3; ++j) {
            qd[j] = brake ? 0 : qd[j] + tau[j] * 1e-3;
            q[j] += qd[j] * 1e-3;
        }
    }
    double q[3] = {0, 0, 0}, qd[3] = {0, 0, 0}, tau[3] = {0, 0, 0};
    bool enabled = true, brake = false, encoders_ok = true;
};

template <typename S>
struct Rig {
    Rig() : p(rrr3<S>()), a(p, 1000, 0) {
        hal::sil::bind(&arm);
        a.tick();
    }
    ~Rig() { hal::sil::bind(nullptr); }
    int send(const proto::Message& m) {  // 0 ACK, else the NACK code
        proto::Message reply{};
        a.handle(m, &reply);
        return reply.type == MsgType::kAck ? 0 : reply.nack.error;
    }
    void tick(int n = 1) {
        for (int k = 0; k < n; ++k) {
            a.tick();
            arm.step();
        }
    }
    // PD (kp 400, kd 40: wn 20 on unit inertia) toward a 1 rad joint-1 move at 2 rad/s.
    void start_move() {
        assert_int_equal(send(block(MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), raws({400, 400, 400}))), 0);
        assert_int_equal(send(block(MsgType::kConfigure, uint8_t(proto::config::Kd::kKind), raws({40, 40, 40}))), 0);
        assert_int_equal(send(block(MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {2, 0, 0})), 0);
        std::vector<int32_t> move = {0, 0};
        for (int32_t v : raws({1, 0, 0, 2, 2, 2, 20, 20, 20, 100, 100, 100})) move.push_back(v);
        assert_int_equal(send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), move)), 0);
        assert_int_equal(send(command(MsgType::kStart)), 0);
    }
    int state() const { return static_cast<int>(a.state()); }
    UnitArm arm;
    model::ChainParams<S, 3> p;
    app::Application<S, 3> a;
};

constexpr int kRun = int(app::State::kRun), kStopping = int(app::State::kStopping), kStopped = int(app::State::kStopped),
              kFault = int(app::State::kFault), kIdle = int(app::State::kIdle);
constexpr int kBadState = int(proto::Error::kBadState), kLimitOutOfRange = int(proto::Error::kLimitOutOfRange),
              kBadPayload = int(proto::Error::kBadPayload);

template <typename S>
void category1_stop() {
    Rig<S> r;
    r.start_move();
    r.tick(300);  // cruising at 2 rad/s
    assert_true(r.arm.qd[0] > 1.8);
    const double q_at_stop = r.arm.q[0];
    proto::Message stop = command(MsgType::kStop);
    stop.stop.category = 1;
    assert_int_equal(r.send(stop), 0);
    assert_int_equal(r.state(), kStopping);
    assert_false(r.arm.brake);
    int ticks = 0;
    const long before = test::g_allocations;
    while (r.state() == kStopping && ticks < 3000) r.tick(), ++ticks;
    assert_int_equal(test::g_allocations - before, 0);
    // 2 rad/s at 5 v = 75 rad/s^2: 27 ms of ramp, then the PD settles below v / 50 = 0.3 rad/s.
    print_message("STOP 1 from 2 rad/s: at rest after %d ticks, %.4f rad past the stop point\n", ticks,
                  r.arm.q[0] - q_at_stop);
    assert_int_equal(r.state(), kStopped);
    assert_true(ticks > 27 && ticks < 300);
    assert_true(r.arm.brake && !r.arm.enabled);
    assert_true(r.arm.q[0] - q_at_stop > 0.02 && r.arm.q[0] - q_at_stop < 0.1);  // v^2 / 2a = 0.027 rad plus lag
    assert_int_equal(r.a.faults(), 0);
    assert_int_equal(r.send(command(MsgType::kReset)), 0);
    assert_int_equal(r.state(), kIdle);
}

// The largest change of the joint reference's acceleration between two ticks, in rad/s^3.
template <typename S>
struct JerkWatch {
    double worst = 0, prev[3] = {0, 0, 0}, worst_from = 0, worst_to = 0;
    int count = 0, worst_at = 0;
    bool first = true;
    void see(const control::JointReference<S, 3>& ref) {
        ++count;
        for (int i = 0; i < 3; ++i) {
            const double a = test::to_d(ref.qdd(i));
            if (!first && std::fabs(a - prev[i]) * 1000.0 > worst) {
                worst = std::fabs(a - prev[i]) * 1000.0;
                worst_at = count, worst_from = prev[i], worst_to = a;
            }
            prev[i] = a;
        }
        first = false;
    }
};

// TRAJECTORY in RUN: the target changed at three points of a move, then jogging;
// the reference continuous in q, qd, qdd (jerk <= 100 rad/s^3), ending on the target.
template <typename S>
void online_replanning() {
    Rig<S> r;
    r.start_move();  // a trapezoid to 1 rad (acceleration steps of its own)
    JerkWatch<S> w;
    const auto retarget = [&](double q1) {
        std::vector<int32_t> move = {3, 0};
        for (int32_t v : raws({q1, 0, 0, 2, 2, 2, 20, 20, 20, 100, 100, 100})) move.push_back(v);
        return r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), move));
    };
    r.tick(150);
    w.see(r.a.reference());  // from here on (the last trapezoid sample included), jerk-limited
    for (const double q1 : {0.4, 1.2, -0.3}) {
        assert_int_equal(retarget(q1), 0);
        for (int k = 0; k < 150; ++k) r.tick(), w.see(r.a.reference());
    }
    for (int k = 0; k < 3000; ++k) r.tick(), w.see(r.a.reference());
    assert_true(r.a.reference().q(0) == fx::from_raw_q16<S>(raw(-0.3)) && r.a.reference().qd(0) == S(0));
    // Jogging at -0.5 rad/s, then back to rest by a velocity of 0.
    std::vector<int32_t> jog;
    for (int32_t v : raws({-0.5, 0, 0, 2, 2, 2, 20, 20, 20, 100, 100, 100})) jog.push_back(v);
    assert_int_equal(r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointVelocity::kKind), jog)), 0);
    for (int k = 0; k < 500; ++k) r.tick(), w.see(r.a.reference());
    assert_true(std::fabs(test::to_d(r.a.reference().qd(0)) + 0.5) < 1e-4);
    jog[0] = 0;
    assert_int_equal(r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointVelocity::kKind), jog)), 0);
    for (int k = 0; k < 500; ++k) r.tick(), w.see(r.a.reference());
    assert_true(r.a.reference().qd(0) == S(0));
    print_message("three target changes and a jog in RUN: reference jerk at most %.2f rad/s^3 (limit 100; tick %d: "
                  "qdd %.5f -> %.5f)\n", w.worst, w.worst_at, w.worst_from, w.worst_to);
    assert_true(w.worst <= 100.0 * (1 + 1e-6) + 1000.0 * 2 / 65536);
    // Only joint moves (S-curve, minimum time) and velocities in RUN.
    assert_int_equal(r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::Hold::kKind), raws({0, 0, 0}))), kBadState);
    std::vector<int32_t> cubic = {1, 0};
    for (int32_t v : raws({0.5, 0, 0, 2, 2, 2, 20, 20, 20, 100, 100, 100})) cubic.push_back(v);
    assert_int_equal(r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), cubic)), kBadState);
    jog[0] = raw(5);  // beyond vmax 2
    assert_int_equal(r.send(block(MsgType::kTrajectory, uint8_t(proto::trajectory::JointVelocity::kKind), jog)), int(proto::Error::kBadValue));
    assert_int_equal(r.state(), kRun);
}

// CONFIGURE stop_jerk: the category-1 stop from full speed jerk-limited, still monitored.
template <typename S>
void jerk_limited_stop() {
    Rig<S> r;
    assert_int_equal(r.send(block(MsgType::kConfigure, uint8_t(proto::config::StopJerk::kKind), raws({-1, 1, 1}))), kLimitOutOfRange);
    assert_int_equal(r.send(block(MsgType::kConfigure, uint8_t(proto::config::StopJerk::kKind), raws({2000, 2000, 2000}))), 0);
    r.start_move();
    r.tick(300);  // cruising at 2 rad/s
    JerkWatch<S> w;
    w.see(r.a.reference());
    proto::Message stop = command(MsgType::kStop);
    stop.stop.category = 1;
    assert_int_equal(r.send(stop), 0);
    int ticks = 0;
    while (r.state() == kStopping && ticks < 3000) r.tick(), w.see(r.a.reference()), ++ticks;
    print_message("jerk-limited STOP 1 from 2 rad/s: at rest after %d ticks, reference jerk at most %.1f rad/s^3 "
                  "(limit 2000)\n", ticks, w.worst);
    assert_int_equal(r.state(), kStopped);
    assert_int_equal(r.a.faults(), 0);
    assert_true(ticks > 27 && ticks < 300);
    assert_true(w.worst <= 2000.0 * (1 + 1e-6) + 1000.0 * 2 / 65536);
}

void test_online_replanning(void**) {
    online_replanning<double>();
    online_replanning<q16>();
}

void test_jerk_limited_stop(void**) {
    jerk_limited_stop<double>();
    jerk_limited_stop<q16>();
}

template <typename S>
void category0_fault_and_reset() {
    Rig<S> r;
    r.start_move();
    r.tick(100);
    r.arm.encoders_ok = false;  // the encoders flag their data: category 0 in this very tick
    r.a.tick();
    assert_int_equal(r.state(), kFault);
    assert_int_equal(r.a.faults(), app::kFaultEncoderStatus);
    assert_true(r.arm.brake && !r.arm.enabled);
    assert_true(r.a.tau().isZero());
    proto::Message t{};
    assert_true(r.a.telemetry(&t));
    assert_int_equal(t.telemetry.fault, app::kFaultEncoderStatus);
    assert_int_equal(t.telemetry.state, kFault);
    // The fault stays latched: no START, no configuration of limits, until RESET.
    r.arm.encoders_ok = true;
    r.tick(10);
    assert_int_equal(r.a.faults(), app::kFaultEncoderStatus);
    assert_int_equal(r.send(command(MsgType::kStart)), kBadState);
    assert_int_equal(r.send(block(MsgType::kConfigure, uint8_t(proto::config::StopTimeout::kKind), {100})), kBadState);
    assert_int_equal(r.send(command(MsgType::kReset)), 0);
    assert_int_equal(r.state(), kIdle);
    assert_int_equal(r.a.faults(), 0);
    r.tick(2);
    assert_int_equal(r.state(), kIdle);  // the estimator restarts: no jump from the old sample
}

template <typename S>
void category1_fault_stops_to_fault() {
    Rig<S> r;
    // Following error 0.05 rad: a weak joint-1 drive (the arm lags) trips it; the stop then brakes.
    assert_int_equal(r.send(block(MsgType::kConfigure, uint8_t(proto::config::LimitFollowing::kKind), raws({0.05, 0.05, 0.05}))), 0);
    r.start_move();
    int k = 0;
    while (r.a.faults() == 0 && k < 2000) {
        r.a.tick();
        r.arm.tau[0] *= 0.05;
        r.arm.step();
        ++k;
    }
    assert_int_equal(r.a.faults(), app::kFaultFollowingError);
    assert_int_equal(r.state(), kStopping);
    int ticks = 0;
    while (r.state() == kStopping && ticks < 3000) r.tick(), ++ticks;
    assert_int_equal(r.state(), kFault);
    assert_true(r.arm.brake);
    print_message("following error latched after %d ticks; category-1 stop to FAULT in %d ticks\n", k, ticks);
    // Deadline overrun reported by the main loop, and the e-stop, in a fresh run.
    Rig<S> d;
    d.start_move();
    d.tick(50);
    d.a.report_fault(app::kFaultDeadline);
    d.tick();
    assert_int_equal(d.state(), kStopping);
    hal::sil::set_estop(true);
    d.a.tick();
    hal::sil::set_estop(false);
    assert_int_equal(d.state(), kFault);
    assert_int_equal(d.a.faults(), app::kFaultDeadline | app::kFaultEstop);
}

// Samples lost on the link: the arm moves on while the firmware does not
// tick, then one tick is told how many periods passed.
template <typename S>
void lost_samples() {
    double ref_q = 0;  // the reference of an uninterrupted run at the same tick (one rig at a time: the HAL is global)
    uint32_t ref_ticks = 0;
    {
        Rig<S> ref;
        ref.start_move();
        ref.tick(304);
        ref.a.tick();
        ref_q = test::to_d(ref.a.reference().q(0));
        ref_ticks = ref.a.ticks();
    }
    Rig<S> r;
    r.start_move();
    r.tick(300);                               // cruising at 2 rad/s
    for (int k = 0; k < 4; ++k) r.arm.step();  // 4 samples lost: the drive holds its torque
    r.a.tick(5);
    // The reference skipped the lost ticks; the rate estimate spans the gap (not 5x the rate).
    const double qd_est = test::to_d(r.a.qd()(0)), qd_true = r.arm.qd[0];
    print_message("after 4 lost samples: rate estimate %.4f rad/s (arm %.4f), reference %.5f rad (uninterrupted %.5f)\n",
                  qd_est, qd_true, test::to_d(r.a.reference().q(0)), ref_q);
    assert_true(std::fabs(test::to_d(r.a.reference().q(0)) - ref_q) < 1e-4);
    assert_true(std::fabs(qd_est - qd_true) < 0.1);
    assert_int_equal(r.a.faults(), 0);
    assert_int_equal(r.state(), kRun);
    assert_int_equal(r.a.ticks(), ref_ticks);
    r.arm.step();
    // 5 lost (6 periods between samples): comm loss, a category-1 stop.
    for (int k = 0; k < 5; ++k) r.arm.step();
    r.a.tick(6);
    assert_int_equal(r.a.faults(), app::kFaultCommLoss);
    assert_int_equal(r.state(), kStopping);
    int ticks = 0;
    while (r.state() == kStopping && ticks < 3000) r.tick(), ++ticks;
    assert_int_equal(r.state(), kFault);
    assert_true(r.arm.brake);
}

template <typename S>
void limits_validated() {
    Rig<S> r;
    const auto cfg = [&](uint8_t item, const std::vector<int32_t>& v) { return r.send(block(MsgType::kConfigure, uint8_t(item), v)); };
    assert_int_equal(cfg(proto::config::LimitVelocity::kKind, raws({1, 1})), kBadPayload);
    assert_int_equal(cfg(proto::config::LimitVelocity::kKind, raws({1, -1, 1})), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::StopDecel::kKind, raws({1, 0, 1})), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::StopTimeout::kKind, {0}), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::LimitSaturation::kKind, {-5}), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::LimitEncoderStuck::kKind, {10, raw(1)}), kBadPayload);
    assert_int_equal(cfg(proto::config::LimitTaskFollowing::kKind, {raw(-0.1)}), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::RestSpeed::kKind, raws({0.1, 0.1, 0})), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::LimitCommTimeout::kKind, {-1}), kLimitOutOfRange);
    assert_int_equal(cfg(proto::config::LimitCommTimeout::kKind, {5, 5}), kBadPayload);
    // Refused values left the defaults alone.
    assert_true(std::fabs(test::to_d(r.a.supervisor_limits().qd_max(1)) - 18.75) < 1e-3);
    assert_int_equal(r.a.supervisor_limits().stop_timeout_ticks, 500);
    assert_int_equal(r.a.supervisor_limits().comm_timeout_ticks, 5);
    assert_int_equal(cfg(proto::config::LimitCommTimeout::kKind, {20}), 0);
    assert_int_equal(r.a.supervisor_limits().comm_timeout_ticks, 20);
    assert_int_equal(cfg(proto::config::LimitVelocity::kKind, raws({1, 2, 0})), 0);
    assert_true(std::fabs(test::to_d(r.a.supervisor_limits().qd_max(1)) - 2) < 1e-4);
    r.start_move();
    assert_int_equal(cfg(proto::config::LimitVelocity::kKind, raws({1, 2, 3})), kBadState);  // not while powered
}

void test_category1_stop(void**) {
    category1_stop<double>();
    category1_stop<q16>();
}
void test_category0_fault(void**) {
    category0_fault_and_reset<double>();
    category0_fault_and_reset<q16>();
}
void test_category1_fault(void**) {
    category1_fault_stops_to_fault<double>();
    category1_fault_stops_to_fault<q16>();
}
void test_lost_samples(void**) {
    lost_samples<double>();
    lost_samples<q16>();
}
void test_limits_validated(void**) {
    limits_validated<double>();
    limits_validated<q16>();
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_monitors),         cmocka_unit_test(test_stop_ramp),
        cmocka_unit_test(test_category1_stop),   cmocka_unit_test(test_category0_fault),
        cmocka_unit_test(test_category1_fault),  cmocka_unit_test(test_limits_validated),
        cmocka_unit_test(test_lost_samples),     cmocka_unit_test(test_online_replanning),
        cmocka_unit_test(test_jerk_limited_stop),
    };
    return cmocka_run_group_tests_name("app: safety supervisor", tests, nullptr, nullptr);
}
