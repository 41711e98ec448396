// Task-space kinematic controllers (firmware/control/task_space.hpp) with a
// perfect inner velocity loop (q' = qd_cmd, RK4, h = 1 ms), and second-order
// differential IK open loop vs CLIK (firmware/control/diff_ik.hpp) on a
// circle: rrr3 and iiwa14 (null space).
#include <cmath>

#include "control/diff_ik.hpp"
#include "control/task_space.hpp"
#include "fx/eigen.hpp"
#include "model/ik.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/planar2.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/to_q16.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using V3 = Eigen::Vector3d;

template <int N>
using VN = tauq::model::VecN<double, N>;

const auto& kRrr3 = tauq::robots::rrr3::kParams;
const auto& kIiwa = tauq::robots::iiwa14::kParams;

struct KinRun {
    double worst_vs_exponential, final_error, posture_distance;
    bool singular;
};

// q' = qd_cmd(q) by RK4; the exponential e0 exp(-K t) is the pseudoinverse's closed form.
template <int N>
KinRun run_kinematic(const TaskSpaceController<double, N>& ctl, const VN<N>& q0, const V3& target, double t_end) {
    VN<N> q = q0;
    const V3 e0 = target - tauq::model::forward_kinematics(*ctl.config().model, q0).ee_pos;
    const TaskReference3<double> ref{target, V3::Zero(), V3::Zero()};
    KinRun r{0, 0, 0, false};
    const double h = 1e-3;
    auto f = [&](const VN<N>& x) {
        const VelocityCommand<double, N> c = ctl.update(x, ref);
        r.singular = r.singular || c.singular;
        return c.qd;
    };
    for (int k = 1; k * h <= t_end + 1e-9; ++k) {
        const VN<N> k1 = f(q), k2 = f(q + k1 * (h / 2)), k3 = f(q + k2 * (h / 2)), k4 = f(q + k3 * h);
        q = q + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6);
        const V3 e = target - tauq::model::forward_kinematics(*ctl.config().model, q).ee_pos;
        const V3 closed = e0 * std::exp(-ctl.config().gain * k * h);
        r.worst_vs_exponential = std::fmax(r.worst_vs_exponential, (e - closed).norm());
        r.final_error = e.norm();
    }
    r.posture_distance = (q - ctl.config().q_rest).norm();
    return r;
}

const VN<3> kRrrQ0(0.2, 0.6, -1.0);

TaskSpaceConfig<double, 3> rrr_config(TaskSpaceMethod m, double gain) {
    return {m, gain, {0.05, 0.05, 0.0}, VN<3>::Zero(), 0.0, VN<3>::Constant(100), &kRrr3, 0};
}

void test_kinematic_controllers_rrr3(void**) {
    const V3 target = tauq::model::forward_kinematics(kRrr3, kRrrQ0).ee_pos + V3(-0.2, 0.3, 0.1);
    TaskSpaceController<double, 3> pinv, damped, trans;
    assert_int_equal(pinv.configure(rrr_config(TaskSpaceMethod::kPseudoinverse, 5)), ControlStatus::kOk);
    assert_int_equal(damped.configure(rrr_config(TaskSpaceMethod::kDampedPseudoinverse, 5)), ControlStatus::kOk);
    assert_int_equal(trans.configure(rrr_config(TaskSpaceMethod::kTranspose, 5)), ControlStatus::kOk);
    const KinRun a = run_kinematic(pinv, kRrrQ0, target, 3.0);
    const KinRun b = run_kinematic(damped, kRrrQ0, target, 3.0);
    const KinRun c = run_kinematic(trans, kRrrQ0, target, 10.0);
    print_message("rrr3 kinematic: pinv max |e - e0 exp(-Kt)| %.2e m, |e(3 s)| %.2e; damped |e(3 s)| %.2e; "
                  "transpose |e(10 s)| %.2e m\n",
                  a.worst_vs_exponential, a.final_error, b.final_error, c.final_error);
    assert_false(a.singular || b.singular || c.singular);
    assert_true(a.worst_vs_exponential < 1e-6);
    assert_true(b.final_error < 1e-5);
    assert_true(c.final_error < 1e-4);
    // Transpose by hand: qd = K J^T e.
    const Eigen::Matrix<double, 6, 3> j = tauq::model::jacobian(kRrr3, kRrrQ0);
    const V3 e = target - tauq::model::forward_kinematics(kRrr3, kRrrQ0).ee_pos;
    const VN<3> want = 5 * j.topRows<3>().transpose() * e;
    assert_true((trans.update(kRrrQ0, {target, V3::Zero(), V3::Zero()}).qd - want).norm() < 1e-12);
    // Velocity limit: clamp and flag.
    TaskSpaceConfig<double, 3> lc = rrr_config(TaskSpaceMethod::kPseudoinverse, 50);
    lc.qd_max = VN<3>::Constant(0.1);
    TaskSpaceController<double, 3> lim;
    lim.configure(lc);
    const VelocityCommand<double, 3> v = lim.update(kRrrQ0, {target, V3::Zero(), V3::Zero()});
    assert_true(v.saturated != 0 && v.qd.cwiseAbs().maxCoeff() <= 0.1);
}

