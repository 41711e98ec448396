// Fixed-point scalar: int32 storage, F fraction bits, saturating arithmetic.
//
// Rules (docs/fixed-point.md): every result is rounded to nearest, ties away
// from zero, and clamped to [INT32_MIN, INT32_MAX] with fx::kSaturated raised;
// nothing wraps and no operation has signed-overflow UB (products and sums go
// through int64). No floating point on the firmware path; to/from double exist
// for host tools only.
#pragma once

#include <cstdint>
#include <limits>

#include "fx/status.hpp"

namespace tauq::fx {

// The narrowing and rounding helpers below run after every product and sum
// and are a few instructions each; -Os would otherwise call them out of line.
#if defined(__GNUC__)
#define TAUQ_FX_INLINE __attribute__((always_inline))
#else
#define TAUQ_FX_INLINE
#endif

namespace detail {

constexpr int32_t kRawMax = std::numeric_limits<int32_t>::max();
constexpr int32_t kRawMin = std::numeric_limits<int32_t>::min();

// The clamp of saturate(), out of line and cold: results rarely saturate,
// and inlined after every product and sum it was a third of the model code.
#if defined(__GNUC__)
[[gnu::noinline, gnu::cold]]
#endif
inline int32_t saturate_clamp(int64_t v) {
    raise(kSaturated);
    return v > 0 ? kRawMax : kRawMin;
}

// Narrows an int64 to int32, clamping (and flagging) what does not fit.
TAUQ_FX_INLINE constexpr int32_t saturate(int64_t v) {
    if (v != static_cast<int32_t>(v)) return saturate_clamp(v);
    return static_cast<int32_t>(v);
}

// a + b and a - b, clamped (and flagged) where the int32 overflows: the
// overflow flag of one 32-bit add (adds + bvs on the M3) instead of an int64
// sum narrowed by saturate(). On overflow the true result has the sign of a
// (for a - b: of a, as a and -b then have the same sign).
TAUQ_FX_INLINE constexpr int32_t add_saturated(int32_t a, int32_t b) {
    int32_t r = 0;
    if (__builtin_add_overflow(a, b, &r)) return saturate_clamp(a < 0 ? -1 : 1);
    return r;
}
TAUQ_FX_INLINE constexpr int32_t sub_saturated(int32_t a, int32_t b) {
    int32_t r = 0;
    if (__builtin_sub_overflow(a, b, &r)) return saturate_clamp(a < 0 ? -1 : 1);
    return r;
}

// v / 2^shift rounded to nearest, ties away from zero (keeps odd symmetry:
// round(-x) == -round(x)). |v| must be < 2^63 - 2^(shift-1).
// Branch-free: for v < 0, -floor((-v + h) / 2^s) = floor((v + h - 1) / 2^s)
// (h = 2^(s-1)), so both signs are one add of h - [v < 0] and a shift.
// For shift <= 32, h - [v < 0] is formed in 32 bits from the sign of v's
// high word and added once (4 instructions on the M3 instead of 5).
TAUQ_FX_INLINE constexpr int64_t round_shift(int64_t v, int shift) {
    if (shift <= 0) return v;
    if (shift <= 32) {
        const uint32_t negative = static_cast<uint32_t>(static_cast<uint64_t>(v) >> 63);  // the high word's sign
        const uint32_t bias = (uint32_t{1} << (shift - 1)) - negative;                       // h or h - 1
        return (v + int64_t{bias}) >> shift;
    }
    const int64_t half = int64_t{1} << (shift - 1);
    return (v + half - (v < 0 ? 1 : 0)) >> shift;
}

// Parses a decimal literal (digits, optional '.', optional e/E exponent) into
// raw fixed-point with F fraction bits, exactly rounded, at compile time and
// with integer arithmetic only.
template <int F>
constexpr int32_t parse_literal(const char* s) {
    // value = mantissa * 10^exp10; mantissa kept below 10^17 (int64 safe).
    int64_t mantissa = 0;
    int exp10 = 0;
    bool seen_point = false;
    int i = 0;
    for (; s[i] != '\0' && s[i] != 'e' && s[i] != 'E'; ++i) {
        if (s[i] == '.') {
            seen_point = true;
        } else if (s[i] == '\'') {
            continue;  // digit separator
        } else if (mantissa < 100000000000000000) {
            mantissa = mantissa * 10 + (s[i] - '0');
            if (seen_point) --exp10;
        } else if (!seen_point) {
            ++exp10;  // digits beyond precision before the point still scale
        }
    }
    if (s[i] == 'e' || s[i] == 'E') {
        ++i;
        bool neg = false;
        if (s[i] == '-' || s[i] == '+') neg = s[i++] == '-';
        int e = 0;
        for (; s[i] != '\0'; ++i) e = e * 10 + (s[i] - '0');
        exp10 += neg ? -e : e;
    }
    // raw = mantissa * 2^F * 10^exp10, as num / den with rounding.
    // Scale up first with the binary factor, keeping everything in uint64.
    uint64_t num = static_cast<uint64_t>(mantissa);
    uint64_t den = 1;
    int shift = F;
    while (exp10 > 0) {
        if (num > (~uint64_t{0}) / 10) return kRawMax;  // far out of range
        num *= 10;
        --exp10;
    }
    while (exp10 < 0) {
        // keep den growing while it can; otherwise drop precision of num
        if (den <= (~uint64_t{0}) / 10) {
            den *= 10;
        } else {
            num /= 10;
        }
        ++exp10;
    }
    while (shift > 0 && num <= ((~uint64_t{0}) >> 1)) {
        num <<= 1;
        --shift;
    }
    while (shift > 0) {  // num too big to shift: shrink den instead
        den >>= 1;
        if (den == 0) return kRawMax;
        --shift;
    }
    const uint64_t q = (num + den / 2) / den;
    return q > static_cast<uint64_t>(kRawMax) ? kRawMax : static_cast<int32_t>(q);
}

// The raw product a b / 2^Shift, rounded and saturated: Fixed's product
// (mul_inline) for raw values in any pair of formats.
template <int Shift>
TAUQ_FX_INLINE constexpr int32_t mul_raw(int32_t a, int32_t b) {
    return saturate(round_shift(int64_t{a} * b, Shift));
}

}  // namespace detail

template <int F>
class Fixed {
    static_assert(F > 0 && F < 31, "fraction bits must be in 1..30");

public:
    static constexpr int kFracBits = F;
    static constexpr int32_t kOneRaw = int32_t{1} << F;

