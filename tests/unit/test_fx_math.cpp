// sin, cos, atan2, sqrt, wrap_angle (Q16.16) against long double, over dense
// sweeps; bounds are the targets (sqrt 1 LSB, atan2 4) or, for sin
// and cos, the measured error (docs/fixed-point.md): Q16.16's linear
// interpolation 0.81 LSB, Q11.20's second-order step 0.54 (its linear
// interpolation was 5.3).
#include <cmath>

#include "support/cmocka.hpp"
#include "support/fx_sweeps.hpp"

namespace {

using namespace tauq::test;
namespace fx = tauq::fx;

void assert_bound(const char* what, const ErrorStats& s, long double bound) {
    print_message("%s: %lld samples, max %.3Lf LSB, rms %.3Lf LSB\n", what, s.count, s.max_abs, s.rms());
    if (s.max_abs > bound) fail_msg("%s: max error %.3Lf LSB at raw %d exceeds %.2Lf", what, s.max_abs, s.worst_input, bound);
}

void test_sin_full_circle(void**) { assert_bound("sin", sweep_sin(), 0.85); }
void test_cos_full_circle(void**) { assert_bound("cos", sweep_cos(), 0.85); }
void test_sincos_full_circle(void**) { assert_bound("sincos", sweep_sincos(), 0.85); }
void test_sin_large_angles(void**) { assert_bound("sin large", sweep_sin_large(), 0.9); }

// Q11.20 (iiwa14, omni3): 0.5 LSB of the final rounding + the step's h^3/6 = 0.04.
void test_sin_q20(void**) { assert_bound("sin Q11.20", sweep_sin<20>(), 0.55); }
void test_cos_q20(void**) { assert_bound("cos Q11.20", sweep_cos<20>(), 0.55); }
void test_sincos_q20(void**) { assert_bound("sincos Q11.20", sweep_sincos<20>(), 0.55); }
// Beyond a few turns the binary angle's constant 2^33/(2 pi), held to 31
// bits (relative 3.7e-10), adds up to 0.8 LSB at 2048 rad.
void test_sin_large_q20(void**) { assert_bound("sin large Q11.20", sweep_sin_large<20>(), 0.75); }
void test_atan2(void**) { assert_bound("atan2", sweep_atan2(), 4); }
void test_sqrt(void**) { assert_bound("sqrt", sweep_sqrt(), 1); }
void test_wrap(void**) { assert_bound("wrap", sweep_wrap(), 1); }

void test_quadrant_points_exact(void**) {
    const q16 half_pi = q16::from_raw(102944);  // round(pi/2 * 2^16)
    const q16 pi = q16::from_raw(205887);
    assert_int_equal(fx::sin(q16(0)).raw(), 0);
    assert_int_equal(fx::cos(q16(0)).raw(), 65536);
    assert_int_equal(fx::sin(half_pi).raw(), 65536);
    assert_int_equal(fx::sin(-half_pi).raw(), -65536);
    assert_int_equal(fx::cos(pi).raw(), -65536);
    assert_int_equal(fx::cos(-pi).raw(), -65536);
    assert_in_range(fx::cos(-half_pi).raw() + 2, 0, 4);  // ~0, the CMSIS-DSP trap
    assert_in_range(fx::sin(pi).raw() + 2, 0, 4);
    const auto sc = fx::sincos(-half_pi);
    assert_int_equal(sc.sin.raw(), fx::sin(-half_pi).raw());
    assert_int_equal(sc.cos.raw(), fx::cos(-half_pi).raw());
}

void test_quadrant_points_exact_q20(void**) {
    using q20 = fx::Fixed<20>;
    const q20 half_pi = q20::from_raw(1647099);  // round(pi/2 * 2^20)
    const q20 pi = q20::from_raw(3294199);
    const int32_t one = 1 << 20;
    assert_int_equal(fx::sin(q20(0)).raw(), 0);
    assert_int_equal(fx::cos(q20(0)).raw(), one);
    assert_int_equal(fx::sin(half_pi).raw(), one);
    assert_int_equal(fx::sin(-half_pi).raw(), -one);
    assert_int_equal(fx::cos(pi).raw(), -one);
    assert_int_equal(fx::cos(-pi).raw(), -one);
    // cos(round(pi/2)) = pi/2 - 1647099 2^-20 = 0.33 LSB, sin(round(pi)) = -0.34 LSB: both round to 0.
    assert_int_equal(fx::cos(-half_pi).raw(), 0);
    assert_int_equal(fx::sin(pi).raw(), 0);
    const auto sc = fx::sincos(-half_pi);
    assert_int_equal(sc.sin.raw(), -one);
    assert_int_equal(sc.cos.raw(), 0);
}

void test_atan2_axes_and_range(void**) {
    const int32_t pi = 205887;
    assert_int_equal(fx::atan2(q16(0), q16(0)).raw(), 0);
    assert_int_equal(fx::atan2(q16(0), q16(1)).raw(), 0);
    assert_int_equal(fx::atan2(q16(0), q16(-1)).raw(), pi);  // (-pi, pi]: +pi on the negative x axis
    assert_int_equal(fx::atan2(q16(1), q16(0)).raw(), 102944);
    assert_int_equal(fx::atan2(q16(-1), q16(0)).raw(), -102944);
    // -3pi/4 = -154415.4 LSB: within 1 LSB, and no overflow on INT32_MIN.
    assert_in_range(fx::atan2(q16::min(), q16::min()).raw(), -154416, -154414);
    assert_in_range(fx::atan2(q16::max(), q16::min()).raw(), 154414, 154416);
}

void test_sqrt_domain(void**) {
    fx::clear_status();
    assert_int_equal(fx::sqrt(q16(-1)).raw(), 0);
    assert_true(fx::status() & fx::kDomain);
    fx::clear_status();
    assert_int_equal(fx::sqrt(q16(4)).raw(), 2 << 16);
    assert_int_equal(fx::sqrt(q16::max()).raw(), 11863283);  // sqrt(32768) * 2^16
    assert_int_equal(fx::status(), 0);
}

void test_wrap_interval(void**) {
    const int32_t pi = 205887;
    assert_int_equal(fx::wrap_angle(q16::from_raw(pi)).raw(), pi);    // +pi stays
    // pi * 2^16 = 205887.4: raw -205887 lies inside (-pi, pi], -205888 beyond -pi.
    assert_int_equal(fx::wrap_angle(q16::from_raw(-pi)).raw(), -pi);
    assert_int_equal(fx::wrap_angle(q16::from_raw(-pi - 1)).raw(), pi);
    assert_int_equal(fx::wrap_angle(q16::from_raw(3 * pi)).raw(), 205886);  // 9.424760 - 2pi
    assert_int_equal(fx::wrap_angle(q16::from_raw(12345)).raw(), 12345);
    for (int32_t r = INT32_MIN; r < INT32_MAX - 99991; r += 99991) {
        const int32_t w = fx::wrap_angle(q16::from_raw(r)).raw();
        if (w <= -pi || w > pi) fail_msg("wrap(%d) = %d outside (-pi, pi]", r, w);
    }
}

// floor(sqrt(v)) checked by its definition, r^2 <= v < (r + 1)^2 (in 128
// bits), on both sides of every path of detail::isqrt64: below 2^32 (Newton),
// 2^32 .. 2^56 (Newton on the top bits + digit recurrence), beyond (digits).
bool is_floor_sqrt(uint64_t v, uint64_t r) {
    const unsigned __int128 lo = static_cast<unsigned __int128>(r) * r;
    const unsigned __int128 hi = static_cast<unsigned __int128>(r + 1) * (r + 1);
    return lo <= v && v < hi;
}

void test_isqrt64_exact(void**) {
    long checked = 0;
    auto check = [&](uint64_t v) {
        ++checked;
        const uint32_t r = fx::detail::isqrt64(v);
        if (!is_floor_sqrt(v, r)) fail_msg("isqrt64(%llu) = %u", static_cast<unsigned long long>(v), r);
    };
    for (uint64_t v = 0; v < (1u << 20); ++v) check(v);
    // each side of perfect squares, roots spread over 0 .. 2^32
    for (uint64_t r = 1; r < (uint64_t{1} << 32); r += 1 + (r >> 6)) {
        check(r * r - 1);
        check(r * r);
        check(r * r + 2 * r);  // (r + 1)^2 - 1
    }
    for (int b = 1; b < 64; ++b) {
        const uint64_t p = uint64_t{1} << b;
        check(p - 1);
        check(p);
        check(p + 1);
    }
    check(~uint64_t{0});
    uint64_t x = 88172645463325252ull;  // xorshift64: values of every magnitude
    for (int k = 0; k < 200000; ++k) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        check(x >> (x % 64));
    }
    print_message("isqrt64: %ld values exact\n", checked);
}