// iiwa14, position task (4-D null space): the null-space term pulls toward
// q_rest without disturbing the task error's exponential decay.
void test_null_space_iiwa14(void**) {
    const VN<7> q0 = (VN<7>() << 0.1, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0).finished();
    const V3 target = tauq::model::forward_kinematics(kIiwa, q0).ee_pos + V3(0.1, -0.1, 0.05);
    const VN<7> rest = q0 + (VN<7>() << 0.5, 0, 0.8, 0, -0.5, 0, 0.3).finished();
    TaskSpaceConfig<double, 7> c{TaskSpaceMethod::kNullSpace, 4, {0, 0, 0}, rest, 2, VN<7>::Constant(10), &kIiwa, 0};
    TaskSpaceController<double, 7> ns, plain;
    assert_int_equal(ns.configure(c), ControlStatus::kOk);
    c.method = TaskSpaceMethod::kDampedPseudoinverse;
    assert_int_equal(plain.configure(c), ControlStatus::kOk);
    const KinRun a = run_kinematic(ns, q0, target, 4.0);
    const KinRun b = run_kinematic(plain, q0, target, 4.0);
    print_message("iiwa14 null space: max |e - e0 exp(-Kt)| %.2e m, |q - q_rest| %.3f rad (without: %.3f)\n",
                  a.worst_vs_exponential, a.posture_distance, b.posture_distance);
    assert_true(a.worst_vs_exponential < 1e-6);
    assert_true(a.posture_distance < 0.85 * b.posture_distance);
}

