// Injected faults of a SIL or PIL run (scenario `faults:`, docs/safety.md):
// a hal::sil::Backend between the firmware and the plant that corrupts what
// the encoders report and what the actuators deliver, from each fault's
// t_s on (for `duration_s` where the kind has one). The plant itself stays
// healthy; the firmware has to notice from what it reads.
//
//   encoder_stuck    joint's counts frozen at their value at t_s
//   encoder_jump     + params.counts (default 50000) from t_s on: a slipped or miscounted encoder
//   encoder_noise    uniform +-params.counts (default 200000) for params.duration_s (default 0.05 s)
//   encoder_dropout  the sample flagged invalid (status) for params.duration_s (default: the rest of the run)
//   torque_loss      the joint's torque is 0 (a dead drive or a broken cable)
//   torque_weak      the joint's torque times params.factor (default 0.3)
//   actuator_saturation  the joint's torque clamped to +-params.limit (N·m), or params.limit_fraction of its effort limit (default 0.05)
// impact_force (a plant wrench) and payload_change (params.kg, a point mass
// fixed at the end effector from t_s on) act on the plant (run_plant.cpp).
// The frame_* kinds act on the link: the session injects them
// (host/runner/link_faults.hpp), in SIL and PIL alike.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "plant/plant.hpp"
#include "sil/sil.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::runner {

class FaultInjector final : public hal::sil::Backend {
public:
    // Throws std::runtime_error for a fault kind this version cannot inject.
    FaultInjector(hal::sil::Backend& inner, const plant::Plant& plant, const scenario::Scenario& sc);

    unsigned joint_count() const override { return inner_.joint_count(); }
    bool read_encoders(int32_t* counts, unsigned n) const override;
    bool read_velocities(int32_t* rate_raw, unsigned n) const override;
    void apply_torques(const int32_t* torque_raw, unsigned n) override;
    void disable() override { inner_.disable(); }
    void enable() override { inner_.enable(); }
    void set_brake(bool engaged) override { inner_.set_brake(engaged); }

private:
    struct Active {
        scenario::Fault fault;
        unsigned joint = 0;  // 0-based
        double t_end = 0;
        int32_t frozen = 0;
        bool captured = false;
    };
    bool on(const Active& a) const;
    double param(const scenario::Fault& f, const char* name, double fallback) const;

    hal::sil::Backend& inner_;
    const plant::Plant& plant_;
    std::vector<double> effort_;
    double half_tick_;
    mutable std::vector<Active> faults_;
    mutable std::mt19937_64 rng_;
};

// The fault kinds a SIL or PIL run injects at the plant.
bool sil_injects(const std::string& kind);
// The link faults (frame_*), which the session injects.
bool link_fault(const std::string& kind);

}  // namespace tauq::runner
