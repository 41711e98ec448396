// 6-D operational-space inverse dynamics with orientation, damped
// pseudoinverse and null-space posture (firmware/control/op_space_pose.hpp,
// damped_pinv.hpp) on iiwa14 with a perfect model (RK4 of the model's forward
// dynamics, h = 1 ms): position error follows the closed form of wn = 10,
// zeta = 1 while the null-space posture task moves the elbow; an orientation
// step converges; the damping schedule; invalid configs; Q16 vs double.
#include <cmath>
#include <random>

#include "control/op_space_pose.hpp"
#include "fx/eigen.hpp"
#include "robots/iiwa14.gen.hpp"
#include "support/rk4_plant.hpp"
#include "support/to_q16.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using V7 = tauq::model::VecN<double, 7>;
using V6 = Vec6<double>;
using V3 = Eigen::Vector3d;
using tauq::test::PlantState;

const auto& kIiwa = tauq::robots::iiwa14::kParams;
const V7 kQ0 = (V7() << 0.1, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0).finished();

OpSpacePoseConfig<double, 7> config(double k_null, double k_n, const DampingConfig<double>& d) {
    const double wn = 10, zeta = 1;
    return {V6::Constant(wn * wn), V6::Constant(2 * zeta * wn), d, kQ0 + V7::Unit(2) * 0.6, k_null, k_n,
            V7::Constant(1e6), &kIiwa};
}

struct Run {
    double worst_position_vs_closed_form, final_position_error, final_orientation_error, posture_distance;
    bool singular;
};

Run simulate(const OpSpacePose<double, 7>& ctl, const PoseReference<double>& ref, double t_end) {
    PlantState<7> x{kQ0, V7::Zero()};
    const V3 e0 = ref.p - tauq::model::forward_kinematics(kIiwa, x.q).ee_pos;
    const double wn = 10, h = 1e-3;
    Run r{0, 0, 0, 0, false};
    for (int k = 1; k * h <= t_end + 1e-9; ++k) {
        tauq::test::rk4_step(kIiwa, x, h, [&](const V7& q, const V7& qd) {
            const OpSpaceCommand<double, 7> c = ctl.update({q, qd}, ref);
            r.singular = r.singular || c.singular;
            return c.torque.tau;
        });
        const double t = k * h;
        const tauq::model::ChainPoses<double, 7> poses = tauq::model::forward_kinematics(kIiwa, x.q);
        for (int a = 0; a < 3; ++a) {
            const double closed = e0(a) * (1 + wn * t) * std::exp(-wn * t);
            r.worst_position_vs_closed_form =
                std::fmax(r.worst_position_vs_closed_form, std::fabs((ref.p(a) - poses.ee_pos(a)) - closed));
        }
        r.final_position_error = (ref.p - poses.ee_pos).norm();
        r.final_orientation_error = tauq::model::detail::orientation_error(poses.ee_rot, ref.r).norm();
    }
    r.posture_distance = (x.q - ctl.config().q_rest).norm();
    return r;
}

PoseReference<double> step_reference(double rotate_z) {
    const tauq::model::ChainPoses<double, 7> p0 = tauq::model::forward_kinematics(kIiwa, kQ0);
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(rotate_z, V3::UnitZ()).toRotationMatrix();
    return {p0.ee_pos + V3(0.05, -0.05, 0.03), p0.ee_rot * rz, V6::Zero(), V6::Zero()};
}

const DampingConfig<double> kNoDamping{0, 0, 0};

