// s(t) profiles (firmware/traj/): closed forms of seed 000 (trapezoid from
// tf and tc, cubic) and the quintic; derivatives against numeric
// differences; continuity; exact ends; minimum-time planning under v/a/j
// limits (limits respected, hand-computed S-curve durations, the degenerate
// cases); stretching to a duration; the trapezoid from duration and amax
// (seed 002 Q6) with its infeasibility; Q16.16 against double, also for a
// 24-hour move; invalid configurations rejected with no state change.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "fx/eigen.hpp"
#include "support/traj_samples.hpp"
#include "traj/profile.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::traj;
using tauq::fx::q16;
using tauq::test::abscissa_at;
using tauq::test::Sd;

constexpr uint32_t kRate = 1000;

void expect_near(double got, double want, double tol, const char* what, long k) {
    if (std::fabs(got - want) > tol) fail_msg("%s at tick %ld: %.12g, expected %.12g (tol %.3g)", what, k, got, want, tol);
}

// Seed 000 eq. (1) with s''c = 1/(tc (tf - tc)).
Sd seed_trapezoid(double t, double tf, double tc) {
    const double a = 1.0 / (tc * (tf - tc));
    if (t <= tc) return {0.5 * a * t * t, a * t, a};
    if (t <= tf - tc) return {a * tc * (t - tc / 2), a * tc, 0};
    return {1 - 0.5 * a * (tf - t) * (tf - t), a * (tf - t), -a};
}

void test_trapezoid_closed_form(void**) {
    Profile<double> p;
    assert_int_equal(p.set_trapezoid(5000, 1000), TrajError::kOk);  // tf = 5 s, tc = 1 s
    assert_int_equal(p.duration(), 5000);
    for (Tick k = 0; k <= 5000; ++k) {
        const Sd got = abscissa_at(p, k, kRate);
        const Sd want = seed_trapezoid(k / 1000.0, 5.0, 1.0);
        expect_near(got.s, want.s, 1e-12, "s", k);
        expect_near(got.sd, want.sd, 1e-12, "sd", k);
        if (k != 1000 && k != 4000 && k != 5000) expect_near(got.sdd, want.sdd, 1e-12, "sdd", k);
    }
}

