// Second-order differential inverse kinematics: joint references (q_d, qd_d,
// qdd_d) for a joint-space inverse-dynamics controller from a Cartesian
// position path (seed 000 section 3), for N joints (3-row position task):
//   open loop (as in the seed):  qdd_d = J^+(q_d) (xdd_d - J'(q_d, qd_d) qd_d)
//   closed loop (CLIK):          qdd_d = J^+ (xdd_d + K_D (xd_d - J qd_d)
//                                              + K_P (x_d - x(q_d)) - J' qd_d)
// integrated once per tick (semi-implicit Euler: qd_d += qdd_d dt, then
// q_d += qd_d dt; dt = 1 / rate_hz). The open-loop version accumulates the
// integration error as task drift (the seed's "error of some centimeters");
// CLIK feeds the task error of the reference itself back and removes it.
// J^+ is the damped pseudoinverse (control/damped_pinv.hpp).
#pragma once

#include "control/damped_pinv.hpp"
#include "control/op_space.hpp"  // TaskReference3
#include "control/status.hpp"
#include "control/types.hpp"
#include "model/dynamics.hpp"

namespace tauq::control {

template <typename S>
struct DiffIkConfig {
    bool closed_loop;        // CLIK when true
    S kp;                    // 1/s^2, >= 0 (closed loop)
    S kd;                    // 1/s, >= 0 (closed loop)
    DampingConfig<S> damping;
    int32_t rate_hz;         // > 0
};

template <typename S, int N>
class SecondOrderIk {
public:
    ControlStatus configure(const DiffIkConfig<S>& c, const model::ChainParams<S, N>* p) {
        if (!detail::nonnegative(c.kp) || !detail::nonnegative(c.kd) || !detail::finite(c.kp) ||
            !detail::finite(c.kd) || !detail::valid_damping(c.damping))
            return ControlStatus::kInvalidGain;
        if (c.rate_hz <= 0) return ControlStatus::kInvalidTimeStep;
        if (p == nullptr) return ControlStatus::kMissingModel;
        cfg_ = c;
        model_ = p;
        dt_ = S(1) / S(c.rate_hz);
        return ControlStatus::kOk;
    }

    // Start from a joint state (e.g. the measured one, or an IK solution).
    void reset(const model::VecN<S, N>& q, const model::VecN<S, N>& qd) {
        q_ = q;
        qd_ = qd;
    }

    // One tick: r is this tick's Cartesian sample, `out` this tick's joint
    // reference (the state before integration, with the qdd computed from r);
    // then the state advances to the next tick. False (qdd = 0) if the damped
    // solve failed.
    bool step(const TaskReference3<S>& r, JointReference<S, N>& out) {
        const model::ChainParams<S, N>& p = *model_;
        const model::ChainPoses<S, N> poses = model::forward_kinematics(p, q_);
        const Eigen::Matrix<S, 6, N> j = model::jacobian(p, poses);
        const Eigen::Matrix<S, 3, N> jv = j.template topRows<3>();
        const Eigen::Matrix<S, 6, 1> jdqd = model::jdot_qdot(p, q_, qd_);
        model::Vec3<S> a = r.xdd - jdqd.template head<3>();
        if (cfg_.closed_loop) {
            const model::Vec3<S> v = jv * qd_;
            const model::Vec3<S> ev = r.xd - v;
            const model::Vec3<S> ex = r.x - poses.ee_pos;
            a = a + ev * cfg_.kd + ex * cfg_.kp;
        }
        model::VecN<S, N> qdd;
        const model::VecN<S, N> zero = model::VecN<S, N>::Zero();
        bool ok = damped_pinv_apply(jv, a, damping_squared(jv, cfg_.damping), qdd);
        if (!ok) qdd = zero;
        out = {q_, qd_, qdd, zero};
        qd_ = qd_ + qdd * dt_;
        q_ = q_ + qd_ * dt_;
        return ok;
    }

    const model::VecN<S, N>& q() const { return q_; }
    const model::VecN<S, N>& qd() const { return qd_; }

private:
    DiffIkConfig<S> cfg_{};
    const model::ChainParams<S, N>* model_ = nullptr;
    S dt_ = S(0);
    model::VecN<S, N> q_ = model::VecN<S, N>::Zero();
    model::VecN<S, N> qd_ = model::VecN<S, N>::Zero();
};

}  // namespace tauq::control