// Row selection: planar2 swings in the x-z plane, so the y row of its
// position Jacobian is zero and J J^T (3 x 3) is singular; leaving y out
// (free_axes bit 1) gives the inverse of the 2 x 2 x-z Jacobian, and the
// task error decays as e0 exp(-K t). rrr3 (3 x 3 Gram, padded) with z left
// out: the manipulability of the x-y rows.
void test_free_axes(void**) {
    const auto& arm = tauq::robots::planar2::kParams;
    const VN<2> q0(0.5, 0.5);
    const V3 target(0.8, 0, -1.2);
    const Eigen::Matrix<double, 6, 2> j = tauq::model::jacobian(arm, q0);
    Eigen::Matrix2d jxz;
    jxz << j.row(0), j.row(2);
    const V3 e = target - tauq::model::forward_kinematics(arm, q0).ee_pos;
    const VN<2> want = 3 * jxz.inverse() * Eigen::Vector2d(e(0), e(2));
    const TaskSpaceConfig<double, 2> all{TaskSpaceMethod::kPseudoinverse, 3, {0, 0, 0}, VN<2>::Zero(), 0,
                                         VN<2>::Constant(100), &arm, 0};
    TaskSpaceConfig<double, 2> xz = all;
    xz.free_axes = 2;
    TaskSpaceController<double, 2> c3, c2;
    assert_int_equal(c3.configure(all), ControlStatus::kOk);
    assert_int_equal(c2.configure(xz), ControlStatus::kOk);
    assert_true(c3.update(q0, {target, V3::Zero(), V3::Zero()}).singular);
    const VelocityCommand<double, 2> v = c2.update(q0, {target, V3::Zero(), V3::Zero()});
    assert_false(v.singular);
    print_message("planar2 pinv, y left out: |qd - K J_xz^-1 e| = %.2e\n", (v.qd - want).norm());
    assert_true((v.qd - want).norm() < 1e-9);
    const KinRun r = run_kinematic(c2, q0, target, 3.0);
    print_message("planar2 pinv, y left out: max |e - e0 exp(-Kt)| %.2e m, |e(3 s)| %.2e m\n", r.worst_vs_exponential,
                  r.final_error);
    assert_true(r.worst_vs_exponential < 1e-6);
    // Damping schedule: w over the selected rows.
    const DampingConfig<double> d{10.0, 0.1, 0.0};
    const double w_xz = std::fabs(jxz.determinant());
    const Eigen::Matrix<double, 3, 2> jv = task_rows<double, 3, 2>(j.topRows<3>(), 2);
    const double l2 = damping_squared(jv, d, 2), l2_want = 0.01 * (1 - (w_xz / 10) * (w_xz / 10));
    assert_true(std::fabs(l2 - l2_want) < 1e-12);
    // The padded 3 x 3 Gram: rrr3 without z.
    const Eigen::Matrix<double, 6, 3> jr = tauq::model::jacobian(kRrr3, kRrrQ0);
    const Eigen::Matrix<double, 2, 3> jxy = jr.topRows<2>();
    const double w_xy = std::sqrt((jxy * jxy.transpose()).determinant());
    const Eigen::Matrix<double, 3, 3> jr_free = task_rows<double, 3, 3>(jr.topRows<3>(), 4);
    const double w = tauq::model::detail::yoshikawa<double, 3, 3>(jr_free, 4);
    using F33 = Eigen::Matrix<q16, 3, 3>;
    F33 jq;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) jq(row, col) = q16::from_double(jr_free(row, col));
    const double wq = tauq::model::detail::yoshikawa<q16, 3, 3>(jq, 4).to_double();
    print_message("rrr3 x-y manipulability %.6f: double %.2e off, Q16 %.2e off\n", w_xy, std::fabs(w - w_xy),
                  std::fabs(wq - w_xy));
    assert_true(std::fabs(w - w_xy) < 1e-12 * w_xy);
    assert_true(std::fabs(wq - w_xy) < 2e-3 * w_xy);
    // No axis left, or a bit beyond z: refused, the old configuration kept.
    xz.free_axes = 7;
    assert_int_equal(c2.configure(xz), ControlStatus::kInvalidGain);
    assert_int_equal(c2.config().free_axes, 2);
}

void test_invalid(void**) {
    TaskSpaceController<double, 3> t;
    assert_int_equal(t.configure(rrr_config(TaskSpaceMethod::kTranspose, 2)), ControlStatus::kOk);
    assert_int_equal(t.configure(rrr_config(TaskSpaceMethod::kTranspose, 0)), ControlStatus::kInvalidGain);
    TaskSpaceConfig<double, 3> bad = rrr_config(TaskSpaceMethod::kNullSpace, 1);
    bad.k_null = -1;
    assert_int_equal(t.configure(bad), ControlStatus::kInvalidGain);
    bad = rrr_config(TaskSpaceMethod::kNullSpace, 1);
    bad.qd_max(2) = 0;
    assert_int_equal(t.configure(bad), ControlStatus::kInvalidLimit);
    assert_true(t.config().gain == 2 && t.config().method == TaskSpaceMethod::kTranspose);
    SecondOrderIk<double, 3> ik;
    assert_int_equal(ik.configure({true, -1, 1, {0, 0, 0}, 1000}, &kRrr3), ControlStatus::kInvalidGain);
    assert_int_equal(ik.configure({true, 1, 1, {0, 0, 0}, 0}, &kRrr3), ControlStatus::kInvalidTimeStep);
    assert_int_equal(ik.configure({true, 1, 1, {0, 0, 0}, 1000}, nullptr), ControlStatus::kMissingModel);
}