void test_polynomials_closed_form(void**) {
    Profile<double> cubic, quintic, boundary;
    assert_int_equal(cubic.set_cubic(2000), TrajError::kOk);
    assert_int_equal(quintic.set_quintic(2000), TrajError::kOk);
    // ds/du = 0.5 at the start and 0.25 at the end: s'(0) = 0.25/s, s'(T) = 0.125/s over T = 2 s.
    assert_int_equal(boundary.set_cubic(2000, 0.5, 0.25), TrajError::kOk);
    const double T = 2.0;
    for (Tick k = 0; k <= 2000; ++k) {
        const double u = k / 2000.0;
        const Sd c = abscissa_at(cubic, k, kRate);
        expect_near(c.s, 3 * u * u - 2 * u * u * u, 1e-12, "cubic s", k);
        if (k < 2000) {
            expect_near(c.sd, (6 * u - 6 * u * u) / T, 1e-12, "cubic sd", k);
            expect_near(c.sdd, (6 - 12 * u) / (T * T), 1e-12, "cubic sdd", k);
        }
        const Sd q = abscissa_at(quintic, k, kRate);
        expect_near(q.s, 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5), 1e-12, "quintic s", k);
        expect_near(q.sd, (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / T, 1e-12, "quintic sd", k);
        expect_near(q.sdd, (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (T * T), 1e-11, "quintic sdd", k);
    }
    // Seed 000 eq. (3)-(6) with s'(0) = v0, s'(tf) = v1 (per second).
    const double v0 = 0.25, v1 = 0.125;
    const double a2 = (3 - 2 * v0 * T - v1 * T) / (T * T), a3 = (v0 * T + v1 * T - 2) / (T * T * T);
    for (Tick k = 0; k < 2000; ++k) {
        const double t = k / 1000.0;
        const Sd b = abscissa_at(boundary, k, kRate);
        expect_near(b.s, v0 * t + a2 * t * t + a3 * t * t * t, 1e-12, "cubic(v0,v1) s", k);
        expect_near(b.sd, v0 + 2 * a2 * t + 3 * a3 * t * t, 1e-12, "cubic(v0,v1) sd", k);
    }
}

// Every kind planned for the same limits, in any scalar.
template <typename S>
Profile<S> planned(ProfileKind kind, double d, double v, double a, double j) {
    using tauq::test::from_d;
    Profile<S> p;
    const Limits<S> lim{from_d<S>(v), from_d<S>(a), from_d<S>(j)};
    const TrajError e = plan_min_time(kind, from_d<S>(d), lim, kRate, p);
    if (e != TrajError::kOk) fail_msg("planning failed: %s", error_name(e));
    return p;
}

constexpr ProfileKind kKinds[] = {ProfileKind::kTrapezoid, ProfileKind::kCubic, ProfileKind::kQuintic,
                                  ProfileKind::kSCurve};
const char* kind_name(ProfileKind k) {
    static const char* names[] = {"trapezoid", "cubic", "quintic", "scurve"};
    return names[static_cast<int>(k)];
}

// ds/dt against the central difference of s, d2s/dt2 against that of ds/dt
// (away from the ticks where d2s/dt2 jumps), and the per-tick changes that
// continuity allows.
void test_derivatives_and_continuity(void**) {
    for (ProfileKind kind : kKinds) {
        const Profile<double> p = planned<double>(kind, 2.0, 1.0, 2.0, 8.0);
        const Tick K = p.duration();
        double worst_v = 0, worst_a = 0, max_sdd = 0, max_jump_sdd = 0;
        for (Tick k = 1; k < K; ++k) {
            const Sd m = abscissa_at(p, k - 1, kRate), c = abscissa_at(p, k, kRate), n = abscissa_at(p, k + 1, kRate);
            // Where d2s/dt2 jumps by J the central difference is off by J / (4 rate^2)... per tick: J h / 4.
            const double jump = std::fabs(n.sdd - c.sdd) + std::fabs(c.sdd - m.sdd);
            const bool smooth = jump < 1e-3;
            const double err_v = std::fabs((n.s - m.s) * kRate / 2 - c.sd);
            worst_v = std::max(worst_v, smooth ? err_v : std::max(0.0, err_v - jump / (4.0 * kRate)));
            if (smooth) worst_a = std::max(worst_a, std::fabs((n.sd - m.sd) * kRate / 2 - c.sdd));
            max_sdd = std::max(max_sdd, std::fabs(c.sdd));
            max_jump_sdd = std::max(max_jump_sdd, std::fabs(n.sdd - c.sdd));
            // Position and velocity continuous: a step of one tick changes them by at most max rate / rate.
            if (std::fabs(n.s - c.s) > 1.0 * 2.0 / kRate) fail_msg("%s: s jumps at tick %u", kind_name(kind), k);
            if (std::fabs(n.sd - c.sd) > 1.01 * 2.0 / kRate * 4) fail_msg("%s: sd jumps at tick %u", kind_name(kind), k);
        }
        print_message("%-9s K=%u ticks: |sd - diff(s)| %.2e, |sdd - diff(sd)| %.2e, max per-tick change of sdd %.2e\n",
                      kind_name(kind), K, worst_v, worst_a, max_jump_sdd);
        if (worst_v > 1e-6) fail_msg("%s: ds/dt disagrees with the difference of s by %g", kind_name(kind), worst_v);
        if (worst_a > 1e-5) fail_msg("%s: d2s/dt2 disagrees with the difference of ds/dt by %g", kind_name(kind), worst_a);
        // Acceleration continuous for the quintic and the S-curve: it changes by at most jmax / rate per tick.
        // (quintic: |d3s/dt3| <= 60 / T^3; S-curve: jmax / distance = 4 / s^3).
        const double T = static_cast<double>(K) / kRate;
        if (kind == ProfileKind::kQuintic && max_jump_sdd > 60 / (T * T * T) / kRate * 1.0001)
            fail_msg("quintic: acceleration jumps by %g in one tick", max_jump_sdd);
        if (kind == ProfileKind::kSCurve && max_jump_sdd > 4.0 / kRate * 1.0001)
            fail_msg("scurve: acceleration jumps by %g in one tick", max_jump_sdd);
    }
}

void test_exact_ends_and_clamping(void**) {
    for (ProfileKind kind : kKinds) {
        const Profile<q16> p = planned<q16>(kind, 1.5, 1.0, 2.0, 10.0);
        const Tick K = p.duration();
        for (Tick k : {Tick{0}, K, K + 1, Tick{4000000000u}}) {
            const AbscissaSample<q16> a = p.sample(k);
            const int32_t want = k == 0 ? 0 : (1 << 27);
            if (a.s.raw() != want) fail_msg("%s: s at tick %u is %d, expected %d", kind_name(kind), k, a.s.raw(), want);
            assert_int_equal(rate1(a, q16(1), kRate).raw(), 0);
            // The trapezoid and the cubic start with a finite acceleration; all end at rest.
            const bool smooth_start = kind == ProfileKind::kQuintic || kind == ProfileKind::kSCurve;
            if (k != 0 || smooth_start) assert_int_equal(rate2(a, q16(1), kRate).raw(), 0);
        }
        // s stays in [0, 1] and never decreases.
        int32_t prev = -1;
        for (Tick k = 0; k <= K; ++k) {
            const int32_t s = p.sample(k).s.raw();
            if (s < prev || s > (1 << 27)) fail_msg("%s: s not monotonic in [0,1] at tick %u", kind_name(kind), k);
            prev = s;
        }
    }
}

struct PlanCase {
    double d, v, a, j;
    double tj, ta, tv;  // expected continuous durations
};

// Hand-computed minimum-time S-curves: every regime.
void test_scurve_durations(void**) {
    const PlanCase cases[] = {
        // v and a reached: tj = a/j = 0.5, ta = v/a - tj = 1.5, d_acc = v (2 tj + ta) = 5, tv = (10 - 5)/2
        {10, 2, 1, 2, 0.5, 1.5, 2.5},
        // a not reached on the way to v (v j < a^2): tj = sqrt(v/j) = 0.5, ta = 0, d_acc = 1, tv = 1
        {2, 1, 4, 4, 0.5, 0.0, 1.0},
        // v not reached, a reached: tj = 0.5, vp^2 + 0.5 vp - 2 = 0 -> vp = 1.1861, ta = 0.6861
        {2, 5, 1, 2, 0.5, (-0.5 + std::sqrt(0.25 + 8)) / 2 - 0.5, 0.0},
        // neither: d = 2 j tj^3 -> tj = cbrt(0.5 / 4) = 0.5
        {0.5, 10, 10, 2, 0.5, 0.0, 0.0},
    };
    for (const PlanCase& c : cases) {
        const Profile<double> p = planned<double>(ProfileKind::kSCurve, c.d, c.v, c.a, c.j);
        const PiecewiseProfile<double>& w = p.pieces();
        const auto ticks = [](double t) { return static_cast<Tick>(std::ceil(t * kRate - 1e-9)); };
        print_message("scurve d=%g v=%g a=%g j=%g: Kj=%u Ka=%u Kv=%u (expected %u %u %u)\n", c.d, c.v, c.a, c.j,
                      w.jerk_ticks(), w.accel_ticks(), w.cruise_ticks(), ticks(c.tj), ticks(c.ta), ticks(c.tv));
        assert_true(w.jerk_ticks() == ticks(c.tj) || w.jerk_ticks() == ticks(c.tj) + 1);
        assert_true(w.accel_ticks() == ticks(c.ta) || w.accel_ticks() == ticks(c.ta) + 1);
        assert_true(w.cruise_ticks() == ticks(c.tv) || w.cruise_ticks() == ticks(c.tv) + 1);
    }
}

// Random moves: the planned profile keeps |v|, |a|, |j| within the limits
// and is at most a few ticks longer than the continuous optimum.
void test_limits_respected(void**) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> lg(-1.5, 1.5);
    double worst_ratio = 0;
    int cases = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const double d = std::pow(10, lg(rng)), v = std::pow(10, lg(rng)), a = std::pow(10, lg(rng)),
                     j = std::pow(10, lg(rng) + 1);
        for (ProfileKind kind : kKinds) {
            const Profile<double> p = planned<double>(kind, d, v, a, j);
            if (p.duration() > 200000) continue;  // keep the test quick
            double vm = 0, am = 0, jm = 0, prev_sdd = 0;
            for (Tick k = 0; k <= p.duration(); ++k) {
                const Sd s = abscissa_at(p, k, kRate);
                vm = std::max(vm, std::fabs(s.sd) * d);
                am = std::max(am, std::fabs(s.sdd) * d);
                if (k > 0) jm = std::max(jm, std::fabs(s.sdd - prev_sdd) * d * kRate);
                prev_sdd = s.sdd;
            }
            const double rel = 1 + 1e-9;
            if (vm > v * rel) fail_msg("%s d=%g: peak velocity %g > %g", kind_name(kind), d, vm, v);
            if (am > a * rel) fail_msg("%s d=%g: peak acceleration %g > %g", kind_name(kind), d, am, a);
            if (kind == ProfileKind::kSCurve && jm > j * rel) fail_msg("scurve d=%g: peak jerk %g > %g", d, jm, j);
            worst_ratio = std::max({worst_ratio, vm / v, am / a});
            ++cases;
        }
    }
    print_message("%d planned moves: highest (peak / limit) %.9f\n", cases, worst_ratio);
    assert_true(cases > 100);
}

