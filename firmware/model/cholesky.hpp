// x = A^-1 b for a small symmetric positive definite A (the damped Gram
// matrices of the pseudoinverse and of the IK step) by Cholesky, A = L L^T,
// for every scalar.
//
// Why not Eigen::LLT: on Fixed at -Os its blocked expressions, norms and
// triangular solvers are out-of-line calls around each product. Here every
// entry of L and of the two triangular solves is one detail::Acc sum (int64,
// one rounding) followed by the division by the pivot, the same operations
// as Eigen's unblocked LLT but rounded once per entry instead of per product.
// The divisions go through fx::divide (the same quotients as operator/,
// without a libgcc 64-bit division each). Fails (false, x untouched) exactly where LLT does: a pivot
// A_jj - sum_k L_jk^2 that is not positive.
#pragma once

#include <cmath>

#include "fx/divide.hpp"
#include "fx/sqrt.hpp"
#include "model/accumulator.hpp"
#include "model/spatial.hpp"

namespace tauq::model {

// A = L L^T: the lower triangle of l (the upper one is left as it was);
// false at the first pivot that is not positive.
template <typename S, int K>
bool cholesky_factor(const Eigen::Matrix<S, K, K>& a, Eigen::Matrix<S, K, K>& l) {
    static_assert(K <= 16, "detail::Acc sums at most 16 terms");
    using std::sqrt;
    for (int j = 0; j < K; ++j) {
        detail::Acc<S> d;
        d.add(a.coeff(j, j));
        for (int k = 0; k < j; ++k) d.sub(l.coeff(j, k), l.coeff(j, k));
        const S djj = d.get();
        if (!(djj > S(0))) return false;
        const S ljj = sqrt(djj);
        l.coeffRef(j, j) = ljj;
        for (int i = j + 1; i < K; ++i) {
            detail::Acc<S> acc;
            acc.add(a.coeff(i, j));
            for (int k = 0; k < j; ++k) acc.sub(l.coeff(i, k), l.coeff(j, k));
            l.coeffRef(i, j) = fx::divide(acc.get(), ljj);
        }
    }
    return true;
}

// x = (L L^T)^-1 b for the factor of cholesky_factor (lower triangle of l).
template <typename S, int K>
void cholesky_substitute(const Eigen::Matrix<S, K, K>& l, const Eigen::Matrix<S, K, 1>& b, Eigen::Matrix<S, K, 1>& x) {
    Eigen::Matrix<S, K, 1> y;  // L y = b
    for (int i = 0; i < K; ++i) {
        detail::Acc<S> acc;
        acc.add(b.coeff(i));
        for (int k = 0; k < i; ++k) acc.sub(l.coeff(i, k), y.coeff(k));
        y.coeffRef(i) = fx::divide(acc.get(), l.coeff(i, i));
    }
    for (int i = K - 1; i >= 0; --i) {  // L^T x = y
        detail::Acc<S> acc;
        acc.add(y.coeff(i));
        for (int k = i + 1; k < K; ++k) acc.sub(l.coeff(k, i), x.coeff(k));
        x.coeffRef(i) = fx::divide(acc.get(), l.coeff(i, i));
    }
}

// Factor and substitute; a factor shared by several right-hand sides is
// cholesky_factor once and cholesky_substitute per vector.
template <typename S, int K>
bool cholesky_solve(const Eigen::Matrix<S, K, K>& a, const Eigen::Matrix<S, K, 1>& b, Eigen::Matrix<S, K, 1>& x) {
    Eigen::Matrix<S, K, K> l;
    if (!cholesky_factor<S, K>(a, l)) return false;
    cholesky_substitute<S, K>(l, b, x);
    return true;
}

}  // namespace tauq::model
