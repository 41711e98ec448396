// a / b for every scalar, with fixed point's result bit for bit (value,
// rounding, saturation and flags of Fixed<F>::operator/), without the 64-bit
// division: on the Cortex-M3 that is a libgcc call (__aeabi_ldivmod,
// ~100-350 instructions); here it is two 32-by-16-bit steps of the hardware
// UDIV (Knuth's algorithm D with 16-bit digits), ~40 instructions. For the
// hot divisions of the model code (Cholesky, LDLT pivots).
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"
#include "fx/generic.hpp"  // kIsFixed

namespace tauq::fx {

namespace detail {

// One 16-bit quotient digit of (rem 2^16 + next) / d for a normalised d
// (top bit set; d1, d0 its halves) and rem < d; rem becomes the remainder.
// rem / d1 overestimates the digit by at most 2; d's low half corrects it.
// The arithmetic is mod 2^32, as exact as the true remainder (< d).
TAUQ_FX_INLINE constexpr uint32_t quotient_digit(uint32_t& rem, uint32_t next, uint32_t d, uint32_t d1, uint32_t d0) {
    uint32_t q = rem / d1;
    uint32_t rhat = rem - q * d1;
    while (q > 0xFFFFu || q * d0 > ((rhat << 16) | next)) {
        --q;
        rhat += d1;
        if (rhat > 0xFFFFu) break;
    }
    rem = (rem << 16) + next - q * d;
    return q;
}

// floor((hi 2^32 + lo) / d) for hi < d (the quotient fits 32 bits), d > 0:
// Knuth's algorithm D with 16-bit digits on d and the numerator normalised
// (shifted until d's top bit is set).
TAUQ_FX_INLINE constexpr uint32_t divide_64_by_32(uint32_t hi, uint32_t lo, uint32_t d) {
    const int s = __builtin_clz(d);
    d <<= s;
    const uint32_t d1 = d >> 16, d0 = d & 0xFFFFu;
    uint32_t rem = s == 0 ? hi : (hi << s) | (lo >> (32 - s));
    const uint32_t n10 = lo << s;
    const uint32_t q1 = quotient_digit(rem, n10 >> 16, d, d1, d0);
    const uint32_t q0 = quotient_digit(rem, n10 & 0xFFFFu, d, d1, d0);
    return (q1 << 16) | q0;
}

// divide_by() below on a raw value with a constant divisor D: bit for bit,
// inlined (a multiply, not a call, on the M3).
template <int D>
TAUQ_FX_INLINE constexpr int32_t divide_raw_by(int32_t r) {
    const int32_t q = r / D, m = r - q * D;  // m has the sign of r: |m| >= D / 2 rounds away
    return q + (m >= (D + 1) / 2 ? 1 : 0) - (m <= -(D + 1) / 2 ? 1 : 0);
}

}  // namespace detail

// x / d rounded to nearest (ties away from zero), 0 < d: scale_ratio(x, 1, d)
// bit for bit, in fixed point one 32-bit division (the hardware SDIV),
// where scale_ratio's 64-bit one is the libgcc call.
template <typename T>
constexpr T divide_by(T x, int32_t d) {
    if constexpr (kIsFixed<T>) {
        const int32_t r = x.raw();
        int32_t q = r / d;
        const int32_t m = r - q * d;
        if (2 * (m < 0 ? -m : m) >= d) q += r < 0 ? -1 : 1;
        return T::from_raw(q);
    } else {
        return x / static_cast<T>(d);
    }
}

template <typename T>
constexpr T divide(T a, T b) {
    if constexpr (kIsFixed<T>) {
        constexpr int F = T::kFracBits;
        static_assert(F >= 0 && F <= 31, "numerator |a| 2^F + |b| / 2 must fit 64 bits");
        if (b.raw() == 0) return a / b;  // the scalar's own divide-by-zero rule
        const bool negative = (a.raw() < 0) != (b.raw() < 0);
        const uint32_t n = a.raw() < 0 ? 0u - static_cast<uint32_t>(a.raw()) : static_cast<uint32_t>(a.raw());
        const uint32_t d = b.raw() < 0 ? 0u - static_cast<uint32_t>(b.raw()) : static_cast<uint32_t>(b.raw());
        // round to nearest as operator/: floor((n 2^F + floor(d / 2)) / d)
        const uint64_t num = (uint64_t{n} << F) + (d >> 1);
        const uint32_t hi = static_cast<uint32_t>(num >> 32);
        // a quotient of 2^32 or more saturates either way (operator/ caps it at 2^32)
        const int64_t mag = hi >= d ? (int64_t{1} << 32) : detail::divide_64_by_32(hi, static_cast<uint32_t>(num), d);
        return T::from_raw(detail::saturate(negative ? -mag : mag));
    } else {
        return a / b;
    }
}

}  // namespace tauq::fx