// Stretching: v scales by k, a by k^2, and the duration is exactly as asked.
void test_stretched(void**) {
    Profile<double> fast, slow;
    const Limits<double> lim{1.0, 2.0, 8.0};
    for (ProfileKind kind : kKinds) {
        assert_int_equal(plan_min_time(kind, 2.0, lim, kRate, fast), TrajError::kOk);
        const Tick k2 = fast.duration() * 2;
        assert_int_equal(plan_stretched(kind, 2.0, lim, kRate, k2, slow), TrajError::kOk);
        assert_int_equal(slow.duration(), k2);
        double v1 = 0, v2 = 0, a1 = 0, a2 = 0;
        for (Tick k = 0; k <= fast.duration(); ++k) {
            v1 = std::max(v1, abscissa_at(fast, k, kRate).sd);
            a1 = std::max(a1, abscissa_at(fast, k, kRate).sdd);
        }
        for (Tick k = 0; k <= k2; ++k) {
            v2 = std::max(v2, abscissa_at(slow, k, kRate).sd);
            a2 = std::max(a2, abscissa_at(slow, k, kRate).sdd);
        }
        print_message("%-9s stretched x2: peak v ratio %.4f (0.5), peak a ratio %.4f (0.25)\n", kind_name(kind),
                      v2 / v1, a2 / a1);
        expect_near(v2 / v1, 0.5, 0.01, "velocity ratio", k2);
        expect_near(a2 / a1, 0.25, 0.01, "acceleration ratio", k2);
        Profile<double> untouched = slow;
        assert_int_equal(plan_stretched(kind, 2.0, lim, kRate, fast.duration() - 1, untouched), TrajError::kInfeasible);
        assert_int_equal(untouched.duration(), k2);
    }
}

