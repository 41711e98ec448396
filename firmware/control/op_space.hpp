// Operational-space inverse dynamics, end-effector position only, for
// 3-joint arms (seed 001 operational space (a)-(c), seed 002 Q7):
//   x~  = x_d - x(q),  x~' = xd_d - J_p qd
//   y_x = xdd_d + K_D x~' + K_P' x~
//   qdd = J_p^-1 (y_x - J_p' qd),  tau = limit(M(q) qdd + C(q, qd) qd + g(q))
// (plus the friction model's torque at the measured qd when one is given,
// control/friction.hpp), which decouples the task error: x~'' + K_D x~' + K_P' x~ = 0 (perfect model,
// away from singularities). Velocity-limiting heuristic (seed 001 (c)), on
// when v_max > 0: K_P'_i = min(K_P_i, K_D_i v_max / |x~|), so that the
// approach speed K_P'/K_D |x~| does not exceed v_max.
//
// J_p^-1 by the closed-form 3x3 inverse (adjugate / determinant); a
// determinant below det_min (|det J_p|, m^3) is a singularity: the command is
// then gravity + C qd only and `singular` is set.
#pragma once

#include "control/friction.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "model/dynamics.hpp"
#include "model/ik.hpp"  // detail::stable_norm

namespace tauq::control {

template <typename S>
struct TaskReference3 {
    model::Vec3<S> x;    // m, base frame
    model::Vec3<S> xd;   // m/s
    model::Vec3<S> xdd;  // m/s^2
};

template <typename S, int N>
struct OpSpaceCommand {
    TorqueCommand<S, N> torque;
    bool singular;  // J_p was (nearly) singular: only C qd + g applied
};

template <typename S>
struct OpSpaceConfig {
    model::Vec3<S> kp;          // 1/s^2, >= 0
    model::Vec3<S> kd;          // 1/s, >= 0
    S v_max;                    // m/s; 0 = no velocity limiting, else > 0
    S det_min;                  // |det J_p| below this counts as singular, m^3, >= 0
    model::VecN<S, 3> tau_max;  // > 0
    const model::ChainParams<S, 3>* model;  // required
    const FrictionModel<S, 3>* friction = nullptr;  // compensated when given; must outlive the controller
};

namespace detail {

// tau = M (J_p^-1 (y_x - J_p' qd)) + C qd + g, or C qd + g at a singularity;
// local, last_rot: the joint poses at s.q and link 2's base-frame rotation
// (from the caller's FK).
template <typename S>
OpSpaceCommand<S, 3> op_space_position_torque(const model::ChainParams<S, 3>& p, const model::LocalPoses<S, 3>& local,
                                              const model::Mat3<S>& last_rot, const JointState<S, 3>& s,
                                              const model::Mat3<S>& jp,
                                              const model::Vec3<S>& y_x, S det_min, const model::VecN<S, 3>& tau_max,
                                              const FrictionModel<S, 3>* friction = nullptr) {
    const auto limited = [&](const model::VecN<S, 3>& tau) {
        return limit_torque(friction != nullptr ? model::VecN<S, 3>(tau + friction->torque(s.qd)) : tau, tau_max);
    };
    const S det = jp.determinant();
    const S abs_det = det < S(0) ? S(-det) : det;
    if (!(abs_det > det_min))  // C qd + g only: the inverse dynamics at q'' = 0
        return {limited(model::rnea(p, local, s.qd, model::VecN<S, 3>(model::VecN<S, 3>::Zero()))), true};
    const Eigen::Matrix<S, 6, 1> jdqd = model::jdot_qdot(p, local, s.qd, last_rot);
    const model::Vec3<S> rhs = y_x - jdqd.template head<3>();
    const model::Mat3<S> jinv = jp.inverse();
    const model::VecN<S, 3> qdd = jinv * rhs;
    // M qdd + C qd + g is the inverse dynamics at q'' = qdd: one RNEA pass.
    return {limited(model::rnea(p, local, s.qd, qdd)), false};
}

}  // namespace detail

template <typename S>
class OpSpacePosition {
public:
    ControlStatus configure(const OpSpaceConfig<S>& c) {
        if (!detail::valid_gains(c.kp, c.kd)) return ControlStatus::kInvalidGain;
        if (!detail::nonnegative(c.v_max) || !detail::finite(c.v_max) || !detail::nonnegative(c.det_min) ||
            !detail::all_positive(c.tau_max))
            return ControlStatus::kInvalidLimit;
        if (c.model == nullptr) return ControlStatus::kMissingModel;
        cfg_ = c;
        return ControlStatus::kOk;
    }

    OpSpaceCommand<S, 3> update(const JointState<S, 3>& s, const TaskReference3<S>& r) const {
        const model::ChainParams<S, 3>& p = *cfg_.model;
        // the joint poses once, for FK and the model calls (a joint not about its own z axis
        // costs Rodrigues and a 3x3 product each time)
        const model::LocalPoses<S, 3> local = model::local_poses(p, s.q);
        const model::ChainPoses<S, 3> poses = model::forward_kinematics(p, local);
        const Eigen::Matrix<S, 6, 3> j = model::jacobian(p, poses);
        const model::Mat3<S> jp = j.template topRows<3>();
        const model::Vec3<S> e = r.x - poses.ee_pos;
        const model::Vec3<S> ed = r.xd - jp * s.qd;
        const model::Vec3<S> kp = effective_kp(e);
        const model::Vec3<S> y = r.xdd + cfg_.kd.cwiseProduct(ed) + kp.cwiseProduct(e);
        return detail::op_space_position_torque(p, local, poses.link_rot[2], s, jp, y, cfg_.det_min, cfg_.tau_max,
                                                cfg_.friction);
    }

    // K_P' of the velocity-limiting heuristic for a task error e.
    model::Vec3<S> effective_kp(const model::Vec3<S>& e) const {
        model::Vec3<S> kp = cfg_.kp;
        if (cfg_.v_max > S(0)) {
            const S norm = model::detail::stable_norm(e);
            for (int i = 0; i < 3; ++i) {
                // kd v_max / |e| < kp  <=>  kd v_max < kp |e| (no division when not limiting)
                if (cfg_.kd(i) * cfg_.v_max < kp(i) * norm) kp(i) = cfg_.kd(i) * cfg_.v_max / norm;
            }
        }
        return kp;
    }

    const OpSpaceConfig<S>& config() const { return cfg_; }

private:
    OpSpaceConfig<S> cfg_{};
};

}  // namespace tauq::control
