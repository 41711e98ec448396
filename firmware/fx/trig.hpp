// sin, cos, atan2 and angle wrap for Fixed<F>, integer arithmetic only.
//
// Angles go to a 32-bit binary angle (2^32 = one turn) so that wrap-around is
// the integer's own modulo; sin comes from a quarter-wave table in Q30 with
// linear interpolation, atan from a table on [0, 1] plus octant symmetry.
// Accuracy for Q16.16 (measured, docs/fixed-point.md): about 1 LSB.
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"
#include "fx/tables.gen.hpp"

namespace tauq::fx {

namespace detail {

constexpr int kFracShift = 30 - tables::kTableBits;  // interpolation bits below the index
constexpr int64_t kPiQ30 = (tables::kPiQ61 + (int64_t{1} << 30)) >> 31;

// Table lookup at a Q30 position in [0, 2^30], interpolated linearly.
constexpr int64_t lookup_q30(const int32_t* table, uint32_t pos_q30) {
    const uint32_t i = pos_q30 >> kFracShift;
    const int64_t frac = pos_q30 & ((uint32_t{1} << kFracShift) - 1);
    if (frac == 0) return table[i];  // also covers the last entry
    const int64_t a = table[i];
    return a + (((table[i + 1] - a) * frac) >> kFracShift);
}

// sin of a binary angle, in Q30.
constexpr int64_t sin_bam_q30(uint32_t bam) {
    const uint32_t quadrant = bam >> 30;
    uint32_t pos = bam & 0x3FFFFFFFu;
    if (quadrant & 1u) pos = (uint32_t{1} << 30) - pos;  // mirror: sin(pi/2 + a) = sin(pi/2 - a)
    const int64_t v = lookup_q30(tables::kSinQ30, pos);
    return quadrant & 2u ? -v : v;
}

}  // namespace detail

// Radians (Q-F) to a binary angle: one turn = 2^32, modulo a turn.
template <int F>
constexpr uint32_t to_binary_angle(Fixed<F> x) {
    const int64_t turns33 = int64_t{x.raw()} * tables::kRadToBam33;
    // int64 -> uint32 keeps the low 32 bits: that is the modulo we want.
    return static_cast<uint32_t>(detail::round_shift(turns33, F + 1));
}

template <int F>
constexpr Fixed<F> sin(Fixed<F> x) {
    return Fixed<F>::from_raw(
        static_cast<int32_t>(detail::round_shift(detail::sin_bam_q30(to_binary_angle(x)), 30 - F)));
}

template <int F>
constexpr Fixed<F> cos(Fixed<F> x) {
    return Fixed<F>::from_raw(static_cast<int32_t>(
        detail::round_shift(detail::sin_bam_q30(to_binary_angle(x) + (uint32_t{1} << 30)), 30 - F)));
}

template <int F>
struct SinCos {
    Fixed<F> sin;
    Fixed<F> cos;
};

// sin and cos of a binary angle (2^32 = one turn).
template <int F>
constexpr SinCos<F> sincos_bam(uint32_t bam) {
    return {Fixed<F>::from_raw(static_cast<int32_t>(detail::round_shift(detail::sin_bam_q30(bam), 30 - F))),
            Fixed<F>::from_raw(static_cast<int32_t>(
                detail::round_shift(detail::sin_bam_q30(bam + (uint32_t{1} << 30)), 30 - F)))};
}

// Both at the cost of one angle conversion.
template <int F>
constexpr SinCos<F> sincos(Fixed<F> x) {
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
