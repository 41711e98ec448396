// Orocos KDL's solvers on the iiwa14 chain of plant/robots/iiwa14.urdf (the
// chain tests/support/kdl_chain.cpp builds, which test_model_kdl checks
// against tauq's model to 1e-9): ChainFkSolverPos_recursive,
// ChainJntToJacSolver, ChainIdSolver_RNE and ChainDynParam::JntToMass on the
// same state ring as bench_model.cpp. Names iiwa14.{fk,jacobian,rnea,
// mass_matrix}.kdl; outputs preallocated, as a real-time user would.
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarray.hpp>
#include <memory>
#include <vector>

#include "bench/bench_states.hpp"
#include "support/kdl_chain.hpp"
#include "support/robots.hpp"

namespace {

using tauq::bench::kStates;
constexpr int kDof = 7;

// Everything a KDL user sets up once: chain, solvers, joint arrays.
struct KdlIiwa14 {
    KDL::Chain chain;
    KDL::Vector gravity;
    std::vector<KDL::JntArray> q, qd, qdd;
    KdlIiwa14() {
        const tauq::plant::Chain c = tauq::plant::load_chain("plant/robots/iiwa14.urdf");
        chain = tauq::test::to_kdl(c);
        const tauq::model::ChainParams<double, kDof> p = tauq::plant::to_params<kDof>(c);
        gravity = KDL::Vector(p.gravity[0], p.gravity[1], p.gravity[2]);
        const tauq::bench::StateRing<kDof> ring = tauq::bench::make_states(p);
        for (int k = 0; k < kStates; ++k) {
            q.emplace_back(kDof), qd.emplace_back(kDof), qdd.emplace_back(kDof);
            for (int i = 0; i < kDof; ++i) {
                q[k](i) = ring.q[k][i];
                qd[k](i) = ring.qd[k][i];
                qdd[k](i) = ring.qdd[k][i];
            }
        }
    }
};

const KdlIiwa14& robot() {
    static const KdlIiwa14 r;  // tests and benchmarks run from the repository root
    return r;
}

void fk(benchmark::State& st) {
    const KdlIiwa14& r = robot();
    KDL::ChainFkSolverPos_recursive solver(r.chain);
    KDL::Frame f;
    int k = 0;
    for (auto _ : st) {
        solver.JntToCart(r.q[k], f);
        benchmark::DoNotOptimize(f);
        k = (k + 1) & (kStates - 1);
    }
}

void jacobian(benchmark::State& st) {
    const KdlIiwa14& r = robot();
    KDL::ChainJntToJacSolver solver(r.chain);
    KDL::Jacobian j(kDof);
    int k = 0;
    for (auto _ : st) {
        solver.JntToJac(r.q[k], j);
        benchmark::DoNotOptimize(j.data.data());
        benchmark::ClobberMemory();
        k = (k + 1) & (kStates - 1);
    }
}

void rnea(benchmark::State& st) {
    const KdlIiwa14& r = robot();
    KDL::ChainIdSolver_RNE solver(r.chain, r.gravity);
    const KDL::Wrenches none(r.chain.getNrOfSegments(), KDL::Wrench::Zero());  // one per segment
    KDL::JntArray tau(kDof);
    int k = 0;
    for (auto _ : st) {
        solver.CartToJnt(r.q[k], r.qd[k], r.qdd[k], none, tau);
        benchmark::DoNotOptimize(tau.data.data());
        benchmark::ClobberMemory();
        k = (k + 1) & (kStates - 1);
    }
}

void mass_matrix(benchmark::State& st) {
    const KdlIiwa14& r = robot();
    KDL::ChainDynParam solver(r.chain, r.gravity);
    KDL::JntSpaceInertiaMatrix m(kDof);
    int k = 0;
    for (auto _ : st) {
        solver.JntToMass(r.q[k], m);
        benchmark::DoNotOptimize(m.data.data());
        benchmark::ClobberMemory();
        k = (k + 1) & (kStates - 1);
    }
}

BENCHMARK(fk)->Name("iiwa14.fk.kdl");
BENCHMARK(jacobian)->Name("iiwa14.jacobian.kdl");
BENCHMARK(rnea)->Name("iiwa14.rnea.kdl");
BENCHMARK(mass_matrix)->Name("iiwa14.mass_matrix.kdl");

}  // namespace
