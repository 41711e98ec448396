// Joint-space references (firmware/traj/): synchronized moves (all joints end
// on the same tick, each within its own limits, the slowest joint sets the
// duration, triangular when vmax is not reached), stretching to a duration,
// waypoint sequences with holds (seed 002 Q1), sinusoids (seed 003 sec. 2.4)
// against the closed form with exact phase after an hour, Q16.16 against
// double, and invalid configurations that leave the previous move in place.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fx/eigen.hpp"
#include "support/traj_samples.hpp"
#include "traj/joint_move.hpp"
#include "traj/sinusoid.hpp"
#include "traj/waypoints.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::traj;
using tauq::fx::q16;
using tauq::model::VecN;
using tauq::test::from_d;
using tauq::test::to_d;

constexpr uint32_t kRate = 1000;

template <typename S, int N>
JointLimits<S, N> limits(const double (&v)[N], const double (&a)[N], const double (&j)[N]) {
    JointLimits<S, N> l;
    for (int i = 0; i < N; ++i) {
        l.v[i] = from_d<S>(v[i]);
        l.a[i] = from_d<S>(a[i]);
        l.j[i] = from_d<S>(j[i]);
    }
    return l;
}

template <typename S, int N>
VecN<S, N> vec(const double (&x)[N]) {
    VecN<S, N> v;
    for (int i = 0; i < N; ++i) v(i) = from_d<S>(x[i]);
    return v;
}

struct Peaks {
    double v[3] = {}, a[3] = {};
    Tick last_motion[3] = {};
};

template <typename S>
Peaks peaks(const JointMove<S, 3>& m) {
    Peaks p;
    VecN<double, 3> prev = VecN<double, 3>::Zero();
    for (Tick k = 0; k <= m.duration() + 5; ++k) {
        const JointSample<S, 3> s = m.sample(k);
        for (int i = 0; i < 3; ++i) {
            p.v[i] = std::max(p.v[i], std::fabs(to_d(s.qd(i))));
            p.a[i] = std::max(p.a[i], std::fabs(to_d(s.qdd(i))));
            if (k > 0 && to_d(s.q(i)) != prev(i)) p.last_motion[i] = k;
            prev(i) = to_d(s.q(i));
        }
    }
    return p;
}

void test_synchronized_move(void**) {
    const double v[] = {1.0, 2.0, 0.5}, a[] = {2.0, 4.0, 1.0}, j[] = {10, 10, 10};
    const double q0[] = {0.0, 1.0, -0.5}, q1[] = {1.0, -1.0, -0.4};
    for (ProfileKind kind : {ProfileKind::kTrapezoid, ProfileKind::kQuintic, ProfileKind::kSCurve}) {
        JointMove<double, 3> m;
        assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), limits<double, 3>(v, a, j), kind, kRate),
                         TrajError::kOk);
        const Peaks p = peaks(m);
        // All joints stop on the same (last) tick, exactly on target.
        for (int i = 0; i < 3; ++i) {
            assert_int_equal(p.last_motion[i], m.duration());
            assert_true(m.sample(m.duration()).q(i) == q1[i]);
            if (p.v[i] > v[i] * (1 + 1e-9) || p.a[i] > a[i] * (1 + 1e-9))
                fail_msg("joint %d beyond its limits: v %g/%g a %g/%g", i, p.v[i], v[i], p.a[i], a[i]);
        }
        // Joints 0 and 1 need the same time (1 rad at 1 rad/s, 2 rad at 2 rad/s): both at their limits;
        // joint 2 (0.1 rad) is time-scaled to a tenth of joint 0's velocity.
        print_message("kind %d: %u ticks, peak v %.4f %.4f %.4f, peak a %.4f %.4f %.4f\n", static_cast<int>(kind),
                      m.duration(), p.v[0], p.v[1], p.v[2], p.a[0], p.a[1], p.a[2]);
        assert_true(std::fabs(p.v[2] / p.v[0] - 0.1) < 1e-9);
        assert_true(std::fabs(p.v[1] / p.v[0] - 2.0) < 1e-9);
        if (kind == ProfileKind::kTrapezoid) {
            // 1 rad at v = 1, a = 2: ta = 0.5 s, T = 1/v + v/a = 1.5 s; vmax and amax reached.
            assert_int_equal(m.duration(), 1500);
            assert_true(std::fabs(p.v[0] - 1.0) < 1e-9 && std::fabs(p.a[0] - 2.0) < 1e-9);
        }
    }
}

