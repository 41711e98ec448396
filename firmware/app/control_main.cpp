// Entry point of the per-robot control image (processor-in-the-loop): the
// same Application<q16, N> the SIL runner ticks, fed over the HAL link.
//
// Built once per robot with TAUQ_ROBOT=<name> (the namespace of its
// generated table robots/<name>.gen.hpp). Lockstep: the host's HELLO sets the
// control rate and creates the application; every SENSOR frame hands its
// sample to the board's lockstep mailbox, runs one tick and answers ACTUATOR
// (then TELEMETRY when due); commands are answered ACK/NACK/HELLO. A refused
// frame is NACKed with its error code; a repeated one is dropped (counted).
//
// The main loop's own monitors (docs/safety.md): the SENSOR tick numbers
// show lost samples (the tick is told how many periods passed; too many is
// comm loss) and a sample that did not advance is NACKed; the board's free-
// running timer times each tick against the control period (deadline); the
// board's watchdog, armed at HELLO and kicked by every pass of the main loop
// and every tick, cuts torque if the loop ever stops (a hung tick or command).
// Under QEMU -icount its clock is instruction-driven, so both are
// deterministic.
#include <optional>

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "model/bound_params.hpp"

#ifndef TAUQ_ROBOT
#error "build with -DTAUQ_ROBOT=<robot> (a namespace of build/gen/robots/<robot>.gen.hpp)"
#endif
#define TAUQ_STRINGIFY2(x) #x
#define TAUQ_STRINGIFY(x) TAUQ_STRINGIFY2(x)
#include TAUQ_STRINGIFY(robots/TAUQ_ROBOT.gen.hpp)

#ifndef TAUQ_SCALAR
// The image's one robot, bound before any model code is instantiated: the
// model folds its table's constants (model/bound_params.hpp). The bound
// (flattened, unrolled) RNEA costs 2-4 KB of flash per joint: up to 3
// joints; iiwa14's 7 would not fit in 64 KiB, and it stays unbound.
constexpr int kMaxBoundJoints = 3;
template <>
struct tauq::model::BoundParams<tauq::fx::q16, tauq::robots::TAUQ_ROBOT::kDof> {
    static constexpr const ChainParams<tauq::fx::q16, tauq::robots::TAUQ_ROBOT::kDof>* kParams =
        tauq::robots::TAUQ_ROBOT::kDof <= kMaxBoundJoints ? &tauq::robots::TAUQ_ROBOT::kParamsQ16 : nullptr;
};
#endif

#include "app/application.hpp"
#include "app/robot_id.hpp"
#include "model/params_convert.hpp"
#include "mps2-an385/lockstep.hpp"
#include "mps2-an385/watchdog.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "proto/endpoint.hpp"
#include "tauq/hal/hal.hpp"
#ifdef TAUQ_BENCH
#include "mps2-an385/stack_paint.hpp"
#endif

