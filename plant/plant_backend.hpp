// A plant behind the SIL HAL: hal::sil::Backend calls (encoder counts in,
// raw Q16.16 torques out) mapped onto a Plant, and tick() to advance it one
// control period under the last torques. Host code: the plant core stays
// independent of the HAL; this adapter is the only place they meet.
#pragma once

#include <cstdint>
#include <vector>

#include "plant/plant.hpp"
#include "sil/sil.hpp"

namespace tauq::plant {

class PlantBackend final : public hal::sil::Backend {
public:
    explicit PlantBackend(Plant& plant);

    unsigned joint_count() const override;
    // Counts of the plant's current state; n beyond the joint count is left alone.
    bool read_encoders(int32_t* counts, unsigned n) const override;
    // Q16.16 N·m (N) per joint, held until the next call; the plant clamps
    // to its effort limits. Ignored while disabled.
    void apply_torques(const int32_t* torque_raw, unsigned n) override;
    // Zero torque from now until enable() (the firmware's safe state).
    void disable() override;
    void set_brake(bool engaged) override;

    void enable() override { disabled_ = false; }
    // The plant's joint rates (the seeds' ideal sensors), raw Q16.16.
    bool read_velocities(int32_t* rate_raw, unsigned n) const override;
    bool disabled() const { return disabled_; }

    // One control tick of the plant under the held torques.
    void tick();

    const std::vector<double>& torques() const { return tau_; }  // N·m (N), as held

private:
    Plant& plant_;
    std::vector<double> tau_;
    bool disabled_ = false;
};

}  // namespace tauq::plant
