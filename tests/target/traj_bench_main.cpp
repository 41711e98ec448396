// Cost on the Cortex-M3 of the jerk-limited planner from any state
// (traj/state_move.hpp, Q16.16): StateMove<q16, 7>::configure over the random
// set of test_traj_state (tests/support/random_state_moves.hpp, the same
// stream), and sample() at every tick of the first moves. Each call is
// bracketed by reads of the board timer (CMSDK APB Timer0, 25 MHz); under
// QEMU -icount shift=S one instruction takes 2^S ns, so instructions =
// counts * 40 / 2^S (tests/target/bench_traj.sh converts). Instructions
// executed, not cycles. Prints over UART0 and exits 0 (1 if a plan failed).
//
// Then the plan's phases, each joint planned again outside configure() and
// summed over the joints: the minimum times (plan_state_min_time), the
// profiles of the move's final duration (plan_state_duration), and the
// sampling's precomputation (sample_in, clamp_to); the rest of configure()
// is the later ends tried for blocked durations and the joints' own
// minimum-time profiles.
#include <cstdint>

#include "app/text_out.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "support/random_state_moves.hpp"
#include "tauq/hal/hal.hpp"
#include "traj/state_move.hpp"

namespace {

using namespace tauq;
using S = fx::q16;
constexpr int kJoints = 7;
constexpr int kPlans = 1000;        // moves planned
constexpr int kSampledMoves = 100;  // of which every tick is sampled
constexpr uint32_t kRate = 1000;

traj::StateMove<S, kJoints> g_move;  // static: about 2 KB

struct Cost {
    uint32_t worst = 0, worst_at = 0;
    uint64_t sum = 0, n = 0;
    uint32_t last = 0;
    void add(uint32_t c, uint32_t at) {
        last = c;
        if (c > worst) worst = c, worst_at = at;
        sum += c, ++n;
    }
    void print(const char* what) const {
        app::put(what);
        app::put(": worst ");
        app::put_int(worst);
        app::put(" (at ");
        app::put_int(worst_at);
        app::put("), mean ");
        app::put_int(n != 0 ? static_cast<int64_t>(sum / n) : 0);
        app::put(", n ");
        app::put_int(static_cast<int64_t>(n));
        app::put("\n");
    }
};

}  // namespace

int main() {
    hal::init();
    std::mt19937_64 rng = test::random_moves_stream(kJoints);
    Cost plan, sample, min_time, duration, precompute;
    int failed = 0;
    uint32_t at_worst[3] = {};  // the phases of the worst plan
    for (int c = 0; c < kPlans; ++c) {
        traj::KinState<S> x0[kJoints], xf[kJoints];
        traj::JerkLimits<S> l[kJoints];
        for (int i = 0; i < kJoints; ++i) {
            const test::RandomJoint<S> j = test::random_joint<S>(rng);
            x0[i] = j.x0, xf[i] = j.xf, l[i] = j.l;
        }
        const uint32_t c0 = hal::mps2::apb_timer::count();
        const traj::TrajError e = g_move.configure(x0, xf, l, kRate);
        plan.add(hal::mps2::apb_timer::count() - c0, static_cast<uint32_t>(c));
        if (e != traj::TrajError::kOk) {
            ++failed;
            continue;
        }
        {
            traj::StateTiming<S> timing[kJoints];
            S longest(0);
            const uint32_t m0 = hal::mps2::apb_timer::count();
            for (int i = 0; i < kJoints; ++i) {
                (void)traj::plan_state_min_time(x0[i], xf[i], l[i], timing[i]);
                if (timing[i].duration > longest) longest = timing[i].duration;
            }
            min_time.add(hal::mps2::apb_timer::count() - m0, static_cast<uint32_t>(c));
            S common = fx::ratio<S>(g_move.duration(), kRate);
            if (common < longest) common = longest;
            static traj::StateProfile<S> p[kJoints];
            const uint32_t d0 = hal::mps2::apb_timer::count();
            for (int i = 0; i < kJoints; ++i) (void)traj::plan_state_duration(x0[i], xf[i], l[i], timing[i], common, p[i]);
            duration.add(hal::mps2::apb_timer::count() - d0, static_cast<uint32_t>(c));
            const uint32_t s0 = hal::mps2::apb_timer::count();
            for (int i = 0; i < kJoints; ++i) {
                p[i].sample_in(g_move.duration(), kRate);
                p[i].clamp_to(l[i]);
            }
            precompute.add(hal::mps2::apb_timer::count() - s0, static_cast<uint32_t>(c));
            if (plan.worst_at == static_cast<uint32_t>(c))
                at_worst[0] = min_time.last, at_worst[1] = duration.last, at_worst[2] = precompute.last;
        }
        if (c >= kSampledMoves) continue;
        for (traj::Tick k = 0; k <= g_move.duration(); ++k) {
            const uint32_t s0 = hal::mps2::apb_timer::count();
            const traj::JointSample<S, kJoints> x = g_move.sample(k);
            sample.add(hal::mps2::apb_timer::count() - s0, k);
            asm volatile("" : : "r"(&x) : "memory");  // the sample is used
        }
    }
    app::put("traj bench (timer counts, 25 MHz): StateMove<q16, 7>, random set of test_traj_state\n");
    plan.print("plan");
    min_time.print("phase min time");
    duration.print("phase duration");
    precompute.print("phase precompute");
    app::put("phase at worst plan: min time ");
    app::put_int(at_worst[0]);
    app::put(", duration ");
    app::put_int(at_worst[1]);
    app::put(", precompute ");
    app::put_int(at_worst[2]);
    app::put("\n");
    sample.print("sample per tick");
    app::put("failed plans: ");
    app::put_int(failed);
    app::put("\n");
    hal::exit(failed == 0 ? 0 : 1);
}