// A short move does not reach vmax: triangular, T = 2 sqrt(d / a).
void test_triangular(void**) {
    const double v[] = {10.0}, a[] = {2.0}, j[] = {1};
    const double q0[] = {0.0}, q1[] = {0.5};
    JointMove<double, 1> m;
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), limits<double, 1>(v, a, j), ProfileKind::kTrapezoid, kRate),
                     TrajError::kOk);
    assert_int_equal(m.duration(), 1000);  // 2 sqrt(0.5 / 2) = 1 s
    assert_int_equal(m.profile().pieces().cruise_ticks(), 0);
    const JointSample<double, 1> mid = m.sample(500);
    assert_true(std::fabs(mid.qd(0) - 1.0) < 1e-12);  // peak a * ta = 2 * 0.5
}

// A duration longer than the minimum stretches the move: v by k, a by k^2.
void test_explicit_duration(void**) {
    const double v[] = {1.0, 1.0}, a[] = {2.0, 2.0}, j[] = {1, 1};
    const double q0[] = {0.0, 0.0}, q1[] = {1.0, 0.5};
    JointMove<double, 2> fast, slow;
    const auto lim = limits<double, 2>(v, a, j);
    assert_int_equal(fast.configure(vec<double>(q0), vec<double>(q1), lim, ProfileKind::kTrapezoid, kRate), TrajError::kOk);
    assert_int_equal(slow.configure(vec<double>(q0), vec<double>(q1), lim, ProfileKind::kTrapezoid, kRate, 3000),
                     TrajError::kOk);
    assert_int_equal(slow.duration(), 3000);
    const double k = 1500.0 / 3000.0;
    assert_true(std::fabs(slow.sample(1500).qd(0) - fast.sample(750).qd(0) * k) < 1e-9);
    assert_true(std::fabs(slow.sample(200).qdd(0) - fast.sample(100).qdd(0) * k * k) < 1e-9);
    JointMove<double, 2> kept = slow;
    assert_int_equal(kept.configure(vec<double>(q0), vec<double>(q1), lim, ProfileKind::kTrapezoid, kRate, 1499),
                     TrajError::kInfeasible);
    assert_int_equal(kept.duration(), 3000);
}

void test_fixed_vs_double(void**) {
    const double v[] = {1.0, 2.0, 0.5}, a[] = {2.0, 4.0, 1.0}, j[] = {10, 20, 5};
    const double q0[] = {0.3, 1.0, -0.5}, q1[] = {1.7, -1.0, 2.0};
    for (ProfileKind kind : {ProfileKind::kTrapezoid, ProfileKind::kCubic, ProfileKind::kQuintic, ProfileKind::kSCurve}) {
        JointMove<double, 3> d;
        JointMove<q16, 3> f;
        assert_int_equal(d.configure(vec<double>(q0), vec<double>(q1), limits<double, 3>(v, a, j), kind, kRate), TrajError::kOk);
        assert_int_equal(f.configure(vec<q16>(q0), vec<q16>(q1), limits<q16, 3>(v, a, j), kind, kRate), TrajError::kOk);
        if (d.duration() != f.duration()) {
            // The S-curve's planning (sqrt, cube root) may round a segment to
            // the next tick in Q16: the moves then differ by a tick's travel.
            assert_true(kind == ProfileKind::kSCurve);
            assert_in_range(f.duration(), d.duration() - 4, d.duration() + 4);
            double worst = 0;
            for (Tick k = 0; k <= d.duration(); ++k)
                worst = std::max(worst, (d.sample(k).q - f.sample(k).q.unaryExpr([](q16 x) { return to_d(x); })).cwiseAbs().maxCoeff());
            print_message("kind %d: Q16 plan %u ticks, double %u ticks; positions within %.2e rad\n", static_cast<int>(kind),
                          f.duration(), d.duration(), worst);
            assert_true(worst < 4.0 * 2.0 / kRate);  // 4 ticks at the peak speed of 2 rad/s
            continue;
        }
        double eq = 0, ev = 0, ea = 0;
        for (Tick k = 0; k <= d.duration(); ++k) {
            const JointSample<double, 3> x = d.sample(k);
            const JointSample<q16, 3> y = f.sample(k);
            for (int i = 0; i < 3; ++i) {
                eq = std::max(eq, std::fabs(x.q(i) - to_d(y.q(i))));
                ev = std::max(ev, std::fabs(x.qd(i) - to_d(y.qd(i))));
                ea = std::max(ea, std::fabs(x.qdd(i) - to_d(y.qdd(i))));
            }
        }
        print_message("kind %d, %u ticks: Q16 vs double q %.2f LSB, qd %.2f LSB, qdd %.2f LSB\n", static_cast<int>(kind),
                      d.duration(), eq * 65536, ev * 65536, ea * 65536);
        // Inputs are rounded to Q16 (0.5 LSB each): bounds 2 LSB on q, qd and qdd.
        if (eq * 65536 > 2 || ev * 65536 > 2 || ea * 65536 > 2) fail_msg("Q16 joint move beyond 2 LSB of double");
        for (int i = 0; i < 3; ++i) assert_int_equal(f.sample(f.duration()).q(i).raw(), q16::from_double(q1[i]).raw());
    }
}

