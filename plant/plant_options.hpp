// Options shared by the ODE plant and the RK4 reference plant: timing,
// encoders, friction, noise, an external end-effector wrench, a brake.
// SI units throughout: s, rad, m, N·m (N for prismatic joints), kg.
#pragma once

#include <cstdint>
#include <vector>

namespace tauq::plant {

// A wrench the environment applies to the end effector during
// [t_start, t_end): base-frame force (N) at the ee origin, and a base-frame
// moment (N·m). Same convention as model::Wrench.
struct EeWrench {
    double force[3] = {0, 0, 0};
    double moment[3] = {0, 0, 0};
    double t_start = 0;
    double t_end = 0;  // empty window: no wrench
};

struct PlantOptions {
    // One control tick = `substeps` integration steps of control_period / substeps.
    double control_period = 1e-3;  // s
    int substeps = 4;

    // ODE constraint parameters (ignored by the reference plant): ERP 0.8
    // pulls joint drift back within a few steps, CFM 1e-10 keeps the joints
    // nearly rigid (see docs/plant.md).
    double erp = 0.8;
    double cfm = 1e-10;

    // Encoders: counts per revolution (revolute joints) and per metre
    // (prismatic joints). Counts are round-half-away-from-zero of the
    // multi-turn joint position, saturated to the int32 range.
    double counts_per_rev = 262144;  // 2^18: 24 µrad per count
    double counts_per_metre = 1e6;   // 1 µm per count
    // Gaussian sensor noise added to the counts before rounding (standard
    // deviation in counts; 0: none). Drawn once per tick from `seed`.
    double noise_counts = 0;
    uint64_t seed = 1;

    // Joint friction per joint (empty: none). viscous: N·m·s/rad (N·s/m),
    // applied as -b·q̇ before every substep; keep b·h/I ≪ 1. coulomb: N·m (N);
    // the ODE plant models it as a zero-velocity joint motor (stiction
    // included); the reference plant as −c·tanh(q̇ / coulomb_speed), smooth
    // so RK4 does not chatter (keep c·h / (I·coulomb_speed) below about 2,
    // RK4's stability bound on that stiff term).
    std::vector<double> viscous;
    std::vector<double> coulomb;
    double coulomb_speed = 0.01;  // rad/s (m/s): |q̇| at which tanh reaches 0.76 of c

    EeWrench wrench;

    // Brake holding torque per joint, N·m (N); 0: 100 × the effort limit.
    double brake_torque = 0;
};

// Fills opts.viscous / opts.coulomb from a chain's URDF <dynamics> values.
template <typename Joints>
void friction_from_model(const Joints& joints, PlantOptions& opts) {
    opts.viscous.clear();
    opts.coulomb.clear();
    for (const auto& j : joints) {
        opts.viscous.push_back(j.viscous);
        opts.coulomb.push_back(j.coulomb);
    }
}

}  // namespace tauq::plant
