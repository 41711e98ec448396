// The joint angle at the encoder's resolution (issue 22): the estimator's
// q_fine() (Q4.27) against 2 pi c / cpr in long double, for 2^20- and
// 2^24-count encoders (shifts), a 10^7-count one (division) and a prismatic
// axis; and the joint-space controllers' K_P (q_ref - q) from it in Q11.20:
// one 2^24 count (0.37 urad, 0.39 LSB of Q11.20) moves the torque by K_P
// times it, as in double, where q alone (Q11.20) moves it only when q's
// rounding steps.
#include <cmath>
#include <cstdint>
#include <random>

#include "app/joint_estimator.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "fx/eigen.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using app::EncoderScale;
using app::EstimatorStatus;
using app::JointEstimator;
using q20 = fx::Fixed<20>;
using Fine = control::FineAngleT<q20>;

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kFineLsb = 1.0L / (1 << 27);

static_assert(std::is_same_v<Fine, fx::Fixed<27>>, "Q4.27");
static_assert(control::kFineJointError<q20> && !control::kFineJointError<fx::q16> && !control::kFineJointError<double>,
              "the fine joint error in Q11.20 only (docs/fixed-point.md)");

template <typename S>
void fine_within_half_lsb() {
    JointEstimator<S, 4> est;
    const EncoderScale scale[4] = {{1 << 20, true}, {1 << 24, true}, {10000000, true}, {1000000, false}};
    assert_int_equal(est.configure(scale, S(50), 1000), EstimatorStatus::kOk);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int32_t> turn(-(1 << 24) * 2, (1 << 24) * 2);  // +-2 turns of a 2^24 encoder
    long double worst = 0;
    model::VecN<control::FineAngleT<S>, 4> qf;
    for (int trial = 0; trial < 20000; ++trial) {
        const int32_t c[4] = {turn(rng) / 16, turn(rng), static_cast<int32_t>(turn(rng) * 10000000LL / (1 << 24)),
                              turn(rng) / 4};  // prismatic: +-8.4 m in um counts
        est.update(c);
        assert_true(est.q_fine(qf));
        const long double want[4] = {2 * kPi * c[0] / (1 << 20), 2 * kPi * c[1] / (1 << 24), 2 * kPi * c[2] / 10000000,
                                     c[3] / 1000000.0L};
        for (int i = 0; i < 4; ++i) {
            // 2 pi is held in Q28 (+-2^-29): up to 12.6 rad that adds 0.25 LSB of Q4.27.
            const long double err = std::fabs(qf(i).raw() * kFineLsb - want[i]) / kFineLsb;
            worst = std::fmax(worst, err);
        }
    }
    print_message("Q%d: q_fine over 20000 samples, 2^20 / 2^24 / 10^7 counts, prismatic: worst %.3Lf LSB of Q4.27\n",
                  S::kFracBits, worst);
    assert_true(worst <= 0.75L);
}

void test_fine_angle_q20(void**) { fine_within_half_lsb<q20>(); }
void test_fine_angle_q16(void**) { fine_within_half_lsb<fx::q16>(); }

// One 2^24 count is 50.3 LSB of Q4.27 and 0.39 LSB of Q11.20: q_fine steps
// every count, q only at about 4 counts in 10.
void test_one_count_steps(void**) {
    JointEstimator<q20, 1> est;
    const EncoderScale scale[1] = {{1 << 24, true}};
    assert_int_equal(est.configure(scale, q20(50), 1000), EstimatorStatus::kOk);
    model::VecN<Fine, 1> a = model::VecN<Fine, 1>::Zero(), b = a;
    int q_steps = 0;
    const int32_t c0 = 3456789;
    for (int k = 0; k < 1000; ++k) {
        const int32_t c[1] = {c0 + k}, c1[1] = {c0 + k + 1};
        est.update(c);
        assert_true(est.q_fine(a));
        const int32_t q_before = est.q()(0).raw();
        est.update(c1);
        assert_true(est.q_fine(b));
        assert_in_range(b(0).raw() - a(0).raw(), 50, 51);
        q_steps += est.q()(0).raw() != q_before;
    }
    print_message("1000 single-count steps of a 2^24 encoder: q_fine steps 1000, q (Q11.20) %d\n", q_steps);
    assert_in_range(q_steps, 350, 430);
    // Beyond +-16 rad (outside every robot's limits) there is no fine angle.
    const int32_t far[1] = {3 << 24};  // 3 turns
    est.update(far);
    assert_false(est.q_fine(a));
}