// Seed 002 Q1: hold 2 s at the start, then through recorded configurations
// with trapezoidal segments at amax = 1 rad/s^2.
void test_waypoints_with_holds(void**) {
    const double v[] = {0.5, 0.5, 0.5}, a[] = {1, 1, 1}, j[] = {1, 1, 1};
    const double p0[] = {0, 0, 0}, p1[] = {0.3, -0.2, 0.4}, p2[] = {0.3, -0.2, 0.4}, p3[] = {-0.1, 0.2, 0.0};
    Waypoint<double, 3> pts[4];
    pts[0].q = vec<double>(p0);
    pts[0].hold = 2000;
    pts[1].q = vec<double>(p1);
    pts[1].hold = 500;
    pts[2].q = vec<double>(p2);  // same point: just another hold
    pts[2].hold = 250;
    pts[3].q = vec<double>(p3);
    pts[3].duration = 3000;
    pts[3].hold = 1000;
    WaypointPath<double, 3> w;
    assert_int_equal(w.configure(pts, 4, limits<double, 3>(v, a, j), ProfileKind::kTrapezoid, kRate), TrajError::kOk);
    // 0.4 rad at v = 0.5, a = 1: T = 0.4/0.5 + 0.5/1 = 1.3 s
    assert_int_equal(w.duration(), 2000 + 1300 + 500 + 250 + 3000 + 1000);
    for (Tick k : {Tick{0}, Tick{1999}, Tick{2000}}) assert_true(w.sample(k).q.isApprox(pts[0].q) && w.sample(k).qd.isZero());
    assert_true(w.sample(3300).q == pts[1].q);
    assert_true(w.sample(4049).q == pts[1].q && w.sample(4049).qd.isZero());
    assert_true(w.sample(4050).q == pts[1].q);
    assert_true(w.sample(7050).q == pts[3].q && w.sample(8049).q == pts[3].q && w.sample(100000).q == pts[3].q);
    double amax = 0;
    for (Tick k = 0; k <= w.duration(); ++k) amax = std::max(amax, w.sample(k).qdd.cwiseAbs().maxCoeff());
    print_message("waypoints: %u ticks, peak |qdd| %.4f rad/s^2 (limit 1)\n", w.duration(), amax);
    assert_true(amax <= 1 + 1e-9);
    WaypointPath<double, 3> kept = w;
    pts[3].duration = 10;  // too short for 0.4 rad at 1 rad/s^2
    assert_int_equal(kept.configure(pts, 4, limits<double, 3>(v, a, j), ProfileKind::kTrapezoid, kRate),
                     TrajError::kInfeasible);
    assert_int_equal(kept.duration(), w.duration());
    assert_int_equal(kept.configure(pts, 17, limits<double, 3>(v, a, j), ProfileKind::kTrapezoid, kRate),
                     TrajError::kTooManyPoints);
}

