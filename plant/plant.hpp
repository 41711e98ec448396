// What every simulated plant offers the SIL runner and the tests: reset to a
// state, advance one control tick under held joint torques, read joint
// state, encoder counts and actuator saturation. Implemented by OdePlant
// (the physics plant) and ReferencePlant (RK4 of the model's dynamics), so a
// controller can run against either unchanged.
//
// Units: rad, m, s; torques N·m for revolute joints, N for prismatic ones.
#pragma once

#include <cstdint>
#include <vector>

#include "plant/encoders.hpp"
#include "plant/plant_options.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::plant {

class Plant {
public:
    virtual ~Plant() = default;
    Plant(const Plant&) = delete;
    Plant& operator=(const Plant&) = delete;

    int dof() const { return static_cast<int>(q_.size()); }

    // Back to t = 0 at joint positions q0 and rates qd0 (nullptr: at rest);
    // arrays of dof() values. Releases the brake, clears saturation counts.
    virtual void reset(const double* q0, const double* qd0 = nullptr) = 0;

    // One control tick: tau (n == dof() values) held over all substeps,
    // clamped to the joints' effort limits first. Throws
    // std::invalid_argument if n != dof().
    virtual void step(const double* tau, int n) = 0;

    // Engaged: every joint is held (ODE: a zero-velocity motor of
    // opts.brake_torque; reference: joints frozen).
    virtual void set_brake(bool engaged) = 0;
    bool brake() const { return brake_; }

    const std::vector<double>& q() const { return q_; }    // multi-turn, rad or m
    const std::vector<double>& qd() const { return qd_; }  // rad/s or m/s
    double time() const { return static_cast<double>(ticks_) * opts_.control_period; }  // s
    uint64_t ticks() const { return ticks_; }

    // Encoder counts of the current state (sampled at reset and after each tick).
    const std::vector<int32_t>& encoders() const { return encoders_.counts(); }
    double counts_per_unit(int joint) const { return encoders_.scale(joint); }

    // Joints clamped in the last tick, and ticks with any joint clamped since reset.
    const std::vector<bool>& saturated() const { return saturated_; }
    uint64_t saturated_ticks() const { return saturated_ticks_; }

    // The state has gone non-finite (the integration blew up) at some tick
    // since reset; encoders then read 0 for the NaN joints, so check this.
    bool diverged() const { return diverged_; }

    // Torque actually applied in the last tick (after the clamp), per joint.
    const std::vector<double>& applied() const { return applied_; }

    const Chain& chain() const { return chain_; }
    const PlantOptions& options() const { return opts_; }

protected:
    // Validates options against the chain (throws std::invalid_argument).
    Plant(const Chain& chain, const PlantOptions& opts);

    // Tick bookkeeping shared by the plants.
    void begin_reset(const double* q0, const double* qd0);
    void clamp_torques(const double* tau, int n);  // fills applied_, saturated_
    void end_tick();                               // ticks_++, divergence check, encoder sample
    bool wrench_active(double t) const { return t >= opts_.wrench.t_start && t < opts_.wrench.t_end; }
    double viscous(int i) const { return opts_.viscous.empty() ? 0.0 : opts_.viscous[static_cast<size_t>(i)]; }
    double coulomb(int i) const { return opts_.coulomb.empty() ? 0.0 : opts_.coulomb[static_cast<size_t>(i)]; }
    double substep() const { return opts_.control_period / opts_.substeps; }

    Chain chain_;
    PlantOptions opts_;
    std::vector<double> q_, qd_, applied_;
    std::vector<bool> saturated_;
    uint64_t ticks_ = 0, saturated_ticks_ = 0;
    bool brake_ = false;
    bool diverged_ = false;
    Encoders encoders_;
};

}  // namespace tauq::plant