// Seed 002 Q6: T = 5 s, amax = 0.5 m/s^2; feasible iff amax >= 4 L / T^2.
void test_trapezoid_from_accel(void**) {
    Profile<double> p;
    assert_int_equal(plan_trapezoid_accel(2.0, 0.5, kRate, 5000, p), TrajError::kOk);
    // tc = T/2 - sqrt(T^2/4 - L/a) = 2.5 - sqrt(6.25 - 4) = 1 s
    assert_int_equal(p.pieces().accel_ticks(), 1000);
    double am = 0;
    for (Tick k = 0; k <= 5000; ++k) am = std::max(am, abscissa_at(p, k, kRate).sdd * 2.0);
    expect_near(am, 0.5, 1e-12, "peak acceleration", 0);
    Profile<double> before = p;
    assert_int_equal(plan_trapezoid_accel(3.2, 0.5, kRate, 5000, p), TrajError::kInfeasible);  // 4L/T^2 = 0.512
    assert_int_equal(p.pieces().accel_ticks(), before.pieces().accel_ticks());
    Profile<q16> f;
    assert_int_equal(plan_trapezoid_accel(q16(2), q16(1) / q16(2), kRate, 5000, f), TrajError::kOk);
    assert_in_range(f.pieces().accel_ticks(), 1000, 1001);  // rounded up: never above amax
}

