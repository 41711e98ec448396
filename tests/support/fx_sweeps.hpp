// Error sweeps of the fixed-point math routines against long double, shared
// by the unit tests (which assert bounds) and tests/tools/fx_error_report.cpp
// (which prints the table in docs/fixed-point.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "fx/fixed.hpp"
#include "fx/sqrt.hpp"
#include "fx/trig.hpp"

namespace tauq::test {

using fx::q16;

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kLsb = 1.0L / 65536;

inline long double value(q16 x) { return static_cast<long double>(x.raw()) * kLsb; }

template <int F>
long double value(fx::Fixed<F> x) { return std::ldexp(static_cast<long double>(x.raw()), -F); }

// Error statistics in LSB of the result format.
struct ErrorStats {
    long double max_abs = 0;
    long double sum_sq = 0;
    long long count = 0;
    int32_t worst_input = 0;

    void add(long double err_lsb, int32_t input) {
        const long double a = std::fabs(err_lsb);
        if (a > max_abs) {
            max_abs = a;
            worst_input = input;
        }
        sum_sq += err_lsb * err_lsb;
        ++count;
    }
    long double rms() const { return count ? std::sqrt(sum_sq / count) : 0; }
};

// Every 7th raw Q16.16 angle over [-4pi, 4pi] (past one wrap each way; in
// Q-F every 7 * 2^(F-16)th, the same 235k samples), plus the exact quadrant
// points: angles near +-pi/2, +-pi.
template <int F, typename Fn>
void for_each_angle(Fn fn) {
    const long double one = std::ldexp(1.0L, F);
    const int32_t lim = static_cast<int32_t>(4 * kPi * one);
    const int32_t step = F >= 16 ? 7 << (F - 16) : 7;
    for (int32_t r = -lim; r <= lim; r += step) fn(fx::Fixed<F>::from_raw(r));
    for (long double k : {-2.0L, -1.0L, -0.5L, 0.0L, 0.5L, 1.0L, 2.0L})
        for (int d = -3; d <= 3; ++d) fn(fx::Fixed<F>::from_raw(static_cast<int32_t>(std::lround(k * kPi * one)) + d));
}

// In LSB of Q-F.
template <int F = 16>
ErrorStats sweep_sin() {
    ErrorStats s;
    for_each_angle<F>([&](fx::Fixed<F> x) { s.add(std::ldexp(value(fx::sin(x)) - std::sin(value(x)), F), x.raw()); });
    return s;
}

template <int F = 16>
ErrorStats sweep_cos() {
    ErrorStats s;
    for_each_angle<F>([&](fx::Fixed<F> x) { s.add(std::ldexp(value(fx::cos(x)) - std::cos(value(x)), F), x.raw()); });
    return s;
}

// sincos against both, the worse of the two per angle.
template <int F = 16>
ErrorStats sweep_sincos() {
    ErrorStats s;
    for_each_angle<F>([&](fx::Fixed<F> x) {
        const auto sc = fx::sincos(x);
        const long double es = std::ldexp(value(sc.sin) - std::sin(value(x)), F);
        const long double ec = std::ldexp(value(sc.cos) - std::cos(value(x)), F);
        s.add(std::fabs(es) > std::fabs(ec) ? es : ec, x.raw());
    });
    return s;
}

// Large angles too: the binary-angle conversion must keep its accuracy.
template <int F = 16>
ErrorStats sweep_sin_large() {
    ErrorStats s;
    for (int32_t r = INT32_MIN + 12345; r < INT32_MAX - 1000003; r += 1000003) {
        const fx::Fixed<F> x = fx::Fixed<F>::from_raw(r);
        s.add(std::ldexp(value(fx::sin(x)) - std::sin(value(x)), F), r);
    }
    return s;
}

// Points on rings of radius 1e-3 .. 2e4 at 0.01 rad steps, plus the axes.
inline ErrorStats sweep_atan2() {
    ErrorStats s;
    for (long double radius : {1e-3L, 0.1L, 1.0L, 7.5L, 300.0L, 2e4L}) {
        for (long double a = -kPi; a <= kPi; a += 0.01L) {
            const q16 y = q16::from_raw(static_cast<int32_t>(std::lround(radius * std::sin(a) * 65536)));
            const q16 x = q16::from_raw(static_cast<int32_t>(std::lround(radius * std::cos(a) * 65536)));
            if (x.raw() == 0 && y.raw() == 0) continue;
            s.add((value(fx::atan2(y, x)) - std::atan2(value(y), value(x))) / kLsb, y.raw());
        }
    }
    return s;
}

// Every raw value up to 2^20, then a geometric walk to INT32_MAX.
inline ErrorStats sweep_sqrt() {
    ErrorStats s;
    auto one = [&](int32_t r) {
        const q16 x = q16::from_raw(r);
        s.add((value(fx::sqrt(x)) - std::sqrt(value(x))) / kLsb, r);
    };
    for (int32_t r = 0; r <= (1 << 20); ++r) one(r);
    for (int64_t r = 1 << 20; r <= INT32_MAX; r += r / 4096 + 1) one(static_cast<int32_t>(r));
    one(INT32_MAX);
    return s;
}

// Wrapped angle vs the exact remainder, over the whole Q16 range.
inline ErrorStats sweep_wrap() {
    ErrorStats s;
    for (int64_t r = INT32_MIN; r <= INT32_MAX; r += 65537) {
        const q16 x = q16::from_raw(static_cast<int32_t>(r));
        const long double w = value(fx::wrap_angle(x));
        long double ref = std::remainder(value(x), 2 * kPi);
        if (ref <= -kPi) ref += 2 * kPi;
        long double err = w - ref;
        if (err > kPi) err -= 2 * kPi;  // both at the +-pi seam
        if (err < -kPi) err += 2 * kPi;
        s.add(err / kLsb, x.raw());
    }
    return s;
}

}  // namespace tauq::test