namespace {

using namespace tauq;
namespace robot = robots::TAUQ_ROBOT;
constexpr int N = robot::kDof;
#ifdef TAUQ_SCALAR
using Scalar = TAUQ_SCALAR;
// Converted at start-up (the comparison builds only).
const model::ChainParams<Scalar, N> g_params =
    model::convert_params<Scalar>(robot::kParams, [](double v) { return static_cast<Scalar>(v); });
#else
using Scalar = fx::q16;
constexpr const model::ChainParams<Scalar, N>& g_params = robot::kParamsQ16;
#endif
using App = app::Application<Scalar, N>;

// Timer counts (25 MHz) of one call of f.
template <typename F>
uint32_t timer_counts(F&& f) {
    const uint32_t c0 = hal::mps2::apb_timer::count();
    f();
    return hal::mps2::apb_timer::count() - c0;
}
#ifdef TAUQ_BENCH
uint16_t clamp16(uint32_t v) { return v > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(v); }
#endif

// Static, not on the stack: the endpoint's buffers and the application are
// the image's largest objects.
proto::Endpoint g_link;
std::optional<App> g_app;
proto::Message g_in, g_out;
bool g_sampled = false;     // a SENSOR sample has been ticked since HELLO
uint32_t g_samples = 0, g_samples_lost = 0, g_samples_stale = 0;
uint32_t g_last_tick = 0;   // its tick number
uint32_t g_period_counts = 0;  // timer counts per control period (HELLO's rate)

void nack(uint16_t seq, proto::Error e) {
    g_out = {};
    g_out.type = proto::MsgType::kNack;
    g_out.nack = {seq, static_cast<uint8_t>(e)};
    g_link.send(&g_out);
}

void on_sensor(const proto::Sensor& s) {
    if (!g_app || s.n != N) {
        nack(g_in.seq, !g_app ? proto::Error::kBadState : proto::Error::kBadPayload);
        return;
    }
    // Periods since the last sample: 1, or more after lost frames. A number
    // that did not advance (modulo 2^32) is refused and runs no tick.
    const uint32_t elapsed = g_sampled ? s.tick - g_last_tick : 1u;
    if (elapsed == 0 || elapsed > 0x80000000u) {
        ++g_samples_stale;
        nack(g_in.seq, proto::Error::kStaleSample);
        return;
    }
    ++g_samples;
    g_samples_lost += elapsed - 1;
    g_sampled = true;
    g_last_tick = s.tick;
    hal::mps2::lockstep::deliver(s.counts, (s.status & proto::kSensorHasRates) != 0 ? s.rates : nullptr, N,
                                 (s.status & proto::kSensorEncoderFault) == 0);
    const uint32_t counts = timer_counts([elapsed] { g_app->tick(elapsed); });
#ifdef TAUQ_BENCH
    const uint16_t cost = clamp16(counts);  // the bench measures the cost: no deadline there
#else
    if (counts > g_period_counts) g_app->report_fault(app::kFaultDeadline);  // acts at the next tick
#endif
    const hal::mps2::lockstep::Actuation a = hal::mps2::lockstep::actuation();
    g_out = {};
    g_out.type = proto::MsgType::kActuator;
    g_out.actuator.echoed_seq = g_in.seq;
#ifdef TAUQ_BENCH
    g_out.actuator.fault = cost;
#else
    g_out.actuator.fault = g_app->faults();
#endif
    g_out.actuator.state = static_cast<uint8_t>(g_app->state());
    g_out.actuator.n = N;
    for (int j = 0; j < N; ++j) g_out.actuator.tau[j] = a.torques[j];
    g_link.send(&g_out);
    g_out = {};
    if (g_app->telemetry(&g_out)) {
#ifdef TAUQ_BENCH
        g_out.telemetry.fault = clamp16(hal::mps2::stack_paint::high_water_bytes());
#endif
        g_link.send(&g_out);
    }
}

// STATUS: every counter of the image (proto::StatusReport).
void on_status() {
    g_out = {};
    g_out.type = proto::MsgType::kStatusReport;
    proto::StatusReport& s = g_out.status;
    if (g_app) {
        const app::CommandCounters& c = g_app->command_counters();
        s.acked = c.acked, s.bad_payload = c.bad_payload, s.bad_state = c.bad_state, s.bad_value = c.bad_value;
        s.busy = c.busy, s.unknown_kind = c.unknown_kind;
    }
    const proto::EndpointCounters& e = g_link.counters();
    s.rx_messages = e.rx_messages, s.rx_rejected = e.rx_rejected, s.rx_overrun = e.rx_overrun, s.rx_cobs = e.rx_cobs;
    s.rx_truncated = e.rx_truncated, s.rx_bad_crc = e.rx_bad_crc, s.rx_wrong_version = e.rx_wrong_version;
    s.rx_wrong_length = e.rx_wrong_length, s.rx_unknown_type = e.rx_unknown_type, s.rx_bad_payload = e.rx_bad_payload;
    const proto::SeqTracker& q = g_link.rx_seq();
    s.seq_gaps = q.gaps(), s.seq_lost = q.lost(), s.seq_duplicates = q.duplicates(), s.seq_stale = q.stale();
    s.samples = g_samples, s.samples_lost = g_samples_lost, s.samples_stale = g_samples_stale;
    g_link.send(&g_out);
}

void on_message() {
    if (g_in.type == proto::MsgType::kSensor) {
        on_sensor(g_in.sensor);
        return;
    }
    if (g_in.type == proto::MsgType::kStatus) {
        on_status();
        return;
    }
    if (g_in.type == proto::MsgType::kHello && !g_app) {
        const uint32_t rate = g_in.hello.tick_hz != 0 ? g_in.hello.tick_hz : hal::tick_hz();
        g_app.emplace(g_params, rate, app::robot_id(TAUQ_STRINGIFY(TAUQ_ROBOT)));
        g_sampled = false;
        g_period_counts = hal::mps2::apb_timer::kClockHz / rate;
        // 50 control periods without a pass of the main loop: hung, not slow.
        hal::mps2::watchdog::start(hal::mps2::watchdog::kClockHz / rate * 50u);
    }
    if (!g_app) {
        nack(g_in.seq, proto::Error::kBadState);
        return;
    }
    g_out = {};
    g_app->handle(g_in, &g_out);
    g_link.send(&g_out);
}

}  // namespace

int main() {
#ifdef TAUQ_BENCH
    hal::mps2::stack_paint::paint();
#endif
    hal::init();
    hal::mps2::lockstep::serve(N);
    for (;;) {
        hal::watchdog_kick();
        switch (g_link.poll(&g_in)) {
            case proto::RxEvent::kNone: break;
            case proto::RxEvent::kMessage: on_message(); break;
            case proto::RxEvent::kRejected:
                nack(g_link.rx_seq_valid() ? g_in.seq : 0, g_link.rx_error());
                break;
            case proto::RxEvent::kRepeat: break;  // counted by the endpoint; the host sends none
        }
    }
}
