// The control loop's board in a SIL run (host/runner/memory_transport.hpp,
// and the tests and fuzzers that run the loop on the host): the SIL HAL
// bound to the lockstep mailbox the MPS2 HAL uses, so the firmware reads the
// SENSOR frame's sample and its torques, power stage and brake leave in
// ACTUATOR as on the board; no timer (no deadline, no tick cost), no stack paint.
#pragma once

#include <cstdint>

#include "proto/messages.hpp"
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

// The host as the control loop's board: no timer (no deadline, no cost), no stack paint.
struct SilBoard {
    MailboxBackend* mailbox;
    void start(uint32_t) {}
    void deliver(const proto::Sensor& s) {
        mailbox->box.deliver(s.counts, (s.status & proto::kSensorHasRates) != 0 ? s.rates : nullptr, s.n,
                             (s.status & proto::kSensorEncoderFault) == 0);
    }
    template <typename F>
    uint32_t timed(F&& f) {
        f();
        return 0;
    }
    bool over_deadline(uint32_t) const { return false; }
    uint16_t tick_cost(uint32_t) const { return 0; }
    uint32_t stack_bytes() const { return 0; }
    hal::LockstepMailbox::Actuation actuation() const { return mailbox->box.actuation(); }
};

}  // namespace tauq::runner
