// Operational-space impedance control, end-effector position (seed 002 Q8):
//   z   = M_D^-1 (M_D xdd_d + K_D x~' + K_P x~)
//   y   = J_A^-1 (z - J_A' qd),   tau = limit(B(q) y + n(q, qd))
// With a perfect model the task error obeys
//   M_D x~'' + K_D x~' + K_P x~ = M_D J B^-1 J^T h_e   (seed 002 eq. 17),
// a mass-spring-damper of the chosen M_D, K_D, K_P (diagonal here). For
// position J_A = J_p. impedance_gains(): K_D = M_D 2 zeta wn, K_P = M_D wn^2.
#pragma once

#include "control/gain_design.hpp"
#include "control/op_space.hpp"

namespace tauq::control {

template <typename S>
struct ImpedanceConfig {
    model::Vec3<S> md;  // desired apparent mass, kg, > 0
    model::Vec3<S> kd;  // damping, N s/m, >= 0
    model::Vec3<S> kp;  // stiffness, N/m, >= 0
    S det_min;          // as OpSpaceConfig
    model::VecN<S, 3> tau_max;
    const model::ChainParams<S, 3>* model;
};

// M_D, and K_D, K_P from wn > 0, zeta >= 0 on each axis.
template <typename S>
ControlStatus impedance_gains(const model::detail::NonDeducedT<model::Vec3<S>>& md, S wn, S zeta, ImpedanceConfig<S>& out) {
    SecondOrderGains<S> g{};
    const ControlStatus st = second_order_gains(wn, zeta, g);
    if (st != ControlStatus::kOk) return st;
    if (!detail::all_positive(md) || !detail::all_finite(md)) return ControlStatus::kInvalidGain;
    out.md = md;
    out.kd = md * g.kd;
    out.kp = md * g.kp;
    return ControlStatus::kOk;
}

template <typename S>
class Impedance {
public:
    ControlStatus configure(const ImpedanceConfig<S>& c) {
        if (!detail::all_positive(c.md) || !detail::all_finite(c.md)) return ControlStatus::kInvalidGain;
        if (!detail::valid_gains(c.kp, c.kd)) return ControlStatus::kInvalidGain;
        // The law is op-space inverse dynamics with gains K/M_D: reuse it.
        OpSpaceConfig<S> os{c.kp.cwiseQuotient(c.md), c.kd.cwiseQuotient(c.md), S(0), c.det_min, c.tau_max, c.model};
        OpSpacePosition<S> inner;
        const ControlStatus st = inner.configure(os);
        if (st != ControlStatus::kOk) return st;
        cfg_ = c;
        inner_ = inner;
        return ControlStatus::kOk;
    }

    OpSpaceCommand<S, 3> update(const JointState<S, 3>& s, const TaskReference3<S>& r) const {
        return inner_.update(s, r);
    }

    const ImpedanceConfig<S>& config() const { return cfg_; }

private:
    ImpedanceConfig<S> cfg_{};
    OpSpacePosition<S> inner_{};
};

}  // namespace tauq::control
