// Jerk-limited moves from any state to any state (firmware/traj/state_*.hpp):
// closed forms (the velocity change, the rest-to-rest S-curve of
// traj/profile.hpp), starts outside the limits, and random moves of 1, 3 and
// 7 joints in double and Q16.16 against the long-double reference
// (tests/support/jerk_reference.hpp): the duration within 2 ticks of the
// reference's, the limits never exceeded (double: 1e-9; Q16.16: 1 LSB), the
// stretches continuous, all joints ending together on the target exactly.
//
// TAUQ_TRAJ_CASES=N sets the random cases per joint count and scalar
// (default 400 in double, 100 in Q16.16; `make traj-sweep` runs 100,000).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "support/jerk_reference.hpp"
#include "support/random_state_moves.hpp"
#include "support/traj_samples.hpp"
#include "traj/profile.hpp"
#include "traj/state_move.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::traj;
using tauq::fx::q16;
using tauq::test::from_d;
using tauq::test::RefLimits;
using tauq::test::RefState;
using tauq::test::to_d;

constexpr uint32_t kRate = 1000;
constexpr double kMaxGap = 64;  // largest jump between stretches, in units of lsb<S>()

void test_velocity_change_closed_form(void**) {
    // 0 -> 1 m/s, amax 2, j 10: ramps of 0.2 s, plateau (1 - 0.4) / 2 = 0.3 s.
    const VelocityChange<double> c = velocity_change(0.0, 0.0, 1.0, 2.0, -2.0, 10.0);
    assert_true(std::fabs(c.seg[0].t - 0.2) < 1e-12 && std::fabs(c.seg[1].t - 0.3) < 1e-12 &&
                std::fabs(c.seg[2].t - 0.2) < 1e-12);
    // No plateau: 0 -> 0.1 with amax 2, j 10: ap = sqrt(1) = 1, ramps of 0.1 s.
    const VelocityChange<double> t = velocity_change(0.0, 0.0, 0.1, 2.0, -2.0, 10.0);
    assert_true(std::fabs(t.seg[0].t - 0.1) < 1e-12 && t.seg[1].t == 0 && std::fabs(t.seg[2].t - 0.1) < 1e-12);
    // Slowing down with a0 = +1 (asymmetric amin -1): the mirrored branch, ending at v1, a = 0.
    const VelocityChange<double> d = velocity_change(1.0, 1.0, -1.0, 2.0, -1.0, 10.0);
    const KinState<double> e = after(d, KinState<double>{0, 1.0, 1.0}, 10.0);
    assert_true(std::fabs(e.v + 1.0) < 1e-12 && std::fabs(e.a) < 1e-12);
    assert_true(d.seg[0].j < 0 && d.seg[1].t > 0);
    // Start acceleration beyond amax (3 > 2): first ramped down to 2 at jmax.
    const VelocityChange<double> o = velocity_change(0.0, 3.0, 2.0, 2.0, -2.0, 10.0);
    assert_true(o.seg[0].j < 0 && std::fabs(o.seg[0].t - 0.1) < 1e-12);
    const KinState<double> oe = after(o, KinState<double>{0, 0.0, 3.0}, 10.0);
    assert_true(std::fabs(oe.v - 2.0) < 1e-12 && std::fabs(oe.a) < 1e-12);
}

// Rest to rest equals the S-curve of traj/profile.hpp (independent closed form).
void test_rest_to_rest_is_the_scurve(void**) {
    const double cases[][4] = {{2.0, 1.0, 2.0, 10.0}, {0.05, 1.0, 2.0, 10.0}, {0.3, 1.0, 2.0, 10.0},
                               {5.0, 0.5, 10.0, 20.0}, {1e-3, 3.0, 30.0, 500.0}};
    for (const auto& c : cases) {
        double tj, ta, tv;
        tauq::traj::detail::piecewise_times(c[0], Limits<double>{c[1], c[2], c[3]}, true, tj, ta, tv);
        const double t_scurve = 4 * tj + 2 * ta + tv;
        StateTiming<double> t;
        assert_int_equal(plan_state_min_time(KinState<double>{}, KinState<double>{c[0], 0, 0},
                                             symmetric_limits(c[1], c[2], c[3]), t),
                         TrajError::kOk);
        std::printf("rest to rest D=%g: %.12f s (S-curve %.12f s)\n", c[0], t.duration, t_scurve);
        assert_true(std::fabs(t.duration - t_scurve) < 1e-9);
    }
}

