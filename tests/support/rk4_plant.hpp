// A small reference plant for controller tests: the model's own forward
// dynamics (double), integrated by classical RK4 with the control law
// evaluated at every stage (a continuous-time controller, so closed-loop
// results can be compared with closed forms up to the RK4 truncation error).
#pragma once

#include "model/dynamics.hpp"

namespace tauq::test {

template <int N>
struct PlantState {
    model::VecN<double, N> q;
    model::VecN<double, N> qd;
};

// One step of h seconds; tau_of(q, qd) -> VecN<double, N> is the control law.
template <int N, typename TauOf>
void rk4_step(const model::ChainParams<double, N>& p, PlantState<N>& x, double h, TauOf tau_of) {
    using V = model::VecN<double, N>;
    auto f = [&](const V& q, const V& qd, V& dq, V& dqd) {
        const V tau = tau_of(q, qd);
        dq = qd;
        dqd = model::forward_dynamics(p, q, qd, tau);
    };
    V k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
    f(x.q, x.qd, k1q, k1v);
    const V q2 = x.q + k1q * (h / 2), v2 = x.qd + k1v * (h / 2);
    f(q2, v2, k2q, k2v);
    const V q3 = x.q + k2q * (h / 2), v3 = x.qd + k2v * (h / 2);
    f(q3, v3, k3q, k3v);
    const V q4 = x.q + k3q * h, v4 = x.qd + k3v * h;
    f(q4, v4, k4q, k4v);
    x.q = x.q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6);
    x.qd = x.qd + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6);
}

}  // namespace tauq::test
