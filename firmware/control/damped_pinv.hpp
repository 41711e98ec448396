// Damped pseudoinverse of a task Jacobian J (R x N, R <= 6, N <= 7) applied
// to a vector, and the null-space projector, with damping that grows near
// singularities (Nakamura & Hanafusa 1986):
//   J^+ v      = J^T (J J^T + lambda^2 1)^-1 v
//   lambda^2   = lambda_min^2 + lambda_max^2 (1 - (w / w0)^2)  when w < w0,
//                lambda_min^2 otherwise;  w = sqrt(det(J J^T)) (Yoshikawa)
//   (1 - J^+ J) z = z - J^+ (J z),   J^+ v + (1 - J^+ J) z = z + J^+ (v - J z)
// lambda_min = lambda_max = 0 gives the plain pseudoinverse (J of full row
// rank required). The R x R system is solved by Cholesky (model/cholesky.hpp);
// it failing (rank lost with too little damping) is reported, never divided
// through.
// Works for every scalar; sums of products through model::detail::Acc.
#pragma once

#include "control/status.hpp"
#include "fx/divide.hpp"
#include "model/cholesky.hpp"
#include "model/manipulability.hpp"

namespace tauq::control {

template <typename S>
struct DampingConfig {
    S w0;          // manipulability below which damping is added (units of w), >= 0
    S lambda_max;  // damping at w = 0 (task units), >= 0
    S lambda_min;  // always-on floor, >= 0
};

namespace detail {

template <typename S>
bool valid_damping(const DampingConfig<S>& d) {
    return nonnegative(d.w0) && nonnegative(d.lambda_max) && nonnegative(d.lambda_min) && finite(d.w0) &&
           finite(d.lambda_max) && finite(d.lambda_min);
}

}  // namespace detail

// j with the rows of free_rows zeroed.
template <typename S, int R, int N>
Eigen::Matrix<S, R, N> task_rows(const Eigen::Matrix<S, R, N>& j, uint32_t free_rows) {
    Eigen::Matrix<S, R, N> out = j;
    for (int r = 0; r < R; ++r)
        if (free_rows & (1u << r)) out.row(r).setZero();
    return out;
}

// lambda^2 of the schedule d at manipulability w.
template <typename S>
S damping_at(S w, const DampingConfig<S>& d) {
    S l2 = d.lambda_min * d.lambda_min;
    if (w < d.w0) {
        const S ratio = fx::divide(w, d.w0);
        l2 = l2 + d.lambda_max * d.lambda_max * (S(1) - ratio * ratio);
    }
    return l2;
}

// The schedule's w is computed only when it can matter.
template <typename S>
bool damping_scheduled(const DampingConfig<S>& d) {
    return d.w0 > S(0) && d.lambda_max > S(0);
}

// lambda^2 for the task Jacobian j (its rows outside free_rows) under the schedule d.
template <typename S, int R, int N>
S damping_squared(const Eigen::Matrix<S, R, N>& j, const DampingConfig<S>& d, uint32_t free_rows = 0) {
    if (!damping_scheduled(d)) return d.lambda_min * d.lambda_min;
    return damping_at(model::detail::yoshikawa<S, R, N>(task_rows(j, free_rows), free_rows), d);
}

// J^+ of one task Jacobian for several vectors: the task rows, lambda^2 and
// the Cholesky factor of J J^T + lambda^2 1 are computed once, and each
// solve below is two triangular substitutions and J^T y. Every result is
// bit for bit that of the free functions further down (which are built on
// it). ok() false: J J^T + lambda^2 1 not positive definite; then every
// solve returns false and leaves its output untouched.
template <typename S, int R, int N>
class DampedPinv {
public:
    // lambda2 given.
    DampedPinv(const Eigen::Matrix<S, R, N>& j, S lambda2, uint32_t free_rows = 0)
        : js_(task_rows(j, free_rows)), lambda2_(lambda2), free_rows_(free_rows) {
        factor(model::detail::gram_rows<S, R, N>(js_));
    }

