// Second-order differential inverse kinematics: joint references (q_d, qd_d,
// qdd_d) for a joint-space inverse-dynamics controller from a Cartesian
// path (seed 000 section 3), for N joints: step() for a position path (3-row
// task), step_pose() for a pose path (6 rows; orientation error
// e_o = 1/2 sum n_k x n_dk, angular velocity / acceleration references):
//   open loop (as in the seed):  qdd_d = J^+(q_d) (xdd_d - J'(q_d, qd_d) qd_d)
//   closed loop (CLIK):          qdd_d = J^+ (xdd_d + K_D (xd_d - J qd_d)
//                                              + K_P (x_d - x(q_d)) - J' qd_d)
// integrated once per tick (semi-implicit Euler: qd_d += qdd_d dt, then
// q_d += qd_d dt; dt = 1 / rate_hz, with the fixed-point remainders carried:
// control/tick_integrator.hpp). The open-loop version accumulates the
// integration error as task drift (the seed's "error of some centimeters");
// CLIK feeds the task error of the reference itself back and removes it.
// J^+ is the damped pseudoinverse (control/damped_pinv.hpp).
#pragma once

#include "control/damped_pinv.hpp"
#include "control/op_space.hpp"       // TaskReference3
#include "control/op_space_pose.hpp"  // PoseReference, Vec6
#include "control/status.hpp"
#include "control/tick_integrator.hpp"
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
    S k_null_damping = S(0); // redundant arms: qdd += (1 - J^+ J)(-K_n qd_d), damps self-motion, 1/s, >= 0
};

template <typename S, int N>
class SecondOrderIk {
public:
    ControlStatus configure(const DiffIkConfig<S>& c, const model::ChainParams<S, N>* p) {
        if (!detail::nonnegative(c.kp) || !detail::nonnegative(c.kd) || !detail::finite(c.kp) ||
            !detail::finite(c.kd) || !detail::valid_damping(c.damping) || !detail::nonnegative(c.k_null_damping) ||
            !detail::finite(c.k_null_damping))
            return ControlStatus::kInvalidGain;
        if (c.rate_hz <= 0) return ControlStatus::kInvalidTimeStep;
        if (p == nullptr) return ControlStatus::kMissingModel;
        cfg_ = c;
        model_ = p;
        return ControlStatus::kOk;
    }

    // Start from a joint state (e.g. the measured one, or an IK solution).
    void reset(const model::VecN<S, N>& q, const model::VecN<S, N>& qd) {
        q_.reset(q, cfg_.rate_hz);
        qd_.reset(qd, cfg_.rate_hz);
    }

    // One tick: r is this tick's Cartesian sample, `out` this tick's joint
    // reference (the state before integration, with the qdd computed from r);
    // then the state advances to the next tick. False (qdd = 0) if the damped
    // solve failed.
    bool step(const TaskReference3<S>& r, JointReference<S, N>& out) {
        const model::ChainParams<S, N>& p = *model_;
        const model::VecN<S, N>& qn = q_.value();
        const model::VecN<S, N>& qdn = qd_.value();
        const model::ChainPoses<S, N> poses = model::forward_kinematics(p, qn);
        const Eigen::Matrix<S, 6, N> j = model::jacobian(p, poses);
        const Eigen::Matrix<S, 3, N> jv = j.template topRows<3>();
        const Eigen::Matrix<S, 6, 1> jdqd = model::jdot_qdot(p, qn, qdn);
        model::Vec3<S> a = r.xdd - jdqd.template head<3>();
        if (cfg_.closed_loop) {
            const model::Vec3<S> v = jv * qdn;
            const model::Vec3<S> ev = r.xd - v;
            const model::Vec3<S> ex = r.x - poses.ee_pos;
            a = a + ev * cfg_.kd + ex * cfg_.kp;
        }
        return advance(jv, a, out);
    }

    // The same for a pose path: r.p, r.r, r.v = [linear; angular], r.a likewise.
    bool step_pose(const PoseReference<S>& r, JointReference<S, N>& out) {
        const model::ChainParams<S, N>& p = *model_;
        const model::VecN<S, N>& qn = q_.value();
        const model::VecN<S, N>& qdn = qd_.value();
        const model::ChainPoses<S, N> poses = model::forward_kinematics(p, qn);
        const Eigen::Matrix<S, 6, N> j = model::jacobian(p, poses);
        const Vec6<S> jdqd = model::jdot_qdot(p, qn, qdn);
        Vec6<S> a = r.a - jdqd;
        if (cfg_.closed_loop) {
            const Vec6<S> v = j * qdn;
            const Vec6<S> ev = r.v - v;
            Vec6<S> ex;
            ex.template head<3>() = r.p - poses.ee_pos;
            ex.template tail<3>() = model::detail::orientation_error(poses.ee_rot, r.r);
            a = a + ev * cfg_.kd + ex * cfg_.kp;
        }
        return advance(j, a, out);
    }

    const model::VecN<S, N>& q() const { return q_.value(); }
    const model::VecN<S, N>& qd() const { return qd_.value(); }

private:
    // qdd = J^+ a; out = this tick's reference; then integrate.
    template <int R>
    bool advance(const Eigen::Matrix<S, R, N>& j, const Eigen::Matrix<S, R, 1>& a, JointReference<S, N>& out) {
        model::VecN<S, N> qdd;
        const model::VecN<S, N> zero = model::VecN<S, N>::Zero();
        const DampedPinv<S, R, N> pinv(j, cfg_.damping);  // one J J^T and factor for both solves
        bool ok = pinv.apply(a, qdd);
        if (ok && cfg_.k_null_damping > S(0)) {
            const model::VecN<S, N> z = qd_.value() * S(-cfg_.k_null_damping);
            model::VecN<S, N> zn;
            ok = pinv.project_null(z, zn);
            if (ok) qdd = qdd + zn;
        }
        if (!ok) qdd = zero;
        out = {q_.value(), qd_.value(), qdd, zero};
        qd_.step(qdd);
        q_.step(qd_.value());
        return ok;
    }

    DiffIkConfig<S> cfg_{};
    const model::ChainParams<S, N>* model_ = nullptr;
    TickIntegrator<S, N> q_, qd_;  // exact per-tick sums in fixed point (tick_integrator.hpp)
};

}  // namespace tauq::control
