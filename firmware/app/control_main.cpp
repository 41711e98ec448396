// Entry point of the per-robot control image (processor-in-the-loop): the
// wiring of the control loop (app/control_loop.hpp), which the SIL session
// runs too, to the robot's table and to a board. The board is chosen at build
// time: TAUQ_BOARD_HEADER names its header (app/boards/<board>.hpp), which
// provides boards::ControlBoard<N> (the loop's Board: lockstep mailbox, tick
// timing against the control period -- the deadline monitor --, watchdog,
// the free-running SysTick and idle sleep, and in bench images the painted
// stack). Under QEMU -icount the clock is instruction-driven, so the
// deadline is deterministic.
//
// Built once per robot and board with TAUQ_ROBOT=<name> (the namespace of
// its generated table robots/<name>.gen.hpp) and TAUQ_BOARD_HEADER.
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
#include "model/params_convert.hpp"

#ifndef TAUQ_SCALAR
#include "model/number_format.hpp"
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

#ifndef TAUQ_BOARD_HEADER
#error "build with -DTAUQ_BOARD_HEADER='\"app/boards/<board>.hpp\"'"
#endif
#include TAUQ_BOARD_HEADER

#include "app/control_loop.hpp"
#include "app/robot_id.hpp"
#include "cortex-m/lockstep.hpp"
#include "proto/endpoint.hpp"
#include "tauq/hal/hal.hpp"
#ifdef TAUQ_BENCH
#include "cortex-m/stack_paint.hpp"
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

using Board = app::boards::ControlBoard<N>;

// Static, not on the stack: the endpoint's buffers and the application are
// the image's largest objects.
proto::Endpoint g_link;
Board g_board;
app::ControlLoop<Scalar, N, Board> g_loop(g_params, app::robot_id(TAUQ_STRINGIFY(TAUQ_ROBOT)), g_link, g_board);

}  // namespace

int main() {
#ifdef TAUQ_BENCH
    hal::cortex_m::stack_paint::paint();
#endif
    hal::init();
    hal::cortex_m::lockstep::serve(N);
    for (;;) {
        hal::watchdog_kick();
        const uint32_t seen = g_board.timer_periods();
        // Free-running with nothing received: sleep until an interrupt. Lockstep
        // spins: under -icount a sleeping core lets virtual time run at the host's pace.
        if (!g_loop.poll() && g_loop.timing() != app::Timing::kLockstep) g_board.idle(seen);
    }
}
