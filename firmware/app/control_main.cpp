// Entry point of the per-robot control image (processor-in-the-loop): the
// board wiring of the control loop (app/control_loop.hpp), which the SIL
// session runs too. Here: the robot's table, the MPS2 board's lockstep
// mailbox, its free-running timer (the tick's cost against the control
// period: the deadline monitor), its watchdog (armed at HELLO, kicked by
// every pass of the main loop and every tick: torque off if the loop ever
// stops) and, in bench images, the painted stack. Under QEMU -icount the
// clock is instruction-driven, so the deadline is deterministic.
//
// Built once per robot with TAUQ_ROBOT=<name> (the namespace of its
// generated table robots/<name>.gen.hpp).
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
#include "model/number_format.hpp"
#include "model/params_convert.hpp"
// The robot's fixed-point format, from its ranges, and its table in it, both
// at compile time from the double table (model/number_format.hpp; the SIL
// chooses the same).
namespace tauq::robots::TAUQ_ROBOT {
using FixedScalar = fx::Fixed<model::control_frac_bits(kParams)>;
constexpr model::ChainParams<FixedScalar, kDof> kParamsFixed =
    model::convert_params<FixedScalar>(kParams, [](double v) { return model::table_value<FixedScalar>(v); });
}  // namespace tauq::robots::TAUQ_ROBOT
// The image's one robot, bound before any model code is instantiated: the
// model folds its table's constants (model/bound_params.hpp). The bound
// (flattened, unrolled) RNEA costs 2-4 KB of flash per joint: up to 3
// joints; iiwa14's 7 would not fit in 64 KiB, and it stays unbound.
constexpr int kMaxBoundJoints = 3;
template <>
struct tauq::model::BoundParams<tauq::robots::TAUQ_ROBOT::FixedScalar, tauq::robots::TAUQ_ROBOT::kDof> {
    static constexpr const ChainParams<tauq::robots::TAUQ_ROBOT::FixedScalar, tauq::robots::TAUQ_ROBOT::kDof>* kParams =
        tauq::robots::TAUQ_ROBOT::kDof <= kMaxBoundJoints ? &tauq::robots::TAUQ_ROBOT::kParamsFixed : nullptr;
};
#endif

#include "app/control_loop.hpp"
#include "app/robot_id.hpp"
#include "model/params_convert.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "mps2-an385/idle.hpp"
#include "mps2-an385/lockstep.hpp"
#include "mps2-an385/systick.hpp"
#include "mps2-an385/watchdog.hpp"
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
using Scalar = robot::FixedScalar;
constexpr const model::ChainParams<Scalar, N>& g_params = robot::kParamsFixed;
#endif

// The MPS2 AN385 board under the control loop.
struct Mps2Board {
    uint32_t period_counts = 0;  // timer counts per control period (HELLO's rate)

    void start(uint32_t rate_hz) {
        period_counts = hal::mps2::apb_timer::kClockHz / rate_hz;
        // 50 control periods without a pass of the main loop: hung, not slow.
        hal::mps2::watchdog::start(hal::mps2::watchdog::kClockHz / rate_hz * 50u);
    }
    void deliver(const proto::Sensor& s) {
        hal::mps2::lockstep::deliver(s.counts, s.rates_or_null(), N, s.encoders_ok());
    }
    template <typename F>
    uint32_t timed(F&& f) {
        const uint32_t c0 = hal::mps2::apb_timer::count();
        f();
        return hal::mps2::apb_timer::count() - c0;
    }
#ifdef TAUQ_BENCH
    // The bench measures the cost: no deadline there.
    bool over_deadline(uint32_t) const { return false; }
    uint16_t tick_cost(uint32_t counts) const { return counts > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(counts); }
    uint32_t stack_bytes() const { return hal::mps2::stack_paint::high_water_bytes(); }
#else
    bool over_deadline(uint32_t counts) const { return counts > period_counts; }
    uint16_t tick_cost(uint32_t) const { return 0; }
    uint32_t stack_bytes() const { return 0; }
#endif
    hal::LockstepMailbox::Actuation actuation() const { return hal::mps2::lockstep::actuation(); }
    // Free-running timing: SysTick at the control rate (rates up to 25 kHz).
    bool start_timer(uint32_t rate_hz) {
        if (rate_hz == 0 || rate_hz > 25'000u) return false;
        hal::mps2::systick::start(rate_hz);
        hal::mps2::idle::start();  // a received byte ends the main loop's sleep
        return true;
    }
    uint32_t timer_periods() const { return hal::mps2::systick::ticks(); }
};

// Static, not on the stack: the endpoint's buffers and the application are
// the image's largest objects.
proto::Endpoint g_link;
Mps2Board g_board;
app::ControlLoop<Scalar, N, Mps2Board> g_loop(g_params, app::robot_id(TAUQ_STRINGIFY(TAUQ_ROBOT)), g_link, g_board);

}  // namespace

int main() {
#ifdef TAUQ_BENCH
    hal::mps2::stack_paint::paint();
#endif
    hal::init();
    hal::mps2::lockstep::serve(N);
    for (;;) {
        hal::watchdog_kick();
        const uint32_t seen = hal::mps2::systick::ticks();
        // Free-running with nothing received: sleep until an interrupt. Lockstep
        // spins: under -icount a sleeping core lets virtual time run at the host's pace.
        if (!g_loop.poll() && g_loop.timing() != app::Timing::kLockstep) hal::mps2::idle::wait(seen);
    }
}
