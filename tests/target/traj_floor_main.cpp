// The cost floor of issue 25's 7-joint plan on the Cortex-M3 (Q16.16): what
// 30,000 instructions can buy. A separate image from traj_bench_main.cpp, so
// that instantiating the planner's parts here does not move -Os's inlining
// of the plan measured there. Over the joints of the same random set
// (tests/support/random_state_moves.hpp):
//   - the first wave's rest-to-rest S-curve, JointMove<q16, 7>::configure at
//     minimum time over the same travels and limits (vmax, amax, jmax);
//   - the primitives: fx::sqrt, fx::divide, one ChangeStart, one
//     velocity_change, one shape() (two changes and their distance), one
//     distance probe, StateProfile::configure, stretch_polynomial,
//     sample_in, clamp_to, and a joint's minimum time and duration profile.
// Each call between two reads of the board timer, the empty bracket's mean
// subtracted; QEMU -icount shift=S, instructions = counts * 40 / 2^S
// (tests/target/bench_traj.sh converts). Counts are whole timer periods
// (10 instructions at S = 2): a mean over many calls resolves an instruction
// or two, a worst case +-10.
#include <cstdint>

#include "app/text_out.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "support/random_state_moves.hpp"
#include "tauq/hal/hal.hpp"
#include "traj/joint_move.hpp"
#include "traj/state_move.hpp"

namespace {

using namespace tauq;
using S = fx::q16;
constexpr int kJoints = 7;
constexpr int kMoves = 200;  // 1,400 joints
constexpr uint32_t kRate = 1000;

struct Cost {
    uint32_t worst = 0;
    uint64_t sum = 0, n = 0;
    void add(uint32_t c) {
        if (c > worst) worst = c;
        sum += c, ++n;
    }
};

uint32_t g_overhead_x16 = 0;  // the empty bracket's mean, in 1/16 counts

// A line "floor NAME: worst W, mean M16, n N" (M16: 1/16 counts, the bracket subtracted).
void print(const char* what, const Cost& c, bool subtract = true) {
    const uint32_t off16 = subtract ? g_overhead_x16 : 0;
    const uint64_t mean16 = c.n != 0 ? (c.sum * 16) / c.n : 0;
    app::put("floor ");
    app::put(what);
    app::put(": worst ");
    app::put_int(static_cast<int64_t>(c.worst) - static_cast<int64_t>(off16 / 16));
    app::put(", mean16 ");
    app::put_int(static_cast<int64_t>(mean16) - static_cast<int64_t>(off16));
    app::put(", n ");
    app::put_int(static_cast<int64_t>(c.n));
    app::put("\n");
}

template <typename T>
inline void keep(const T& x) {
    asm volatile("" : : "r"(&x) : "memory");
}

template <typename F>
inline void timed(Cost& c, F f) {
    const uint32_t c0 = hal::mps2::apb_timer::count();
    f();
    c.add(hal::mps2::apb_timer::count() - c0);
}

struct Joint {
    traj::KinState<S> x0, xf;
    traj::JerkLimits<S> l;
};
Joint g_joints[kMoves][kJoints];
traj::JointMove<S, kJoints> g_rest;
traj::StateProfile<S> g_profile;

}  // namespace