void test_position_closed_form_with_posture(void**) {
    OpSpacePose<double, 7> with, without;
    assert_int_equal(with.configure(config(25, 10, kNoDamping)), ControlStatus::kOk);
    assert_int_equal(without.configure(config(0, 10, kNoDamping)), ControlStatus::kOk);
    const Run a = simulate(with, step_reference(0), 2.0);
    const Run b = simulate(without, step_reference(0), 2.0);
    print_message("iiwa14 op-space ID, 8 cm step, orientation held: max |p~ - closed form| %.2e m (posture on), "
                  "%.2e m (off); |e_o(2 s)| %.2e rad; |q - q_rest| %.4f rad (posture on) vs %.4f (off)\n",
                  a.worst_position_vs_closed_form, b.worst_position_vs_closed_form, a.final_orientation_error,
                  a.posture_distance, b.posture_distance);
    assert_false(a.singular);
    assert_true(a.worst_position_vs_closed_form < 1e-6);
    assert_true(b.worst_position_vs_closed_form < 1e-6);
    assert_true(a.final_orientation_error < 1e-6);
    assert_true(a.posture_distance < b.posture_distance - 0.05);
}

void test_orientation_step(void**) {
    OpSpacePose<double, 7> ctl;
    assert_int_equal(ctl.configure(config(25, 10, kNoDamping)), ControlStatus::kOk);
    const Run r = simulate(ctl, step_reference(0.4), 3.0);
    print_message("iiwa14 orientation step 0.4 rad + 8 cm: |p~(3 s)| %.2e m, |e_o(3 s)| %.2e rad, "
                  "max |p~ - closed form| %.2e m\n",
                  r.final_position_error, r.final_orientation_error, r.worst_position_vs_closed_form);
    assert_true(r.final_position_error < 1e-6);
    assert_true(r.final_orientation_error < 1e-6);
}

void test_damping_schedule(void**) {
    const DampingConfig<double> d{0.05, 0.1, 0.001};
    const Eigen::Matrix<double, 6, 7> j_singular = tauq::model::jacobian(kIiwa, V7::Zero().eval());  // stretched up
    const Eigen::Matrix<double, 6, 7> j_good = tauq::model::jacobian(kIiwa, kQ0);
    const double w_good = tauq::model::manipulability(j_good);
    const double l2_sing = damping_squared(j_singular, d), l2_good = damping_squared(j_good, d);
    print_message("damping: q = 0 (singular) lambda^2 %.3e, q0 (w = %.4f) lambda^2 %.3e\n", l2_sing, w_good, l2_good);
    assert_true(std::fabs(l2_sing - (0.1 * 0.1 + 1e-6)) < 1e-12);
    const double want_good = w_good < 0.05 ? 1e-6 + 0.01 * (1 - std::pow(w_good / 0.05, 2)) : 1e-6;
    assert_true(std::fabs(l2_good - want_good) < 1e-12);
    // The damped command at the singularity is finite and bounded.
    OpSpacePose<double, 7> ctl;
    assert_int_equal(ctl.configure(config(0, 10, d)), ControlStatus::kOk);
    const tauq::model::ChainPoses<double, 7> p0 = tauq::model::forward_kinematics(kIiwa, V7::Zero().eval());
    const PoseReference<double> ref{p0.ee_pos + V3(0.1, 0, -0.05), p0.ee_rot, V6::Zero(), V6::Zero()};
    const OpSpaceCommand<double, 7> c = ctl.update({V7::Zero(), V7::Zero()}, ref);
    print_message("damped command at q = 0: |tau| %.2f N m\n", c.torque.tau.norm());
    assert_false(c.singular);
    assert_true(c.torque.tau.allFinite());
    assert_true(c.torque.tau.norm() < 2000);
    // Pseudoinverse identity away from singularities: J J^+ v = v (no damping).
    V7 out;
    const V6 v = (V6() << 0.1, -0.2, 0.3, 0.05, 0.0, -0.1).finished();
    assert_true(damped_pinv_apply(j_good, v, 0.0, out));
    assert_true((j_good * out - v).norm() < 1e-10);
    V7 ns;
    assert_true(null_space_project(j_good, V7::Ones().eval(), 0.0, ns));
    assert_true((j_good * ns).norm() < 1e-10);
}

