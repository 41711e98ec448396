// The physics plant: the URDF chain as an articulated rigid-body system in
// ODE (libode 0.16, double precision).
//
// Construction, at every reset(q0, qd0):
//  - one body per moving link, built at the pose of q0 from the chain's own
//    forward kinematics; the ODE body frame is the link's COM with the link's
//    axes, so the URDF inertia (about the COM, link axes) is the body's mass
//    matrix unchanged;
//  - a hinge (revolute) or slider (prismatic) per joint, attached as
//    (child, parent) — parent 0 (the static world) for the first joint, which
//    fixes the base — at the joint origin with the joint axis in world
//    coordinates. With this order ODE's angle, rate and torque signs equal
//    the model's;
//  - ODE measures hinge angles (−π..π) and slider positions from the attach
//    pose, i.e. from q0: the plant keeps q0 as an offset and accumulates the
//    per-tick angle change (unwrapped), so q is multi-turn and exact at
//    reset;
//  - gravity from the chain (base frame = world).
// Stepping: dWorldStep (the accurate solver; QuickStep diverges on 7-DOF
// closed loops) `substeps` times per tick; the joint torques (clamped to the
// effort limits), viscous friction −b·q̇ and the ee wrench are re-applied
// before every substep (ODE clears force accumulators each step). Coulomb
// friction and the brake are a zero-velocity joint motor with FMax = the
// friction force / the brake torque.
// ODE's stepper is a leapfrog with velocities half a substep behind the
// positions; the plant respects that: it starts the velocities half a
// substep back (stagger_start), adds the gyroscopic torques itself at the
// positions' instant (ODE's implicit term dissipates energy), and reports q̇
// at the tick instant. See docs/plant.md for the measurements behind each.
//
// ODE is initialized once per process (dInitODE2 on first use, dCloseODE at
// exit) and per thread (dAllocateODEDataForThread), so plants may run on
// several threads, one plant per thread at a time.
#pragma once

#include <memory>

#include "plant/plant.hpp"

namespace tauq::plant {

class OdePlant final : public Plant {
public:
    // Builds at q = 0, at rest. Throws std::invalid_argument on bad options.
    explicit OdePlant(const Chain& chain, const PlantOptions& opts = PlantOptions());
    ~OdePlant() override;

    void reset(const double* q0, const double* qd0 = nullptr) override;
    void step(const double* tau, int n) override;
    void set_brake(bool engaged) override;
    // From now on, a point mass (kg, > 0) rigidly fixed at the end effector:
    // a payload picked up mid-run. Gone after reset(). Throws std::invalid_argument.
    void attach_payload(double mass);

private:
    struct Impl;
    void apply_motors();
    void add_gyroscopic_torques();
    void add_forces(double t);
    void stagger_start();
    std::unique_ptr<Impl> impl_;
};

}  // namespace tauq::plant
