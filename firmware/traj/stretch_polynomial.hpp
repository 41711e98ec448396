// A stretch of constant jerk as polynomials in its normalised time
// u = tau / T (fixed point only, for sampling on the Cortex-M3):
//   a = a0 + (jT) u,   v = v0 + (a0 T) u + (j T^2 / 2) u^2,
//   p = p0 + (v0 T) u + (a0 T^2 / 2) u^2 + (j T^3 / 6) u^3.
// u is Q0.31 (u^2 Q0.30, u^3 Q0.29), each coefficient is raw scalar units
// times 2, 4 or 8 to match, so that every term is one 32x32 -> 64 product
// (SMLAL) into a 64-bit sum whose high word is the result: one rounding per
// output instead of one per product, no shifts, no saturation (the
// coefficients are checked at build time to keep the sums inside int32;
// otherwise the stretch is sampled by advance_fine()). The instant tau is
// in FineTimeT<S>; u = tau * 2^s * recip / 2^32 with recip = (2^63 - 1) /
// (T 2^s), T 2^s normalised into [2^31, 2^32).
//
// Error against the exact polynomial: the coefficients' rounding (1/4 LSB
// each), u's truncation (2^-31 of a coefficient below 2^30: 1/2 LSB at
// most) and the sum's rounding (1/2 LSB, half up): 1 to 2 LSB.
#pragma once

#include <cstdint>

#include "fx/divide.hpp"
#include "fx/generic.hpp"
#include "traj/jerk_segment.hpp"

