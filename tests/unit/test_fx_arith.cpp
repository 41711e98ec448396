// Fixed<F> arithmetic against exact long double references: rounding to
// nearest (ties away from zero), saturation at both ends, INT32_MIN, x/0.
#include <cmath>
#include <cstdint>
#include <random>

#include "fx/fixed.hpp"
#include "support/cmocka.hpp"

namespace {

using tauq::fx::Fixed;
using tauq::fx::q16;
namespace fx = tauq::fx;
using namespace tauq::fx;  // _q16 literal

// Exact reference: v in LSB, rounded ties away from zero, clamped.
struct Ref {
    int32_t raw;
    bool saturated;
};
Ref ref_round(long double v) {
    const long double r = v >= 0 ? std::floor(v + 0.5L) : -std::floor(-v + 0.5L);
    if (r > INT32_MAX) return {INT32_MAX, true};
    if (r < INT32_MIN) return {INT32_MIN, true};
    return {static_cast<int32_t>(r), false};
}

// Interesting raw values: the ends, around zero and one, around half-LSB ties.
const int32_t kEdges[] = {INT32_MIN, INT32_MIN + 1, -65537, -65536, -65535, -32769, -32768, -32767, -2, -1, 0,
                          1,         2,             32767,  32768,  32769,  65535,  65536,  65537,  INT32_MAX - 1,
                          INT32_MAX};

template <typename Op, typename RefOp>
void check_all_pairs(Op op, RefOp ref) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    std::uniform_int_distribution<int32_t> small(-(8 << 16), 8 << 16);
    auto one = [&](int32_t a, int32_t b) {
        fx::clear_status();
        const q16 got = op(q16::from_raw(a), q16::from_raw(b));
        const Ref want = ref(static_cast<long double>(a), static_cast<long double>(b));
        if (got.raw() != want.raw) fail_msg("a=%d b=%d: got %d want %d", a, b, got.raw(), want.raw);
        const bool flagged = (fx::status() & fx::kSaturated) != 0;
        if (flagged != want.saturated) fail_msg("a=%d b=%d: saturation flag %d want %d", a, b, flagged, want.saturated);
    };
    for (int32_t a : kEdges)
        for (int32_t b : kEdges) one(a, b);
    for (int i = 0; i < 200000; ++i) one(any(rng), any(rng));
    for (int i = 0; i < 200000; ++i) one(small(rng), small(rng));
    for (int i = 0; i < 100000; ++i) one(any(rng), small(rng));
}

void test_add_sub(void**) {
    check_all_pairs([](q16 a, q16 b) { return a + b; }, [](long double a, long double b) { return ref_round(a + b); });
    check_all_pairs([](q16 a, q16 b) { return a - b; }, [](long double a, long double b) { return ref_round(a - b); });
}

void test_mul(void**) {
    check_all_pairs([](q16 a, q16 b) { return a * b; },
                    [](long double a, long double b) { return ref_round(a * b / 65536); });
}

void test_mul_rounding_is_odd_symmetric(void**) {
    // 0.5 LSB ties: +0.5 -> 1, -0.5 -> -1 (ties away from zero).
    assert_int_equal((q16::from_raw(1) * q16::from_raw(32768)).raw(), 1);
    assert_int_equal((q16::from_raw(-1) * q16::from_raw(32768)).raw(), -1);
    assert_int_equal((q16::from_raw(1) * q16::from_raw(32767)).raw(), 0);
    assert_int_equal((q16::from_raw(-1) * q16::from_raw(32767)).raw(), 0);
}

// round_shift's branch-free form against the two-branch definition (ties
// away from zero: round(-x) == -round(x)) for every shift the code uses,
// at the ties, around zero and at the ends of its precondition.
void test_round_shift_matches_two_branch_form(void**) {
    auto two_branch = [](int64_t v, int s) {
        const int64_t h = int64_t{1} << (s - 1);
        return v >= 0 ? (v + h) >> s : -((-v + h) >> s);
    };
    std::mt19937_64 rng(11);
    for (int s = 1; s <= 48; ++s) {
        const int64_t h = int64_t{1} << (s - 1);
        const int64_t lim = INT64_MAX - h;  // |v| < 2^63 - 2^(s-1)
        const int64_t around[] = {0, 1, -1, h, -h, h - 1, -(h - 1), h + 1, -(h + 1), 2 * h, -2 * h, 3 * h, -3 * h,
                                  lim - 1, -(lim - 1)};
        for (int64_t v : around)
            if (fx::detail::round_shift(v, s) != two_branch(v, s)) fail_msg("v=%lld s=%d", (long long)v, s);
        std::uniform_int_distribution<int64_t> any(-(lim - 1), lim - 1);
        std::uniform_int_distribution<int64_t> near(-8 * h, 8 * h);
        for (int i = 0; i < 20000; ++i) {
            const int64_t a = any(rng), b = near(rng);
            if (fx::detail::round_shift(a, s) != two_branch(a, s)) fail_msg("v=%lld s=%d", (long long)a, s);
            if (fx::detail::round_shift(b, s) != two_branch(b, s)) fail_msg("v=%lld s=%d", (long long)b, s);
        }
    }
}

