// ChainParams in another scalar: every number passes through `to`, e.g.
// [](double v) { return fx::q16::from_double(v); } on the host, or a cast.
#pragma once

#include "model/chain_params.hpp"

namespace tauq::model {

template <typename T, typename S, int N, typename Conv>
constexpr ChainParams<T, N> convert_params(const ChainParams<S, N>& p, Conv to) {
    auto vec = [&](T (&dst)[3], const S (&src)[3]) {
        for (int k = 0; k < 3; ++k) dst[k] = to(src[k]);
    };
    auto mat = [&](T (&dst)[3][3], const S (&src)[3][3]) {
        for (int r = 0; r < 3; ++r) vec(dst[r], src[r]);
    };
    ChainParams<T, N> out{};
    for (int i = 0; i < N; ++i) {
        const JointParams<S>& s = p.joints[i];
        JointParams<T>& d = out.joints[i];
        d.type = s.type;
        vec(d.xyz, s.xyz);
        mat(d.rot, s.rot);
        vec(d.axis, s.axis);
        d.mass = to(s.mass);
        vec(d.com, s.com);
        mat(d.inertia, s.inertia);
        d.q_min = to(s.q_min);
        d.q_max = to(s.q_max);
        d.qd_max = to(s.qd_max);
        d.tau_max = to(s.tau_max);
        d.viscous = to(s.viscous);
        d.coulomb = to(s.coulomb);
    }
    vec(out.ee_xyz, p.ee_xyz);
    mat(out.ee_rot, p.ee_rot);
    vec(out.gravity, p.gravity);
    return out;
}

}  // namespace tauq::model