// Circle of radius 0.2 m at 0.5 Hz in a horizontal plane, 1 kHz, 5 s: task
// error of the joint reference itself, x(q_d(t)) - x_d(t).
struct IkRun {
    double max_error, final_error;
};

IkRun run_circle(bool closed_loop) {
    const VN<3> qc(0.3, 0.6, -1.2);
    const V3 centre = tauq::model::forward_kinematics(kRrr3, qc).ee_pos;
    const double rho = 0.2, w = M_PI;
    auto xd = [&](double t) { return V3(centre + rho * V3(std::cos(w * t), std::sin(w * t), 0)); };
    const V3 v0(0, rho * w, 0);
    const tauq::model::IkResult<double, 3> start = tauq::model::ik_position(kRrr3, xd(0), qc);
    const Eigen::Matrix<double, 6, 3> j0 = tauq::model::jacobian(kRrr3, start.q);
    const Eigen::Matrix3d jv0 = j0.topRows<3>();
    const VN<3> qd0 = jv0.inverse() * v0;
    SecondOrderIk<double, 3> ik;
    const double wn = 20;
    ik.configure({closed_loop, wn * wn, 2 * wn, {0, 0, 0}, 1000}, &kRrr3);
    ik.reset(start.q, qd0);
    IkRun r{0, 0};
    for (int k = 0; k < 5000; ++k) {
        const double t = k * 1e-3;
        const TaskReference3<double> ref{xd(t), V3(-rho * w * std::sin(w * t), rho * w * std::cos(w * t), 0),
                                         V3(-rho * w * w * std::cos(w * t), -rho * w * w * std::sin(w * t), 0)};
        JointReference<double, 3> out;
        assert_true(ik.step(ref, out));
        const double e = (tauq::model::forward_kinematics(kRrr3, out.q).ee_pos - ref.x).norm();
        r.max_error = std::fmax(r.max_error, e);
        r.final_error = e;
    }
    return r;
}

void test_second_order_ik_drift_vs_clik(void**) {
    const IkRun open = run_circle(false), clik = run_circle(true);
    print_message("second-order IK on a 0.2 m circle, 1 kHz, 5 s: open loop max %.2e m (end %.2e), CLIK max %.2e m (end %.2e)\n",
                  open.max_error, open.final_error, clik.max_error, clik.final_error);
    assert_true(clik.max_error < 2e-4);
    assert_true(open.final_error > 10 * clik.final_error);
}

// iiwa14: a 0.15 m circle at 0.5 Hz with the orientation held, 6-D task
// (step_pose), self-motion damped (K_n = 10/s): position and orientation
// error of the reference itself.
struct PoseRun {
    double max_position, max_orientation;
};

