// The SIL HAL's backend in a SIL run (host/runner/memory_transport.hpp, and
// the tests and fuzzers that run the loop on the host): the lockstep mailbox
// the MPS2 HAL uses, so the firmware reads the SENSOR frame's sample and its
// torques, power stage and brake leave in ACTUATOR as on the board. The loop's
// board over the same mailbox is app::LockstepBoard.
#pragma once

#include <cstdint>

#include "sil/sil.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"

namespace tauq::runner {

// The SIL HAL's backend: the lockstep mailbox.
class MailboxBackend final : public hal::sil::Backend {
public:
    explicit MailboxBackend(unsigned joints) { box.serve(joints); }
    hal::LockstepMailbox box;

    unsigned joint_count() const override { return box.joints(); }
    bool read_encoders(int32_t* counts, unsigned n) const override {
        return box.read_encoders(counts, n) == hal::Status::kOk;
    }
    bool read_velocities(int32_t* rate_raw, unsigned n) const override {
        return box.read_velocities(rate_raw, n) == hal::Status::kOk;
    }
    void apply_torques(const int32_t* torque_raw, unsigned n) override { box.command_torques(torque_raw, n); }
    void disable() override { box.motors_disable(); }
    void enable() override { box.motors_enable(); }
    void set_brake(bool engaged) override { box.set_brake(engaged); }
};

}  // namespace tauq::runner
