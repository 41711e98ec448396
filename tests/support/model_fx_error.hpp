// Fixed point (Q16.16, or the format Fx) against double for the model algorithms of one robot:
// relative torque error ||tau_fx - tau|| / ||tau|| of RNEA and the EE position
// error, over random states within the joint and velocity limits. Inputs are
// quantised once; the double reference uses the unquantised parameters and
// states, so the figures include every source of fixed-point error. Shared by
// tests/unit/test_model_fixed.cpp (bounds) and tests/tools/model_fx_report.cpp.
#pragma once

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "model/params_convert.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::test {

struct Distribution {
    std::vector<double> v;
    double quantile(double p) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0 : v[static_cast<size_t>(p * (v.size() - 1))];
    }
};

struct ModelFxError {
    Distribution tau_rel;    // RNEA torque, relative
    Distribution grav_rel;   // g(q), relative
    Distribution ee_pos;     // EE position, m
    uint32_t saturations = 0;  // states in which any fixed-point op saturated
    int samples = 0;
};

template <int N, typename Fx = fx::q16>
ModelFxError model_fx_error(const std::string& urdf, int samples, unsigned seed) {
    using q16 = Fx;  // the format under test
    using namespace tauq::model;
    const ChainParams<double, N> pd = plant::to_params<N>(plant::load_chain(urdf));
    const ChainParams<q16, N> pf = convert_params<q16>(pd, [](double v) { return q16::from_double(v); });
    const auto to_fx = [](const VecN<double, N>& v) {
        return v.unaryExpr([](double x) { return q16::from_double(x); }).eval();
    };
    const auto to_d = [](const auto& v) { return v.unaryExpr([](q16 x) { return x.to_double(); }).eval(); };
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    ModelFxError out;
    for (int s = 0; s < samples; ++s) {
        VecN<double, N> q, qd, qdd;
        for (int i = 0; i < N; ++i) {
            const auto& j = pd.joints[i];
            q(i) = j.q_min + (j.q_max - j.q_min) * (0.5 + 0.5 * unit(rng));
            qd(i) = j.qd_max * unit(rng);
            qdd(i) = 2 * unit(rng);  // rad/s^2 (m/s^2): a brisk move
        }
        fx::clear_status();
        const VecN<q16, N> qf = to_fx(q);
        const auto tau_f = to_d(rnea(pf, qf, to_fx(qd), to_fx(qdd)));
        const auto g_f = to_d(gravity(pf, qf));
        const Vec3<double> ee_f = to_d(forward_kinematics(pf, qf).ee_pos);
        if (fx::status() != 0) ++out.saturations;
        const auto tau = rnea(pd, q, qd, qdd);
        const auto g = gravity(pd, q);
        out.tau_rel.v.push_back((tau_f - tau).norm() / tau.norm());
        out.grav_rel.v.push_back((g_f - g).norm() / std::max(g.norm(), 1e-9));
        out.ee_pos.v.push_back((ee_f - forward_kinematics(pd, q).ee_pos).norm());
        ++out.samples;
    }
    return out;
}

}  // namespace tauq::test