PoseRun run_pose_circle(bool closed_loop) {
    const VN<7> q0 = (VN<7>() << 0.1, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0).finished();
    const tauq::model::ChainPoses<double, 7> p0 = tauq::model::forward_kinematics(kIiwa, q0);
    const double rho = 0.15, w = M_PI;
    const V3 centre = p0.ee_pos - V3(rho, 0, 0);
    SecondOrderIk<double, 7> ik;
    const double wn = 20;
    ik.configure({closed_loop, wn * wn, 2 * wn, {0, 0, 0}, 1000, 10.0}, &kIiwa);
    Vec6<double> v0 = Vec6<double>::Zero();
    v0(1) = rho * w;
    VN<7> qd0;
    damped_pinv_apply(tauq::model::jacobian(kIiwa, q0), v0, 0.0, qd0);
    ik.reset(q0, qd0);
    PoseRun r{0, 0};
    for (int k = 0; k < 5000; ++k) {
        const double t = k * 1e-3, c = std::cos(w * t), s = std::sin(w * t);
        PoseReference<double> ref{centre + rho * V3(c, s, 0), p0.ee_rot, Vec6<double>::Zero(), Vec6<double>::Zero()};
        ref.v.head<3>() = V3(-rho * w * s, rho * w * c, 0);
        ref.a.head<3>() = V3(-rho * w * w * c, -rho * w * w * s, 0);
        JointReference<double, 7> out;
        assert_true(ik.step_pose(ref, out));
        const tauq::model::ChainPoses<double, 7> p = tauq::model::forward_kinematics(kIiwa, out.q);
        r.max_position = std::fmax(r.max_position, (p.ee_pos - ref.p).norm());
        r.max_orientation =
            std::fmax(r.max_orientation, tauq::model::detail::orientation_error(p.ee_rot, ref.r).norm());
    }
    return r;
}

void test_second_order_pose_ik(void**) {
    const PoseRun open = run_pose_circle(false), clik = run_pose_circle(true);
    print_message("iiwa14 pose IK on a 0.15 m circle, orientation held, 5 s: open loop max %.2e m / %.2e rad, "
                  "CLIK max %.2e m / %.2e rad\n",
                  open.max_position, open.max_orientation, clik.max_position, clik.max_orientation);
    assert_true(clik.max_position < 5e-4);
    assert_true(clik.max_orientation < 1e-3);
    assert_true(open.max_position > 5 * clik.max_position);
}

// Q16.16 vs double: kinematic controllers at one state (all four methods).
void test_q16_vs_double(void**) {
    using tauq::test::to_q16;
    using F3 = tauq::model::VecN<q16, 3>;
    const V3 target = tauq::model::forward_kinematics(kRrr3, kRrrQ0).ee_pos + V3(-0.05, 0.03, 0.02);
    double worst = 0;
    for (TaskSpaceMethod m : {TaskSpaceMethod::kTranspose, TaskSpaceMethod::kPseudoinverse,
                              TaskSpaceMethod::kDampedPseudoinverse, TaskSpaceMethod::kNullSpace}) {
        TaskSpaceConfig<double, 3> c = rrr_config(m, 5);
        c.k_null = 1;
        TaskSpaceController<double, 3> cd;
        cd.configure(c);
        TaskSpaceController<q16, 3> cf;
        const DampingConfig<q16> df{q16::from_double(0.05), q16::from_double(0.05), q16(0)};
        assert_int_equal(cf.configure({m, q16(5), df, F3::Zero(), q16(1), F3::Constant(q16(100)),
                                       &tauq::robots::rrr3::q16_raw::kParamsQ16, 0}),
                         ControlStatus::kOk);
        const VN<3> qd = cd.update(kRrrQ0, {target, V3::Zero(), V3::Zero()}).qd;
        const F3 qf = cf.update(to_q16(kRrrQ0), {to_q16(V3(target)), F3::Zero(), F3::Zero()}).qd;
        for (int i = 0; i < 3; ++i) worst = std::fmax(worst, std::fabs(qf(i).to_double() - qd(i)) / qd.cwiseAbs().maxCoeff());
    }
    print_message("task-space controllers Q16 vs double: worst relative error %.2e (bound 5e-3)\n", worst);
    assert_true(worst < 5e-3);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kinematic_controllers_rrr3),
        cmocka_unit_test(test_null_space_iiwa14),
        cmocka_unit_test(test_free_axes),
        cmocka_unit_test(test_invalid),
        cmocka_unit_test(test_second_order_ik_drift_vs_clik),
        cmocka_unit_test(test_second_order_pose_ik),
        cmocka_unit_test(test_q16_vs_double),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
