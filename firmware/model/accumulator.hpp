// The sum of products a0 b0 + a1 b1 + ... with one rounding, for every scalar.
//
// Why: a chain of saturating Fixed<F> operators rounds (and tests for
// saturation) after every product and every sum, and Eigen's expression code
// around them does not inline at -Os; an int64 sum of exact products, rounded
// and saturated once, is both cheaper on a Cortex-M3 and more accurate.
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"

// The accumulator's members are a handful of instructions each: calling them
// (what -Os does on its own) costs more than their bodies.
#if defined(__GNUC__)
#define TAUQ_ACC_INLINE inline __attribute__((always_inline))
#else
#define TAUQ_ACC_INLINE inline
#endif

// Fully unrolls the 3-term loops of the 3-vector kernels: -Os keeps a loop
// (counter, compare, branch, address arithmetic: ~4 instructions per
// 6-instruction product, and the cross products' (r + 1) % 3 indices computed
// at run time) that unrolled costs a few bytes of flash each.
#if defined(__GNUC__) && !defined(__clang__)
#define TAUQ_UNROLL3 _Pragma("GCC unroll 3")
#else
#define TAUQ_UNROLL3
#endif

namespace tauq::model::detail {

// a0 b0 + a1 b1 + ...: plain arithmetic for floating scalars.
template <typename S>
struct Acc {
    S sum = S(0);
    void add(S a, S b) { sum = sum + a * b; }
    void sub(S a, S b) { sum = sum - a * b; }
    void add(S a) { sum = sum + a; }
    S get() const { return sum; }
};

// For Fixed<F>: each 2F-fraction-bit product is shifted right (floor) by
// kGuard = 4 bits, so at most 16 terms (|a b| <= 2^62 each) sum in int64
// without overflow; the sum is rounded to nearest (ties away from zero) and
// saturated once (flag raised). Error: at most 0.5 LSB from the final
// rounding plus < 2^(4-F) LSB per product from the floors (16 terms in
// Q16.16: < 2^-8 LSB), against about 0.5 LSB per product and per sum of a
// chain of Fixed operators. Callers keep to <= 16 terms.
template <int F>
struct Acc<fx::Fixed<F>> {
    static_assert(F > 3, "accumulator needs F > 3");
    static constexpr int kGuard = 4;
    int64_t sum = 0;
    TAUQ_ACC_INLINE void add(fx::Fixed<F> a, fx::Fixed<F> b) { sum += (int64_t{a.raw()} * b.raw()) >> kGuard; }
    TAUQ_ACC_INLINE void sub(fx::Fixed<F> a, fx::Fixed<F> b) { sum -= (int64_t{a.raw()} * b.raw()) >> kGuard; }
    TAUQ_ACC_INLINE void add(fx::Fixed<F> a) { sum += int64_t{a.raw()} * (int64_t{1} << (F - kGuard)); }  // exact
    TAUQ_ACC_INLINE fx::Fixed<F> get() const {
        // round to nearest, ties away from zero, by a constant shift
        return fx::Fixed<F>::from_raw(fx::detail::saturate(fx::detail::round_shift(sum, F - kGuard)));
    }
};

// a0 b0 + a1 b1 + ... summed exactly, rounded once: the accumulator of the
// kinematic and dynamic kernels (model/fused_products.hpp, dynamics.hpp,
// spatial.hpp). Floating scalars: plain arithmetic, as Acc.
template <typename S>
struct ExactAcc : Acc<S> {};

// For Fixed<F>: each product is added exactly (2F fraction bits; one smlal
// on the M3, where Acc's guard shift costs four more instructions), in
// unsigned (mod 2^64) arithmetic, and the sum is rounded to nearest (ties
// away from zero) and saturated once. Error: at most 0.5 LSB.
// Range: modular addition makes the result exact whenever the true final
// sum is inside int64, |sum a_i b_i| < 2^63, i.e. < 2^31 in real units^2
// for Q16.16, whatever the partial sums do; beyond that it wraps and the
// result is wrong instead of clamped. The kernels that use it multiply
// rotations (|r| <= 1), link constants of the robot table and the arm's
// motion and wrenches: a sum of 2^31 (e.g. more than two products of
// 32768 x 32768) needs rates or torques of tens of thousands of rad/s or
// N m, which Q16.16 cannot hold in the kernels' outputs anyway. The solvers
// (cholesky, damped least squares, IK), whose intermediates grow without
// bound near a singularity, keep the guarded Acc, which cannot overflow.
template <int F>
struct ExactAcc<fx::Fixed<F>> {
    static_assert(F > 0 && F <= 32, "ExactAcc rounds by a shift of 1..32 bits");
    uint64_t sum = 0;
    TAUQ_ACC_INLINE void add(fx::Fixed<F> a, fx::Fixed<F> b) {
        sum += static_cast<uint64_t>(int64_t{a.raw()} * b.raw());
    }
    TAUQ_ACC_INLINE void sub(fx::Fixed<F> a, fx::Fixed<F> b) {
        sum -= static_cast<uint64_t>(int64_t{a.raw()} * b.raw());
    }
    TAUQ_ACC_INLINE void add(fx::Fixed<F> a) { sum += static_cast<uint64_t>(int64_t{a.raw()}) << F; }  // exact
    TAUQ_ACC_INLINE fx::Fixed<F> get() const {
        // fx::detail::round_shift(sum, F), with the bias added mod 2^64
        const uint32_t negative = static_cast<uint32_t>(sum >> 63);  // the sum's sign
        const uint32_t bias = (uint32_t{1} << (F - 1)) - negative;  // h or h - 1
        const int64_t rounded = static_cast<int64_t>(sum + bias) >> F;
        return fx::Fixed<F>::from_raw(fx::detail::saturate(rounded));
    }
};

}  // namespace tauq::model::detail
