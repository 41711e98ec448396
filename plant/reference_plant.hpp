// The reference plant: classical RK4 of the model's forward dynamics
// (firmware/model, in double) with the ODE plant's tick interface, so tests
// run one controller against both and compare. Torques are held over the
// tick (zero-order hold, as in the ODE plant), each substep is one RK4 step
// of control_period / substeps.
//
// Options it models: effort clamp, viscous friction (−b·q̇ in the
// derivative), Coulomb friction with a smooth sign (−c·tanh(q̇/coulomb_speed):
// a true sign would chatter under RK4; no stiction), the ee wrench (through
// RNEA's external wrench, window checked at each substep's start as in the
// ODE plant), encoders and noise. It ignores ERP/CFM; its brake freezes every
// joint (q̇ = 0).
#pragma once

#include <memory>

#include "plant/plant.hpp"

namespace tauq::plant {

class ReferencePlant final : public Plant {
public:
    explicit ReferencePlant(const Chain& chain, const PlantOptions& opts = PlantOptions());
    ~ReferencePlant() override;

    void reset(const double* q0, const double* qd0 = nullptr) override;
    void step(const double* tau, int n) override;
    void set_brake(bool engaged) override;

    struct Integrator;  // per-DOF RK4 (model code is templated on N)

private:
    std::unique_ptr<Integrator> rk4_;
};

}  // namespace tauq::plant