int main() {
    hal::init();
    std::mt19937_64 rng = test::random_moves_stream(kJoints);
    for (auto& move : g_joints)
        for (Joint& j : move) {
            const test::RandomJoint<S> r = test::random_joint<S>(rng);
            j = {r.x0, r.xf, r.l};
        }
    std::mt19937_64 pick(0x25f100);
    std::uniform_int_distribution<int32_t> fraction(0, (int32_t{1} << S::kFracBits) - 1);
    Cost empty, rest, sqrt_c, divide_c, start_c, change_c, shape_c, probe_c, configure_c, poly_c, sample_in_c,
        clamp_c, precompute_c, min_time_c, duration_c;
    for (int k = 0; k < 4096; ++k) timed(empty, [] { asm volatile("" ::: "memory"); });
    g_overhead_x16 = static_cast<uint32_t>((empty.sum * 16) / empty.n);
    for (int m = 0; m < kMoves; ++m) {
        // The rest-to-rest S-curve of the first wave over the same travels, under vmax, amax, jmax.
        model::VecN<S, kJoints> q0, q1;
        traj::JointLimits<S, kJoints> lim;
        for (int i = 0; i < kJoints; ++i) {
            const Joint& j = g_joints[m][i];
            q0(i) = j.x0.p, q1(i) = j.xf.p;
            lim.v[i] = j.l.vmax, lim.a[i] = j.l.amax, lim.j[i] = j.l.jmax;
        }
        timed(rest, [&] { keep(g_rest.configure(q0, q1, lim, traj::ProfileKind::kSCurve, kRate)); });
        for (int i = 0; i < kJoints; ++i) {
            const Joint& j = g_joints[m][i];
            const traj::JerkLimits<S>& l = j.l;
            // fx::sqrt of a squared peak acceleration (0..400 rad^2/s^4), fx::divide of an
            // acceleration by a jerk.
            const S x = S::from_raw(static_cast<int32_t>(pick() % (400u << 16)));
            timed(sqrt_c, [&] { keep(fx::sqrt(x)); });
            const S num = l.amax, den = l.jmax;
            timed(divide_c, [&] { keep(fx::divide(num, den)); });
            traj::ChangeStart<S> cs;
            timed(start_c, [&] { cs = traj::change_start(j.x0.v, j.x0.a, l.amax, l.amin, l.jmax); });
            keep(cs);
            const S vp = l.vmin + S::from_raw(static_cast<int32_t>(
                                      (int64_t{S(l.vmax - l.vmin).raw()} * fraction(pick)) >> S::kFracBits));
            traj::VelocityChange<S> vc;
            timed(change_c, [&] { vc = traj::velocity_change(cs, vp); });
            keep(vc);
            const traj::detail::ShapeStarts<S> starts = traj::detail::shape_starts(j.x0, j.xf, l);
            traj::detail::Shape<S> sh;
            timed(shape_c, [&] { sh = traj::detail::shape(starts, j.x0, j.xf, vp); });
            keep(sh);
            const S d = j.xf.p - j.x0.p;
            timed(probe_c, [&] { keep(traj::detail::distance_probe(sh, vp, d, l.jmax)); });
            // A joint's phases as StateMove::configure runs them (the duration at the minimum's tick).
            traj::StateTiming<S> t;
            traj::TrajError e = traj::TrajError::kOk;
            timed(min_time_c, [&] { e = traj::plan_state_min_time(j.x0, j.xf, l, t); });
            if (e != traj::TrajError::kOk) continue;
            int64_t ticks = 0;
            if (!traj::detail::to_ticks(t.duration, kRate, ticks)) continue;
            S duration = fx::ratio<S>(ticks, kRate);
            if (duration < t.duration) duration = t.duration;
            timed(duration_c, [&] { e = traj::plan_state_duration(j.x0, j.xf, l, t, duration, g_profile); });
            if (e != traj::TrajError::kOk) continue;
            // The profile itself from its changes, then the sampling's precomputation.
            const traj::detail::Shape<S> at = traj::detail::shape(starts, j.x0, j.xf, g_profile.cruise_velocity());
            const S tc = g_profile.stretch(traj::StateProfile<S>::kCruise).t;
            timed(configure_c, [&] { g_profile.configure(j.x0, at.a, g_profile.cruise_velocity(), tc, at.b_rev, j.xf, l.jmax); });
            for (int s = 0; s < traj::StateProfile<S>::kStretches; ++s) {
                if (s == traj::StateProfile<S>::kCruise) continue;
                const traj::KinState<S>& from = g_profile.stretch_start(s);
                const traj::JerkSegment<S>& seg = g_profile.stretch(s);
                timed(poly_c, [&] { keep(traj::stretch_polynomial(from, seg.j, seg.t)); });
            }
            const uint32_t n = static_cast<uint32_t>(ticks);
            timed(sample_in_c, [&] { g_profile.sample_in(n, kRate); });
            timed(clamp_c, [&] { g_profile.clamp_to(l); });
            timed(precompute_c, [&] {
                g_profile.sample_in(n, kRate);
                g_profile.clamp_to(l);
            });
        }
    }
    app::put("traj floor (timer counts, 25 MHz; mean16 in 1/16 counts, the empty bracket subtracted)\n");
    print("bracket (not subtracted)", empty, false);
    print("rest-to-rest 7-joint plan (JointMove)", rest);
    print("fx::sqrt", sqrt_c);
    print("fx::divide", divide_c);
    print("change_start", start_c);
    print("velocity_change", change_c);
    print("shape (2 changes, d and t)", shape_c);
    print("distance_probe", probe_c);
    print("joint min time", min_time_c);
    print("joint duration profile", duration_c);
    print("StateProfile::configure", configure_c);
    print("stretch_polynomial", poly_c);
    print("sample_in", sample_in_c);
    print("clamp_to", clamp_c);
    print("sample_in + clamp_to", precompute_c);
    hal::exit(0);
}
