// The joint angle at the encoder's resolution (issue 22), in Q11.20 (iiwa14,
// omni3) and Q16.16 (rrr3, planar2, rprp4): the estimator's q_fine() (q mod 1
// rad in Q0.32) against 2 pi c / cpr in long double, for 2^20- and
// 2^24-count encoders, a 10^7-count one, a 5-count one (its scale beyond
// 2^64) and a prismatic axis; control::p_term against K_P (q_ref - q_exact)
// over errors up to 0.6 rad (the fine path and the fallback to q); PD and
// PID with K_P = 100 over single 2^24 counts: the torque moves by K_P times
// each count, as in double, where q alone moves it only when q's rounding
// steps; and rrr3's computed torque in Q16.16 likewise (by M K_P a count).
// Every torque check fails with kFineJointError off.
#include <cmath>
#include <cstdint>
#include <random>

#include "app/joint_estimator.hpp"
#include "control/computed_torque.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "fx/eigen.hpp"
#include "robots/rrr3.gen.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using app::EncoderScale;
using app::EstimatorStatus;
using app::JointEstimator;
using q20 = fx::Fixed<20>;
using fx::q16;

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kTwo32 = 4294967296.0L;

static_assert(control::kFineJointError<q20> && control::kFineJointError<q16> && !control::kFineJointError<double>,
              "the fine joint error in every fixed-point format (docs/fixed-point.md)");

// Distance of a Q0.32 angle fraction from x (in LSB of Q32), modulo 2^32.
long double frac_distance(uint32_t frac, long double x_lsb) {
    long double d = std::fmod(static_cast<long double>(frac) - x_lsb, kTwo32);
    if (d > kTwo32 / 2) d -= kTwo32;
    if (d < -kTwo32 / 2) d += kTwo32;
    return std::fabs(d);
}

template <typename S>
void fine_within_bound() {
    constexpr int kJ = 5;
    JointEstimator<S, kJ> est;
    const EncoderScale scale[kJ] = {{1 << 20, true}, {1 << 24, true}, {10000000, true}, {5, true}, {1000000, false}};
    assert_int_equal(est.configure(scale, S(50), 1000), EstimatorStatus::kOk);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int32_t> turn(-(1 << 24) * 2, (1 << 24) * 2);  // +-2 turns of a 2^24 encoder
    long double worst = 0, worst_lsb = 0, worst_q = 0;
    control::FineAngles<kJ> qf;
    for (int trial = 0; trial < 20000; ++trial) {
        const int32_t c[kJ] = {turn(rng) / 16, turn(rng), static_cast<int32_t>(turn(rng) * 10000000LL / (1 << 24)),
                               turn(rng), turn(rng) / 4};  // 5 counts: +-6.7e6 turns; prismatic: +-8.4 m in um
        est.update(c);
        qf = est.q_fine();
        const long double want[kJ] = {2 * kPi * c[0] / (1 << 20), 2 * kPi * c[1] / (1 << 24),
                                      2 * kPi * c[2] / 10000000, 2 * kPi * c[3] / 5, c[4] / 1000000.0L};
        for (int i = 0; i < kJ; ++i) {
            // M's rounding: |c| / 2^33 LSB; the reference's own (long double,
            // 64-bit mantissa): a few 2^-64 of 2^32 |q|.
            const long double x = want[i] * kTwo32;
            const long double bound = 0.5L + std::fabs(static_cast<long double>(c[i])) / (kTwo32 * 2) +
                                      std::ldexp(std::fabs(x), -61);
            const long double err = frac_distance(qf.frac[i], std::fmod(x, kTwo32));
            worst = std::fmax(worst, err / bound);
            worst_lsb = std::fmax(worst_lsb, err);
            // The fine angle agrees with q (within q's half LSB, in Q32) where q
            // holds the angle; q's 2 pi in Q28 adds 0.0646 2^-28 rad a turn.
            if (std::fabs(want[i]) < (1 << (31 - S::kFracBits)) / 2) {
                const uint32_t q_frac = static_cast<uint32_t>(est.q()(i).raw()) << (32 - S::kFracBits);
                const long double lsb_q = std::ldexp(1.0L, -S::kFracBits);
                const long double q_bound =
                    0.5L + (scale[i].revolute ? std::fabs(want[i]) / (2 * kPi) * 0.0646L / (1 << 28) / lsb_q : 0);
                worst_q = std::fmax(worst_q, frac_distance(qf.frac[i], q_frac) / (lsb_q * kTwo32) / q_bound);
            }
        }
    }
    print_message("Q%d: q_fine over 20000 samples, 2^20 / 2^24 / 10^7 / 5 counts, prismatic: worst %.4Lf LSB of Q32, %.4Lf "
                  "of the bound (0.5 + |c| / 2^33); q within %.4Lf of its bound (0.5 LSB + 2 pi's rounding)\n",
                  S::kFracBits, worst_lsb, worst, worst_q);
    assert_true(worst <= 1.0L);
    assert_true(worst_q <= 1.0L + 1e-3L);  // plus the fine angle's 0.51 LSB of Q32
}