// PD, computed torque and PID in Q11.20 with K_P = 100 N m/rad against double
// on the same counts: the torque follows each count (37 uN m) to within an
// LSB with q_fine, and is off by up to K_P x 0.5 LSB (48 LSB) without it.
template <typename Update>
void count_steps_vs_double(const char* name, Update update) {
    JointEstimator<q20, 1> est;
    const EncoderScale scale[1] = {{1 << 24, true}};
    assert_int_equal(est.configure(scale, q20(50), 1000), EstimatorStatus::kOk);
    const q20 q_ref = q20::from_raw(1234567);  // 1.177 rad
    const long double lsb = 1.0L / (1 << 20);
    long double worst_fine = 0, worst_coarse = 0;
    int distinct_fine = 0, distinct_coarse = 0;
    int32_t last_fine = 0, last_coarse = 0;
    model::VecN<Fine, 1> qf;
    for (int k = 0; k < 400; ++k) {
        const int32_t c[1] = {3086000 + k};  // around q_ref
        est.update(c);
        assert_true(est.q_fine(qf));
        const long double q_exact = 2 * kPi * c[0] / (1 << 24);
        const long double want = 100 * (q_ref.raw() * lsb - q_exact);
        control::JointState<q20, 1> with{est.q(), model::VecN<q20, 1>::Zero(), &qf};
        control::JointState<q20, 1> without{est.q(), model::VecN<q20, 1>::Zero()};
        const int32_t t_fine = update(with, q_ref), t_coarse = update(without, q_ref);
        worst_fine = std::fmax(worst_fine, std::fabs(t_fine * lsb - want) / lsb);
        worst_coarse = std::fmax(worst_coarse, std::fabs(t_coarse * lsb - want) / lsb);
        distinct_fine += k == 0 || t_fine != last_fine;
        distinct_coarse += k == 0 || t_coarse != last_coarse;
        last_fine = t_fine, last_coarse = t_coarse;
    }
    print_message("%s: 400 counts of 2^24: torque vs double worst %.2Lf LSB with q_fine (%d distinct), %.2Lf without (%d)\n",
                  name, worst_fine, distinct_fine, worst_coarse, distinct_coarse);
    assert_true(worst_fine <= 1.0L);
    assert_int_equal(distinct_fine, 400);
    assert_true(worst_coarse > 10);  // the test can tell the two apart
}

void test_pd_count_steps(void**) {
    control::Pd<q20, 1> pd;
    control::PdConfig<q20, 1> cfg{};
    cfg.kp(0) = q20(100);
    cfg.kd(0) = q20(0);
    cfg.gravity_compensation = false;
    cfg.tau_max(0) = q20(1000);
    cfg.model = nullptr;
    assert_int_equal(pd.configure(cfg), control::ControlStatus::kOk);
    count_steps_vs_double("PD", [&](const control::JointState<q20, 1>& s, q20 q_ref) {
        return pd.update(s, control::JointReference<q20, 1>::hold(model::VecN<q20, 1>::Constant(q_ref))).tau(0).raw();
    });
}

void test_pid_count_steps(void**) {
    control::Pid<q20, 1> pid;
    control::PidConfig<q20, 1> cfg{};
    cfg.kp(0) = q20(100);
    cfg.ki(0) = q20(0);
    cfg.kd(0) = q20(0);
    cfg.tf(0) = q20::from_ratio(1, 100);
    cfg.rate_hz = 1000;
    cfg.kt(0) = q20(0);
    cfg.i_max(0) = q20(0);
    cfg.tau_max(0) = q20(1000);
    cfg.ff_vel(0) = q20(0);
    cfg.ff_acc(0) = q20(0);
    assert_int_equal(pid.configure(cfg), control::ControlStatus::kOk);
    count_steps_vs_double("PID", [&](const control::JointState<q20, 1>& s, q20 q_ref) {
        pid.reset();  // no derivative or integral term: the P term alone
        return pid.update(s, control::JointReference<q20, 1>::hold(model::VecN<q20, 1>::Constant(q_ref))).tau(0).raw();
    });
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fine_angle_q20),  cmocka_unit_test(test_fine_angle_q16),
        cmocka_unit_test(test_one_count_steps), cmocka_unit_test(test_pd_count_steps),
        cmocka_unit_test(test_pid_count_steps),
    };
    return cmocka_run_group_tests_name("fine joint error", tests, nullptr, nullptr);
}
