// Task-space kinematic controllers (seed 003 section 2.6): from the
// end-effector position error e = x_d - x(q) to a joint velocity command
// qd_cmd for an inner joint loop (e.g. PID or computed torque tracking it):
//   kTranspose:            qd = K J_v^T e                        (JacTrans)
//   kPseudoinverse:        qd = J_v^+ (xd_d + K e),  lambda = 0     (JacPseudo)
//   kDampedPseudoinverse:  the same with the damping schedule       (JacDPseudo)
//   kNullSpace:            damped, + (1 - J_v^+ J_v) K_null (q_rest - q)  (JacNullSpace)
// then |qd_i| <= qd_max_i (same clamp helper as the torque limits; bit i of
// `saturated`). With the pseudoinverse and perfect velocity tracking, e
// decays as e' = -K e. An LLT failure (rank lost, no damping) gives qd = 0
// and `singular`. free_axes (bit 0 x, 1 y, 2 z) leaves position axes out of
// the task (damped_pinv.hpp: row selection): a planar arm controls the two
// axes of its plane; 0 controls all three.
#pragma once

#include "control/damped_pinv.hpp"
#include "control/op_space.hpp"  // TaskReference3
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "model/kinematics.hpp"

namespace tauq::control {

enum class TaskSpaceMethod : uint8_t {
    kTranspose = 0,
    kPseudoinverse = 1,
    kDampedPseudoinverse = 2,
    kNullSpace = 3,
};

template <typename S, int N>
struct TaskSpaceConfig {
    TaskSpaceMethod method;
    S gain;                     // K: 1/s (pseudoinverse), rad/(m s) (transpose), > 0
    DampingConfig<S> damping;   // kDampedPseudoinverse, kNullSpace
    model::VecN<S, N> q_rest;   // kNullSpace: resting posture, rad
    S k_null;                   // kNullSpace: 1/s, >= 0
    model::VecN<S, N> qd_max;   // velocity limits, > 0
    const model::ChainParams<S, N>* model;  // required
    uint8_t free_axes;          // bit i: axis i not controlled (0: x, y and z), at most 2 bits of 0..2
};

template <typename S, int N>
struct VelocityCommand {
    model::VecN<S, N> qd;  // rad/s
    uint32_t saturated;    // bit i: joint i clamped to qd_max
    bool singular;
};

template <typename S, int N>
class TaskSpaceController {
public:
    ControlStatus configure(const TaskSpaceConfig<S, N>& c) {
        if (!detail::positive(c.gain) || !detail::finite(c.gain) || !detail::nonnegative(c.k_null) ||
            !detail::finite(c.k_null) || !detail::valid_damping(c.damping))
            return ControlStatus::kInvalidGain;
        if (!detail::all_positive(c.qd_max)) return ControlStatus::kInvalidLimit;
        if (c.model == nullptr) return ControlStatus::kMissingModel;
        if (c.free_axes >= 7) return ControlStatus::kInvalidGain;  // no axis left, or a bit beyond z
        cfg_ = c;
        return ControlStatus::kOk;
    }

    VelocityCommand<S, N> update(const model::VecN<S, N>& q, const TaskReference3<S>& r) const {
        const model::ChainPoses<S, N> poses = model::forward_kinematics(*cfg_.model, q);
        const Eigen::Matrix<S, 6, N> j = model::jacobian(*cfg_.model, poses);
        const uint32_t free = cfg_.free_axes;
        const Eigen::Matrix<S, 3, N> jv = task_rows<S, 3, N>(j.template topRows<3>(), free);
        const model::Vec3<S> e = r.x - poses.ee_pos;
        model::VecN<S, N> qd = model::VecN<S, N>::Zero();
        if (cfg_.method == TaskSpaceMethod::kTranspose) {
            const model::Vec3<S> ke = e * cfg_.gain;
            qd = jv.transpose() * ke;  // a free axis has a zero row in jv
        } else {
            // one J J^T and factor for both solves (J J^T shared with the manipulability)
            const DampedPinv<S, 3, N> pinv = cfg_.method == TaskSpaceMethod::kPseudoinverse
                                                  ? DampedPinv<S, 3, N>(jv, S(0), free)
                                                  : DampedPinv<S, 3, N>(jv, cfg_.damping, free);
            const model::Vec3<S> v = r.xd + e * cfg_.gain;
            if (!pinv.apply(v, qd)) return {model::VecN<S, N>::Zero(), 0u, true};
            if (cfg_.method == TaskSpaceMethod::kNullSpace) {
                const model::VecN<S, N> z = (cfg_.q_rest - q) * cfg_.k_null;
                model::VecN<S, N> zn;
                if (!pinv.project_null(z, zn)) return {model::VecN<S, N>::Zero(), 0u, true};
                qd = qd + zn;
            }
        }
        const TorqueCommand<S, N> lim = limit_torque(qd, cfg_.qd_max);
        return {lim.tau, lim.saturated, false};
    }

    const TaskSpaceConfig<S, N>& config() const { return cfg_; }

private:
    // Unconfigured: zero gains and no model (update() needs configure() first).
    TaskSpaceConfig<S, N> cfg_{TaskSpaceMethod::kTranspose, S(0), {S(0), S(0), S(0)}, model::VecN<S, N>::Zero(), S(0),
                               model::VecN<S, N>::Zero(), nullptr, 0};
};

}  // namespace tauq::control
