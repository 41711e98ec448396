// Damped-least-squares IK (firmware/model/ik.hpp) and the Yoshikawa
// manipulability (firmware/model/manipulability.hpp) on the robots' URDF
// files: IK to random reachable targets from perturbed starts converges
// within the joint limits, unreachable targets are reported as such;
// manipulability matches closed forms (rrr3, planar2), direct determinants
// (all robots, double) and stays close to double in Q16.16.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fx/eigen.hpp"
#include "model/ik.hpp"
#include "model/manipulability.hpp"
#include "model/params_convert.hpp"
#include "plant/urdf_chain.hpp"
#include "support/robots.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::model;
using tauq::fx::q16;

using tauq::test::robot;

template <int N>
VecN<double, N> random_q(const ChainParams<double, N>& p, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    VecN<double, N> q;
    for (int i = 0; i < N; ++i) q(i) = p.joints[i].q_min + (p.joints[i].q_max - p.joints[i].q_min) * u(rng);
    return q;
}

template <typename S, int N>
bool within_limits(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    for (int i = 0; i < N; ++i)
        if (q(i) < p.joints[i].q_min || q(i) > p.joints[i].q_max) return false;
    return true;
}

template <typename S, int N>
bool at_a_limit(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    for (int i = 0; i < N; ++i)
        if (q(i) == p.joints[i].q_min || q(i) == p.joints[i].q_max) return true;
    return false;
}

double quantile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[static_cast<size_t>(p * (v.size() - 1))];
}

const char* status_name(IkStatus s) {
    switch (s) {
        case IkStatus::kConverged: return "converged";
        case IkStatus::kMaxIterations: return "max iterations";
        case IkStatus::kStalled: return "stalled";
        case IkStatus::kSingular: return "singular";
        case IkStatus::kInvalidOptions: return "invalid options";
    }
    return "?";
}

// Random q* within the limits, target = FK(q*), start = q* + U(-0.4, 0.4)
// rad (clamped by the solver): position error <= 1e-6 m, within the limits.
template <int N>
void check_ik_position(const char* name, unsigned seed) {
    const ChainParams<double, N> p = robot<N>(name);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> perturb(-0.4, 0.4);
    IkOptions<double> o = ik_default_options<double>();
    std::vector<double> its, errs;
    std::mt19937 retry_rng(seed + 1000);
    int failures = 0, retries = 0;
    const int trials = 500;
    for (int k = 0; k < trials; ++k) {
        const VecN<double, N> qs = random_q(p, rng);
        VecN<double, N> q0 = qs;
        for (int i = 0; i < N; ++i) q0(i) += perturb(rng);
        const Vec3<double> target = forward_kinematics(p, qs).ee_pos;
        IkResult<double, N> r = ik_position(p, target, q0, o);
        if (r.status == IkStatus::kStalled && at_a_limit(p, r.q)) {
            // A start that reaches the saddle of the error held by a joint limit
            // (ik.hpp) stalls there exactly; the documented remedy is another
            // start: one retry, from another perturbation of the same solution.
            ++retries;
            print_message("%s trial %d: stalled at a joint limit (error %.3g m), retrying\n", name, k,
                          r.position_error);
            for (int i = 0; i < N; ++i) q0(i) = qs(i) + perturb(retry_rng);  // the trials' stream untouched
            r = ik_position(p, target, q0, o);
        }
        const double err = (forward_kinematics(p, r.q).ee_pos - target).norm();
        if (!within_limits(p, r.q)) fail_msg("%s trial %d: IK left the joint limits", name, k);
        if (std::fabs(err - r.position_error) > 1e-12)
            fail_msg("%s: reported error %.3g != %.3g", name, r.position_error, err);
        if (r.status != IkStatus::kConverged || err > 1e-6) {
            ++failures;
            print_message("%s trial %d: %s after %d iterations, error %.3g m\n", name, k, status_name(r.status),
                          r.iterations, err);
            continue;
        }
        its.push_back(r.iterations);
        errs.push_back(err);
    }
    print_message(
        "%s ik_position: %d/%d converged (%d after a retry from another start); iterations p50 %.0f p95 %.0f max "
        "%.0f; error max %.2e m\n",
        name, trials - failures, trials, retries, quantile(its, 0.5), quantile(its, 0.95), quantile(its, 1.0),
        quantile(errs, 1.0));
    assert_int_equal(failures, 0);
    assert_true(retries <= trials / 100);  // saddle starts stay rare (<= 1 %)
}

