// How a session's frames reach the firmware and come back: a byte stream
// both ways. Two implementations: the firmware's control loop in this
// process (memory_transport.hpp: SIL, any scalar) and QEMU's UART on a
// UNIX socket (qemu_process.hpp: PIL). A serial device (HIL) is a third:
// open the port, write, and read with a timeout; the session is the same.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tauq::runner {

class Transport {
public:
    virtual ~Transport() = default;
    // Queues len bytes for the firmware (all of them, or throws).
    virtual void write(const uint8_t* data, std::size_t len) = 0;
    // Up to cap bytes from the firmware, waiting at most timeout_s (host wall
    // clock) for the first; 0 when none came. Throws if the other end is gone.
    virtual std::size_t read(uint8_t* buf, std::size_t cap, double timeout_s) = 0;
    // What runs the firmware, for a failure's diagnosis (e.g. QEMU's command line).
    virtual std::string describe() const = 0;
};

}  // namespace tauq::runner
