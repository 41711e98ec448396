// tauq's model algorithms on iiwa14 (firmware/model): forward kinematics, the
// geometric Jacobian (with its FK), RNEA and the mass matrix (CRBA), in
// double, float and Q16.16, on the state ring of bench_states.hpp. The
// double figures are compared with Orocos KDL on the same chain and states
// (bench_kdl.cpp): names iiwa14.{fk,jacobian,rnea,mass_matrix}.SCALAR.
#include "fx/eigen.hpp"
// after fx/eigen.hpp (the firmware's Eigen configuration comes first)
#include <benchmark/benchmark.h>

#include <string>

#include "bench/bench_controllers.hpp"
#include "bench/bench_states.hpp"
#include "bench/robot_tables.hpp"
#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "robots/iiwa14.gen.hpp"

namespace {

using namespace tauq;
using bench::kStates;

template <typename S, int N>
struct ModelInputs {
    model::VecN<S, N> q[kStates], qd[kStates], qdd[kStates];
};

template <typename S, int N>
ModelInputs<S, N> model_inputs(const model::ChainParams<double, N>& pd) {
    const bench::StateRing<N> ring = bench::make_states(pd);
    ModelInputs<S, N> in;
    for (int k = 0; k < kStates; ++k)
        for (int i = 0; i < N; ++i) {
            in.q[k](i) = bench::from_double<S>(ring.q[k][i]);
            in.qd[k](i) = bench::from_double<S>(ring.qd[k][i]);
            in.qdd[k](i) = bench::from_double<S>(ring.qdd[k][i]);
        }
    return in;
}

template <typename S, int N, typename Fn>
void add(const std::string& name, const ModelInputs<S, N>& in, Fn fn) {
    benchmark::RegisterBenchmark(name.c_str(), [in, fn](benchmark::State& st) {
        int k = 0;
        for (auto _ : st) {
            auto out = fn(in, k);
            benchmark::DoNotOptimize(out);
            k = (k + 1) & (kStates - 1);
        }
    });
}

template <typename S>
void register_iiwa14() {
    constexpr int N = robots::iiwa14::kDof;
    const model::ChainParams<S, N>& p = bench::robot_tables<S>(robots::iiwa14::kParams, robots::iiwa14::kParamsQ16);
    const ModelInputs<S, N> in = model_inputs<S, N>(robots::iiwa14::kParams);
    const std::string post = std::string(".") + bench::scalar_name<S>();
    const model::ChainParams<S, N>* pp = &p;
    using In = ModelInputs<S, N>;
    add("iiwa14.fk" + post, in, [pp](const In& x, int k) { return model::forward_kinematics(*pp, x.q[k]).ee_pos; });
    add("iiwa14.jacobian" + post, in, [pp](const In& x, int k) { return model::jacobian(*pp, x.q[k]); });
    add("iiwa14.rnea" + post, in, [pp](const In& x, int k) { return model::rnea(*pp, x.q[k], x.qd[k], x.qdd[k]); });
    add("iiwa14.mass_matrix" + post, in, [pp](const In& x, int k) { return model::mass_matrix(*pp, x.q[k]); });
}

const bool registered = [] {
    register_iiwa14<double>();
    register_iiwa14<float>();
    register_iiwa14<fx::q16>();
    return true;
}();

}  // namespace
