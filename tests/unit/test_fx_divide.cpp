// fx::divide against Fixed<F>::operator/ (itself tested against long double
// in test_fx_arith): the same raw result and the same status flags, for the
// edges of the range, ties, quotients at and beyond 2^31 and 2^32, random
// pairs of every magnitude, in Q16.16 and Q4.27; and the 64-by-32 kernel
// against the compiler's 64-bit division.
#include <cstdint>

#include "fx/divide.hpp"
#include "support/cmocka.hpp"

namespace {

namespace fx = tauq::fx;
using fx::Fixed;

const int32_t kEdges[] = {INT32_MIN, INT32_MIN + 1, -65537, -65536, -65535, -32769, -32768, -32767, -3, -2, -1, 0,
                          1,         2,             3,      32767,  32768,  32769,  65535,  65536,  65537,
                          1 << 30,   INT32_MAX - 1, INT32_MAX};

struct XorShift {  // values of every magnitude: a random word shifted right by a random count
    uint64_t x = 88172645463325252ull;
    uint64_t next() {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        return x;
    }
    int32_t any_raw() {
        const uint64_t v = next();
        return static_cast<int32_t>(static_cast<uint32_t>(v >> 32) >> (v % 32));
    }
};

template <int F>
long check_against_operator(int random_pairs) {
    long checked = 0;
    auto one = [&](int32_t a, int32_t b) {
        ++checked;
        const Fixed<F> x = Fixed<F>::from_raw(a), y = Fixed<F>::from_raw(b);
        fx::clear_status();
        const int32_t want = (x / y).raw();
        const uint32_t want_flags = fx::status();
        fx::clear_status();
        const int32_t got = fx::divide(x, y).raw();
        const uint32_t got_flags = fx::status();
        if (got != want || got_flags != want_flags)
            fail_msg("Q%d divide(%d, %d) = %d (flags %u), operator/ %d (flags %u)", F, a, b, got, got_flags, want,
                     want_flags);
    };
    for (int32_t a : kEdges)
        for (int32_t b : kEdges) one(a, b);
    // exact ties: a 2^F / (c 2^(F+1)) = a / (2c) ends in one half when a = c mod 2c
    for (int32_t c = 1; c < 64 && (int64_t{c} << (F + 1)) <= INT32_MAX; ++c)
        for (int32_t a = -4 * c; a <= 4 * c; ++a) one(a, c << (F + 1)), one(a, -(c << (F + 1)));
    for (int32_t b = 1; b < 2048; ++b)  // small divisors: large quotients, up to saturation
        for (int32_t a = -70000; a <= 70000; a += 997) one(a, b);
    XorShift r;
    for (int k = 0; k < random_pairs; ++k) {
        const int32_t a = r.any_raw(), b = r.any_raw();
        one(a, b), one(-a, b), one(a, -b);
    }
    return checked;
}

void test_q16_matches_operator(void**) {
    print_message("Q16.16: %ld pairs identical\n", check_against_operator<16>(300000));
}

void test_q27_matches_operator(void**) {
    print_message("Q4.27: %ld pairs identical\n", check_against_operator<27>(100000));
}

void test_kernel_against_64_bit_division(void**) {
    XorShift r;
    for (int k = 0; k < 300000; ++k) {
        uint32_t d = static_cast<uint32_t>(r.next() >> 32) >> (r.next() % 32);
        if (d == 0) d = 1;
        const uint64_t lo = r.next() >> 32;
        const uint32_t hi = static_cast<uint32_t>(r.next() >> 32) % d;  // hi < d
        const uint64_t num = (uint64_t{hi} << 32) | lo;
        const uint32_t got = fx::detail::divide_64_by_32(hi, static_cast<uint32_t>(lo), d);
        if (got != num / d) fail_msg("%llu / %u = %u, not %llu", static_cast<unsigned long long>(num), d, got,
                                     static_cast<unsigned long long>(num / d));
    }
    // the largest quotients and the normalisation edges
    assert_int_equal(fx::detail::divide_64_by_32(0xFFFFFFFEu, 0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFFu);
    assert_int_equal(fx::detail::divide_64_by_32(0, 0xFFFFFFFFu, 1), 0xFFFFFFFFu);
    assert_int_equal(fx::detail::divide_64_by_32(0x7FFF, 0xFFFFFFFFu, 0x8000), 0xFFFFFFFFu);
    assert_int_equal(fx::detail::divide_64_by_32(1, 0, 3), 0x55555555u);
}

void test_floating_is_plain_division(void**) {
    assert_true(fx::divide(1.0, 4.0) == 0.25);
    assert_true(fx::divide(3.0f, -2.0f) == -1.5f);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_q16_matches_operator),
        cmocka_unit_test(test_q27_matches_operator),
        cmocka_unit_test(test_kernel_against_64_bit_division),
        cmocka_unit_test(test_floating_is_plain_division),
    };
    return cmocka_run_group_tests_name("fx divide", tests, nullptr, nullptr);
}