void test_fine_angle_q20(void**) { fine_within_bound<q20>(); }
void test_fine_angle_q16(void**) { fine_within_bound<q16>(); }

// One 2^24 count is 1608.5 LSB of Q0.32, 0.39 LSB of Q11.20 and 0.024 of
// Q16.16: the fine angle steps every count, q only at some.
template <typename S>
void one_count_steps(int q_lo, int q_hi) {
    JointEstimator<S, 1> est;
    const EncoderScale scale[1] = {{1 << 24, true}};
    assert_int_equal(est.configure(scale, S(50), 1000), EstimatorStatus::kOk);
    control::FineAngles<1> a{}, b{};
    int q_steps = 0;
    const int32_t c0 = -3456789;
    for (int k = 0; k < 1000; ++k) {
        const int32_t c[1] = {c0 + k}, c1[1] = {c0 + k + 1};
        est.update(c);
        a = est.q_fine();
        const int32_t q_before = est.q()(0).raw();
        est.update(c1);
        b = est.q_fine();
        assert_in_range(b.frac[0] - a.frac[0], 1608, 1609);  // modulo 2^32
        q_steps += est.q()(0).raw() != q_before;
    }
    print_message("Q%d: 1000 single-count steps of a 2^24 encoder: q_fine steps 1000, q %d\n", S::kFracBits, q_steps);
    assert_in_range(q_steps, q_lo, q_hi);
}

void test_one_count_steps(void**) {
    one_count_steps<q20>(350, 430);  // 390 expected
    one_count_steps<q16>(15, 35);    // 24 expected
}

// p_term against K_P (q_ref - 2 pi c / cpr) in long double, K_P = 100, over
// errors of +-0.6 rad around random angles (+-2 turns): within 0.5 LSB plus
// K_P x the fine angle's error where |q_ref - q| < 1/4 rad (a wrong wrap of
// the Q0.32 error would be off by K_P rad), within K_P x (q's 0.5 LSB) + 0.5
// LSB beyond.
template <typename S>
void p_term_vs_exact() {
    JointEstimator<S, 1> est;
    const EncoderScale scale[1] = {{1 << 20, true}};
    assert_int_equal(est.configure(scale, S(50), 1000), EstimatorStatus::kOk);
    const model::VecN<S, 1> kp = model::VecN<S, 1>::Constant(S(100));
    const long double lsb = std::ldexp(1.0L, -S::kFracBits);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int32_t> counts(-(1 << 21), 1 << 21);
    std::uniform_int_distribution<int32_t> offset(-static_cast<int32_t>(0.6 / lsb), static_cast<int32_t>(0.6 / lsb));
    long double worst_fine = 0, worst_coarse = 0;
    int fine = 0, coarse = 0;
    control::FineAngles<1> qf;
    for (int trial = 0; trial < 200000; ++trial) {
        const int32_t c[1] = {counts(rng)};
        est.update(c);
        qf = est.q_fine();
        const model::VecN<S, 1> q_ref = model::VecN<S, 1>::Constant(S::from_raw(est.q()(0).raw() + offset(rng)));
        const control::JointState<S, 1> s{est.q(), model::VecN<S, 1>::Zero(), &qf};
        const long double e = q_ref(0).raw() * lsb - 2 * kPi * c[0] / (1 << 20);
        const long double err = std::fabs(control::p_term(kp, q_ref, s, 0).raw() * lsb - 100 * e) / lsb;
        if (std::fabs(q_ref(0).raw() - est.q()(0).raw()) < (1 << (S::kFracBits - 2))) {
            worst_fine = std::fmax(worst_fine, err);
            ++fine;
        } else {
            worst_coarse = std::fmax(worst_coarse, err);
            ++coarse;
        }
    }
    // K_P x the fine angle's 0.5 + 2^-12 LSB of Q32, in LSB of the format.
    const long double fine_bound = 0.5L + 100 * 0.51L * std::ldexp(1.0L, S::kFracBits - 32);
    print_message("Q%d: p_term vs K_P (q_ref - q_exact), K_P = 100, |e| < 0.6 rad: worst %.4Lf LSB over %d fine "
                  "(bound %.4Lf), %.2Lf over %d beyond 1/4 rad\n",
                  S::kFracBits, worst_fine, fine, fine_bound, worst_coarse, coarse);
    assert_true(fine > 50000 && coarse > 50000);
    assert_true(worst_fine <= fine_bound);
    assert_true(worst_coarse <= 0.5L + 100 * 0.5L + 0.01L);
}