// Seed 003 sec. 2.4: 2 Hz and 0.5 Hz references; Q16.16 keeps the phase
// exact for an hour (3.6 million ticks).
void test_sinusoid(void**) {
    SineParams<double, 2> pd;
    SineParams<q16, 2> pf;
    const double off[] = {0.1, -0.2}, amp[] = {0.5, 1.0}, f[] = {2.0, 0.5}, ph[] = {0.0, 0.7};
    for (int i = 0; i < 2; ++i) {
        pd.offset[i] = off[i], pd.amplitude[i] = amp[i], pd.freq_hz[i] = f[i], pd.phase[i] = ph[i];
        pf.offset[i] = q16::from_double(off[i]), pf.amplitude[i] = q16::from_double(amp[i]);
        pf.freq_hz[i] = q16::from_double(f[i]), pf.phase[i] = q16::from_double(ph[i]);
    }
    Sinusoid<double, 2> sd;
    Sinusoid<q16, 2> sf;
    assert_int_equal(sd.configure(pd, kRate), TrajError::kOk);
    assert_int_equal(sf.configure(pf, kRate), TrajError::kOk);
    double eq = 0, ev = 0, ea = 0, edq = 0;
    for (uint64_t k : {uint64_t{0}, uint64_t{1}, uint64_t{137}, uint64_t{1000}, uint64_t{3599999}, uint64_t{3600000},
                       uint64_t{3600123}}) {
        const double t = static_cast<double>(k) / kRate;
        const JointSample<double, 2> x = sd.sample(k);
        const JointSample<q16, 2> y = sf.sample(k);
        for (int i = 0; i < 2; ++i) {
            const double w = 2 * M_PI * f[i], arg = w * t + ph[i];
            edq = std::max(edq, std::fabs(x.q(i) - (off[i] + amp[i] * std::sin(arg))));
            edq = std::max(edq, std::fabs(x.qd(i) - amp[i] * w * std::cos(arg)));
            edq = std::max(edq, std::fabs(x.qdd(i) + amp[i] * w * w * std::sin(arg)));
            eq = std::max(eq, std::fabs(to_d(y.q(i)) - x.q(i)));
            ev = std::max(ev, std::fabs(to_d(y.qd(i)) - x.qd(i)) / (w * amp[i]));
            ea = std::max(ea, std::fabs(to_d(y.qdd(i)) - x.qdd(i)) / (w * w * amp[i]));
        }
    }
    print_message("sinusoid: double vs closed form %.2e; Q16 vs double up to t = 3600 s: q %.2f LSB, qd %.2e, qdd %.2e (relative to peak)\n",
                  edq, eq * 65536, ev, ea);
    assert_true(edq < 1e-9);
    if (eq * 65536 > 3) fail_msg("Q16 sinusoid position beyond 3 LSB after an hour");
    assert_true(ev < 1e-4 && ea < 1e-4);
    Sinusoid<double, 2> kept = sd;
    pd.freq_hz[1] = -1;
    assert_int_equal(kept.configure(pd, kRate), TrajError::kBadLimit);
    pd.freq_hz[1] = NAN;
    assert_int_equal(kept.configure(pd, kRate), TrajError::kNotFinite);
    assert_true(kept.sample(1234).q == sd.sample(1234).q);
}

void test_invalid_moves(void**) {
    const double v[] = {1.0, 1.0}, a[] = {1.0, 1.0}, j[] = {1, 1};
    const double q0[] = {0, 0}, q1[] = {1, 1};
    JointMove<double, 2> m;
    const auto lim = limits<double, 2>(v, a, j);
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), lim, ProfileKind::kQuintic, kRate), TrajError::kOk);
    const Tick before = m.duration();
    auto bad = lim;
    bad.a[1] = 0;
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q0), lim, ProfileKind::kQuintic, kRate), TrajError::kZeroLength);
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), bad, ProfileKind::kQuintic, kRate), TrajError::kBadLimit);
    bad = lim;
    bad.j[0] = -1;  // only the S-curve needs jerk limits
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), bad, ProfileKind::kSCurve, kRate), TrajError::kBadLimit);
    VecN<double, 2> nan_q = vec<double>(q1);
    nan_q(1) = NAN;
    assert_int_equal(m.configure(vec<double>(q0), nan_q, lim, ProfileKind::kQuintic, kRate), TrajError::kNotFinite);
    assert_int_equal(m.configure(vec<double>(q0), vec<double>(q1), lim, ProfileKind::kQuintic, 0), TrajError::kBadRate);
    assert_int_equal(m.duration(), before);
    assert_true(m.target() == vec<double>(q1));
    // A zero-length move with a duration is a hold.
    assert_int_equal(m.configure(vec<double>(q1), vec<double>(q1), lim, ProfileKind::kQuintic, kRate, 500), TrajError::kOk);
    assert_true(m.sample(250).q == vec<double>(q1) && m.sample(250).qd.isZero());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_synchronized_move), cmocka_unit_test(test_triangular),
        cmocka_unit_test(test_explicit_duration), cmocka_unit_test(test_fixed_vs_double),
        cmocka_unit_test(test_waypoints_with_holds), cmocka_unit_test(test_sinusoid),
        cmocka_unit_test(test_invalid_moves),
    };
    return cmocka_run_group_tests_name("traj: joint moves, waypoints, sinusoids", tests, nullptr, nullptr);
}