// Starts outside the limits are brought back: v0 = 1.5 vmax, a0 beyond amax.
void test_start_outside_limits(void**) {
    const JerkLimits<double> l = symmetric_limits(1.0, 2.0, 10.0);
    const KinState<double> starts[] = {{0, 1.5, 0}, {0, 0.5, 3.0}, {0, -1.2, -2.5}, {0, 1.5, 3.0}};
    for (const KinState<double>& x0 : starts) {
        StateMove<double, 1> m;
        const KinState<double> s[1] = {x0}, f[1] = {{1.0, 0, 0}};
        const JerkLimits<double> lim[1] = {l};
        assert_int_equal(m.configure(s, f, lim, kRate), TrajError::kOk);
        // Once back inside, the profile stays inside until the end.
        bool inside = false, left_again = false;
        double prev_a = x0.a;
        for (Tick k = 0; k <= m.duration(); ++k) {
            const KinState<double> x = m.joint_at(0, k);
            const bool in = x.v <= 1.0 + 1e-9 && x.v >= -1.0 - 1e-9 && std::fabs(x.a) <= 2.0 + 1e-9;
            if (inside && !in) left_again = true;
            inside = inside || in;
            assert_true(std::fabs(x.a - prev_a) <= 10.0 / kRate + 1e-9);  // jerk bounded throughout
            prev_a = x.a;
        }
        assert_true(inside && !left_again);
        assert_true(m.joint_at(0, m.duration()).p == 1.0);
    }
}

struct Stats {
    long cases = 0, failures = 0, unsynced = 0, phase = 0;
    long worst_ticks = -1000;        // K - ceil(reference * rate), worst case
    double worst_limit = 0;          // limit excess (units of the tolerance)
    double worst_stretch_limit = 0;  // the same at the stretches' ends (before the samples' clamp)
    double worst_gap = 0;            // discontinuity between stretches
    double plan_seconds = 0;         // wall time in StateMove::configure
};

template <typename S>
double lsb() {
    if constexpr (tauq::fx::kIsFixed<S>) {
        return 1.0 / 65536.0;
    } else {
        return 1e-9;
    }
}