namespace tauq::traj {

struct StretchPolynomial {
    uint32_t recip = 0;  // (2^63 - 1) / (T_fine << norm), 0: not usable (advance_fine)
    int32_t norm = 0;    // T_fine << norm lies in [2^31, 2^32)
    int32_t a1 = 0;              // 2 jT
    int32_t v1 = 0, v2 = 0;      // 2 a0 T, 4 jT^2 / 2
    int32_t p1 = 0, p2 = 0, p3 = 0;  // 2 v0 T, 4 a0 T^2 / 2, 8 jT^3 / 6
};

namespace detail {

// x / 2^shift rounded into an int32 accumulator-safe coefficient, or false
// when |x / 2^shift| reaches `bound`.
inline bool coefficient(int64_t x, int shift, int64_t bound, int32_t& out) {
    const int64_t r = fx::detail::round_shift(x, shift);
    if (r >= bound || r <= -bound) return false;
    out = static_cast<int32_t>(r);
    return true;
}

inline int64_t magnitude(int64_t x) { return x < 0 ? -x : x; }

// |x| y < 2^bits for y > 0, from the operands' bit lengths (no division).
inline bool product_below(int64_t x, int64_t y, int bits) {
    const uint64_t m = static_cast<uint64_t>(magnitude(x));
    const int lx = m == 0 ? 0 : 64 - __builtin_clzll(m);
    const int ly = 64 - __builtin_clzll(static_cast<uint64_t>(y));
    return lx + ly <= bits;
}

}  // namespace detail

// The polynomial of the stretch from x under jerk j for T (raw scalar and
// FineTimeT<S> formats of Fixed<F>); recip 0 when T is 0, T_fine >= 2^32 or
// the sums could leave int32.
template <typename S>
StretchPolynomial stretch_polynomial(const KinState<S>& x, S j, S t) {
    constexpr int F = S::kFracBits;
    constexpr int kExtra = FineTimeT<S>::kFracBits - F;
    StretchPolynomial out;
    const int64_t T = t.raw();
    const uint64_t t_fine = static_cast<uint64_t>(T) << kExtra;
    if (T <= 0 || t_fine >= (uint64_t{1} << 32)) return out;
    constexpr int64_t kCap = int64_t{1} << 30;  // every coefficient and every output below 2^30
    constexpr int G = 8;  // bits dropped from jT and a0 T (in 2^(2F)) before the next product
    const int64_t jt = int64_t{j.raw()} * T;    // jT in 2^(2F)
    const int64_t at = int64_t{x.a.raw()} * T;  // a0 T in 2^(2F)
    const int64_t vt = int64_t{x.v.raw()} * T;  // v0 T in 2^(2F)
    const int64_t jt_g = fx::detail::round_shift(jt, G), at_g = fx::detail::round_shift(at, G);
    if (!detail::product_below(jt_g, T, 62) || !detail::product_below(at_g, T, 62)) return out;
    const int64_t jtt = jt_g * T, att = at_g * T;  // jT^2, a0 T^2 in 2^(3F - G)
    const int64_t jtt_c = fx::detail::round_shift(jtt, F);  // jT^2 in 2^(2F - G)
    if (!detail::product_below(jtt_c, T, 60)) return out;
    // 8 jT^3 / 6 as 4 jT^3 (raw) divided by 3 in 32 bits (a 64-bit division is a libgcc call on the M3).
    const int64_t jttt4 = fx::detail::round_shift(jtt_c * T, 2 * F - G - 2);
    if (jttt4 >= fx::detail::kRawMax || jttt4 <= fx::detail::kRawMin) return out;
    const int64_t jttt = fx::detail::divide_raw_by<3>(static_cast<int32_t>(jttt4));
    if (!detail::coefficient(jt, F - 1, kCap, out.a1) || !detail::coefficient(at, F - 1, kCap, out.v1) ||
        !detail::coefficient(jtt, 2 * F - G - 1, kCap, out.v2) || !detail::coefficient(vt, F - 1, kCap, out.p1) ||
        !detail::coefficient(att, 2 * F - G - 1, kCap, out.p2) || !detail::coefficient(jttt, 0, kCap, out.p3))
        return out;
    // The sums' magnitudes (each term at most coefficient / 2, / 4, / 8 in raw units).
    const int64_t pa = detail::magnitude(x.a.raw()) + detail::magnitude(out.a1) / 2 + 1;
    const int64_t pv = detail::magnitude(x.v.raw()) + detail::magnitude(out.v1) / 2 + detail::magnitude(out.v2) / 4 + 1;
    const int64_t pp = detail::magnitude(x.p.raw()) + detail::magnitude(out.p1) / 2 + detail::magnitude(out.p2) / 4 +
                       detail::magnitude(out.p3) / 8 + 1;
    if (pa >= kCap || pv >= kCap || pp >= kCap) return out;
    out.norm = __builtin_clz(static_cast<uint32_t>(t_fine));
    // (2^63 - 1) / T' with T' >= 2^31: the high word 2^31 - 1 is below T', the quotient fits 32 bits.
    out.recip = fx::detail::divide_64_by_32(0x7FFFFFFFu, 0xFFFFFFFFu, static_cast<uint32_t>(t_fine << out.norm));
    return out;
}

// The state tau (FineTimeT<S> raw, 0 <= tau < T_fine) after x, through c (recip != 0).
template <typename S>
inline TAUQ_FX_INLINE KinState<S> sample_polynomial(const KinState<S>& x, const StretchPolynomial& c, uint32_t tau) {
    const uint32_t u1 = static_cast<uint32_t>((uint64_t{tau << c.norm} * c.recip) >> 32);  // Q0.31
    const int32_t u = static_cast<int32_t>(u1);
    const int32_t u2 = static_cast<int32_t>((int64_t{u} * u) >> 32);   // Q0.30
    const int32_t u3 = static_cast<int32_t>((int64_t{u2} * u) >> 32);  // Q0.29
    constexpr int64_t kOne = int64_t{1} << 32, kHalf = int64_t{1} << 31;  // the high word rounded half up
    const int64_t a = int64_t{x.a.raw()} * kOne + kHalf + int64_t{c.a1} * u;
    const int64_t v = int64_t{x.v.raw()} * kOne + kHalf + int64_t{c.v1} * u + int64_t{c.v2} * u2;
    const int64_t p = int64_t{x.p.raw()} * kOne + kHalf + int64_t{c.p1} * u + int64_t{c.p2} * u2 + int64_t{c.p3} * u3;
    return {S::from_raw(static_cast<int32_t>(p >> 32)), S::from_raw(static_cast<int32_t>(v >> 32)),
            S::from_raw(static_cast<int32_t>(a >> 32))};
}

}  // namespace tauq::traj