// DampedPinv (one J J^T, shared with the manipulability, one factor for
// several solves) gives in Q16.16 exactly what the separate steps give:
// lambda^2 = damping_squared, J^+ v by its own Gram matrix and
// cholesky_solve, the null-space projection, over random iiwa14 poses (near
// and away from the schedule's w0 so both branches run); and J^+ v matches
// double within 1e-2 relative to |J^+ v| (measured 5e-3: lambda^2 ~ 1e-2
// near q = 0).
void test_shared_factor_q16(void**) {
    using Q7 = tauq::model::VecN<q16, 7>;
    using QJ = Eigen::Matrix<q16, 6, 7>;
    const auto& iiwa_q = tauq::robots::iiwa14::q16_raw::kParamsQ16;
    const DampingConfig<q16> dq{q16::from_double(0.05), q16::from_double(0.1), q16::from_double(0.001)};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    int damped = 0;
    double worst_rel = 0;
    for (int k = 0; k < 300; ++k) {
        V7 qd_;
        for (int i = 0; i < 7; ++i) qd_(i) = u(rng) * (k % 3 == 0 ? 0.1 : 1.0);  // near q = 0: small w
        const Q7 q = tauq::test::to_q16(qd_);
        const QJ j = tauq::model::jacobian(iiwa_q, q);
        const DampedPinv<q16, 6, 7> pinv(j, dq);
        const q16 l2 = damping_squared(j, dq);
        assert_int_equal(pinv.lambda2().raw(), l2.raw());
        if (l2.raw() != (dq.lambda_min * dq.lambda_min).raw()) ++damped;
        Vec6<q16> v;
        for (int r = 0; r < 6; ++r) v(r) = q16::from_double(0.2 * u(rng));
        // the separate steps, spelled out
        Eigen::Matrix<q16, 6, 6> a = tauq::model::detail::gram_rows<q16, 6, 7>(j);
        for (int r = 0; r < 6; ++r) a(r, r) = a(r, r) + l2;
        Vec6<q16> y;
        assert_true((tauq::model::cholesky_solve<q16, 6>(a, v, y)));
        Q7 want;
        for (int i = 0; i < 7; ++i) {
            tauq::model::detail::Acc<q16> acc;
            for (int r = 0; r < 6; ++r) acc.add(j(r, i), y(r));
            want(i) = acc.get();
        }
        Q7 got, ns, ns_want;
        assert_true(pinv.apply(v, got));
        for (int i = 0; i < 7; ++i) assert_int_equal(got(i).raw(), want(i).raw());
        const Q7 z = Q7::Constant(q16::from_double(0.3));
        assert_true(pinv.project_null(z, ns));
        Q7 back;
        const Vec6<q16> jz = j * z;
        assert_true((DampedPinv<q16, 6, 7>(j, l2).apply(jz, back)));
        ns_want = z - back;
        for (int i = 0; i < 7; ++i) assert_int_equal(ns(i).raw(), ns_want(i).raw());
        // against double
        Eigen::Matrix<double, 6, 7> jd;
        V6 vd;
        V7 gotd;
        for (int r = 0; r < 6; ++r) {
            vd(r) = v(r).to_double();
            for (int i = 0; i < 7; ++i) jd(r, i) = j(r, i).to_double();
        }
        for (int i = 0; i < 7; ++i) gotd(i) = got(i).to_double();
        const Eigen::Matrix<double, 6, 6> ad =
            jd * jd.transpose() + Eigen::Matrix<double, 6, 6>::Identity() * l2.to_double();
        const V7 ref = jd.transpose() * ad.llt().solve(vd);
        worst_rel = std::max(worst_rel, (gotd - ref).norm() / std::max(ref.norm(), 1e-3));
    }
    print_message("DampedPinv Q16: 300 poses (%d damped) bit-identical to the separate steps; "
                  "J^+ v vs double: worst %.2e relative\n", damped, worst_rel);
    assert_true(damped > 0 && damped < 300);
    assert_true(worst_rel < 1e-2);  // measured 5.0e-3 (lambda^2 ~ 1e-2 near q = 0)
}

