// The lockstep mailbox of a HAL binding whose plant runs elsewhere (the host
// plant under PIL, the SIL session): the control loop hands each SENSOR
// sample to deliver(); the HAL's read_encoders / read_velocities serve it;
// command_torques, motors_disable / enable and set_brake fill the outgoing
// side, which the loop reads back (actuation()) for its ACTUATOR answer. One
// definition for every binding that needs it (hal/mps2-an385, the host's
// in-memory transport), so they serve the firmware the same sample and send
// back the same torques. Nothing here reads time; no heap.
#pragma once

#include <cstdint>

#include "tauq/hal/hal.hpp"

namespace tauq::hal {

class LockstepMailbox {
public:
    // What the firmware did to the actuators since the last deliver().
    struct Actuation {
        const int32_t* torques;  // raw Q16.16 N·m, served-joint entries (0 while disabled)
        bool commanded;          // command_torques was called this tick
        bool enabled;            // power stage closed (motors_enable, not yet disabled)
        bool brake;              // brake engaged
    };

    // Joints served from now on (0 until called: nothing is served).
    void serve(unsigned joints) { joints_ = joints < kMaxJoints ? joints : kMaxJoints; }
    unsigned joints() const { return joints_; }

    // The sample of this tick; rates may be null (no velocity sensor); valid
    // false when the sensors flagged it (read_encoders answers kFault).
    void deliver(const int32_t* counts, const int32_t* rates, unsigned n, bool valid) {
        valid_ = valid;
        for (unsigned j = 0; j < n && j < joints_; ++j) {
            counts_[j] = counts[j];
            rates_[j] = rates != nullptr ? rates[j] : 0;
        }
        have_rates_ = rates != nullptr;
        commanded_ = false;
    }
    Actuation actuation() const { return {torques_, commanded_, enabled_, brake_}; }

    // --- the HAL calls -------------------------------------------------------------
    Status read_encoders(int32_t* counts, unsigned n) const {
        if (n > joints_ || (n > 0 && counts == nullptr)) return Status::kBadArgument;
        for (unsigned j = 0; j < n; ++j) counts[j] = counts_[j];
        return valid_ ? Status::kOk : Status::kFault;
    }
    // The plant's ideal rates when the SENSOR frame carried them.
    Status read_velocities(int32_t* rate_raw, unsigned n) const {
        if (n > joints_ || (n > 0 && rate_raw == nullptr)) return Status::kBadArgument;
        if (!have_rates_) return Status::kNotReady;
        for (unsigned j = 0; j < n; ++j) rate_raw[j] = rates_[j];
        return Status::kOk;
    }
    Status command_torques(const int32_t* torque_raw, unsigned n) {
        if (n > joints_ || (n > 0 && torque_raw == nullptr)) return Status::kBadArgument;
        // An open power stage passes no torque, as the SIL plant backend does.
        for (unsigned j = 0; j < n; ++j) torques_[j] = enabled_ ? torque_raw[j] : 0;
        commanded_ = true;
        return Status::kOk;
    }
    // The power stage and brake are the host plant's: their state travels in ACTUATOR.
    void motors_disable() {
        enabled_ = false;
        for (int32_t& t : torques_) t = 0;
    }
    void motors_enable() { enabled_ = true; }
    void set_brake(bool engaged) { brake_ = engaged; }

private:
    unsigned joints_ = 0;
    int32_t counts_[kMaxJoints] = {};
    int32_t rates_[kMaxJoints] = {};
    bool have_rates_ = false;
    bool valid_ = true;
    int32_t torques_[kMaxJoints] = {};
    bool commanded_ = false;
    bool enabled_ = true;
    bool brake_ = false;
};

}  // namespace tauq::hal