// Q16.16 sqrt is round-to-nearest of sqrt(raw 2^16): (2r - 1)^2 < 4v < (2r + 1)^2.
void test_sqrt_rounded_exactly(void**) {
    for (int64_t raw = 0; raw <= INT32_MAX; raw += 1 + (raw >> 10)) {
        const uint64_t v = static_cast<uint64_t>(raw) << 16;
        const int64_t r = fx::sqrt(q16::from_raw(static_cast<int32_t>(raw))).raw();
        const unsigned __int128 v4 = static_cast<unsigned __int128>(v) * 4;
        const unsigned __int128 below = static_cast<unsigned __int128>(2 * r - 1) * (2 * r - 1);
        const unsigned __int128 above = static_cast<unsigned __int128>(2 * r + 1) * (2 * r + 1);
        if (!((r == 0 || below < v4) && v4 < above)) fail_msg("sqrt(raw %lld) = raw %lld", static_cast<long long>(raw), static_cast<long long>(r));
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sin_full_circle),   cmocka_unit_test(test_cos_full_circle),
        cmocka_unit_test(test_sincos_full_circle), cmocka_unit_test(test_sin_large_angles),
        cmocka_unit_test(test_sin_q20),           cmocka_unit_test(test_cos_q20),
        cmocka_unit_test(test_sincos_q20),        cmocka_unit_test(test_sin_large_q20),
        cmocka_unit_test(test_quadrant_points_exact_q20), cmocka_unit_test(test_atan2),
        cmocka_unit_test(test_sqrt),              cmocka_unit_test(test_wrap),
        cmocka_unit_test(test_quadrant_points_exact), cmocka_unit_test(test_atan2_axes_and_range),
        cmocka_unit_test(test_sqrt_domain),       cmocka_unit_test(test_wrap_interval),
        cmocka_unit_test(test_isqrt64_exact),     cmocka_unit_test(test_sqrt_rounded_exactly),
    };
    return cmocka_run_group_tests_name("fx math", tests, nullptr, nullptr);
}
