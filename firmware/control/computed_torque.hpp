// Computed torque (joint-space inverse dynamics), seed 001 joint space (a)-(c):
//   y   = qdd_ref + K_D (qd_ref - qd) + K_P (q_ref - q)
//   kFull:          tau = M(q) y + C(q, qd) qd + g(q)     (decoupled: e'' + K_D e' + K_P e = 0)
//   kGravityOnly:   tau = M(q) y + g(q)                   (C qd left as a coupling disturbance)
//   kDecentralized: tau = D y + C(q, qd) qd + g(q),  D constant diagonal:
//                   diag M(q = 0) (seed 001's D_average, off-diagonal dropped)
//                   when mass_diag is all zero, else mass_diag (> 0)
// plus the friction model's torque at the reference velocity qd_ref when one
// is given (control/friction.hpp: a feedforward, so a joint the reference
// moves is not held by stiction, and no measurement noise enters), then the
// effort limits. Gains from wn, zeta: second_order_gains()
// (K_P = wn^2, K_D = 2 zeta wn), in 1/s^2 and 1/s (y is an acceleration).
#pragma once

#include "control/friction.hpp"
#include "control/gain_design.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "model/dynamics.hpp"

namespace tauq::control {

enum class ComputedTorqueVariant : uint8_t { kFull = 0, kGravityOnly = 1, kDecentralized = 2 };

template <typename S, int N>
struct ComputedTorqueConfig {
    ComputedTorqueVariant variant;
    model::VecN<S, N> kp;         // 1/s^2, >= 0
    model::VecN<S, N> kd;         // 1/s, >= 0
    model::VecN<S, N> mass_diag;  // kDecentralized: all 0 -> diag M(0); else each > 0 (kg m^2)
    model::VecN<S, N> tau_max;    // effort limits, > 0
    const model::ChainParams<S, N>* model;  // required; must outlive the controller
    const FrictionModel<S, N>* friction = nullptr;  // compensated when given; must outlive the controller
};

template <typename S, int N>
class ComputedTorque {
public:
    ControlStatus configure(const ComputedTorqueConfig<S, N>& c) {
        if (!detail::valid_gains(c.kp, c.kd)) return ControlStatus::kInvalidGain;
        if (!detail::all_positive(c.tau_max)) return ControlStatus::kInvalidLimit;
        if (c.model == nullptr) return ControlStatus::kMissingModel;
        model::VecN<S, N> d = c.mass_diag;
        if (c.variant == ComputedTorqueVariant::kDecentralized) {
            if (d == model::VecN<S, N>::Zero()) d = mass_diagonal_at_zero(*c.model);
            if (!detail::all_positive(d) || !detail::all_finite(d)) return ControlStatus::kInvalidModel;
        }
        cfg_ = c;
        cfg_.mass_diag = d;
        return ControlStatus::kOk;
    }

    TorqueCommand<S, N> update(const JointState<S, N>& s, const JointReference<S, N>& r) const {
        const model::ChainParams<S, N>& p = *cfg_.model;
        model::VecN<S, N> y;
        for (int i = 0; i < N; ++i)
            y(i) = r.qdd(i) + cfg_.kd(i) * (r.qd(i) - s.qd(i)) + p_term(cfg_.kp, r.q, s, i);
        model::VecN<S, N> tau;
        // M y + C qd + g is the inverse dynamics at q'' = y: one RNEA pass, no
        // mass matrix (kGravityOnly: the same at q' = 0, which drops C qd).
        // The zero vector is made only where it is used.
        switch (cfg_.variant) {
            case ComputedTorqueVariant::kFull:
                tau = model::rnea(p, s.q, s.qd, y);
                break;
            case ComputedTorqueVariant::kGravityOnly:
                tau = model::rnea(p, s.q, model::VecN<S, N>::Zero().eval(), y);
                break;
            case ComputedTorqueVariant::kDecentralized:
                tau = cfg_.mass_diag.cwiseProduct(y) + model::rnea(p, s.q, s.qd, model::VecN<S, N>::Zero().eval());
                break;
        }
        if (cfg_.friction != nullptr) tau = tau + cfg_.friction->torque(r.qd);
        return limit_torque(tau, cfg_.tau_max);
    }

    // The configuration in use; for kDecentralized, mass_diag holds the D used.
    const ComputedTorqueConfig<S, N>& config() const { return cfg_; }

private:
    ComputedTorqueConfig<S, N> cfg_{};
};

}  // namespace tauq::control
