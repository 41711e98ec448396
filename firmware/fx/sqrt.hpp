// Square root of Fixed<F>, exactly rounded, integer arithmetic only.
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"

namespace tauq::fx {

namespace detail {

// floor(sqrt(v)) by integer Newton from above: r' = (r + v / r) / 2 falls
// strictly until it reaches floor(sqrt(v)) from any start at or above it.
// The start 2^ceil(bits / 2) is within 2x: ~6 steps, each one 32-bit
// division (a single UDIV on the Cortex-M3, where a 64-bit one is a libgcc
// call of ~100 instructions).
constexpr uint32_t isqrt32(uint32_t v) {
    if (v == 0) return 0;
    const int bits = 32 - __builtin_clz(v);
    uint32_t r = uint32_t{1} << ((bits + 1) / 2);  // > sqrt(v); r + v / r <= 2^17 below
    for (;;) {
        const uint32_t next = (r + v / r) >> 1;
        if (next >= r) return r;
        r = next;
    }
}

// floor(sqrt(v)), digit by digit (two bits of v per result bit), starting at
// the highest set bit pair so small inputs take few iterations. 64-bit
// throughout: for the inputs beyond isqrt64's 32-bit recurrence.
constexpr uint32_t isqrt64_by_digits(uint64_t v) {
    if (v == 0) return 0;
    uint64_t bit = uint64_t{1} << ((63 - __builtin_clzll(v)) & ~1);
    uint64_t rem = v;
    uint64_t root = 0;
    while (bit != 0) {
        if (rem >= root + bit) {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return static_cast<uint32_t>(root);
}

// floor(sqrt(v)). v < 2^32: isqrt32. Below 2^56 (every Fixed<F> with
// F <= 24, Q16.16's raw << 16 < 2^47): isqrt32 of the top 31-32 bits m
// (v = m 4^t + low), then the t bit pairs of `low` by the digit recurrence
// rem' = 4 rem + pair, root' = 2 root (+1 if rem' >= 4 root + 1), whose
// remainder (< 2 root + 1 < 2^29) stays in 32 bits. Beyond: digit by digit
// in 64 bits.
constexpr uint32_t isqrt64(uint64_t v) {
    if ((v >> 32) == 0) return isqrt32(static_cast<uint32_t>(v));
    if ((v >> 56) != 0) return isqrt64_by_digits(v);
    const int bits = 64 - __builtin_clzll(v);  // 33 .. 56
    const int t = (bits - 31) / 2;             // 1 .. 12: m = v / 4^t < 2^32
    const uint32_t m = static_cast<uint32_t>(v >> (2 * t));
    uint32_t root = isqrt32(m);
    uint32_t rem = m - root * root;
    uint32_t low = static_cast<uint32_t>(v) << (32 - 2 * t);  // the 2t bits below m, top-aligned
    for (int i = 0; i < t; ++i) {
        rem = (rem << 2) | (low >> 30);
        low <<= 2;
        const uint32_t trial = (root << 2) | 1;
        root <<= 1;
        if (rem >= trial) {
            rem -= trial;
            root |= 1;
        }
    }
    return root;
}

}  // namespace detail

// sqrt(x) rounded to nearest; x < 0 gives 0 and raises kDomain.
template <int F>
constexpr Fixed<F> sqrt(Fixed<F> x) {
    if (x.raw() < 0) {
        raise(kDomain);
        return Fixed<F>(0);
    }
    const uint64_t v = static_cast<uint64_t>(x.raw()) << F;
    uint64_t r = detail::isqrt64(v);
    if (v - r * r > r) ++r;  // v > r^2 + r  <=>  v > (r + 1/2)^2 for integers
    return Fixed<F>::from_raw(static_cast<int32_t>(r));
}

}  // namespace tauq::fx