void test_ik_position_rrr3(void**) { check_ik_position<3>("rrr3", 1); }
void test_ik_position_iiwa14(void**) { check_ik_position<7>("iiwa14", 2); }

// Full pose for the 7-DOF arm: position <= 1e-6 m and orientation <= 1e-6 rad.
void test_ik_pose_iiwa14(void**) {
    const ChainParams<double, 7> p = robot<7>("iiwa14");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> perturb(-0.3, 0.3);
    const IkOptions<double> o = ik_default_options<double>();
    std::vector<double> its, errs, oerrs;
    int failures = 0;
    const int trials = 300;
    for (int k = 0; k < trials; ++k) {
        const VecN<double, 7> qs = random_q(p, rng);
        VecN<double, 7> q0 = qs;
        for (int i = 0; i < 7; ++i) q0(i) += perturb(rng);
        const ChainPoses<double, 7> goal = forward_kinematics(p, qs);
        const IkResult<double, 7> r = ik_pose(p, goal.ee_pos, goal.ee_rot, q0, o);
        const ChainPoses<double, 7> got = forward_kinematics(p, r.q);
        const double err = (got.ee_pos - goal.ee_pos).norm();
        const double oerr = Eigen::AngleAxisd(got.ee_rot.transpose() * goal.ee_rot).angle();
        if (!within_limits(p, r.q)) fail_msg("iiwa14 pose trial %d: IK left the joint limits", k);
        if (r.status != IkStatus::kConverged || err > 1e-6 || oerr > 1e-6) {
            ++failures;
            print_message("iiwa14 pose trial %d: %s after %d iterations, error %.3g m, %.3g rad\n", k,
                          status_name(r.status), r.iterations, err, oerr);
            continue;
        }
        its.push_back(r.iterations);
        errs.push_back(err);
        oerrs.push_back(oerr);
    }
    print_message(
        "iiwa14 ik_pose: %d/%d converged; iterations p50 %.0f p95 %.0f max %.0f; error max %.2e m, %.2e rad\n",
        trials - failures, trials, quantile(its, 0.5), quantile(its, 0.95), quantile(its, 1.0), quantile(errs, 1.0),
        quantile(oerrs, 1.0));
    assert_int_equal(failures, 0);
}

// Out of reach: not converged, still within the limits, bounded iterations,
// and the closest approach is about (distance - reach).
template <int N>
void check_unreachable(const char* name, const Vec3<double>& target, double min_error) {
    const ChainParams<double, N> p = robot<N>(name);
    std::mt19937 rng(9);
    IkOptions<double> o = ik_default_options<double>();
    for (int k = 0; k < 20; ++k) {
        const IkResult<double, N> r = ik_position(p, target, random_q(p, rng), o);
        if (k == 0)
            print_message("%s unreachable (%.1f, %.1f, %.1f): %s after %d iterations, error %.4f m\n", name, target(0),
                          target(1), target(2), status_name(r.status), r.iterations, r.position_error);
        if (r.status == IkStatus::kConverged) fail_msg("%s: unreachable target reported as converged", name);
        assert_true(r.iterations <= o.max_iterations);
        if (!within_limits(p, r.q)) fail_msg("%s: IK left the joint limits on an unreachable target", name);
        if (r.position_error < min_error) fail_msg("%s: error %.3g below the geometric bound", name, r.position_error);
    }
}

// rrr3 reaches 2 m from its shoulder at (0, 0, 1); iiwa14 about 1.3 m from its base.
void test_unreachable_rrr3(void**) { check_unreachable<3>("rrr3", Vec3<double>(3, 1, 2), 1.3); }
void test_unreachable_iiwa14(void**) { check_unreachable<7>("iiwa14", Vec3<double>(1.5, 0.5, 1), 0.3); }