void test_div(void**) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    std::uniform_int_distribution<int32_t> small(-(100 << 16), 100 << 16);
    auto one = [&](int32_t a, int32_t b) {
        if (b == 0) return;
        fx::clear_status();
        const q16 got = q16::from_raw(a) / q16::from_raw(b);
        const Ref want = ref_round(static_cast<long double>(a) * 65536 / b);
        if (got.raw() != want.raw) fail_msg("%d / %d: got %d want %d", a, b, got.raw(), want.raw);
        if (((fx::status() & fx::kSaturated) != 0) != want.saturated) fail_msg("%d / %d: flag", a, b);
    };
    for (int32_t a : kEdges)
        for (int32_t b : kEdges) one(a, b);
    for (int i = 0; i < 200000; ++i) one(any(rng), any(rng));
    for (int i = 0; i < 200000; ++i) one(small(rng), small(rng));
}

void test_div_by_zero_saturates_and_flags(void**) {
    fx::clear_status();
    assert_int_equal((3_q16 / q16(0)).raw(), INT32_MAX);
    assert_true(fx::status() & fx::kDivByZero);
    fx::clear_status();
    assert_int_equal((-3_q16 / q16(0)).raw(), INT32_MIN);
    assert_true(fx::status() & fx::kDivByZero);
    fx::clear_status();
    assert_int_equal(q16::from_ratio(5, 0).raw(), INT32_MAX);
    assert_true(fx::status() & fx::kDivByZero);
}

void test_negate_and_abs_of_int32_min(void**) {
    fx::clear_status();
    assert_int_equal((-q16::min()).raw(), INT32_MAX);
    assert_true(fx::status() & fx::kSaturated);
    fx::clear_status();
    assert_int_equal(abs(q16::min()).raw(), INT32_MAX);
    assert_true(fx::status() & fx::kSaturated);
    fx::clear_status();
    assert_int_equal(abs(-2_q16).raw(), 2 << 16);
    assert_int_equal((-q16::max()).raw(), INT32_MIN + 1);
    assert_int_equal(fx::status(), 0);
}

void test_flag_is_sticky_until_cleared(void**) {
    fx::clear_status();
    (void)(q16::max() + q16(1));
    (void)(1_q16 + 1_q16);  // a clean operation does not clear it
    assert_true(fx::status() & fx::kSaturated);
    fx::clear_status();
    assert_int_equal(fx::status(), 0);
}

void test_literals_are_exact_and_constexpr(void**) {
    constexpr q16 a = 1.5_q16;
    static_assert(a.raw() == 98304, "1.5 in Q16.16");
    static_assert((3.14159265358979_q16).raw() == 205887, "pi rounds to 205887");
    static_assert((1e-3_q16).raw() == 66, "1e-3 * 65536 = 65.536");
    static_assert((0.5e1_q16).raw() == 5 << 16, "exponent");
    static_assert((32767.99999_q16).raw() == INT32_MAX, "largest");
    static_assert(q16::from_ratio(1, 3).raw() == 21845, "1/3");
    static_assert(q16::from_ratio(-1, 3).raw() == -21845, "-1/3");
    static_assert(q16(-7).raw() == -7 * 65536, "from int");
    assert_int_equal(a.raw(), 98304);
}

void test_int_and_double_conversions(void**) {
    fx::clear_status();
    assert_int_equal(q16(40000).raw(), INT32_MAX);  // beyond 32767: saturates
    assert_true(fx::status() & fx::kSaturated);
    assert_int_equal((2.5_q16).to_int(), 3);
    assert_int_equal((-2.5_q16).to_int(), -3);
    assert_int_equal(q16::from_double(-1.25).raw(), -81920);
    assert_int_equal(q16::from_double(1e9).raw(), INT32_MAX);
    assert_int_equal(q16::from_double(-1e9).raw(), INT32_MIN);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-32000.0, 32000.0);
    for (int i = 0; i < 100000; ++i) {
        const double d = u(rng);
        const q16 x = q16::from_double(d);
        assert_true(std::fabs(x.to_double() - d) <= 0.5 / 65536 + 1e-12);
    }
}

void test_other_formats(void**) {
    using q24 = Fixed<24>;
    using q8 = Fixed<8>;
    assert_int_equal((q24::from_ratio(1, 2) * q24::from_ratio(1, 2)).raw(), 1 << 22);
    assert_int_equal((q8(100) * q8(100)).raw(), 10000 << 8);
    fx::clear_status();
    assert_int_equal((q24(100) * q24(100)).raw(), INT32_MAX);  // 10000 > 127
    assert_true(fx::status() & fx::kSaturated);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_add_sub),
        cmocka_unit_test(test_mul),
        cmocka_unit_test(test_mul_rounding_is_odd_symmetric),
        cmocka_unit_test(test_round_shift_matches_two_branch_form),
        cmocka_unit_test(test_div),
        cmocka_unit_test(test_div_by_zero_saturates_and_flags),
        cmocka_unit_test(test_negate_and_abs_of_int32_min),
        cmocka_unit_test(test_flag_is_sticky_until_cleared),
        cmocka_unit_test(test_literals_are_exact_and_constexpr),
        cmocka_unit_test(test_int_and_double_conversions),
        cmocka_unit_test(test_other_formats),
    };
    return cmocka_run_group_tests_name("fx arithmetic", tests, nullptr, nullptr);
}
