// Firmware code must not allocate: run it with counting operator new/delete
// and (outside ASan, which owns malloc) counting malloc/calloc/realloc, and
// assert the count stays at zero. A canary proves the counters do count.
#include <cstdlib>
#include <new>
#include <vector>

#include "app/selftest.hpp"
#include "fx/eigen.hpp"
#include "fx/trig.hpp"
#include "mock/hal_mock.hpp"
#include "model/dynamics.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/count_allocations.hpp"
#include "traj/cartesian_path.hpp"
#include "traj/sinusoid.hpp"
#include "traj/waypoints.hpp"
#include "support/cmocka.hpp"

using tauq::test::g_allocations;

namespace {

using tauq::fx::q16;

void test_counter_counts(void**) {
    const unsigned long before = g_allocations;
    std::vector<int> v(100);
    v[3] = 1;
    assert_true(g_allocations > before);
}

void test_firmware_math_and_selftest_do_not_allocate(void**) {
    tauq::hal::mock::reset();
    Eigen::Matrix<q16, 7, 7> A = Eigen::Matrix<q16, 7, 7>::Identity() * q16(2);
    A(0, 1) = A(1, 0) = q16::from_ratio(1, 4);
    Eigen::Matrix<q16, 7, 1> b = Eigen::Matrix<q16, 7, 1>::Ones();
    const unsigned long before = g_allocations;

    const tauq::app::SelftestResult r = tauq::app::run_selftest();
    const Eigen::Matrix<q16, 7, 1> x = A.ldlt().solve(b);
    const Eigen::Matrix<q16, 7, 7> AtA = A.transpose() * A;
    const q16 s = tauq::fx::sin(x(0)) + tauq::fx::atan2(x(1), AtA(2, 2));

    const unsigned long during = g_allocations - before;
    assert_int_equal(r.failed, 0);
    assert_true(s.raw() != 0);
    assert_int_equal(during, 0);
}

// Every model algorithm, in Q16.16 and in double, on the generated tables.
template <typename S, int N>
void run_model(const tauq::model::ChainParams<S, N>& p, S& sink) {
    using namespace tauq::model;
    VecN<S, N> q, qd, qdd;
    for (int i = 0; i < N; ++i) q(i) = S(i % 3) / S(4), qd(i) = S(1) / S(i + 2), qdd(i) = S(1);
    const Wrench<S> w{Vec3<S>(S(1), S(0), S(2)), Vec3<S>(S(0), S(1), S(0))};
    const auto poses = forward_kinematics(p, q);
    const auto J = jacobian(p, poses);
    const auto M = mass_matrix(p, q);
    const VecN<S, N> tau = rnea(p, q, qd, qdd, &w);
    const VecN<S, N> g = gravity(p, q);
    const VecN<S, N> c = coriolis(p, q, qd);
    const VecN<S, N> a = forward_dynamics(p, q, qd, tau);
    const auto jd = jdot_qdot(p, q, qd);
    sink = poses.ee_pos(0) + J(0, 0) + M(0, 0) + tau(0) + g(0) + c(0) + a(0) + jd(0);
}

void test_model_algorithms_do_not_allocate(void**) {
    q16 sf(0);
    double sd = 0;
    const unsigned long before = g_allocations;
    run_model(tauq::robots::iiwa14::kParamsQ16, sf);
    run_model(tauq::robots::iiwa14::kParams, sd);
    run_model(tauq::robots::rrr3::kParamsQ16, sf);
    run_model(tauq::robots::rrr3::kParams, sd);
    assert_int_equal(g_allocations - before, 0);
    assert_true(sd != 0);
}

// Planning and sampling every trajectory generator.
template <typename S>
S run_traj() {
    using namespace tauq::traj;
    using tauq::model::VecN;
    JointLimits<S, 3> lim;
    for (int i = 0; i < 3; ++i) lim.v[i] = S(1), lim.a[i] = S(2), lim.j[i] = S(8);
    S sink(0);
    for (ProfileKind kind : {ProfileKind::kTrapezoid, ProfileKind::kCubic, ProfileKind::kQuintic, ProfileKind::kSCurve}) {
        JointMove<S, 3> m;
        m.configure(VecN<S, 3>::Zero(), VecN<S, 3>(S(1), S(-1), S(2)), lim, kind, 1000);
        for (Tick k = 0; k <= m.duration(); k += 97) sink += m.sample(k).qdd(2);
    }
    Waypoint<S, 3> pts[2];
    pts[0].q = VecN<S, 3>::Zero();
    pts[0].hold = 100;
    pts[1].q = VecN<S, 3>::Ones();
    WaypointPath<S, 3> w;
    w.configure(pts, 2, lim, ProfileKind::kTrapezoid, 1000);
    SineParams<S, 3> sp;
    sp.amplitude[0] = S(1), sp.freq_hz[0] = S(2);
    Sinusoid<S, 3> sine;
    sine.configure(sp, 1000);
    CartesianMove<S> c;
    c.path.configure_circle(tauq::model::Vec3<S>(S(1) / S(2), S(0), S(1) / S(2)), S(1) / S(10));
    plan_trapezoid_accel(c.path.length(), S(1), 1000, 4000, c.profile);
    for (Tick k = 0; k <= 4000; k += 101) sink += w.sample(k).q(0) + sine.sample(k).qd(0) + c.sample(k).a(2);
    return sink;
}

void test_trajectories_do_not_allocate(void**) {
    const unsigned long before = g_allocations;
    const q16 f = run_traj<q16>();
    const double d = run_traj<double>();
    assert_int_equal(g_allocations - before, 0);
    assert_true(f.raw() != 0 && d != 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counter_counts),
        cmocka_unit_test(test_firmware_math_and_selftest_do_not_allocate),
        cmocka_unit_test(test_model_algorithms_do_not_allocate),
        cmocka_unit_test(test_trajectories_do_not_allocate),
    };
    return cmocka_run_group_tests_name("no allocation", tests, nullptr, nullptr);
}