// One random move of N joints: false (and a line on stdout) if any check fails.
template <typename S, int N>
bool check_case(std::mt19937_64& rng, bool sampled, Stats& st) {
    KinState<S> x0[N], xf[N];
    JerkLimits<S> l[N];
    for (int i = 0; i < N; ++i) {
        const tauq::test::RandomJoint<S> c = tauq::test::random_joint<S>(rng);
        x0[i] = c.x0, xf[i] = c.xf, l[i] = c.l;
    }
    ++st.cases;
    StateMove<S, N> m;
    const auto t0 = std::chrono::steady_clock::now();
    const TrajError e = m.configure(x0, xf, l, kRate);
    st.plan_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (e != TrajError::kOk) {
        std::printf("case %ld: %s\n", st.cases, error_name(e));
        return false;
    }
    long double ref = 0;
    for (int i = 0; i < N; ++i) {
        const RefLimits rl{to_d(l[i].vmax), to_d(l[i].vmin), to_d(l[i].amax), to_d(l[i].amin), to_d(l[i].jmax)};
        const long double t = tauq::test::ref_min_time({to_d(x0[i].p), to_d(x0[i].v), to_d(x0[i].a)},
                                                       {to_d(xf[i].p), to_d(xf[i].v), to_d(xf[i].a)}, rl, 1000);
        if (t < 0) {
            std::printf("case %ld: the reference found no profile\n", st.cases);
            return false;
        }
        ref = std::max(ref, t);
    }
    const long ref_ticks = static_cast<long>(std::ceil(static_cast<double>(ref) * kRate - 1e-6));
    const long excess = static_cast<long>(m.duration()) - ref_ticks;
    st.worst_ticks = std::max(st.worst_ticks, std::labs(excess));
    st.unsynced += m.synchronized() ? 0 : 1;
    st.phase += m.phase_synchronized() ? 1 : 0;
    bool ok = std::labs(excess) <= 2;
    if (!ok) std::printf("case %ld: %u ticks, reference %ld\n", st.cases, m.duration(), ref_ticks);
    const double tol = lsb<S>();
    for (int i = 0; i < N; ++i) {
        const StateProfile<S>& p = m.profile(i);
        const double vmax = to_d(l[i].vmax), vmin = to_d(l[i].vmin), amax = to_d(l[i].amax), amin = to_d(l[i].amin);
        const double jmax = to_d(l[i].jmax);
        // Every stretch: jerk bounded, ends on the next one's start, inside the limits (v at its extremum too).
        for (int s = 0; s < StateProfile<S>::kStretches; ++s) {
            const JerkSegment<S>& g = p.stretch(s);
            const KinState<S>& x = p.stretch_start(s);
            if (std::fabs(to_d(g.j)) > jmax || to_d(g.t) < 0) ok = false;
            const KinState<S> y = advance(x, g.j, g.t);
            const KinState<S> next = s + 1 < StateProfile<S>::kStretches ? p.stretch_start(s + 1) : xf[i];
            // The cruise's position too: its travel is vp tc (a root of the duration's residual).
            const double gap = std::max({std::fabs(to_d(y.v) - to_d(next.v)), std::fabs(to_d(y.a) - to_d(next.a)),
                                         std::fabs(to_d(y.p) - to_d(next.p))});
            st.worst_gap = std::max(st.worst_gap, gap / tol);
            if (gap > kMaxGap * tol) ok = false;
            double vx = std::max(to_d(x.v), to_d(y.v)), vn = std::min(to_d(x.v), to_d(y.v));
            const double ax = to_d(x.a), jx = to_d(g.j);
            if (jx != 0 && ax / jx < 0 && -ax / jx < to_d(g.t)) {  // a crosses zero inside: v extremum
                const double tz = -ax / jx, vz = to_d(x.v) + ax * tz + jx * tz * tz / 2;
                vx = std::max(vx, vz), vn = std::min(vn, vz);
            }
            const double excess_l = std::max({vx - vmax, vmin - vn, std::max(to_d(x.a), to_d(y.a)) - amax,
                                              amin - std::min(to_d(x.a), to_d(y.a))});
            // Fixed point: the stretches' own states may pass a limit by the rounding of their
            // durations; the samples are clamped (checked below).
            st.worst_stretch_limit = std::max(st.worst_stretch_limit, excess_l / tol);
            if (excess_l > tol && !tauq::fx::kIsFixed<S>) ok = false;
        }
        // Ends on the target exactly, on the common last tick.
        // (a blocked joint: on its own end, between ticks).
        const KinState<S> last = m.ends_on_tick(i) ? m.joint_at(i, m.duration()) : p.at(p.duration());
        if (!(last.p == xf[i].p && last.v == xf[i].v && last.a == xf[i].a)) ok = false;
        if (sampled) {
            double prev_a = to_d(m.joint_at(i, 0).a);
            for (Tick k = 1; k <= m.duration(); ++k) {
                const KinState<S> x = m.joint_at(i, k);
                const double a = to_d(x.a);
                const double over = std::max({to_d(x.v) - vmax, vmin - to_d(x.v), a - amax, amin - a});
                st.worst_limit = std::max(st.worst_limit, over / tol);
                if (std::fabs(a - prev_a) > jmax / kRate + 2 * tol || over > tol) {
                    if (ok)
                        std::printf("case %ld joint %d tick %u: a %.6f after %.6f (jerk step %.6f), v %.6f\n", st.cases,
                                    i, k, a, prev_a, jmax / kRate, to_d(x.v));
                    ok = false;
                }
                prev_a = a;
            }
        }
        if (!ok) {
            std::printf("case %ld joint %d: limit or continuity check failed\n", st.cases, i);
            break;
        }
    }
    return ok;
}