    // Trivial, as for float: `Fixed x;` (and Eigen's default-constructed
    // matrices) are indeterminate until written; `Fixed x{}` and `S(0)` are 0.
    // Why: zeroing every temporary was ~4 % of a control tick on the M3.
    Fixed() = default;
    // From an integer value (Eigen writes Scalar(0), Scalar(1)); saturates.
    TAUQ_FX_INLINE constexpr Fixed(int v) : raw_(detail::saturate(static_cast<int64_t>(v) * kOneRaw)) {}

    static constexpr Fixed from_raw(int32_t raw) {
        Fixed f{};
        f.raw_ = raw;
        return f;
    }
    // num / den, rounded to nearest; den == 0 saturates and flags.
    static constexpr Fixed from_ratio(int64_t num, int64_t den) {
        return Fixed::from_raw(detail::saturate(divide_raw(num, den, F)));
    }

    constexpr int32_t raw() const { return raw_; }
    // Nearest integer (ties away from zero).
    constexpr int32_t to_int() const {
        return static_cast<int32_t>(detail::round_shift(raw_, F));
    }

    static constexpr Fixed max() { return from_raw(detail::kRawMax); }
    static constexpr Fixed min() { return from_raw(detail::kRawMin); }
    static constexpr Fixed lsb() { return from_raw(1); }

    // Host tools only: the firmware path never sees a double.
    static Fixed from_double(double v) {
        if (!(v == v)) {  // NaN
            raise(kDomain);
            return Fixed(0);
        }
        const double scaled = v * static_cast<double>(kOneRaw);
        if (scaled >= 2147483647.5) return saturated(detail::kRawMax);
        if (scaled <= -2147483648.5) return saturated(detail::kRawMin);
        const double r = scaled >= 0 ? scaled + 0.5 : scaled - 0.5;
        return from_raw(static_cast<int32_t>(static_cast<int64_t>(r)));
    }
    double to_double() const { return static_cast<double>(raw_) / kOneRaw; }