void test_p_term_q20(void**) { p_term_vs_exact<q20>(); }
void test_p_term_q16(void**) { p_term_vs_exact<q16>(); }

// PD and PID with K_P = 100 N m/rad against double on the same counts: the
// torque follows each 2^24 count (37 uN m: 39 LSB of Q11.20, 2.4 of Q16.16)
// to within 0.5125 LSB with q_fine, and is off by up to K_P x 0.5 LSB of q
// (50 LSB) without it.
template <typename S, typename Update>
void count_steps_vs_double(const char* name, Update update) {
    JointEstimator<S, 1> est;
    const EncoderScale scale[1] = {{1 << 24, true}};
    assert_int_equal(est.configure(scale, S(50), 1000), EstimatorStatus::kOk);
    const S q_ref = S::from_raw(static_cast<int32_t>(1234567 >> (20 - S::kFracBits)));  // 1.177 rad
    const long double lsb = std::ldexp(1.0L, -S::kFracBits);
    long double worst_fine = 0, worst_coarse = 0;
    int distinct_fine = 0, distinct_coarse = 0;
    int32_t last_fine = 0, last_coarse = 0;
    control::FineAngles<1> qf;
    for (int k = 0; k < 400; ++k) {
        const int32_t c[1] = {3086000 + k};  // around q_ref
        est.update(c);
        qf = est.q_fine();
        const long double want = 100 * (q_ref.raw() * lsb - 2 * kPi * c[0] / (1 << 24));
        const control::JointState<S, 1> with{est.q(), model::VecN<S, 1>::Zero(), &qf};
        const control::JointState<S, 1> without{est.q(), model::VecN<S, 1>::Zero()};
        const int32_t t_fine = update(with, q_ref), t_coarse = update(without, q_ref);
        worst_fine = std::fmax(worst_fine, std::fabs(t_fine * lsb - want) / lsb);
        worst_coarse = std::fmax(worst_coarse, std::fabs(t_coarse * lsb - want) / lsb);
        distinct_fine += k == 0 || t_fine != last_fine;
        distinct_coarse += k == 0 || t_coarse != last_coarse;
        last_fine = t_fine, last_coarse = t_coarse;
    }
    print_message("%s Q%d: 400 counts of 2^24: torque vs double worst %.3Lf LSB with q_fine (%d distinct), %.2Lf "
                  "without (%d)\n",
                  name, S::kFracBits, worst_fine, distinct_fine, worst_coarse, distinct_coarse);
    assert_true(worst_fine <= 0.5L + 100 * 0.51L * std::ldexp(1.0L, S::kFracBits - 32));  // as in p_term_vs_exact
    assert_int_equal(distinct_fine, 400);
    assert_true(worst_coarse > 10);  // the test can tell the two apart
}

template <typename S>
void pd_count_steps() {
    control::Pd<S, 1> pd;
    control::PdConfig<S, 1> cfg{};
    cfg.kp(0) = S(100);
    cfg.kd(0) = S(0);
    cfg.gravity_compensation = false;
    cfg.tau_max(0) = S(1000);
    cfg.model = nullptr;
    assert_int_equal(pd.configure(cfg), control::ControlStatus::kOk);
    count_steps_vs_double<S>("PD", [&](const control::JointState<S, 1>& s, S q_ref) {
        return pd.update(s, control::JointReference<S, 1>::hold(model::VecN<S, 1>::Constant(q_ref))).tau(0).raw();
    });
}

template <typename S>
void pid_count_steps() {
    control::Pid<S, 1> pid;
    control::PidConfig<S, 1> cfg{};
    cfg.kp(0) = S(100);
    cfg.ki(0) = S(0);
    cfg.kd(0) = S(0);
    cfg.tf(0) = S::from_ratio(1, 100);
    cfg.rate_hz = 1000;
    cfg.kt(0) = S(0);
    cfg.i_max(0) = S(0);
    cfg.tau_max(0) = S(1000);
    cfg.ff_vel(0) = S(0);
    cfg.ff_acc(0) = S(0);
    assert_int_equal(pid.configure(cfg), control::ControlStatus::kOk);
    count_steps_vs_double<S>("PID", [&](const control::JointState<S, 1>& s, S q_ref) {
        pid.reset();  // no derivative or integral term: the P term alone
        return pid.update(s, control::JointReference<S, 1>::hold(model::VecN<S, 1>::Constant(q_ref))).tau(0).raw();
    });
}

