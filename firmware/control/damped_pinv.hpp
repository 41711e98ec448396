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

// lambda^2 for the task Jacobian j (its rows outside free_rows) under the schedule d.
template <typename S, int R, int N>
S damping_squared(const Eigen::Matrix<S, R, N>& j, const DampingConfig<S>& d, uint32_t free_rows = 0) {
    S l2 = d.lambda_min * d.lambda_min;
    if (d.w0 > S(0) && d.lambda_max > S(0)) {
        const S w = model::detail::yoshikawa<S, R, N>(task_rows(j, free_rows), free_rows);
        if (w < d.w0) {
            const S ratio = w / d.w0;
            l2 = l2 + d.lambda_max * d.lambda_max * (S(1) - ratio * ratio);
        }
    }
    return l2;
}

// out = J^+ v with damping lambda2 (over the rows outside free_rows); false
// (out untouched) if J J^T + lambda2 1 is not positive definite.
template <typename S, int R, int N>
bool damped_pinv_apply(const Eigen::Matrix<S, R, N>& j, const Eigen::Matrix<S, R, 1>& v, S lambda2,
                       model::VecN<S, N>& out, uint32_t free_rows = 0) {
    const Eigen::Matrix<S, R, N> js = task_rows(j, free_rows);
    Eigen::Matrix<S, R, R> a = model::detail::gram_rows<S, R, N>(js);
    Eigen::Matrix<S, R, 1> vs = v;
    for (int r = 0; r < R; ++r) {
        const bool free = (free_rows & (1u << r)) != 0;
        a.coeffRef(r, r) = free ? S(1) : a.coeff(r, r) + lambda2;
        if (free) vs.coeffRef(r) = S(0);
    }
    Eigen::Matrix<S, R, 1> y;
    if (!model::cholesky_solve<S, R>(a, vs, y)) return false;
    for (int i = 0; i < N; ++i) {
        model::detail::Acc<S> acc;
        for (int r = 0; r < R; ++r) acc.add(js.coeff(r, i), y.coeff(r));  // coeff(): no bounds-check call
        out.coeffRef(i) = acc.get();
    }
    return true;
}

// out = (1 - J^+ J) z (J^+ damped as above); false if the solve failed.
template <typename S, int R, int N>
bool null_space_project(const Eigen::Matrix<S, R, N>& j, const model::VecN<S, N>& z, S lambda2,
                        model::VecN<S, N>& out, uint32_t free_rows = 0) {
    const Eigen::Matrix<S, R, 1> jz = j * z;
    model::VecN<S, N> back;
    if (!damped_pinv_apply(j, jz, lambda2, back, free_rows)) return false;
    out = z - back;
    return true;
}

// out = J^+ v + (1 - J^+ J) z (the task command plus the null-space part of
// z), as z + J^+ (v - J z): one damped solve instead of one for each term;
// false if the solve failed.
template <typename S, int R, int N>
bool damped_pinv_with_null_space(const Eigen::Matrix<S, R, N>& j, const Eigen::Matrix<S, R, 1>& v,
                                 const model::VecN<S, N>& z, S lambda2, model::VecN<S, N>& out,
                                 uint32_t free_rows = 0) {
    const Eigen::Matrix<S, R, 1> rest = v - j * z;
    model::VecN<S, N> task;
    if (!damped_pinv_apply(j, rest, lambda2, task, free_rows)) return false;
    out = z + task;
    return true;
}

}  // namespace tauq::control
