// The serial link's budget for one HIL run (docs/hil.md): the worst-case
// wire bytes of each frame a control period carries, per direction, against
// what the baud carries in one period (8N1: 10 bit times a byte). Free-running
// HIL pipelines the two directions (the SENSOR of period k+1 goes out while
// the ACTUATOR of period k comes back: one period of latency), so each
// direction must fit one period on its own; lockstep would need both in turn.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tauq::runner {

struct LinkBudget {
    int dof = 0;
    uint32_t rate_hz = 0, baud = 0;
    // Worst-case wire bytes (COBS of header, payload and CRC, and the delimiter).
    std::size_t sensor_bytes = 0, actuator_bytes = 0, telemetry_bytes = 0;
    std::size_t to_firmware = 0, to_host = 0;  // per control period
    double capacity = 0;                       // bytes one period carries at the baud
    bool fits() const { return static_cast<double>(to_firmware) <= capacity && static_cast<double>(to_host) <= capacity; }
    // The lowest baud at which both directions fit one period (bytes · 10 · rate).
    uint64_t baud_needed() const;
    // The highest control rate (Hz) that fits at this baud.
    uint32_t max_rate_hz() const;
    // What would fit, for the refusal's message.
    std::string advice() const;
};

// SENSOR with the plant's rates (`rates`), ACTUATOR, and TELEMETRY every tick
// (what the session exchanges), for dof joints at rate_hz over baud.
LinkBudget link_budget(int dof, uint32_t rate_hz, uint32_t baud, bool rates = true);

// Worst-case wire bytes of a frame of `payload` bytes.
std::size_t wire_frame_bytes(std::size_t payload);

}  // namespace tauq::runner
