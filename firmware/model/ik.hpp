// Numeric inverse kinematics by damped least squares (DLS), with joint
// limits: to place initial states from Cartesian targets, not for the tick.
//
// Each iteration, at the current q (always inside the limits):
//   e  = task error (position: p_d - p(q); pose: [p_d - p(q); w e_o]),
//   dq = J_f^T (J_f J_f^T + lambda_k^2 1)^-1 e     (DLS, task-space form, R <= 6)
//   lambda_k^2 = min(lambda^2, |e|^2) + lambda_min^2
// where J_f is the task Jacobian (linear rows, or all 6 with the angular
// rows weighted by w) with the columns of blocked joints zeroed. The damping
// is lambda far from the target (robust DLS through singularities) and
// shrinks with the error (Levenberg-Marquardt style, cf. Sugihara 2011,
// "Solvability-unconcerned inverse kinematics by the Levenberg-Marquardt
// method"): near the solution it is a Gauss-Newton step, so targets close
// to a singularity still converge in a few iterations instead of at the
// rate lambda^2 / (s^2 + lambda^2) of fixed damping. A joint is
// blocked when it sits on a limit and the step would push it further out;
// the step is recomputed without it (at most N passes). The step is scaled
// down so that max |dq_i| <= max_step, then q <- clamp(q + dq, q_min, q_max).
// Orientation error (Siciliano et al., eq. 3.85): e_o = 1/2 sum_k n_k x n_dk
// over the columns n_k of R(q) and n_dk of R_d, which is the rotation vector
// for small errors; as it also vanishes at a 180 degree error, a pose only
// counts as converged if, in addition, trace(R^T R_d) > 1 (error below 90 degrees).
//
// Stops: error <= tolerance -> kConverged; a step with max |dq_i| <= min_step
// while the error is above tolerance, or stall_iterations steps without a
// new smallest error -> kStalled (a local minimum or saddle of the error
// within the limits, e.g. a stretched elbow held by a joint limit); the
// Cholesky factorisation failing (lambda_min = 0 at a singularity) -> kSingular; after
// max_iterations steps -> kMaxIterations. Bounded work: at most
// max_iterations * N factorisations of an R x R matrix, no allocation.
//
// Scalars: double, float and fx::Fixed<F> (no floating point on that path;
// compiles for Cortex-M3). Measured (tests/unit/test_model_ik.cpp and
// exploratory runs): double converges to 1e-9 m in <= 25 iterations for
// rrr3 / iiwa14 from starts within 0.4 rad of a solution (1 of 500 rrr3
// starts stalls exactly on the joint-limit saddle described below and
// converges from another start); Q16.16 converges
// to its default tolerance of 16 LSB (2.4e-4 m) in <= 14 iterations from
// starts within 0.4 rad, true error (including Q16 FK) <= 2.7e-4 m, and
// never saturated, even for a target 8 m out of rrr3's reach. In Q16 the
// damped solve y = (J J^T + lambda_k^2 1)^-1 e is bounded by |e| / lambda_k^2:
// at most 1e4 |e| while |e| >= lambda, and below 64 once |e| < lambda (then
// lambda_k^2 >= |e|^2 + 4 LSB). Like any local method it can stop on a joint
// limit (kStalled / kMaxIterations; double rrr3 with starts 1 rad away: 2 %
// of random targets; float rrr3 from 0.4 rad: 3 of 300, on the stretched-
// elbow saddle held by the q3 = -2 pi limit that double's smaller rounding
// noise escapes): try another start.
#pragma once

#include <cstdint>
#include <limits>

#include "model/cholesky.hpp"
#include "model/kinematics.hpp"
#include "model/manipulability.hpp"  // detail::gram_rows, detail::Acc

