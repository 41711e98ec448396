// Cartesian paths (firmware/traj/cartesian_path.hpp): the line of seed 000
// sec. 2.c and the circle of eq. (7) against their closed forms, velocity
// and acceleration against numeric differences of the samples (and the
// seed's printed circle acceleration shown wrong), a general centre and
// normal, slerp between orientations, the operational-space trapezoid of
// seed 002 Q6, Q16.16 against double, invalid geometry rejected.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fx/eigen.hpp"
#include "support/traj_samples.hpp"
#include "traj/cartesian_path.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::traj;
using tauq::fx::q16;
using tauq::model::Mat3;
using tauq::model::Vec3;
using tauq::test::to_d;

constexpr uint32_t kRate = 1000;

template <typename S>
Vec3<double> v3d(const Vec3<S>& v) {
    return Vec3<double>(to_d(v(0)), to_d(v(1)), to_d(v(2)));
}

template <typename S>
Vec3<S> v3(double x, double y, double z) {
    return Vec3<S>(tauq::test::from_d<S>(x), tauq::test::from_d<S>(y), tauq::test::from_d<S>(z));
}

// Worst |v - diff(p)| and |a - diff(v)| over a move (central differences).
template <typename S>
void check_derivatives(const CartesianMove<S>& m, double tol_v, double tol_a, const char* what) {
    double ev = 0, ea = 0;
    for (Tick k = 1; k < m.duration(); ++k) {
        const CartesianSample<S> a = m.sample(k - 1), b = m.sample(k), c = m.sample(k + 1);
        const Vec3<double> dv = (v3d<S>(c.p) - v3d<S>(a.p)) * (kRate / 2.0) - v3d<S>(b.v);
        const Vec3<double> da = (v3d<S>(c.v) - v3d<S>(a.v)) * (kRate / 2.0) - v3d<S>(b.a);
        // Skip where the acceleration steps (trapezoid): its second difference is then not small.
        const bool jump = (v3d<S>(c.a) - 2 * v3d<S>(b.a) + v3d<S>(a.a)).norm() > 1e-4;
        ev = std::max(ev, jump ? 0.0 : dv.norm());
        if (!jump) ea = std::max(ea, da.norm());
    }
    print_message("%s: |v - diff(p)| %.2e m/s, |a - diff(v)| %.2e m/s^2\n", what, ev, ea);
    if (ev > tol_v || ea > tol_a) fail_msg("%s: derivatives disagree with differences (%g, %g)", what, ev, ea);
}

void test_line(void**) {
    CartesianMove<double> m;
    const Vec3<double> p0(0.4, -0.1, 0.6), p1(0.5, 0.2, 0.3);
    assert_int_equal(m.path.configure_line(p0, p1), TrajError::kOk);
    assert_int_equal(m.profile.set_trapezoid(3000, 600), TrajError::kOk);
    for (Tick k = 0; k <= 3000; k += 50) {
        const AbscissaSample<double> s = m.profile.sample(k);
        const CartesianSample<double> c = m.sample(k);
        const double sd = rate1(s, 1.0, kRate), sdd = rate2(s, 1.0, kRate);
        assert_true((c.p - (p0 + s.s * (p1 - p0))).norm() < 1e-12);
        assert_true((c.v - sd * (p1 - p0)).norm() < 1e-12);
        assert_true((c.a - sdd * (p1 - p0)).norm() < 1e-12);
    }
    assert_true(m.sample(3000).p == p0 + (p1 - p0));
    check_derivatives(m, 1e-6, 1e-5, "line, trapezoid");
    assert_true(std::fabs(m.path.length() - (p1 - p0).norm()) < 1e-15);
}

