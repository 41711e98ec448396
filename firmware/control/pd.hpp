// P, PD and PD + gravity compensation in joint space (seed 003 section 2):
//   tau = limit(K_P e + K_D (qd_ref - qd) [+ g(q)]),   e = q_ref - q
// P control is K_D = 0. Without gravity compensation the arm settles where
// K_P e = g(q) (a steady-state error); with it, at e = 0. With a friction
// model (control/friction.hpp) its torque at the measured qd is added too.
#pragma once

#include "control/friction.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "model/dynamics.hpp"

namespace tauq::control {

template <typename S, int N>
struct PdConfig {
    model::VecN<S, N> kp;                 // N m / rad, >= 0
    model::VecN<S, N> kd;                 // N m s / rad, >= 0
    bool gravity_compensation;            // add g(q) from `model`
    model::VecN<S, N> tau_max;            // effort limits, > 0
    const model::ChainParams<S, N>* model;  // required with gravity compensation; must outlive the controller
    const FrictionModel<S, N>* friction = nullptr;  // compensated when given; must outlive the controller
};

template <typename S, int N>
class Pd {
public:
    ControlStatus configure(const PdConfig<S, N>& c) {
        if (!detail::valid_gains(c.kp, c.kd)) return ControlStatus::kInvalidGain;
        if (!detail::all_positive(c.tau_max)) return ControlStatus::kInvalidLimit;
        if (c.gravity_compensation && c.model == nullptr) return ControlStatus::kMissingModel;
        cfg_ = c;
        return ControlStatus::kOk;
    }

    TorqueCommand<S, N> update(const JointState<S, N>& s, const JointReference<S, N>& r) const {
        model::VecN<S, N> tau;
        for (int i = 0; i < N; ++i) tau(i) = p_term(cfg_.kp, r.q, s, i) + cfg_.kd(i) * (r.qd(i) - s.qd(i));
        if (cfg_.gravity_compensation) tau = tau + model::gravity(*cfg_.model, s.q);
        if (cfg_.friction != nullptr) tau = tau + cfg_.friction->torque(s.qd);
        return limit_torque(tau, cfg_.tau_max);
    }

    const PdConfig<S, N>& config() const { return cfg_; }

private:
    PdConfig<S, N> cfg_{};
};

}  // namespace tauq::control
