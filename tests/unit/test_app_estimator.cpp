// The joint estimator (firmware/app/joint_estimator.hpp): positions from
// encoder counts exactly rounded in Q16.16 (revolute and prismatic, multi-turn),
// the filtered-difference rate against the Tustin low-pass computed here in
// double, a constant-rate ramp read back at its rate, bad scales rejected.
#include <cmath>
#include <cstdint>
#include <random>

#include "app/joint_estimator.hpp"
#include "fx/eigen.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using tauq::app::EncoderScale;
using tauq::app::EstimatorStatus;
using tauq::app::JointEstimator;
using tauq::fx::q16;

void test_positions_exact(void**) {
    JointEstimator<q16, 2> est;
    const EncoderScale scale[2] = {{1 << 20, true}, {100000, false}};  // 2^20 counts/rev; 10 um counts
    assert_int_equal(est.configure(scale, q16(50), 1000), EstimatorStatus::kOk);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int32_t> counts(-(1 << 24), 1 << 24);  // +-16 turns, +-168 m
    double worst = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const int32_t c[2] = {counts(rng), counts(rng) / 64};
        est.update(c);
        const double want[2] = {2 * M_PI * c[0] / (1 << 20), c[1] / 100000.0};
        for (int i = 0; i < 2; ++i) worst = std::fmax(worst, std::fabs(est.q()(i).to_double() - want[i]) * 65536);
    }
    print_message("positions from counts, 20000 samples up to 16 turns / 168 m: worst %.3f LSB of Q16\n", worst);
    assert_true(worst <= 0.5 + 1e-6);
}

// Rate of a ramp of 37 counts per tick after the filter settles, and the
// step response against the same Tustin filter in double.
void test_rate_filter(void**) {
    JointEstimator<q16, 1> f;
    JointEstimator<double, 1> d;
    const EncoderScale scale[1] = {{1 << 20, true}};
    assert_int_equal(f.configure(scale, q16(50), 1000), EstimatorStatus::kOk);
    assert_int_equal(d.configure(scale, 50.0, 1000), EstimatorStatus::kOk);
    const double rate = 37 * 1000 * 2 * M_PI / (1 << 20);  // rad/s
    const double two_tau_rate = 1000 / (M_PI * 50), a = (two_tau_rate - 1) / (two_tau_rate + 1);
    double v = 0, x_prev = 0, worst_d = 0, worst_f = 0;
    for (int k = 0; k < 300; ++k) {
        const int32_t c[1] = {37 * k};
        f.update(c);
        d.update(c);
        const double x = k == 0 ? 0 : rate;
        v = k == 0 ? 0 : a * v + (1 - a) / 2 * (x + x_prev);
        x_prev = x;
        worst_d = std::fmax(worst_d, std::fabs(d.qd()(0) - v));
        worst_f = std::fmax(worst_f, std::fabs(f.qd()(0).to_double() - v));
    }
    print_message("ramp %.4f rad/s, fc 50 Hz: settled %.6f (double) %.6f (Q16); vs closed form %.1e / %.2f LSB\n", rate,
                  d.qd()(0), f.qd()(0).to_double(), worst_d, worst_f * 65536);
    assert_true(worst_d < 1e-9);  // the firmware takes pi to 9 digits for the cutoff
    assert_true(worst_f * 65536 < 4);
    assert_true(std::fabs(d.qd()(0) - rate) < 1e-9);
    // Q16: each tick rounds a v (a = 0.73 here): steady error up to 0.5 / (1 - a) LSB.
    f.reset();
    const int32_t still[1] = {12345};
    f.update(still);
    assert_int_equal(f.qd()(0).raw(), 0);  // restarts at rest
}

// counts -> units by a shift for 2^n-count encoders: the same raw value as
// the rounded 64-bit division it replaces (written out here), revolute and
// prismatic, over every count within +-2^16 and random counts up to the
// int32 clamp, for 2^0 .. 2^30 counts and for non-powers of two.
void test_power_of_two_scale_matches_division(void**) {
    auto by_division = [](int64_t counts, EncoderScale e) {
        const int64_t c = counts > INT32_MAX ? INT32_MAX : (counts < INT32_MIN ? INT32_MIN : counts);
        const int64_t num = e.revolute ? c * 1686629713 : c * 65536;
        const int64_t den = e.revolute ? int64_t{e.counts} << 12 : int64_t{e.counts};
        const int64_t q = num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
        return q > INT32_MAX ? INT32_MAX : (q < INT32_MIN ? INT32_MIN : static_cast<int32_t>(q));
    };
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int64_t> any(-(int64_t{1} << 33), int64_t{1} << 33);
    const int32_t others[] = {1000, 4096 * 3, 1 << 20 | 1, 2000000};
    auto check = [&](EncoderScale e) {
        const tauq::app::detail::CountsToUnits<q16> to_units(e);
        auto one = [&](int64_t c) {
            const int32_t got = to_units(c).raw();
            if (got != by_division(c, e))
                fail_msg("counts %lld scale %d revolute %d: %d want %d", (long long)c, e.counts, e.revolute, got,
                         by_division(c, e));
        };
        for (int64_t c = -(1 << 16); c <= (1 << 16); ++c) one(c);
        for (int i = 0; i < 20000; ++i) one(any(rng));
    };
    for (bool revolute : {true, false}) {
        for (int n = 0; n <= 30; ++n) check({int32_t{1} << n, revolute});
        for (int32_t k : others) check({k, revolute});
    }
}

void test_bad_configuration(void**) {
    JointEstimator<double, 1> e;
    const EncoderScale good[1] = {{4096, true}}, bad[1] = {{0, true}};
    assert_int_equal(e.configure(bad, 50.0, 1000), EstimatorStatus::kBadScale);
    assert_int_equal(e.configure(good, 0.0, 1000), EstimatorStatus::kBadCutoff);
    assert_int_equal(e.configure(good, 600.0, 1000), EstimatorStatus::kBadCutoff);  // above Nyquist
    assert_int_equal(e.configure(good, NAN, 1000), EstimatorStatus::kBadCutoff);
    assert_int_equal(e.configure(good, 50.0, 0), EstimatorStatus::kBadRate);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_positions_exact),
        cmocka_unit_test(test_rate_filter),
        cmocka_unit_test(test_power_of_two_scale_matches_division),
        cmocka_unit_test(test_bad_configuration),
    };
    return cmocka_run_group_tests_name("app: joint estimator", tests, nullptr, nullptr);
}
