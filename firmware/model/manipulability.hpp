// Yoshikawa manipulability of a geometric Jacobian (model/kinematics.hpp:
// 6 x N, linear rows first):
//   manipulability(J)          = sqrt(det(J J^T))     N >= 6   (6 x 6)
//                                sqrt(det(J^T J))     N <  6   (N x N)
//   position_manipulability(J) = sqrt(det(Jv Jv^T))   N >= 3   (3 x 3, Jv = linear rows)
//                                sqrt(det(Jv^T Jv))   N <  3   (N x N)
// i.e. the product of the singular values of J (of Jv): zero at a
// singularity, the volume of the velocity ellipsoid elsewhere. The full
// version mixes m and rad: compare values of one robot only.
//
// The determinant is never formed: the Gram matrix G (symmetric positive
// semi-definite, K <= 6) is factored by LDLT with diagonal pivoting (the
// largest remaining diagonal first; detail::pivots_psd) and w = prod_k sqrt(d_k). A
// pivot at the rounding-noise level or below (rank lost) gives w = 0 exactly;
// otherwise, as with any Gram-matrix method, a singular value s is resolved
// only down to about sqrt(noise of G): ~1e-8 in double.
//
// Fixed point (fx::Fixed<F>; figures for Q16.16, all measured in
// tests/unit/test_model_ik.cpp):
//  - Range: J is first scaled by the largest power of two 2^k (k <= 8) that
//    keeps every Gram entry (a sum of at most 7 products, accumulated in
//    int64 and rounded once) below a quarter of the range (8192); w is then
//    prod_i (sqrt(d_i) 2^-k). Jacobian entries (reach in m, axes <= 1) up
//    to sqrt(8192 / 7) = 34 m get some scaling; with k = 0 the Gram matrix
//    saturates (fx::kSaturated) only beyond sqrt(32768 / 7) = 68 m. Pivots
//    of an LDLT with diagonal pivoting satisfy d_i <= G_ii, so every partial
//    product is bounded by the Hadamard bound prod_i max(1, sqrt(G_ii))
//    (< 1000 for a 7-joint arm of 1.3 m reach): nothing saturates for the
//    project's robots (0 of 2000 random states for rrr3 and iiwa14).
//  - Resolution: a singular value sigma enters as d ~ sigma^2 4^k; without
//    the scaling it would be lost below ~4e-3 (d < 1 LSB). Measured against
//    double over the joint limits: rrr3 relative error of w p95 5.9e-5
//    (w > 1e-2), position variant p95 7.4e-4; iiwa14 (w <= 0.16, small
//    singular values) p95 1.2e-3 and 3.0e-4 (Eigen's LDLT, before
//    pivots_psd: 8.2e-5, 1.0e-3, 1.5e-3, 3.4e-4). Use it for monitoring and
//    thresholds (e.g. "w below 1e-2"), not for precise comparisons near 0.
// Floating scalars have no such limits beyond their own precision.
#pragma once

#include <cmath>
#include <limits>

#include "fx/divide.hpp"
#include "fx/eigen.hpp"
#include "fx/generic.hpp"  // kIsFixed
#include "model/dynamics.hpp"  // detail::Acc
#include "model/spatial.hpp"