namespace tauq::model {

enum class IkStatus : uint8_t {
    kConverged = 0,      // error within tolerance
    kMaxIterations = 1,  // ran out of iterations, still moving
    kStalled = 2,        // no progress above tolerance (unreachable, local minimum, saddle)
    kSingular = 3,       // damped system not positive definite (lambda_min = 0 at a singularity)
    kInvalidOptions = 4, // max_step <= 0, negative tolerance/damping, max_iterations < 0, stall_iterations < 1
};

template <typename S>
struct IkOptions {
    int max_iterations;
    S tolerance;              // position error norm, m
    S orientation_tolerance;  // ik_pose: norm of e_o, rad
    S damping;                // lambda, far from the target, in the task's units (m)
    S damping_min;            // lambda_min, the floor near the target (> 0 keeps the system definite)
    S max_step;               // largest |dq_i| per iteration, rad or m
    S min_step;               // a step below it counts as stalled
    int stall_iterations;     // this many steps without a smaller error than the best so far: stalled
    S orientation_weight;     // ik_pose: w, m per rad of orientation error
};

// 100 iterations, tolerance max(1e-9, 16 eps) (double 1e-9 m, float
// 1.9e-6 m, Q16.16 16 LSB = 2.4e-4 m; the same in rad for orientation),
// lambda = 0.01, lambda_min = 2 sqrt(eps) (double 3e-8, float 6.9e-4, Q16
// 2^-7 so that lambda_min^2 is 4 LSB: with 1 LSB the rounding of J J^T
// occasionally made the damped matrix indefinite), steps of at most 0.2 rad
// (m), min_step 2 eps, stalled after 20 steps without a new best error, w = 1.
template <typename S>
IkOptions<S> ik_default_options() {
    const S eps = std::numeric_limits<S>::epsilon();
    const S thousand(1000);
    const S nano = S(1) / thousand / thousand / thousand;  // 0 in Q16: eps wins
    const S tol = nano > S(16) * eps ? nano : S(16) * eps;
    using std::sqrt;
    return {100, tol, tol, S(1) / S(100), S(2) * sqrt(eps), S(1) / S(5), S(2) * eps, 20, S(1)};
}

template <typename S, int N>
struct IkResult {
    IkStatus status;
    int iterations;           // steps taken
    VecN<S, N> q;             // last iterate, within the joint limits
    S position_error;         // ||p_d - p(q)||, m
    S orientation_error;      // ik_pose: ||e_o||, rad (0 for ik_position)
};

namespace detail {

// sqrt(sum v_i^2) without squaring tiny or huge values (fixed point: an
// error of 1e-3 m squares to 1e-6, below Q16's LSB).
template <typename S, int K>
S stable_norm(const Eigen::Matrix<S, K, 1>& v) {
    using std::sqrt;
    S m(0);
    for (int k = 0; k < K; ++k) {
        const S a = v(k) < S(0) ? S(-v(k)) : v(k);
        if (a > m) m = a;
    }
    if (m == S(0)) return m;
    Acc<S> acc;
    for (int k = 0; k < K; ++k) {
        const S t = v(k) / m;
        acc.add(t, t);
    }
    return m * sqrt(acc.get());
}

template <typename S, int N>
VecN<S, N> clamp_to_limits(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    VecN<S, N> out = q;
    for (int i = 0; i < N; ++i) {
        if (out(i) < p.joints[i].q_min) out(i) = p.joints[i].q_min;
        if (out(i) > p.joints[i].q_max) out(i) = p.joints[i].q_max;
    }
    return out;
}

template <typename S, int K>
S max_abs(const Eigen::Matrix<S, K, 1>& v) {
    S m(0);
    for (int k = 0; k < K; ++k) {
        const S a = v(k) < S(0) ? S(-v(k)) : v(k);
        if (a > m) m = a;
    }
    return m;
}

// One DLS step for an R-row task with blocked joints; false if the damped
// Gram matrix cannot be factored.
template <typename S, int N, int R>
bool dls_step(const ChainParams<S, N>& p, const Eigen::Matrix<S, R, N>& J, const Eigen::Matrix<S, R, 1>& e,
              const VecN<S, N>& q, const IkOptions<S>& o, VecN<S, N>& dq) {
    bool blocked[N] = {};
    const S err = stable_norm(e);
    const S lambda2 = (err < o.damping ? err * err : o.damping * o.damping) + o.damping_min * o.damping_min;
    for (int pass = 0; pass <= N; ++pass) {
        Eigen::Matrix<S, R, N> jf = J;
        for (int i = 0; i < N; ++i)
            if (blocked[i]) jf.col(i).setZero();
        Eigen::Matrix<S, R, R> a = gram_rows<S, R, N>(jf);
        for (int r = 0; r < R; ++r) a.coeffRef(r, r) = a.coeff(r, r) + lambda2;
        Eigen::Matrix<S, R, 1> y;
        if (!cholesky_solve<S, R>(a, e, y)) return false;
        for (int i = 0; i < N; ++i) {
            Acc<S> acc;
            for (int r = 0; r < R; ++r) acc.add(jf.coeff(r, i), y.coeff(r));
            dq.coeffRef(i) = acc.get();
        }
        const S m = max_abs(dq);
        if (m > o.max_step) {
            const S scale = o.max_step / m;
            for (int i = 0; i < N; ++i) dq(i) = dq(i) * scale;
        }
        bool changed = false;
        for (int i = 0; i < N; ++i) {
            if (blocked[i]) continue;
            const JointParams<S>& j = p.joints[i];
            if ((q(i) <= j.q_min && dq(i) < S(0)) || (q(i) >= j.q_max && dq(i) > S(0))) {
                blocked[i] = true;
                changed = true;
            }
        }
        if (!changed) return true;
    }
    return true;  // every joint blocked: dq = 0
}

template <typename S>
Vec3<S> orientation_error(const Mat3<S>& r, const Mat3<S>& rd) {
    Vec3<S> e = Vec3<S>::Zero();
    for (int k = 0; k < 3; ++k) e = e + cross3<S>(r.col(k), rd.col(k));
    return e / S(2);
}

// Smallest error so far; false once `window` updates in a row brought none.
template <typename S>
struct Progress {
    S best = std::numeric_limits<S>::max();
    int since_best = 0;
    bool update(S err, int window) {
        if (err < best) {
            best = err;
            since_best = 0;
            return true;
        }
        return ++since_best < window;
    }
};

template <typename S>
bool options_valid(const IkOptions<S>& o) {
    return o.max_iterations >= 0 && o.stall_iterations >= 1 && o.tolerance >= S(0) && o.orientation_tolerance >= S(0) &&
           o.damping >= S(0) && o.damping_min >= S(0) && o.max_step > S(0) && o.min_step >= S(0);
}

// Applies one damped least-squares step towards the error e (limits
// clamped); false, with res.status set, when the iteration must stop.
template <typename S, int N, int R>
bool advance(const ChainParams<S, N>& p, const Eigen::Matrix<S, R, N>& J, const Eigen::Matrix<S, R, 1>& e,
             const IkOptions<S>& options, IkResult<S, N>& res) {
    VecN<S, N> dq;
    if (!dls_step<S, N, R>(p, J, e, res.q, options, dq)) {
        res.status = IkStatus::kSingular;
        return false;
    }
    if (max_abs(dq) <= options.min_step) {
        res.status = IkStatus::kStalled;
        return false;
    }
    res.q = clamp_to_limits(p, VecN<S, N>(res.q + dq));
    ++res.iterations;
    return true;
}

}  // namespace detail

// Joint positions that put the end-effector origin at `target` (base frame),
// starting from q_init (clamped into the limits first).
template <typename S, int N>
IkResult<S, N> ik_position(const ChainParams<S, N>& p, const detail::NonDeducedT<Vec3<S>>& target,
                           const detail::NonDeducedT<VecN<S, N>>& q_init,
                           const detail::NonDeducedT<IkOptions<S>>& options = ik_default_options<S>()) {
    IkResult<S, N> res{IkStatus::kMaxIterations, 0, detail::clamp_to_limits(p, q_init), S(0), S(0)};
    if (!detail::options_valid(options)) {
        res.status = IkStatus::kInvalidOptions;
        return res;
    }
    detail::Progress<S> progress;
    for (;;) {
        const ChainPoses<S, N> poses = forward_kinematics(p, res.q);
        const Vec3<S> e = target - poses.ee_pos;
        res.position_error = detail::stable_norm(e);
        if (res.position_error <= options.tolerance) {
            res.status = IkStatus::kConverged;
            return res;
        }
        if (res.iterations >= options.max_iterations) return res;  // kMaxIterations
        if (!progress.update(res.position_error, options.stall_iterations)) {
            res.status = IkStatus::kStalled;
            return res;
        }
        const Eigen::Matrix<S, 3, N> jv = jacobian(p, poses).template topRows<3>();
        if (!detail::advance<S, N, 3>(p, jv, e, options, res)) return res;
    }
}

// Position and orientation: the end-effector frame at (target_position,
// target_rotation) (base frame; rotation base <- ee).
template <typename S, int N>
IkResult<S, N> ik_pose(const ChainParams<S, N>& p, const detail::NonDeducedT<Vec3<S>>& target_position,
                       const detail::NonDeducedT<Mat3<S>>& target_rotation,
                       const detail::NonDeducedT<VecN<S, N>>& q_init,
                       const detail::NonDeducedT<IkOptions<S>>& options = ik_default_options<S>()) {
    IkResult<S, N> res{IkStatus::kMaxIterations, 0, detail::clamp_to_limits(p, q_init), S(0), S(0)};
    if (!detail::options_valid(options)) {
        res.status = IkStatus::kInvalidOptions;
        return res;
    }
    const S w = options.orientation_weight;
    detail::Progress<S> progress;
    for (;;) {
        const ChainPoses<S, N> poses = forward_kinematics(p, res.q);
        const Vec3<S> ep = target_position - poses.ee_pos;
        const Vec3<S> eo = detail::orientation_error(poses.ee_rot, target_rotation);
        res.position_error = detail::stable_norm(ep);
        res.orientation_error = detail::stable_norm(eo);
        S trace(0);
        for (int k = 0; k < 3; ++k) trace = trace + detail::dot3<S>(poses.ee_rot.col(k), target_rotation.col(k));
        if (res.position_error <= options.tolerance && res.orientation_error <= options.orientation_tolerance &&
            trace > S(1)) {
            res.status = IkStatus::kConverged;
            return res;
        }
        if (res.iterations >= options.max_iterations) return res;  // kMaxIterations
        if (!progress.update(res.position_error + w * res.orientation_error, options.stall_iterations)) {
            res.status = IkStatus::kStalled;
            return res;
        }
        Eigen::Matrix<S, 6, N> J = jacobian(p, poses);
        J.template bottomRows<3>() = J.template bottomRows<3>() * w;
        Eigen::Matrix<S, 6, 1> e;
        e.template head<3>() = ep;
        e.template tail<3>() = eo * w;
        if (!detail::advance<S, N, 6>(p, J, e, options, res)) return res;
    }
}

}  // namespace tauq::model