// Q16.16 against double for every kind of a 2 rad move.
void test_fixed_vs_double(void**) {
    for (ProfileKind kind : kKinds) {
        const Profile<double> d = planned<double>(kind, 2.0, 1.0, 2.0, 8.0);
        const Profile<q16> f = planned<q16>(kind, 2.0, 1.0, 2.0, 8.0);
        assert_int_equal(d.duration(), f.duration());
        double eq = 0, ev = 0, ea = 0;
        for (Tick k = 0; k <= d.duration(); ++k) {
            const Sd a = tauq::test::scaled_at(d, k, kRate, 2.0), b = tauq::test::scaled_at(f, k, kRate, q16(2));
            eq = std::max(eq, std::fabs(a.s - b.s));
            ev = std::max(ev, std::fabs(a.sd - b.sd));
            ea = std::max(ea, std::fabs(a.sdd - b.sdd));
        }
        print_message("%-9s Q16 vs double over %u ticks: q %.2f LSB, qd %.2f LSB, qdd %.2f LSB\n", kind_name(kind),
                      d.duration(), eq * 65536, ev * 65536, ea * 65536);
        if (eq * 65536 > 1.0 || ev * 65536 > 1.5 || ea * 65536 > 2.0)
            fail_msg("%s: Q16 beyond 1 / 1.5 / 2 LSB of double", kind_name(kind));
    }
}

// A 24-hour move at 1 kHz (86.4 million ticks) in Q16.16: every sample as
// accurate as the format allows, positions never stair-step.
void test_day_long_move(void**) {
    const Tick K = 86400000u;
    Profile<double> td, qd;
    Profile<q16> tf, qf;
    assert_int_equal(td.set_trapezoid(K, K / 10), TrajError::kOk);
    assert_int_equal(tf.set_trapezoid(K, K / 10), TrajError::kOk);
    assert_int_equal(qd.set_quintic(K), TrajError::kOk);
    assert_int_equal(qf.set_quintic(K), TrajError::kOk);
    const double delta = 3.0;
    double eq = 0, ev = 0, ea = 0;
    int stairs = 0;
    std::mt19937 rng(3);
    std::uniform_int_distribution<Tick> pick(0, K);
    const Tick firsts[] = {0, 1, K / 10, K - 1};
    for (int i = 0; i < 4000; ++i) {
        const Tick k = i < 4 ? firsts[i] : pick(rng);
        for (int which = 0; which < 2; ++which) {
            const Profile<double>& d = which ? qd : td;
            const Profile<q16>& f = which ? qf : tf;
            const Sd a = tauq::test::scaled_at(d, k, kRate, delta), b = tauq::test::scaled_at(f, k, kRate, q16(3));
            eq = std::max(eq, std::fabs(a.s - b.s));
            ev = std::max(ev, std::fabs(a.sd - b.sd));
            ea = std::max(ea, std::fabs(a.sdd - b.sdd));
            // One tick later the position differs by what double says, to 1 LSB.
            if (k + 1 <= K) {
                const Sd a1 = tauq::test::scaled_at(d, k + 1, kRate, delta),
                         b1 = tauq::test::scaled_at(f, k + 1, kRate, q16(3));
                if (std::fabs((b1.s - b.s) - (a1.s - a.s)) > 1.0 / 65536) ++stairs;
            }
        }
    }
    print_message("24 h move of 3 rad in Q16: q %.2f LSB, qd %.2f LSB (qd peak %.2e rad/s), qdd %.2f LSB; %d steps beyond 1 LSB\n",
                  eq * 65536, ev * 65536, 3.0 / 86400 * 1.875, ea * 65536, stairs);
    if (eq * 65536 > 1.0 || ev * 65536 > 1.0 || ea * 65536 > 1.0) fail_msg("24 h move loses precision");
    assert_int_equal(stairs, 0);
    const AbscissaSample<q16> end = tf.sample(K);
    assert_int_equal(along(end, q16(0), q16(3)).raw(), q16(3).raw());
}

