// Gain design from a desired closed loop (natural frequency wn, damping zeta).
//
// Decentralized joint control (seed 002, eq. 2-7): each joint modelled as
//   q_i = Km / (s (1 + Tm s)) xi_i,   Km = 1/F,  Tm = B_bar/F          (eq. 3)
// (B_bar: constant diagonal inertia, F: viscous friction), with the PID
//   PID(s) = (Kv + Kp Kv Tv) + Kp Kv / s + Kv Tv s                     (eq. 4)
// and Tv = Tm (pole-zero cancellation), Kv = 2 zeta wn / Km, Kp = wn / (2 zeta)
// (eq. 6) gives H_cl = wn^2 / (s^2 + 2 zeta wn s + wn^2) (eq. 5). Parallel
// form: kp = Kv (1 + Kp Tv), ki = Kp Kv, kd = Kv Tv. Reference feedforward
// (eq. 7): q* = q_d + qd_d / Kp + qdd_d / (Kp Km Kv), i.e. ref_vel = 1/Kp,
// ref_acc = 1/(Kp Km Kv) = 1/wn^2.
//
// Second-order error dynamics (computed torque, op-space, impedance):
// K_P = wn^2, K_D = 2 zeta wn.
//
// Divisions only (no sqrt), so every scalar works; it is configuration-time
// code, not for the tick.
#pragma once

#include "control/status.hpp"
#include "model/dynamics.hpp"

namespace tauq::control {

template <typename S>
struct JointMotorModel {
    S km;  // Km = 1/F, rad/(N m s)
    S tm;  // Tm = B_bar/F, s
};

// Km, Tm from B_bar > 0 (kg m^2) and F > 0 (N m s/rad); else kInvalidModel.
template <typename S>
ControlStatus joint_motor_model(S b_bar, S friction, JointMotorModel<S>& out) {
    if (!detail::positive(b_bar) || !detail::positive(friction) || !detail::finite(b_bar) ||
        !detail::finite(friction))
        return ControlStatus::kInvalidModel;
    out = {S(1) / friction, b_bar / friction};
    return ControlStatus::kOk;
}

template <typename S>
struct DecentralizedPidGains {
    S Kv, Kp, Tv;    // eq. 4/6 form
    S kp, ki, kd;    // parallel form
    S ref_vel;       // eq. 7: coefficient of qd_d in q*, s
    S ref_acc;       // eq. 7: coefficient of qdd_d in q*, s^2
};

// km > 0, tm > 0, wn > 0, zeta > 0; else kInvalidModel (km, tm) or kInvalidGain.
template <typename S>
ControlStatus design_decentralized_pid(S km, S tm, S wn, S zeta, DecentralizedPidGains<S>& out) {
    if (!detail::positive(km) || !detail::positive(tm) || !detail::finite(km) || !detail::finite(tm))
        return ControlStatus::kInvalidModel;
    if (!detail::positive(wn) || !detail::positive(zeta) || !detail::finite(wn) || !detail::finite(zeta))
        return ControlStatus::kInvalidGain;
    DecentralizedPidGains<S> g;
    g.Tv = tm;
    g.Kv = S(2) * zeta * wn / km;
    g.Kp = wn / (S(2) * zeta);
    g.kp = g.Kv + g.Kp * g.Kv * g.Tv;
    g.ki = g.Kp * g.Kv;
    g.kd = g.Kv * g.Tv;
    g.ref_vel = S(1) / g.Kp;
    g.ref_acc = S(1) / (g.Kp * km * g.Kv);
    out = g;
    return ControlStatus::kOk;
}

// Eq. 7: the shaped position reference q* fed to the PID.
template <typename S>
S shaped_reference(const DecentralizedPidGains<S>& g, S q_d, S qd_d, S qdd_d) {
    return q_d + g.ref_vel * qd_d + g.ref_acc * qdd_d;
}

template <typename S>
struct SecondOrderGains {
    S kp;  // wn^2, 1/s^2
    S kd;  // 2 zeta wn, 1/s
};

// wn > 0, zeta >= 0 (zeta = 0: undamped, allowed); else kInvalidGain.
template <typename S>
ControlStatus second_order_gains(S wn, S zeta, SecondOrderGains<S>& out) {
    if (!detail::positive(wn) || !detail::nonnegative(zeta) || !detail::finite(wn) || !detail::finite(zeta))
        return ControlStatus::kInvalidGain;
    out = {wn * wn, S(2) * zeta * wn};
    return ControlStatus::kOk;
}

// Seed 001's "average" mass matrix: M(q = 0) with the off-diagonal terms
// dropped (its diagonal), the B_bar of the decentralized designs.
template <typename S, int N>
model::VecN<S, N> mass_diagonal_at_zero(const model::ChainParams<S, N>& p) {
    const model::VecN<S, N> zero = model::VecN<S, N>::Zero();
    const Eigen::Matrix<S, N, N> m = model::mass_matrix(p, zero);
    return m.diagonal();
}

}  // namespace tauq::control