// A target behind a joint limit: rrr3's azimuth joint limited to [0, 0.5]
// rad, target at azimuth -90 degrees (horizontal radius r = 1.65 m). Every
// pose within the limits keeps the wrist in the half-planes of azimuth
// [0, 0.5] or [pi, pi + 0.5] (arm folded back over the top), the nearest at
// 90 - 28.6 degrees: at least r cos(0.5) = 1.448 m from the target. Not
// converged, joint 1 parked on a limit, never outside.
void test_limits_respected(void**) {
    const ChainParams<double, 3> free_arm = robot<3>("rrr3");
    ChainParams<double, 3> p = free_arm;
    p.joints[0].q_min = 0;
    p.joints[0].q_max = 0.5;
    const Vec3<double> target = forward_kinematics(free_arm, VecN<double, 3>(-M_PI / 2, 0.3, 0.5)).ee_pos;
    const IkOptions<double> o = ik_default_options<double>();
    const IkResult<double, 3> r = ik_position(p, target, VecN<double, 3>(0.25, 0.3, 0.5), o);
    print_message("rrr3 with q1 in [0, 0.5], target at -90 deg: %s after %d iterations, error %.3f m, q1 = %.3f\n",
                  status_name(r.status), r.iterations, r.position_error, r.q(0));
    assert_true(r.status != IkStatus::kConverged);
    assert_true(within_limits(p, r.q));
    assert_true(r.position_error >= 1.44);
    assert_true(r.q(0) == 0 || r.q(0) == 0.5);
    // A start outside the limits is clamped first.
    const IkResult<double, 3> r2 = ik_position(p, target, VecN<double, 3>(-3, 0.3, 0.5), o);
    assert_true(within_limits(p, r2.q));
    // Invalid options are refused before any work.
    IkOptions<double> bad_options = o;
    bad_options.max_step = 0;
    const IkResult<double, 3> bad = ik_position(p, target, VecN<double, 3>(0.25, 0.3, 0.5), bad_options);
    assert_int_equal(static_cast<int>(bad.status), static_cast<int>(IkStatus::kInvalidOptions));
    assert_int_equal(bad.iterations, 0);
}

// Float and Q16.16 builds of the same solver (default options of each
// scalar: tolerance 1.9e-6 m and 16 LSB = 2.4e-4 m), starts within 0.4 rad;
// the error is measured in double on the returned q. No saturation in Q16.
// A converged result must be right; float may miss at most 1 %.
template <int N>
void check_ik_float_and_q16(const char* name, unsigned seed) {
    const ChainParams<double, N> pd = robot<N>(name);
    const ChainParams<float, N> pfl = convert_params<float>(pd, [](double v) { return static_cast<float>(v); });
    const ChainParams<q16, N> pq = convert_params<q16>(pd, [](double v) { return q16::from_double(v); });
    const auto tq = [](double v) { return q16::from_double(v); };
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> perturb(-0.4, 0.4);
    std::vector<double> ef, eq, itf, itq;
    int fails_f = 0, fails_q = 0;
    unsigned saturated = 0;
    const int trials = 300;
    for (int k = 0; k < trials; ++k) {
        const VecN<double, N> qs = random_q(pd, rng);
        VecN<double, N> q0 = qs;
        for (int i = 0; i < N; ++i) q0(i) += perturb(rng);
        const Vec3<double> target = forward_kinematics(pd, qs).ee_pos;
        const IkResult<float, N> rf =
            ik_position(pfl, target.template cast<float>().eval(), q0.template cast<float>().eval());
        const double e_f = (forward_kinematics(pd, rf.q.template cast<double>().eval()).ee_pos - target).norm();
        if (rf.status == IkStatus::kConverged && e_f > 1e-5) fail_msg("%s: float IK converged to %.3g m", name, e_f);
        if (rf.status != IkStatus::kConverged) ++fails_f;
        if (!within_limits(pfl, rf.q)) fail_msg("%s: float IK left the limits", name);
        ef.push_back(e_f);
        itf.push_back(rf.iterations);
        tauq::fx::clear_status();
        const IkResult<q16, N> rq = ik_position(pq, target.unaryExpr(tq).eval(), q0.unaryExpr(tq).eval());
        if (tauq::fx::status() != 0) ++saturated;
        const VecN<double, N> qq = rq.q.unaryExpr([](q16 v) { return v.to_double(); });
        const double e_q = (forward_kinematics(pd, qq).ee_pos - target).norm();
        if (rq.status != IkStatus::kConverged || e_q > 5e-4) ++fails_q;
        if (!within_limits(pq, rq.q)) fail_msg("%s: Q16 IK left the limits", name);
        eq.push_back(e_q);
        itq.push_back(rq.iterations);
    }
    print_message("%s ik_position float: %d/%d not converged; error p95 %.2e m; iterations max %.0f\n", name, fails_f,
                  trials, quantile(ef, 0.95), quantile(itf, 1.0));
    print_message("%s ik_position Q16: %d/%d failed; true error p50 %.2e p95 %.2e max %.2e m; iterations p95 %.0f "
                  "max %.0f; saturated %u\n",
                  name, fails_q, trials, quantile(eq, 0.5), quantile(eq, 0.95), quantile(eq, 1.0), quantile(itq, 0.95),
                  quantile(itq, 1.0), saturated);
    // float: rrr3 stops in 3 of 300 cases on the stretched-elbow saddle held by
    // the q3 = -2 pi limit, which double's smaller noise escapes (see ik.hpp).
    if (fails_f > trials / 100) fail_msg("%s: %d float IK runs did not converge", name, fails_f);
    assert_int_equal(fails_q, 0);
    assert_int_equal(saturated, 0);
}