namespace tauq::model {

// Fully unrolls the short loops over a row or column of these matrices (at
// most 7 entries): at -Os a loop's counter, compare and address arithmetic
// cost about as much as the one or two products in its body.
#if defined(__GNUC__) && !defined(__clang__)
#define TAUQ_UNROLL_ROW _Pragma("GCC unroll 7")
#else
#define TAUQ_UNROLL_ROW
#endif

namespace detail {

// The pivots d_0 >= d_1 >= ... of G = P^T L D L^T P with diagonal pivoting
// (the largest remaining diagonal first, as Eigen's LDLT): symmetric
// elimination on a copy, D only (L is not kept). Each Schur-complement entry
// G_ij - l_i G_pj (l_i = G_ip / d) is one rounding. Returns the number of
// pivots above floor_rel d_0 before the first one at or below it (then stops).
// Why not Eigen::LDLT: on Fixed at -Os it builds L, the transpositions and an
// L1 norm through out-of-line Block expressions, ~4x the instructions.
template <typename S, int K>
int pivots_psd(const Eigen::Matrix<S, K, K>& g, S floor_rel, S (&d)[K]) {
    Eigen::Matrix<S, K, K> w = g;
    bool used[K] = {};
    S floor(0);
    for (int step = 0; step < K; ++step) {
        int p = -1;
        TAUQ_UNROLL_ROW for (int i = 0; i < K; ++i)
            if (!used[i] && (p < 0 || w.coeff(i, i) > w.coeff(p, p))) p = i;
        const S dp = w.coeff(p, p);
        if (step == 0) floor = floor_rel * dp;  // d_0 is the largest pivot
        if (!(dp > floor)) return step;
        d[step] = dp;
        used[p] = true;
        S l[K];
        TAUQ_UNROLL_ROW for (int i = 0; i < K; ++i) l[i] = used[i] ? S(0) : fx::divide(w.coeff(i, p), dp);
        for (int i = 0; i < K; ++i) {
            if (used[i]) continue;
            for (int j = i; j < K; ++j) {
                if (used[j]) continue;
                Acc<S> acc;
                acc.add(w.coeff(i, j));
                acc.sub(l[i], w.coeff(p, j));
                w.coeffRef(i, j) = w.coeffRef(j, i) = acc.get();
            }
        }
    }
    return K;
}

// sqrt(det(G)) * 2^(-K shift) of a symmetric positive semi-definite K x K
// matrix G (the Gram matrix of a Jacobian scaled by 2^shift). A pivot at or
// below the rounding noise of the factorisation counts as zero (rank lost):
// K eps d_max for floating scalars, 0 for fixed point (its noise is
// absolute, a few LSB; see the header comment).
// `padded` diagonal entries are unit rows added by the caller (see
// yoshikawa's free_rows): they are not scaled, so not unscaled either.
template <typename S, int K>
S sqrt_det_psd(const Eigen::Matrix<S, K, K>& g, int shift, int padded = 0) {
    using std::sqrt;
    S floor_rel(0);
    if constexpr (!std::numeric_limits<S>::is_exact) floor_rel = S(K) * std::numeric_limits<S>::epsilon();
    S d[K];
    if (pivots_psd<S, K>(g, floor_rel, d) < K) return S(0);
    const S unscale = S(1) / S(1 << shift);  // a power of two: exact in fixed point
    S w(1);
    for (int k = 0; k < K; ++k) w = w * (k < K - padded ? sqrt(d[k]) * unscale : sqrt(d[k]));
    return w;
}

// G = A A^T (rows of A) with one rounding per entry, exactly symmetric.
// Entries through coeff(): operator() checks bounds (eigen_assert, a trap in
// firmware), an out-of-line call per access at -Os.
template <typename S, int R, int C>
Eigen::Matrix<S, R, R> gram_rows(const Eigen::Matrix<S, R, C>& a) {
    Eigen::Matrix<S, R, R> g;
    for (int r = 0; r < R; ++r)
        for (int c = r; c < R; ++c) {
            Acc<S> acc;
            TAUQ_UNROLL_ROW for (int k = 0; k < C; ++k) acc.add(a.coeff(r, k), a.coeff(c, k));
            g.coeffRef(r, c) = g.coeffRef(c, r) = acc.get();
        }
    return g;
}

// 2^shift x, exactly: the caller keeps it in range (gram_shift). Fixed
// point: the raw value times 2^shift, which is what x * S(2^shift) rounds to.
template <typename S>
S scaled_pow2(S x, int shift) {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_raw(x.raw() * (int32_t{1} << shift));
    } else {
        return x * S(1 << shift);
    }
}

template <typename S, int R, int C>
Eigen::Matrix<S, R, C> scaled_pow2(const Eigen::Matrix<S, R, C>& a, int shift) {
    Eigen::Matrix<S, R, C> out;
    for (int c = 0; c < C; ++c)
        TAUQ_UNROLL_ROW for (int r = 0; r < R; ++r) out.coeffRef(r, c) = scaled_pow2(a.coeff(r, c), shift);
    return out;
}

// Fixed point: the power of two (at most 2^8) by which A can be scaled so
// that its Gram matrix (at most C products per entry) stays below a quarter
// of the format's range; it buys the pivots up to 16 bits of resolution.
// Floating point: 0.
template <typename S, int R, int C>
int gram_shift(const Eigen::Matrix<S, R, C>& a) {
    if constexpr (!std::numeric_limits<S>::is_exact) {
        return 0;
    } else {
        using std::sqrt;
        S m(0);
        for (int c = 0; c < C; ++c)
            TAUQ_UNROLL_ROW for (int r = 0; r < R; ++r) {
                const S v = a.coeff(r, c) < S(0) ? S(-a.coeff(r, c)) : a.coeff(r, c);
                if (v > m) m = v;
            }
        // |entry| * 2^s <= bound; a constant (no run-time sqrt or division)
        constexpr S bound = sqrt(std::numeric_limits<S>::max() / S(4) / S(C));
        // m * 2^(shift+1) is exact in int64 (the Fixed product would round it
        // to the same value, or saturate where it exceeds bound anyway)
        int shift = 0;
        while (shift < 8 && (int64_t{m.raw()} << (shift + 1)) <= bound.raw()) ++shift;
        return shift;
    }
}

// G = A A^T and Gs = (2^shift A)(2^shift A)^T, each entry as gram_rows gives
// it, in one pass: the damped pseudoinverse needs G, the manipulability
// Gs (gram_shift's scaling); the same products, read once.
template <typename S, int R, int C>
void gram_rows_and_scaled(const Eigen::Matrix<S, R, C>& a, int shift, Eigen::Matrix<S, R, R>& g,
                          Eigen::Matrix<S, R, R>& gs) {
    const Eigen::Matrix<S, R, C> as = scaled_pow2(a, shift);
    for (int r = 0; r < R; ++r)
        for (int c = r; c < R; ++c) {
            Acc<S> acc, accs;
            TAUQ_UNROLL_ROW for (int k = 0; k < C; ++k) {
                acc.add(a.coeff(r, k), a.coeff(c, k));
                accs.add(as.coeff(r, k), as.coeff(c, k));
            }
            g.coeffRef(r, c) = g.coeffRef(c, r) = acc.get();
            gs.coeffRef(r, c) = gs.coeffRef(c, r) = accs.get();
        }
}

// yoshikawa() (R <= C) from the Gram matrix gs of the A scaled by 2^shift:
// the free rows' diagonal entries set to 1, then sqrt_det_psd.
template <typename S, int R>
S yoshikawa_of_scaled_gram(Eigen::Matrix<S, R, R> gs, int shift, uint32_t free_rows) {
    int padded = 0;
    for (int r = 0; r < R; ++r)
        if (free_rows & (1u << r)) gs.coeffRef(r, r) = S(1), ++padded;
    return sqrt_det_psd<S, R>(gs, shift, padded);
}

// sqrt(det(A A^T)) if R <= C, else sqrt(det(A^T A)): the smaller Gram matrix.
// free_rows (bit r: row r left out; the caller has zeroed it): in A A^T the
// row's diagonal is set to 1, which leaves the selected rows' determinant;
// A^T A needs nothing, a zero row adds nothing to it.
template <typename S, int R, int C>
S yoshikawa(const Eigen::Matrix<S, R, C>& a, uint32_t free_rows = 0) {
    const int shift = gram_shift<S, R, C>(a);
    const Eigen::Matrix<S, R, C> as = scaled_pow2(a, shift);
    if constexpr (R <= C) {
        return yoshikawa_of_scaled_gram<S, R>(gram_rows<S, R, C>(as), shift, free_rows);
    } else {
        const Eigen::Matrix<S, C, R> at = as.transpose();
        return sqrt_det_psd<S, C>(gram_rows<S, C, R>(at), shift);
    }
}

}  // namespace detail

// sqrt(det(J J^T)) (N >= 6) or sqrt(det(J^T J)) (N < 6) of the full 6 x N
// geometric Jacobian.
template <typename S, int N>
S manipulability(const Eigen::Matrix<S, 6, N>& J) {
    return detail::yoshikawa<S, 6, N>(J);
}

// The same for the 3 linear rows only: sqrt(det(Jv Jv^T)) (N >= 3) or
// sqrt(det(Jv^T Jv)) (N < 3), m^3 (m^N) for revolute joints at unit lever.
template <typename S, int N>
S position_manipulability(const Eigen::Matrix<S, 6, N>& J) {
    const Eigen::Matrix<S, 3, N> jv = J.template topRows<3>();
    return detail::yoshikawa<S, 3, N>(jv);
}

}  // namespace tauq::model