void test_pd_count_steps(void**) {
    pd_count_steps<q20>();
    pd_count_steps<q16>();
}
void test_pid_count_steps(void**) {
    pid_count_steps<q20>();
    pid_count_steps<q16>();
}

// Computed torque (gravity only, at rest) on rrr3 in Q16.16, K_P = (4 pi)^2:
// over 400 consecutive counts of joint 3's 2^24 encoder (q steps 10 times)
// every count moves the torque; while q holds, by M(q) K_P 2 pi c / 2^24
// from the plateau's first count (double, the same q; spans up to 938 LSB)
// within |M(j, 3)| + 6 LSB (y_3 is rounded to Q16.16 at both ends, the
// RNEA rounds: 0.91 of that seen). With q alone the torque moves only when q's
// rounding steps (and is then off by up to M K_P x 0.5 LSB of q).
void test_computed_torque_count_steps(void**) {
    using V3 = model::VecN<q16, 3>;
    using D3 = model::VecN<double, 3>;
    JointEstimator<q16, 3> est;
    const EncoderScale scale[3] = {{1 << 24, true}, {1 << 24, true}, {1 << 24, true}};
    assert_int_equal(est.configure(scale, q16(50), 1000), EstimatorStatus::kOk);
    const double kp = 16 * 3.14159265358979323846 * 3.14159265358979323846;
    control::ComputedTorque<q16, 3> ct;
    assert_int_equal(ct.configure({control::ComputedTorqueVariant::kGravityOnly, V3::Constant(q16::from_double(kp)),
                                   V3::Zero(), V3::Zero(), V3::Constant(q16(30000)),
                                   &robots::rrr3::q16_raw::kParamsQ16}),
                     control::ControlStatus::kOk);
    const control::JointReference<q16, 3> ref = control::JointReference<q16, 3>::hold(V3(q16(0), q16(1), q16(-1)));
    const int32_t c0[3] = {0, 2670000, -2660000};  // about (0, 1, -1) rad
    int distinct_fine = 0, distinct_coarse = 0, q_steps = 0, compared = 0;
    long double worst = 0, widest = 0;
    V3 last_fine = V3::Zero(), last_coarse = V3::Zero(), start_tau = V3::Zero();
    int start_k = 0;
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 400; ++k) {
        const int32_t c[3] = {c0[0], c0[1], c0[2] + k};
        const V3 q_before = est.q();
        est.update(c);
        const control::FineAngles<3> qf = est.q_fine();
        const V3 t_fine = ct.update({est.q(), V3::Zero(), &qf}, ref).tau;
        const V3 t_coarse = ct.update({est.q(), V3::Zero()}, ref).tau;
        if (k > 0) {
            distinct_fine += t_fine != last_fine;
            distinct_coarse += t_coarse != last_coarse;
        }
        if (k == 0 || est.q() != q_before) {  // a new plateau of q: M at it (double)
            q_steps += k > 0;
            D3 q_d;
            for (int j = 0; j < 3; ++j) q_d(j) = est.q()(j).to_double();
            m = model::mass_matrix(robots::rrr3::kParams, q_d);
            start_tau = t_fine, start_k = k;
        } else {
            for (int j = 0; j < 3; ++j) {
                // e falls by one count a step: -M(j, 3) K_P 2 pi / 2^24 per count, in LSB.
                const long double want = -m(j, 2) * kp * 2 * kPi / (1 << 24) * 65536 * (k - start_k);
                const long double got = static_cast<long double>(t_fine(j).raw()) - start_tau(j).raw();
                worst = std::fmax(worst, std::fabs(got - want) / (std::fabs(m(j, 2)) + 6));
                widest = std::fmax(widest, std::fabs(want));
            }
            ++compared;
        }
        last_fine = t_fine, last_coarse = t_coarse;
    }
    print_message("computed torque Q16: 399 single counts of 2^24 (q steps %d): torque changes %d times with q_fine "
                  "(within a plateau of q vs M K_P dq: worst %.2Lf of the bound over %d, spans up to %.0Lf LSB), %d "
                  "without\n",
                  q_steps, distinct_fine, worst, compared, widest, distinct_coarse);
    assert_int_equal(distinct_fine, 399);
    assert_true(worst <= 1);
    assert_true(compared > 350);
    assert_true(distinct_coarse <= q_steps);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fine_angle_q20), cmocka_unit_test(test_fine_angle_q16),
        cmocka_unit_test(test_one_count_steps), cmocka_unit_test(test_p_term_q20),
        cmocka_unit_test(test_p_term_q16),     cmocka_unit_test(test_pd_count_steps),
        cmocka_unit_test(test_pid_count_steps), cmocka_unit_test(test_computed_torque_count_steps),
    };
    return cmocka_run_group_tests_name("fine joint error", tests, nullptr, nullptr);
}