void test_ik_float_and_q16_rrr3(void**) { check_ik_float_and_q16<3>("rrr3", 5); }
void test_ik_float_and_q16_iiwa14(void**) { check_ik_float_and_q16<7>("iiwa14", 6); }

// ---------------------------------------------------------------------------
// Manipulability.

// rrr3 (anthropomorphic arm, a2 = a3 = 1): |det Jv| = a2 a3 |s3 (a2 c2 + a3 c23)|.
// planar2 (l1 = l2 = 1): sqrt(det(Jv^T Jv)) = l1 l2 |s2|.
void test_manipulability_closed_forms(void**) {
    const ChainParams<double, 3> rrr3 = robot<3>("rrr3");
    const ChainParams<double, 2> planar2 = robot<2>("planar2");
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    double worst = 0;
    for (int k = 0; k < 1000; ++k) {
        const VecN<double, 3> q(u(rng), u(rng), u(rng));
        const double w = position_manipulability(jacobian(rrr3, q));
        const double ref = std::fabs(std::sin(q(2)) * (std::cos(q(1)) + std::cos(q(1) + q(2))));
        worst = std::max(worst, std::fabs(w - ref));
        const VecN<double, 2> q2(u(rng), u(rng));
        worst = std::max(worst, std::fabs(position_manipulability(jacobian(planar2, q2)) - std::fabs(std::sin(q2(1)))));
    }
    print_message("position manipulability vs closed forms (rrr3, planar2): worst %.2e\n", worst);
    if (worst > 1e-12) fail_msg("manipulability differs from the closed form by %.3g", worst);
    // Singular poses: stretched elbow (q3 = 0), wrist over the base axis.
    assert_true(position_manipulability(jacobian(rrr3, VecN<double, 3>(0.3, 0.4, 0))) < 1e-12);
    assert_true(position_manipulability(jacobian(rrr3, VecN<double, 3>(0.3, M_PI / 3, M_PI / 3))) < 1e-12);
}

// Against det formed directly, every robot, both variants: |w^2 - det| relative
// to the Hadamard bound prod G_kk >= det (floored at 1e-6: rprp4's Jv has a
// zero row). det is ill-conditioned near 0, so compare determinants, not
// square roots.
template <int K>
double det_error(double w, const Eigen::Matrix<double, K, K>& g) {
    return std::fabs(w * w - g.determinant()) / std::max(g.diagonal().prod(), 1e-6);
}

template <int N>
double check_against_det(const char* name, unsigned seed) {
    const ChainParams<double, N> p = robot<N>(name);
    std::mt19937 rng(seed);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
        const Eigen::Matrix<double, 6, N> J = jacobian(p, random_q(p, rng));
        const Eigen::Matrix<double, 3, N> Jv = J.template topRows<3>();
        double e, ev;
        if constexpr (N < 6) {
            e = det_error<N>(manipulability(J), J.transpose() * J);
        } else {
            e = det_error<6>(manipulability(J), J * J.transpose());
        }
        if constexpr (N < 3) {
            ev = det_error<N>(position_manipulability(J), Jv.transpose() * Jv);
        } else {
            ev = det_error<3>(position_manipulability(J), Jv * Jv.transpose());
        }
        worst = std::max({worst, e, ev});
    }
    print_message("%s manipulability^2 vs det: worst %.2e (relative to prod G_kk)\n", name, worst);
    if (worst > 1e-12) fail_msg("%s: manipulability^2 differs from det by %.3g", name, worst);
    return worst;
}

