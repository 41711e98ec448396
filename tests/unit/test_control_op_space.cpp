// Operational-space inverse dynamics (position, 3-DOF), the velocity-limiting
// heuristic and impedance control on rrr3 with a perfect model (RK4 of the
// model's forward dynamics, h = 1 ms): seed 001 op-space (a) step from
// q0 = [0, pi/4, -pi/2] to x_f = [-L, -L, 0] (L = 1 m) follows the closed-form
// task error; (c) with v_max = 5 m/s the end-effector speed stays near v_max
// while without it exceeds it; impedance (M_D = 1, wn = 10, zeta = 0.5 / 2,
// seed 002 Q10) follows its mass-spring-damper; invalid configs; Q16 vs double.
#include <cmath>
#include <random>

#include "control/impedance.hpp"
#include "control/op_space.hpp"
#include "fx/eigen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/rk4_plant.hpp"
#include "support/to_q16.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using V3 = tauq::model::VecN<double, 3>;
using tauq::test::PlantState;

const auto& kRrr3 = tauq::robots::rrr3::kParams;
const double kWn = 2 * 2 * M_PI;

double closed_form(double e0, double wn, double zeta, double t) {
    if (zeta == 1) return e0 * (1 + wn * t) * std::exp(-wn * t);
    if (zeta > 1) {  // overdamped, e'(0) = 0
        const double r = wn * std::sqrt(zeta * zeta - 1), s1 = -zeta * wn + r, s2 = -zeta * wn - r;
        return e0 * (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
    }
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return e0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

struct Run {
    double worst_vs_closed_form, peak_speed, final_error;
    bool singular;
};

template <typename Ctl>
Run simulate(const Ctl& ctl, const V3& xf, double wn, double zeta, double t_end) {
    PlantState<3> x{V3(0, M_PI / 4, -M_PI / 2), V3::Zero()};
    const V3 x0 = tauq::model::forward_kinematics(kRrr3, x.q).ee_pos;
    const V3 e0 = xf - x0;
    const TaskReference3<double> ref{xf, V3::Zero(), V3::Zero()};
    Run r{0, 0, 0, false};
    const double h = 1e-3;
    for (int k = 1; k * h <= t_end + 1e-9; ++k) {
        tauq::test::rk4_step(kRrr3, x, h, [&](const V3& q, const V3& qd) {
            const OpSpaceCommand<double, 3> c = ctl.update({q, qd}, ref);
            r.singular = r.singular || c.singular;
            return c.torque.tau;
        });
        const tauq::model::ChainPoses<double, 3> poses = tauq::model::forward_kinematics(kRrr3, x.q);
        const Eigen::Matrix<double, 6, 3> j = tauq::model::jacobian(kRrr3, poses);
        const V3 v = j.topRows<3>() * x.qd;
        r.peak_speed = std::fmax(r.peak_speed, v.norm());
        for (int a = 0; a < 3; ++a)
            r.worst_vs_closed_form = std::fmax(r.worst_vs_closed_form,
                                               std::fabs((xf(a) - poses.ee_pos(a)) - closed_form(e0(a), wn, zeta, k * h)));
        r.final_error = (xf - poses.ee_pos).norm();
    }
    return r;
}

OpSpaceConfig<double> os_config(double v_max) {
    return {V3::Constant(kWn * kWn), V3::Constant(2 * kWn), v_max, 1e-6, V3::Constant(1e7), &kRrr3};
}

void test_op_space_closed_form(void**) {
    OpSpacePosition<double> os;
    assert_int_equal(os.configure(os_config(0)), ControlStatus::kOk);
    const Run r = simulate(os, V3(-1, -1, 0), kWn, 1.0, 2.0);
    print_message("op-space ID, seed 001 (a) x_f = [-L, -L, 0]: max |x~ - closed form| %.2e m, |x~(2 s)| %.2e m, "
                  "peak speed %.2f m/s\n", r.worst_vs_closed_form, r.final_error, r.peak_speed);
    assert_false(r.singular);
    assert_true(r.worst_vs_closed_form < 1e-6);
}

void test_velocity_limiting(void**) {
    OpSpacePosition<double> os;
    assert_int_equal(os.configure(os_config(5.0)), ControlStatus::kOk);
    // effective K_P by hand: |e| = 2 m -> kd v_max / |e| = 25.13 * 5 / 2 = 62.8 < 157.9
    const V3 kpe = os.effective_kp(V3(2, 0, 0));
    assert_true(std::fabs(kpe(0) - 2 * kWn * 5 / 2) < 1e-9);
    assert_true(os.effective_kp(V3(0.01, 0, 0))(1) == kWn * kWn);  // small error: unlimited
    const Run lim = simulate(os, V3(-1, -1, 0), kWn, 1.0, 4.0);
    OpSpacePosition<double> free;
    free.configure(os_config(0));
    const Run unl = simulate(free, V3(-1, -1, 0), kWn, 1.0, 4.0);
    print_message("velocity limiting v_max 5 m/s: peak speed %.3f m/s (unlimited %.3f m/s), |x~(4 s)| %.2e m\n",
                  lim.peak_speed, unl.peak_speed, lim.final_error);
    assert_true(unl.peak_speed > 5.5);
    assert_true(lim.peak_speed < 5.0 * 1.02);
    assert_true(lim.final_error < 1e-4);
}

void test_impedance_free_motion(void**) {
    for (double zeta : {0.5, 2.0}) {
        ImpedanceConfig<double> c{V3::Ones(), V3::Zero(), V3::Zero(), 1e-6, V3::Constant(1e7), &kRrr3};
        assert_int_equal(impedance_gains(V3(1, 1, 1), 10.0, zeta, c), ControlStatus::kOk);
        assert_true(c.kp == V3::Constant(100) && c.kd == V3::Constant(20 * zeta));
        Impedance<double> imp;
        assert_int_equal(imp.configure(c), ControlStatus::kOk);
        const Run r = simulate(imp, V3(1.2, 0.5, 0.8), 10.0, zeta, 2.0);
        print_message("impedance M_D = 1, wn 10, zeta %.1f: max |x~ - closed form| %.2e m\n", zeta,
                      r.worst_vs_closed_form);
        assert_true(r.worst_vs_closed_form < 1e-6);
    }
    // Apparent mass 2 with K = 2 (100, 20): the same law as op-space with K / M_D.
    Impedance<double> imp;
    imp.configure({V3::Constant(2), V3::Constant(40), V3::Constant(200), 1e-6, V3::Constant(1e7), &kRrr3});
    OpSpacePosition<double> os;
    os.configure({V3::Constant(100), V3::Constant(20), 0.0, 1e-6, V3::Constant(1e7), &kRrr3});
    const JointState<double, 3> s{V3(0.2, 0.9, -1.1), V3(0.3, -0.2, 0.5)};
    const TaskReference3<double> ref{V3(0.5, 0.5, 1.0), V3(0.1, 0, 0), V3(0, 1, 0)};
    assert_true((imp.update(s, ref).torque.tau - os.update(s, ref).torque.tau).norm() < 1e-9);
}

void test_singular_and_invalid(void**) {
    OpSpacePosition<double> os;
    assert_int_equal(os.configure(os_config(0)), ControlStatus::kOk);
    // Stretched elbow (q3 = 0) at q2 = 0: J_p loses rank.
    const JointState<double, 3> s{V3(0.3, 0, 0), V3::Zero()};
    const OpSpaceCommand<double, 3> c = os.update(s, {V3(1, 1, 1), V3::Zero(), V3::Zero()});
    assert_true(c.singular);
    assert_true((c.torque.tau - tauq::model::gravity(kRrr3, s.q)).norm() < 1e-9);
    OpSpaceConfig<double> bad = os_config(0);
    bad.kp(0) = -1;
    assert_int_equal(os.configure(bad), ControlStatus::kInvalidGain);
    bad = os_config(-1);
    assert_int_equal(os.configure(bad), ControlStatus::kInvalidLimit);
    bad = os_config(0);
    bad.model = nullptr;
    assert_int_equal(os.configure(bad), ControlStatus::kMissingModel);
    assert_true(os.config().kp == V3::Constant(kWn * kWn) && os.config().v_max == 0);
    Impedance<double> imp;
    assert_int_equal(imp.configure({V3(1, 0, 1), V3::Ones(), V3::Ones(), 0.0, V3::Ones(), &kRrr3}),
                     ControlStatus::kInvalidGain);
    ImpedanceConfig<double> ic{V3::Ones(), V3::Ones(), V3::Ones(), 0.0, V3::Ones(), &kRrr3};
    assert_int_equal(impedance_gains(V3(1, 1, 1), -3.0, 1.0, ic), ControlStatus::kInvalidGain);
    assert_true(ic.kp == V3::Ones());
}

// Q16.16 vs double at random non-singular states (|det J_p| > 0.05 m^3),
// errors of +-0.1 m, v_max = 5: worst |dtau| relative to max |tau_double|.
void test_q16_vs_double(void**) {
    using F3 = tauq::model::VecN<q16, 3>;
    OpSpacePosition<double> od;
    od.configure(os_config(5.0));
    OpSpacePosition<q16> of;
    assert_int_equal(of.configure({tauq::test::to_q16(od.config().kp), tauq::test::to_q16(od.config().kd), q16(5), q16::from_double(1e-3),
                                   F3::Constant(q16(30000)), &tauq::robots::rrr3::q16_raw::kParamsQ16}),
                     ControlStatus::kOk);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    int n = 0;
    tauq::fx::clear_status();
    while (n < 300) {
        const V3 q(M_PI * u(rng), M_PI * u(rng), M_PI * u(rng)), qd(u(rng), u(rng), u(rng));
        const Eigen::Matrix<double, 6, 3> j = tauq::model::jacobian(kRrr3, q);
        if (std::fabs(j.topRows<3>().determinant()) < 0.05) continue;
        ++n;
        const V3 x = tauq::model::forward_kinematics(kRrr3, q).ee_pos + 0.1 * V3(u(rng), u(rng), u(rng));
        const OpSpaceCommand<double, 3> cd = od.update({q, qd}, {x, V3::Zero(), V3::Zero()});
        const OpSpaceCommand<q16, 3> cf = of.update({tauq::test::to_q16(q), tauq::test::to_q16(qd)}, {tauq::test::to_q16(x), F3::Zero(), F3::Zero()});
        assert_false(cf.singular);
        double err = 0;
        for (int a = 0; a < 3; ++a) err = std::fmax(err, std::fabs(cf.torque.tau(a).to_double() - cd.torque.tau(a)));
        worst = std::fmax(worst, err / cd.torque.tau.cwiseAbs().maxCoeff());
    }
    print_message("op-space ID Q16 vs double, 300 states with |det J_p| >= 0.05: worst relative error %.2e (bound 1e-2)\n",
                  worst);
    assert_true(worst < 1e-2);
    assert_int_equal(tauq::fx::status() & tauq::fx::kSaturated, 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_op_space_closed_form),
        cmocka_unit_test(test_velocity_limiting),
        cmocka_unit_test(test_impedance_free_motion),
        cmocka_unit_test(test_singular_and_invalid),
        cmocka_unit_test(test_q16_vs_double),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
