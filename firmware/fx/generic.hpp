// Operations with one meaning for every scalar of the firmware (double, float,
// fx::Fixed<F>) that plain operators cannot express exactly in fixed point:
// integer ratios, products into another format, x * num / den without an
// intermediate rounding, conversion of seconds to ticks. Generic code (the
// trajectory generators) calls these and stays one code path for all scalars.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "fx/fixed.hpp"

namespace tauq::fx {

template <typename T>
struct IsFixed : std::false_type {};
template <int F>
struct IsFixed<Fixed<F>> : std::true_type {};
template <typename T>
inline constexpr bool kIsFixed = IsFixed<T>::value;

// A finer companion format of S: Fixed<G> where S is a fixed-point format
// with at most G fraction bits; S itself for double and float.
template <typename S, int G>
struct Finer {
    using type = S;
};
template <int F, int G>
struct Finer<Fixed<F>, G> {
    static_assert(F <= G, "the scalar is already finer than the companion format");
    using type = Fixed<G>;
};
template <typename S, int G>
using FinerT = typename Finer<S, G>::type;

// 2 pi for the floating-point branches of generic code (newlib's strict
// C++17 headers have no M_PI); fixed point uses binary angles instead.
inline constexpr double kTwoPi = 6.283185307179586476925;

namespace detail {

// num / den rounded to nearest (ties away from zero), den > 0.
constexpr int64_t div_round(int64_t num, int64_t den) {
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

}  // namespace detail

// num / den in T (den == 0 saturates and flags in fixed point).
template <typename T>
constexpr T ratio(int64_t num, int64_t den) {
    if constexpr (kIsFixed<T>) {
        return T::from_ratio(num, den);
    } else {
        return static_cast<T>(static_cast<double>(num) / static_cast<double>(den));
    }
}

// A value in another format, rounded to nearest and saturated.
template <typename To, typename From>
constexpr To convert(From x) {
    if constexpr (kIsFixed<To> && kIsFixed<From>) {
        constexpr int shift = From::kFracBits - To::kFracBits;
        const int64_t raw = shift >= 0 ? detail::round_shift(x.raw(), shift)
                                       : int64_t{x.raw()} * (int64_t{1} << (shift < 0 ? -shift : 0));
        return To::from_raw(detail::saturate(raw));
    } else {
        static_assert(!kIsFixed<To> && !kIsFixed<From>, "convert between fixed and floating point on the host only");
        return static_cast<To>(x);
    }
}

// a * b delivered in R, with one rounding (the product is exact in int64).
template <typename R, typename A, typename B>
constexpr R mul_as(A a, B b) {
    if constexpr (kIsFixed<R>) {
        static_assert(kIsFixed<A> && kIsFixed<B>, "mixed fixed/floating product");
        constexpr int shift = A::kFracBits + B::kFracBits - R::kFracBits;
        static_assert(shift >= 0, "result format finer than the product");
        return R::from_raw(detail::saturate(detail::round_shift(int64_t{a.raw()} * b.raw(), shift)));
    } else {
        return static_cast<R>(a * b);
    }
}

// x * num / den with one rounding; 0 < den, |num| < 2^32.
template <typename T>
constexpr T scale_ratio(T x, int64_t num, int64_t den) {
    if constexpr (kIsFixed<T>) {
        return T::from_raw(detail::saturate(detail::div_round(int64_t{x.raw()} * num, den)));
    } else {
        return static_cast<T>(static_cast<double>(x) * static_cast<double>(num) / static_cast<double>(den));
    }
}

// a * b / c with one rounding; c != 0 (fixed: |a*b| in int64, always true).
template <typename T>
constexpr T mul_div(T a, T b, T c) {
    if constexpr (kIsFixed<T>) {
        if (c.raw() == 0) return a * b / c;  // the scalar's own divide-by-zero rule
        const int64_t num = int64_t{a.raw()} * b.raw();
        const int64_t den = c.raw();
        return T::from_raw(detail::saturate(den > 0 ? detail::div_round(num, den) : detail::div_round(-num, -den)));
    } else {
        return a * b / c;
    }
}

// a * b < c * d, exactly (no rounding, no saturation).
template <typename T>
constexpr bool product_less(T a, T b, T c, T d) {
    if constexpr (kIsFixed<T>) {
        return int64_t{a.raw()} * b.raw() < int64_t{c.raw()} * d.raw();
    } else {
        return a * b < c * d;
    }
}

// The smallest tick count whose duration is at least `seconds` (>= 0) at
// rate_hz; fixed point: exact on the raw value; floating point: within a
// millionth of a tick, so that 0.4 / 0.5 * 1000 is 800 ticks and not 801.
template <typename T>
constexpr int64_t ceil_ticks(T seconds, uint32_t rate_hz) {
    if constexpr (kIsFixed<T>) {
        const int64_t scaled = int64_t{seconds.raw()} * rate_hz;
        return (scaled + (int64_t{1} << T::kFracBits) - 1) >> T::kFracBits;
    } else {
        return static_cast<int64_t>(std::ceil(static_cast<double>(seconds) * rate_hz - 1e-6));
    }
}

// Raw Q16.16 units per SI unit (the wire format's scale).
constexpr double kQ16Scale = 65536.0;

// A value as raw Q?.G (the wire's formats: value * 2^G), rounded and
// saturated, and back.
template <int G, typename T>
int32_t to_raw_q(T x) {
    if constexpr (kIsFixed<T>) {
        return convert<Fixed<G>>(x).raw();
    } else {
        const double v = std::round(std::ldexp(static_cast<double>(x), G));
        if (!(v == v)) return 0;
        return v >= 2147483647.0 ? detail::kRawMax : (v <= -2147483648.0 ? detail::kRawMin : static_cast<int32_t>(v));
    }
}
template <int G, typename T>
T from_raw_q(int32_t raw) {
    if constexpr (kIsFixed<T>) {
        return convert<T>(Fixed<G>::from_raw(raw));
    } else {
        return static_cast<T>(std::ldexp(static_cast<double>(raw), -G));
    }
}
// Q16.16, the wire's format of most values.
template <typename T>
int32_t to_raw_q16(T x) {
    return to_raw_q<16>(x);
}
template <typename T>
T from_raw_q16(int32_t raw) {
    return from_raw_q<16, T>(raw);
}

// False for NaN and infinities (fixed point has neither).
template <typename T>
constexpr bool is_finite(T x) {
    if constexpr (kIsFixed<T>) {
        (void)x;
        return true;
    } else {
        return std::isfinite(x);
    }
}

}  // namespace tauq::fx