void test_manipulability_vs_det(void**) {
    check_against_det<3>("rrr3", 1);
    check_against_det<2>("planar2", 2);
    check_against_det<4>("rprp4", 3);  // rank 3 < 4 columns: w = 0; Jv rank 2 < 3: 0
    check_against_det<3>("omni3", 4);
    check_against_det<7>("iiwa14", 5);
    const ChainParams<double, 4> rprp4 = robot<4>("rprp4");
    const VecN<double, 4> q(0.3, 0.5, 1.0, 0.6);
    assert_true(manipulability(jacobian(rprp4, q)) == 0 && position_manipulability(jacobian(rprp4, q)) == 0);
}

// Q16.16 against double (parameters and q quantised once, reference on the
// originals): absolute and relative error, no saturation.
template <int N>
void check_manip_q16(const char* name, unsigned seed) {
    const ChainParams<double, N> pd = robot<N>(name);
    const ChainParams<q16, N> pf = convert_params<q16>(pd, [](double v) { return q16::from_double(v); });
    std::mt19937 rng(seed);
    std::vector<double> rel, relv, absw;
    unsigned saturated = 0;
    double wmax = 0;
    for (int k = 0; k < 2000; ++k) {
        const VecN<double, N> q = random_q(pd, rng);
        const VecN<q16, N> qf = q.unaryExpr([](double v) { return q16::from_double(v); });
        tauq::fx::clear_status();
        const Eigen::Matrix<q16, 6, N> Jf = jacobian(pf, qf);
        const double wf = manipulability(Jf).to_double(), wvf = position_manipulability(Jf).to_double();
        if (tauq::fx::status() != 0) ++saturated;
        const Eigen::Matrix<double, 6, N> J = jacobian(pd, q);
        const double w = manipulability(J), wv = position_manipulability(J);
        wmax = std::max(wmax, w);
        absw.push_back(std::fabs(wf - w));
        // Relative where the pose is not near-singular (w above 1e-2).
        if (w > 1e-2) rel.push_back(std::fabs(wf - w) / w);
        if (wv > 1e-2) relv.push_back(std::fabs(wvf - wv) / wv);
    }
    print_message("%s Q16 manipulability: |dw| p95 %.2e max %.2e (w up to %.3f); rel (w > 1e-2) p50 %.2e p95 %.2e; "
                  "position rel p50 %.2e p95 %.2e; saturated %u/2000\n",
                  name, quantile(absw, 0.95), quantile(absw, 1.0), wmax, quantile(rel, 0.5), quantile(rel, 0.95),
                  quantile(relv, 0.5), quantile(relv, 0.95), saturated);
    assert_int_equal(saturated, 0);
    if (quantile(rel, 0.95) > 1e-2 || quantile(relv, 0.95) > 1e-2)
        fail_msg("%s: Q16 manipulability p95 relative error above 1e-2", name);
}

void test_manipulability_q16(void**) {
    check_manip_q16<3>("rrr3", 7);
    check_manip_q16<7>("iiwa14", 8);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ik_position_rrr3),
        cmocka_unit_test(test_ik_position_iiwa14),
        cmocka_unit_test(test_ik_pose_iiwa14),
        cmocka_unit_test(test_unreachable_rrr3),
        cmocka_unit_test(test_unreachable_iiwa14),
        cmocka_unit_test(test_limits_respected),
        cmocka_unit_test(test_ik_float_and_q16_rrr3),
        cmocka_unit_test(test_ik_float_and_q16_iiwa14),
        cmocka_unit_test(test_manipulability_closed_forms),
        cmocka_unit_test(test_manipulability_vs_det),
        cmocka_unit_test(test_manipulability_q16),
    };
    return cmocka_run_group_tests_name("model: IK and manipulability", tests, nullptr, nullptr);
}