// Random cases per joint count: TAUQ_TRAJ_CASES, or `fallback` (a few seconds in make test).
long case_count(long fallback) {
    const char* env = std::getenv("TAUQ_TRAJ_CASES");
    return env != nullptr ? std::max(1L, std::atol(env)) : fallback;
}

template <typename S, int N>
void random_moves(const char* scalar, long cases) {
    std::mt19937_64 rng = tauq::test::random_moves_stream(N);
    Stats st;
    for (long c = 0; c < cases; ++c)
        if (!check_case<S, N>(rng, c < 50, st)) ++st.failures;
    const char* unit = tauq::fx::kIsFixed<S> ? "LSB" : "x 1e-9";
    std::printf("%s, %d joint(s), %ld random cases: %ld failing; duration vs reference within %ld ticks; "
                "samples beyond a limit by at most %.2f %s (stretch ends %.2f); largest gap between stretches "
                "%.3g %s; %ld unsynchronised, %ld phase-synchronised; %.1f us per plan (host)\n",
                scalar, N, st.cases, st.failures, st.worst_ticks, st.worst_limit, unit, st.worst_stretch_limit,
                st.worst_gap, unit, st.unsynced, st.phase, 1e6 * st.plan_seconds / static_cast<double>(st.cases));
    assert_int_equal(st.failures, 0);
}

void test_random_double(void**) {
    const long n = case_count(400);
    random_moves<double, 1>("double", n);
    random_moves<double, 3>("double", n);
    random_moves<double, 7>("double", n);
}

void test_random_q16(void**) {
    const long n = case_count(100);
    random_moves<q16, 1>("Q16.16", n);
    random_moves<q16, 3>("Q16.16", n);
    random_moves<q16, 7>("Q16.16", n);
}

void test_invalid(void**) {
    StateTiming<double> t;
    const KinState<double> x0{}, xf{1, 0, 0};
    assert_int_equal(plan_state_min_time(x0, xf, symmetric_limits(0.0, 1.0, 1.0), t), TrajError::kBadLimit);
    assert_int_equal(plan_state_min_time(x0, xf, JerkLimits<double>{1, 0, 1, -1, 1}, t), TrajError::kBadLimit);
    assert_int_equal(plan_state_min_time(x0, KinState<double>{1, 2.0, 0}, symmetric_limits(1.0, 1.0, 1.0), t),
                     TrajError::kBadTarget);
    assert_int_equal(plan_state_min_time(x0, KinState<double>{NAN, 0, 0}, symmetric_limits(1.0, 1.0, 1.0), t),
                     TrajError::kNotFinite);
    StateMove<double, 1> m;
    const KinState<double> s[1] = {x0}, f[1] = {xf};
    const JerkLimits<double> l[1] = {symmetric_limits(1.0, 1.0, 1.0)};
    assert_int_equal(m.configure(s, f, l, 0), TrajError::kBadRate);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_velocity_change_closed_form), cmocka_unit_test(test_rest_to_rest_is_the_scurve),
        cmocka_unit_test(test_start_outside_limits),        cmocka_unit_test(test_random_double),
        cmocka_unit_test(test_random_q16),                  cmocka_unit_test(test_invalid),
    };
    return cmocka_run_group_tests_name("traj: jerk-limited moves from any state", tests, nullptr, nullptr);
}