    // lambda2 from the schedule d (damping_squared); for R <= N the
    // manipulability's Gram matrix comes from the same products as J J^T.
    DampedPinv(const Eigen::Matrix<S, R, N>& j, const DampingConfig<S>& d, uint32_t free_rows = 0)
        : js_(task_rows(j, free_rows)), lambda2_(d.lambda_min * d.lambda_min), free_rows_(free_rows) {
        Eigen::Matrix<S, R, R> g;
        if (!damping_scheduled(d)) {
            g = model::detail::gram_rows<S, R, N>(js_);
        } else if constexpr (R <= N) {
            const int shift = model::detail::gram_shift<S, R, N>(js_);
            Eigen::Matrix<S, R, R> gs;
            model::detail::gram_rows_and_scaled<S, R, N>(js_, shift, g, gs);
            lambda2_ = damping_at(model::detail::yoshikawa_of_scaled_gram<S, R>(gs, shift, free_rows), d);
        } else {
            g = model::detail::gram_rows<S, R, N>(js_);
            lambda2_ = damping_at(model::detail::yoshikawa<S, R, N>(js_, free_rows), d);
        }
        factor(g);
    }

    bool ok() const { return ok_; }
    S lambda2() const { return lambda2_; }

    // out = J^+ v.
    bool apply(const Eigen::Matrix<S, R, 1>& v, model::VecN<S, N>& out) const {
        if (!ok_) return false;
        Eigen::Matrix<S, R, 1> vs = v;
        for (int r = 0; r < R; ++r)
            if (free_rows_ & (1u << r)) vs.coeffRef(r) = S(0);
        Eigen::Matrix<S, R, 1> y;
        model::cholesky_substitute<S, R>(l_, vs, y);
        for (int i = 0; i < N; ++i) {
            model::detail::Acc<S> acc;
            TAUQ_UNROLL_ROW for (int r = 0; r < R; ++r) acc.add(js_.coeff(r, i), y.coeff(r));  // coeff(): no bounds check
            out.coeffRef(i) = acc.get();
        }
        return true;
    }

    // out = (1 - J^+ J) z.
    bool project_null(const model::VecN<S, N>& z, model::VecN<S, N>& out) const {
        const Eigen::Matrix<S, R, 1> jz = js_ * z;  // a free row's entry is not used
        model::VecN<S, N> back;
        if (!apply(jz, back)) return false;
        out = z - back;
        return true;
    }

    // out = J^+ v + (1 - J^+ J) z, as z + J^+ (v - J z): one solve.
    bool apply_with_null_space(const Eigen::Matrix<S, R, 1>& v, const model::VecN<S, N>& z,
                               model::VecN<S, N>& out) const {
        const Eigen::Matrix<S, R, 1> rest = v - js_ * z;
        model::VecN<S, N> task;
        if (!apply(rest, task)) return false;
        out = z + task;
        return true;
    }

private:
    // J J^T + lambda^2 1 (a free row: unit diagonal), factored.
    void factor(Eigen::Matrix<S, R, R> a) {
        for (int r = 0; r < R; ++r) a.coeffRef(r, r) = (free_rows_ & (1u << r)) ? S(1) : a.coeff(r, r) + lambda2_;
        ok_ = model::cholesky_factor<S, R>(a, l_);
    }

    Eigen::Matrix<S, R, N> js_;  // J, free rows zeroed
    Eigen::Matrix<S, R, R> l_;   // Cholesky factor (lower triangle)
    S lambda2_;
    uint32_t free_rows_;
    bool ok_ = false;
};

// out = J^+ v with damping lambda2 (over the rows outside free_rows); false
// (out untouched) if J J^T + lambda2 1 is not positive definite.
template <typename S, int R, int N>
bool damped_pinv_apply(const Eigen::Matrix<S, R, N>& j, const Eigen::Matrix<S, R, 1>& v, S lambda2,
                       model::VecN<S, N>& out, uint32_t free_rows = 0) {
    return DampedPinv<S, R, N>(j, lambda2, free_rows).apply(v, out);
}

// out = (1 - J^+ J) z (J^+ damped as above); false if the solve failed.
template <typename S, int R, int N>
bool null_space_project(const Eigen::Matrix<S, R, N>& j, const model::VecN<S, N>& z, S lambda2,
                        model::VecN<S, N>& out, uint32_t free_rows = 0) {
    return DampedPinv<S, R, N>(j, lambda2, free_rows).project_null(z, out);
}

// out = J^+ v + (1 - J^+ J) z (the task command plus the null-space part of
// z), as z + J^+ (v - J z): one damped solve instead of one for each term;
// false if the solve failed.
template <typename S, int R, int N>
bool damped_pinv_with_null_space(const Eigen::Matrix<S, R, N>& j, const Eigen::Matrix<S, R, 1>& v,
                                 const model::VecN<S, N>& z, S lambda2, model::VecN<S, N>& out,
                                 uint32_t free_rows = 0) {
    return DampedPinv<S, R, N>(j, lambda2, free_rows).apply_with_null_space(v, z, out);
}

}  // namespace tauq::control
