// sin, cos, atan2 and angle wrap for Fixed<F>, integer arithmetic only.
//
// Angles go to a 32-bit binary angle (2^32 = one turn) so that wrap-around is
// the integer's own modulo; sin comes from a quarter-wave table in Q30,
// interpolated linearly (error h^2/8 = 4.7e-6) in formats where that is under
// half an LSB (Q16.16: 0.31), else by a second-order Taylor step from the
// node with the same table's cos as the derivative (h^3/6 = 3.9e-8, Q11.20:
// 0.04 LSB); atan from a table on [0, 1] plus octant symmetry.
// Accuracy (measured, docs/fixed-point.md): Q16.16 0.81 LSB, Q11.20 0.54.
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"
#include "fx/tables.gen.hpp"

namespace tauq::fx {

namespace detail {

constexpr int kFracShift = 30 - tables::kTableBits;  // interpolation bits below the index
constexpr int64_t kPiQ30 = (tables::kPiQ61 + (int64_t{1} << 30)) >> 31;

// Table lookup at a Q30 position in [0, 2^30], interpolated linearly. The
// values are Q30 (|v| <= 2^30): int32 except for the step times the fraction.
constexpr int32_t lookup_q30(const int32_t* table, uint32_t pos_q30) {
    const uint32_t i = pos_q30 >> kFracShift;
    const uint32_t frac = pos_q30 & ((uint32_t{1} << kFracShift) - 1);
    if (frac == 0) return table[i];  // also covers the last entry
    const int32_t a = table[i];
    return a + static_cast<int32_t>((int64_t{table[i + 1] - a} * frac) >> kFracShift);
}

// The linear interpolation's error bound h^2/8 in Q30, h = (pi/2) / 2^kTableBits
// (5053 for 256 intervals): (pi 2^22)^2 = pi^2 2^44, and h^2/8 2^30 = pi^2 2^(25 - 2 kTableBits).
constexpr int64_t kLinearErrorQ30 = ((kPiQ30 >> 8) * (kPiQ30 >> 8)) >> (44 - 25 + 2 * tables::kTableBits);

// Whether Q-F needs more than the linear interpolation: its error above half an LSB.
template <int F>
constexpr bool kSinQuadratic = (kLinearErrorQ30 << F) > (int64_t{1} << 29);

// One table interval in radians, Q32: (pi/2) 2^(32 - kTableBits) = pi 2^(31 - kTableBits).
constexpr uint32_t kStepQ32 = static_cast<uint32_t>(round_shift(tables::kPiQ61, 30 + tables::kTableBits));

// sin at a Q30 position in [0, 2^30] of the quarter wave, by
// sin(x_i + d) = s_i + d (c_i - s_i d / 2) + O(d^3/6), c_i = cos(x_i) = the
// table's mirror entry. Every term is non-negative in the first quadrant
// (c_i - s_i d/2 >= sin h - h/2 > 0), so the products are unsigned 32x32 -> 64
// whose high words are the Q30 results (truncated: < 3e-9 in all).
constexpr int32_t sin_quadratic_q30(uint32_t pos_q30) {
    const uint32_t i = pos_q30 >> kFracShift;
    const uint32_t frac = pos_q30 & ((uint32_t{1} << kFracShift) - 1);
    const int32_t s = tables::kSinQ30[i];
    if (frac == 0) return s;  // also covers the last entry
    const uint32_t c = static_cast<uint32_t>(tables::kSinQ30[(1u << tables::kTableBits) - i]);
    const uint32_t d = static_cast<uint32_t>((uint64_t{frac << (32 - kFracShift)} * kStepQ32) >> 32);  // rad, Q32
    const uint32_t half_sd = static_cast<uint32_t>((uint64_t{static_cast<uint32_t>(s)} * d) >> 33);  // s d / 2, Q30
    return s + static_cast<int32_t>((uint64_t{d} * (c - half_sd)) >> 32);
}

// sin of a binary angle, in Q30, for Q-F (linear or second-order, above).
template <int F>
constexpr int32_t sin_bam_q30(uint32_t bam) {
    const uint32_t quadrant = bam >> 30;
    uint32_t pos = bam & 0x3FFFFFFFu;
    if (quadrant & 1u) pos = (uint32_t{1} << 30) - pos;  // mirror: sin(pi/2 + a) = sin(pi/2 - a)
    int32_t v = 0;  // initialised: C++17 constexpr (clang's fuzz build) allows no other
    if constexpr (kSinQuadratic<F>) {
        v = sin_quadratic_q30(pos);
    } else {
        v = lookup_q30(tables::kSinQ30, pos);
    }
    return quadrant & 2u ? -v : v;
}

// A Q30 value (|v| <= 2^30) in Q-F, rounded as round_shift() does, in int32.
template <int F>
TAUQ_FX_INLINE constexpr Fixed<F> from_q30(int32_t v) {
    constexpr int kShift = 30 - F;
    if constexpr (kShift == 0) {
        return Fixed<F>::from_raw(v);
    } else {
        return Fixed<F>::from_raw((v + (int32_t{1} << (kShift - 1)) - (v < 0 ? 1 : 0)) >> kShift);
    }
}

}  // namespace detail

// Radians (Q-F) to a binary angle: one turn = 2^32, modulo a turn.
template <int F>
TAUQ_FX_INLINE constexpr uint32_t to_binary_angle(Fixed<F> x) {
    const int64_t turns33 = int64_t{x.raw()} * tables::kRadToBam33;
    // int64 -> uint32 keeps the low 32 bits: that is the modulo we want.
    return static_cast<uint32_t>(detail::round_shift(turns33, F + 1));
}

template <int F>
constexpr Fixed<F> sin(Fixed<F> x) {
    return detail::from_q30<F>(detail::sin_bam_q30<F>(to_binary_angle(x)));
}

template <int F>
constexpr Fixed<F> cos(Fixed<F> x) {
    return detail::from_q30<F>(detail::sin_bam_q30<F>(to_binary_angle(x) + (uint32_t{1} << 30)));
}

template <int F>
struct SinCos {
    Fixed<F> sin;
    Fixed<F> cos;
};

// sin and cos of a binary angle (2^32 = one turn); inlined (a call would
// cost about as much as the two rounding steps around the table lookups).
template <int F>
TAUQ_FX_INLINE constexpr SinCos<F> sincos_bam(uint32_t bam) {
    return {detail::from_q30<F>(detail::sin_bam_q30<F>(bam)),
            detail::from_q30<F>(detail::sin_bam_q30<F>(bam + (uint32_t{1} << 30)))};
}

// Both at the cost of one angle conversion.
template <int F>
TAUQ_FX_INLINE constexpr SinCos<F> sincos(Fixed<F> x) {
    return sincos_bam<F>(to_binary_angle(x));
}

// Angle of (x, y) in (-pi, pi]; atan2(0, 0) = 0.
template <int F>
constexpr Fixed<F> atan2(Fixed<F> y, Fixed<F> x) {
    const int64_t yr = y.raw();
    const int64_t xr = x.raw();
    const uint64_t ay = static_cast<uint64_t>(yr < 0 ? -yr : yr);
    const uint64_t ax = static_cast<uint64_t>(xr < 0 ? -xr : xr);
    if (ax == 0 && ay == 0) return Fixed<F>(0);
    const bool steep = ay > ax;  // |angle| in (pi/4, 3pi/4): use atan(x/y)
    const uint64_t num = steep ? ax : ay;
    const uint64_t den = steep ? ay : ax;
    const uint32_t ratio_q30 = static_cast<uint32_t>(((num << 30) + den / 2) / den);
    int64_t a = detail::lookup_q30(tables::kAtanQ30, ratio_q30);
    if (steep) a = detail::kPiQ30 / 2 - a;
    if (xr < 0) a = detail::kPiQ30 - a;
    if (yr < 0) a = -a;
    return Fixed<F>::from_raw(static_cast<int32_t>(detail::round_shift(a, 30 - F)));
}

// x - 2*pi*k in (-pi, pi], with 2*pi held to 16 bits beyond the format so
// that wrapping a large angle adds well under 1 LSB.
template <int F>
constexpr Fixed<F> wrap_angle(Fixed<F> x) {
    constexpr int kExtra = 16;
    constexpr int64_t pi = detail::round_shift(tables::kPiQ61, 61 - F - kExtra);
    constexpr int64_t two_pi = 2 * pi;
    const int64_t v = int64_t{x.raw()} * (int64_t{1} << kExtra);
    // k = round(v / 2pi); v and two_pi are both well inside int64.
    const int64_t k = (v >= 0 ? v + pi : v - pi) / two_pi;
    int64_t r = v - k * two_pi;
    if (r > pi) r -= two_pi;
    if (r <= -pi) r += two_pi;
    int64_t out = detail::round_shift(r, kExtra);
    // Rounding can step just past +-pi when pi's fraction in the format is
    // above one half; the representable interval is [-floor(pi), floor(pi)].
    constexpr int64_t pi_floor = pi >> kExtra;
    if (out > pi_floor) out = pi_floor;
    if (out < -pi_floor) out = -pi_floor;
    return Fixed<F>::from_raw(static_cast<int32_t>(out));
}

}  // namespace tauq::fx
