// Operational-space inverse dynamics with orientation, for redundant arms
// (seed 000 section 4, the iiwa):
//   x~  = [p_d - p;  e_o],  e_o = 1/2 sum_k n_k x n_dk (rotation vector for
//         small errors; Siciliano et al. eq. 3.85, model::detail::orientation_error)
//   x~' = [pd_d - J_v qd;  w_d - J_w qd]
//   y   = xdd_d - J' qd + K_D x~' + K_P x~                      (6-vector)
//   tau = limit(B (J^+ y + (1 - J^+ J) z) + C qd + g)
//   z   = K_null (q_rest - q) - K_n qd                          (null-space posture)
// p is the end-effector position in Q4.27 in fixed point (model/fine_kinematics.hpp:
// Q11.20's forward kinematics erred by 3.5 µm), from the encoder's fine angle when
// s.q_fine is given; J, J' qd and e_o use the tick's Q11.20 poses.
// (plus the friction model's torque at the measured qd when one is given,
// control/friction.hpp). J^+ the damped pseudoinverse of control/damped_pinv.hpp (damping grows as
// the manipulability falls below w0). An LLT failure (no damping at a
// singularity) gives tau = limit(C qd + g) and `singular`.
#pragma once

#include "control/damped_pinv.hpp"
#include "control/op_space.hpp"  // OpSpaceCommand
#include "control/friction.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "model/dynamics.hpp"
#include "model/fine_kinematics.hpp"
#include "model/ik.hpp"  // detail::orientation_error

namespace tauq::control {

template <typename S>
using Vec6 = Eigen::Matrix<S, 6, 1>;

template <typename S>
struct PoseReference {
    model::Vec3<S> p;    // m
    model::Mat3<S> r;    // base <- desired end-effector frame
    Vec6<S> v;           // [linear m/s; angular rad/s]
    Vec6<S> a;           // [linear m/s^2; angular rad/s^2]
};

template <typename S, int N>
struct OpSpacePoseConfig {
    Vec6<S> kp;               // [position 1/s^2 x3; orientation 1/s^2 x3], >= 0
    Vec6<S> kd;               // 1/s, >= 0
    DampingConfig<S> damping;
    model::VecN<S, N> q_rest;  // null-space posture target, rad
    S k_null;                  // posture gain, 1/s^2, >= 0
    S k_null_damping;          // K_n, 1/s, >= 0
    model::VecN<S, N> tau_max;  // > 0
    const model::ChainParams<S, N>* model;  // required
    const FrictionModel<S, N>* friction = nullptr;  // compensated when given; must outlive the controller
};

template <typename S, int N>
class OpSpacePose {
public:
    ControlStatus configure(const OpSpacePoseConfig<S, N>& c) {
        if (!detail::valid_gains(c.kp, c.kd) || !detail::nonnegative(c.k_null) ||
            !detail::nonnegative(c.k_null_damping) || !detail::finite(c.k_null) || !detail::finite(c.k_null_damping) ||
            !detail::valid_damping(c.damping))
            return ControlStatus::kInvalidGain;
        if (!detail::all_positive(c.tau_max)) return ControlStatus::kInvalidLimit;
        if (c.model == nullptr) return ControlStatus::kMissingModel;
        cfg_ = c;
        fine_ = model::kFineKinematics<S> && model::fine_position_fits(*c.model);
        return ControlStatus::kOk;
    }

    // ee_pos (optional): the end-effector position at s.q it computed, for
    // callers that need it too (forward_kinematics(p, s.q).ee_pos).
    OpSpaceCommand<S, N> update(const JointState<S, N>& s, const PoseReference<S>& r,
                                model::Vec3<S>* ee_pos = nullptr) const {
        const model::ChainParams<S, N>& p = *cfg_.model;
        const model::LocalPoses<S, N> local = model::local_poses(p, s.q);  // shared by the model calls
        const model::ChainPoses<S, N> poses = model::forward_kinematics(p, local);
        const Eigen::Matrix<S, 6, N> j = model::jacobian(p, poses);
        Vec6<S> e;
        e.template head<3>() = position_error(s, r.p, poses.ee_pos, ee_pos);
        e.template tail<3>() = model::detail::orientation_error(poses.ee_rot, r.r);
        const Vec6<S> jqd = j * s.qd;
        const Vec6<S> ed = r.v - jqd;
        const Vec6<S> jdqd = model::jdot_qdot(p, local, s.qd, poses.link_rot[N - 1]);
        const Vec6<S> y = r.a - jdqd + cfg_.kd.cwiseProduct(ed) + cfg_.kp.cwiseProduct(e);
        const DampedPinv<S, 6, N> pinv(j, cfg_.damping);  // J J^T shared with the manipulability
        const model::VecN<S, N> z = (cfg_.q_rest - s.q) * cfg_.k_null - s.qd * cfg_.k_null_damping;
        model::VecN<S, N> acc;  // J^+ y + (1 - J^+ J) z, one damped solve
        if (!pinv.apply_with_null_space(y, z, acc)) {
            const model::VecN<S, N> zero = model::VecN<S, N>::Zero();  // C qd + g only
            return {limited(model::rnea(p, local, s.qd, zero), s.qd), true};
        }
        // B acc + C qd + g is the inverse dynamics at q'' = acc: one RNEA pass.
        return {limited(model::rnea(p, local, s.qd, acc), s.qd), false};
    }

    const OpSpacePoseConfig<S, N>& config() const { return cfg_; }

private:
    using K = model::KinematicT<S>;

    // p_d - p, p from the end-effector position in K when the chain has one
    // (model/fine_kinematics.hpp: Q4.27 in fixed point), the difference
    // formed there and rounded once; else from the poses. ee_pos (optional): p.
    model::Vec3<S> position_error(const JointState<S, N>& s, const model::Vec3<S>& p_d, const model::Vec3<S>& coarse,
                                  model::Vec3<S>* ee_pos) const {
        if constexpr (model::kFineKinematics<S>) {
            if (fine_) {
                const uint32_t* frac = s.q_fine != nullptr ? s.q_fine->frac : nullptr;
                const model::Vec3<K> x = model::fine_ee_position(*cfg_.model, model::fine_angles<K>(s.q, frac));
                model::Vec3<S> e;
                for (int k = 0; k < 3; ++k) {
                    e.coeffRef(k) = fx::convert<S>(fx::convert<K>(p_d.coeff(k)) - x.coeff(k));
                    if (ee_pos != nullptr) ee_pos->coeffRef(k) = fx::convert<S>(x.coeff(k));
                }
                return e;
            }
        }
        (void)s;
        if (ee_pos != nullptr) *ee_pos = coarse;
        return p_d - coarse;
    }

    TorqueCommand<S, N> limited(const model::VecN<S, N>& tau, const model::VecN<S, N>& qd) const {
        if (cfg_.friction == nullptr) return limit_torque(tau, cfg_.tau_max);
        return limit_torque(model::VecN<S, N>(tau + cfg_.friction->torque(qd)), cfg_.tau_max);
    }

    OpSpacePoseConfig<S, N> cfg_{};
    bool fine_ = false;  // the end-effector position in K (fixed point, a chain that fits)
};

}  // namespace tauq::control