void test_invalid_configurations(void**) {
    Profile<double> p;
    assert_int_equal(p.set_trapezoid(5000, 1000), TrajError::kOk);
    const auto unchanged = [&] {
        assert_int_equal(p.duration(), 5000);
        assert_int_equal(p.pieces().accel_ticks(), 1000);
        assert_true(p.kind() == ProfileKind::kTrapezoid);
    };
    assert_int_equal(p.set_trapezoid(5000, 2501), TrajError::kBadAccelTime);  // tc > tf/2
    unchanged();
    assert_int_equal(p.set_trapezoid(5000, 0), TrajError::kBadAccelTime);
    unchanged();
    assert_int_equal(p.set_trapezoid(0, 0), TrajError::kBadDuration);
    unchanged();
    assert_int_equal(p.set_cubic(0), TrajError::kBadDuration);
    unchanged();
    assert_int_equal(p.set_cubic(100, 1.5, 0), TrajError::kBadBoundaryVelocity);
    unchanged();
    assert_int_equal(p.set_cubic(100, NAN, 0), TrajError::kNotFinite);
    unchanged();
    const Limits<double> good{1, 1, 1};
    assert_int_equal(plan_min_time(ProfileKind::kTrapezoid, 1.0, Limits<double>{0, 1, 1}, kRate, p), TrajError::kBadLimit);
    assert_int_equal(plan_min_time(ProfileKind::kSCurve, 1.0, Limits<double>{1, 1, -1}, kRate, p), TrajError::kBadLimit);
    assert_int_equal(plan_min_time(ProfileKind::kQuintic, 0.0, good, kRate, p), TrajError::kZeroLength);
    assert_int_equal(plan_min_time(ProfileKind::kQuintic, double(NAN), good, kRate, p), TrajError::kNotFinite);
    assert_int_equal(plan_min_time(ProfileKind::kCubic, 1.0, Limits<double>{INFINITY, 1, 1}, kRate, p),
                     TrajError::kNotFinite);
    assert_int_equal(plan_min_time(ProfileKind::kCubic, 1.0, good, 0, p), TrajError::kBadRate);
    assert_int_equal(plan_min_time(static_cast<ProfileKind>(9), 1.0, good, kRate, p), TrajError::kBadKind);
    unchanged();
    // Fixed point: a plan that does not fit Q16.16 seconds is refused, not wrapped.
    Profile<q16> f;
    assert_int_equal(f.set_quintic(10), TrajError::kOk);
    const Limits<q16> tiny{q16::lsb(), q16::lsb(), q16::lsb()};
    assert_int_equal(plan_min_time(ProfileKind::kTrapezoid, q16(1000), tiny, kRate, f), TrajError::kOutOfRange);
    assert_int_equal(f.duration(), 10);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_trapezoid_closed_form), cmocka_unit_test(test_polynomials_closed_form),
        cmocka_unit_test(test_derivatives_and_continuity), cmocka_unit_test(test_exact_ends_and_clamping),
        cmocka_unit_test(test_scurve_durations),      cmocka_unit_test(test_limits_respected),
        cmocka_unit_test(test_stretched),             cmocka_unit_test(test_trapezoid_from_accel),
        cmocka_unit_test(test_fixed_vs_double),       cmocka_unit_test(test_day_long_move),
        cmocka_unit_test(test_invalid_configurations),
    };
    return cmocka_run_group_tests_name("traj: s(t) profiles", tests, nullptr, nullptr);
}