    // --- arithmetic -----------------------------------------------------------
    friend TAUQ_FX_INLINE constexpr Fixed operator+(Fixed a, Fixed b) {
        return from_raw(detail::add_saturated(a.raw_, b.raw_));
    }
    friend TAUQ_FX_INLINE constexpr Fixed operator-(Fixed a, Fixed b) {
        return from_raw(detail::sub_saturated(a.raw_, b.raw_));
    }
    friend TAUQ_FX_INLINE constexpr Fixed operator-(Fixed a) { return from_raw(detail::sub_saturated(0, a.raw_)); }
    friend constexpr Fixed operator+(Fixed a) { return a; }
    // operator* is a call (inlined everywhere it cost ~6 KB of flash);
    // mul_inline() is the same product inlined, for the few hot loops.
    friend TAUQ_FX_INLINE constexpr Fixed mul_inline(Fixed a, Fixed b) {
        return from_raw(detail::mul_raw<F>(a.raw_, b.raw_));
    }
    friend constexpr Fixed operator*(Fixed a, Fixed b) { return mul_inline(a, b); }
    friend constexpr Fixed operator/(Fixed a, Fixed b) {
        return from_raw(detail::saturate(divide_raw(a.raw_, b.raw_, F)));
    }

    constexpr Fixed& operator+=(Fixed b) { return *this = *this + b; }
    constexpr Fixed& operator-=(Fixed b) { return *this = *this - b; }
    constexpr Fixed& operator*=(Fixed b) { return *this = *this * b; }
    constexpr Fixed& operator/=(Fixed b) { return *this = *this / b; }

    // abs(INT32_MIN) saturates to max (and flags) instead of overflowing.
    friend TAUQ_FX_INLINE constexpr Fixed abs(Fixed a) { return a.raw_ < 0 ? -a : a; }
    friend constexpr Fixed abs2(Fixed a) { return a * a; }

    friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }

private:
    static Fixed saturated(int32_t raw) {
        raise(kSaturated);
        return from_raw(raw);
    }

    // (num * 2^shift) / den rounded to nearest, in int64 (result unclamped but
    // bounded so that saturate() sees it); den == 0 -> +/-max with kDivByZero.
    static constexpr int64_t divide_raw(int64_t num, int64_t den, int shift) {
        if (den == 0) {
            raise(kDivByZero);
            return num >= 0 ? (int64_t{detail::kRawMax} + 1) : (int64_t{detail::kRawMin} - 1);
        }
        const bool negative = (num < 0) != (den < 0);
        const uint64_t n = num < 0 ? 0 - static_cast<uint64_t>(num) : static_cast<uint64_t>(num);
        const uint64_t d = den < 0 ? 0 - static_cast<uint64_t>(den) : static_cast<uint64_t>(den);
        // Results beyond int32 only need to be recognised as such: cap n so
        // the shifted numerator cannot overflow uint64.
        const uint64_t limit = (~uint64_t{0} >> 1) >> shift;
        if (n > limit) return negative ? (int64_t{detail::kRawMin} - 1) : (int64_t{detail::kRawMax} + 1);
        const uint64_t q = ((n << shift) + d / 2) / d;
        const uint64_t cap = uint64_t{1} << 32;  // far beyond int32: saturate() clamps
        const int64_t mag = static_cast<int64_t>(q > cap ? cap : q);
        return negative ? -mag : mag;
    }

    int32_t raw_;
};

// The format of kinematic quantities (rad, m, rad/s, N·m): Q16.16.
using q16 = Fixed<16>;

// Exact compile-time literal: 1.5_q16, 3.14159265_q16, 1e-3_q16.
template <char... C>
constexpr q16 operator""_q16() {
    constexpr char s[] = {C..., '\0'};
    return q16::from_raw(detail::parse_literal<16>(s));
}

}  // namespace tauq::fx