void test_invalid(void**) {
    OpSpacePose<double, 7> ctl;
    const OpSpacePoseConfig<double, 7> good = config(1, 1, kNoDamping);
    assert_int_equal(ctl.configure(good), ControlStatus::kOk);
    OpSpacePoseConfig<double, 7> bad = good;
    bad.kp(4) = -1;
    assert_int_equal(ctl.configure(bad), ControlStatus::kInvalidGain);
    bad = good;
    bad.damping.lambda_max = std::nan("");
    assert_int_equal(ctl.configure(bad), ControlStatus::kInvalidGain);
    bad = good;
    bad.k_null = -2;
    assert_int_equal(ctl.configure(bad), ControlStatus::kInvalidGain);
    bad = good;
    bad.tau_max(6) = 0;
    assert_int_equal(ctl.configure(bad), ControlStatus::kInvalidLimit);
    bad = good;
    bad.model = nullptr;
    assert_int_equal(ctl.configure(bad), ControlStatus::kMissingModel);
    assert_true(ctl.config().kp == good.kp && ctl.config().k_null == 1);
}

// Q16.16 vs double at random states near kQ0 (+-0.5 rad, +-0.5 rad/s), pose
// errors of a few cm / 0.1 rad, damping floor lambda_min = 0.01.
void test_q16_vs_double(void**) {
    using F7 = tauq::model::VecN<q16, 7>;
    using tauq::test::to_q16;
    const DampingConfig<double> d{0.02, 0.05, 0.01};
    OpSpacePose<double, 7> cd;
    cd.configure(config(25, 10, d));
    OpSpacePose<q16, 7> cf;
    const OpSpacePoseConfig<double, 7>& c = cd.config();
    const DampingConfig<q16> df{q16::from_double(d.w0), q16::from_double(d.lambda_max), q16::from_double(d.lambda_min)};
    assert_int_equal(cf.configure({to_q16(c.kp), to_q16(c.kd), df, to_q16(c.q_rest), q16(25), q16(10),
                                   F7::Constant(q16(1000)), &tauq::robots::iiwa14::q16_raw::kParamsQ16}),
                     ControlStatus::kOk);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    tauq::fx::clear_status();
    for (int n = 0; n < 200; ++n) {
        V7 q = kQ0, qd;
        for (int i = 0; i < 7; ++i) q(i) += 0.5 * u(rng), qd(i) = 0.5 * u(rng);
        const tauq::model::ChainPoses<double, 7> p = tauq::model::forward_kinematics(kIiwa, q);
        const Eigen::Matrix3d rd = p.ee_rot * Eigen::AngleAxisd(0.1 * u(rng), V3(u(rng), u(rng), 1).normalized()).toRotationMatrix();
        const PoseReference<double> rdbl{p.ee_pos + 0.03 * V3(u(rng), u(rng), u(rng)), rd, V6::Zero(), V6::Zero()};
        Eigen::Matrix<q16, 3, 3> rq;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) rq(a, b) = q16::from_double(rd(a, b));
        const PoseReference<q16> rfx{to_q16(V3(rdbl.p)), rq, Vec6<q16>::Zero(), Vec6<q16>::Zero()};
        const OpSpaceCommand<double, 7> td = cd.update({q, qd}, rdbl);
        const OpSpaceCommand<q16, 7> tf = cf.update({to_q16(q), to_q16(qd)}, rfx);
        assert_false(tf.singular);
        double err = 0;
        for (int i = 0; i < 7; ++i) err = std::fmax(err, std::fabs(tf.torque.tau(i).to_double() - td.torque.tau(i)));
        worst = std::fmax(worst, err / td.torque.tau.cwiseAbs().maxCoeff());
    }
    print_message("iiwa14 6-D op-space ID Q16 vs double, 200 states: worst relative error %.2e (bound 2e-2)\n", worst);
    assert_true(worst < 2e-2);
    assert_int_equal(tauq::fx::status() & tauq::fx::kSaturated, 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_position_closed_form_with_posture),
        cmocka_unit_test(test_orientation_step),
        cmocka_unit_test(test_damping_schedule),
        cmocka_unit_test(test_shared_factor_q16),
        cmocka_unit_test(test_invalid),
        cmocka_unit_test(test_q16_vs_double),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