// Seed 000 eq. (7): centre c = p0 + r y; x = c_x, y = c_y - r cos 2 pi s,
// z = c_z - r sin 2 pi s.
void test_seed_circle(void**) {
    CartesianMove<double> m;
    const Vec3<double> p0(0.5, 0.0, 0.5);
    const double r = 0.1;
    assert_int_equal(m.path.configure_circle(p0, r), TrajError::kOk);
    assert_int_equal(m.profile.set_cubic(4000), TrajError::kOk);
    const Vec3<double> c = p0 + Vec3<double>(0, r, 0);
    double seed_acc_error = 0;
    for (Tick k = 0; k <= 4000; k += 10) {
        const AbscissaSample<double> s = m.profile.sample(k);
        const double th = 2 * M_PI * s.s, sd = rate1(s, 1.0, kRate), sdd = rate2(s, 1.0, kRate);
        const CartesianSample<double> x = m.sample(k);
        const Vec3<double> want(c(0), c(1) - r * std::cos(th), c(2) - r * std::sin(th));
        if ((x.p - want).norm() > 1e-12) fail_msg("circle position at tick %u off by %g", k, (x.p - want).norm());
        // The seed's printed acceleration (its ddot term uses sdot^2 where sddot belongs):
        const double w = 2 * M_PI;
        const Vec3<double> seed_acc(0, w * w * r * sd * sd * std::cos(th) + w * r * sd * sd * std::sin(th),
                                    w * w * r * sd * sd * std::sin(th) - w * r * sd * sd * std::cos(th));
        const Vec3<double> right(0, w * w * r * sd * sd * std::cos(th) + w * r * sdd * std::sin(th),
                                 w * w * r * sd * sd * std::sin(th) - w * r * sdd * std::cos(th));
        if ((x.a - right).norm() > 1e-9) fail_msg("circle acceleration at tick %u off by %g", k, (x.a - right).norm());
        seed_acc_error = std::max(seed_acc_error, (seed_acc - x.a).norm());
    }
    print_message("seed circle r = 0.1 m, cubic 4 s: the seed's printed acceleration is off by up to %.3f m/s^2\n",
                  seed_acc_error);
    assert_true(seed_acc_error > 0.01);
    assert_true((m.sample(4000).p - p0).norm() < 1e-15);
    check_derivatives(m, 1e-6, 1e-5, "seed circle, cubic");
}

void test_general_circle(void**) {
    CartesianMove<double> m;
    const Vec3<double> c(0.3, 0.2, 0.4), n = Vec3<double>(1, 1, 1).normalized();
    const Vec3<double> p0 = c + 0.15 * Vec3<double>(1, -1, 0).normalized();
    assert_int_equal(m.path.configure_circle(p0, c, n), TrajError::kOk);
    assert_int_equal(m.profile.set_quintic(3000), TrajError::kOk);
    double off_plane = 0, off_radius = 0;
    for (Tick k = 0; k <= 3000; k += 7) {
        const CartesianSample<double> x = m.sample(k);
        off_plane = std::max(off_plane, std::fabs((x.p - c).dot(n)));
        off_radius = std::max(off_radius, std::fabs((x.p - c).norm() - 0.15));
        assert_true(std::fabs(x.v.dot(x.p - c)) < 1e-12);  // velocity tangent
    }
    assert_true(off_plane < 1e-12 && off_radius < 1e-12);
    // Right-handed about n: a quarter of the way round, p - c = 0.15 (n x u).
    Profile<double> linear;
    const Vec3<double> u = (p0 - c).normalized();
    CartesianMove<double> q = m;
    assert_int_equal(q.profile.set_cubic(4, 1.0, 1.0), TrajError::kOk);  // s = u: a quarter at tick 1
    assert_true((q.sample(1).p - (c + 0.15 * n.cross(u))).norm() < 1e-12);
    // Central differences are off by h^2/6 |p'''| ~ 1.5e-6 m/s here (|p'''| ~ v w^2 ~ 9 m/s^3).
    check_derivatives(m, 5e-6, 5e-5, "general circle, quintic");
}

void test_slerp(void**) {
    CartesianMove<double> m;
    assert_int_equal(m.path.configure_line(Vec3<double>(0, 0, 0), Vec3<double>(0.1, 0, 0)), TrajError::kOk);
    assert_int_equal(m.profile.set_quintic(2000), TrajError::kOk);
    const Mat3<double> r0 = Eigen::AngleAxisd(0.3, Vec3<double>(0, 0, 1)).toRotationMatrix();
    for (double angle : {0.0, 1.0, 2.5, 3.1}) {
        const Vec3<double> axis = Vec3<double>(1, 2, -1).normalized();
        const Mat3<double> r1 = r0 * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        assert_int_equal(m.path.set_slerp(r0, r1), TrajError::kOk);
        assert_true((m.sample(0).r - r0).norm() < 1e-12);
        assert_true((m.sample(2000).r - r1).norm() < 1e-9);
        const Mat3<double> half = r0 * Eigen::AngleAxisd(angle / 2, axis).toRotationMatrix();
        assert_true((m.sample(1000).r - half).norm() < 1e-9);
        // omega = R0 axis phi s'; check against the numeric derivative of R: R' = [w]x R.
        const Tick k = 700;
        const Mat3<double> rd = (m.sample(k + 1).r - m.sample(k - 1).r) * (kRate / 2.0);
        const Mat3<double> w = rd * m.sample(k).r.transpose();
        const Vec3<double> omega_num(w(2, 1), w(0, 2), w(1, 0));
        assert_true((omega_num - m.sample(k).omega).norm() < 1e-5);
        const Vec3<double> alpha_num = (m.sample(k + 1).omega - m.sample(k - 1).omega) * (kRate / 2.0);
        assert_true((alpha_num - m.sample(k).alpha).norm() < 1e-5);
    }
}

// Seed 002 Q6: operational-space trapezoid, T = 5 s, amax = 0.5 m/s^2.
void test_op_space_trapezoid(void**) {
    CartesianMove<double> m;
    assert_int_equal(m.path.configure_line(Vec3<double>(0.1, 0, 0.1), Vec3<double>(0.1, 0.2, 0.05)), TrajError::kOk);
    assert_int_equal(plan_trapezoid_accel(m.path.length(), 0.5, kRate, 5000, m.profile), TrajError::kOk);
    double amax = 0;
    for (Tick k = 0; k <= 5000; ++k) amax = std::max(amax, m.sample(k).a.norm());
    print_message("op-space trapezoid L = %.4f m, T = 5 s: peak acceleration %.6f m/s^2 (amax 0.5), tc = %u ticks\n",
                  m.path.length(), amax, m.profile.pieces().accel_ticks());
    assert_true(amax <= 0.5 + 1e-12 && amax > 0.499);
    CartesianMove<double> far;
    assert_int_equal(far.path.configure_line(Vec3<double>(0, 0, 0), Vec3<double>(3.2, 0, 0)), TrajError::kOk);
    assert_int_equal(plan_trapezoid_accel(far.path.length(), 0.5, kRate, 5000, far.profile), TrajError::kInfeasible);
}

void test_fixed_vs_double(void**) {
    CartesianMove<double> d;
    CartesianMove<q16> f;
    assert_int_equal(d.path.configure_circle(Vec3<double>(0.5, 0, 0.5), 0.1), TrajError::kOk);
    assert_int_equal(f.path.configure_circle(v3<q16>(0.5, 0, 0.5), q16::from_double(0.1)), TrajError::kOk);
    assert_int_equal(d.profile.set_trapezoid(4000, 1000), TrajError::kOk);
    assert_int_equal(f.profile.set_trapezoid(4000, 1000), TrajError::kOk);
    double ep = 0, ev = 0, ea = 0;
    for (Tick k = 0; k <= 4000; ++k) {
        const CartesianSample<double> a = d.sample(k);
        const CartesianSample<q16> b = f.sample(k);
        ep = std::max(ep, (a.p - v3d<q16>(b.p)).cwiseAbs().maxCoeff());
        ev = std::max(ev, (a.v - v3d<q16>(b.v)).cwiseAbs().maxCoeff());
        ea = std::max(ea, (a.a - v3d<q16>(b.a)).cwiseAbs().maxCoeff());
    }
    print_message("circle r = 0.1 m in Q16 vs double: p %.2f LSB, v %.2f LSB, a %.2f LSB\n", ep * 65536, ev * 65536,
                  ea * 65536);
    if (ep * 65536 > 3 || ev * 65536 > 4 || ea * 65536 > 8) fail_msg("Q16 circle beyond 3/4/8 LSB of double");
    for (int i = 0; i < 3; ++i) assert_int_equal(f.sample(4000).p(i).raw(), f.path.start()(i).raw());
}

void test_invalid_geometry(void**) {
    CartesianPath<double> p;
    assert_int_equal(p.configure_line(Vec3<double>(0, 0, 0), Vec3<double>(1, 0, 0)), TrajError::kOk);
    assert_int_equal(p.configure_line(Vec3<double>(1, 2, 3), Vec3<double>(1, 2, 3)), TrajError::kZeroLength);
    assert_int_equal(p.configure_circle(Vec3<double>(1, 2, 3), 0.0), TrajError::kZeroRadius);
    assert_int_equal(p.configure_circle(Vec3<double>(1, 0, 0), Vec3<double>(0, 0, 0), Vec3<double>(1, 0, 0)),
                     TrajError::kBadGeometry);  // normal along the radius
    assert_int_equal(p.configure_circle(Vec3<double>(1, 0, 0), Vec3<double>(0, 0, 0), Vec3<double>(0, 0, 0)),
                     TrajError::kBadGeometry);
    assert_int_equal(p.configure_line(Vec3<double>(0, NAN, 0), Vec3<double>(1, 0, 0)), TrajError::kNotFinite);
    assert_true(p.kind() == PathKind::kLine);
    assert_true(std::fabs(p.length() - 1.0) < 1e-15);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_line),     cmocka_unit_test(test_seed_circle),        cmocka_unit_test(test_general_circle),
        cmocka_unit_test(test_slerp),    cmocka_unit_test(test_op_space_trapezoid), cmocka_unit_test(test_fixed_vs_double),
        cmocka_unit_test(test_invalid_geometry),
    };
    return cmocka_run_group_tests_name("traj: Cartesian paths", tests, nullptr, nullptr);
}
