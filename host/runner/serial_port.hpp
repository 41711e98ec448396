// The HIL transport: a serial device (a board's /dev/ttyACM0 or /dev/ttyUSB0,
// or QEMU's UART on a pty), termios raw 8N1 at the given baud, non-blocking.
// Ptys, USB CDC and QEMU ignore the baud, so the port paces its own writes to
// it: a frame is handed to the device when its last byte would have arrived
// over a wire at that baud, and the wire stays busy for it (the throughput and
// the per-frame delay of a real UART; --no-pace when the device's UART does
// it). Writes never block a free-running session: what the device does not
// take at once waits in a small queue that read() keeps flushing while it
// takes in the other side's bytes (two sides that each wait to write would
// deadlock), and a frame that does not fit the queue is refused whole
// (try_write). cut() / reconnect() close and reopen the device (a pulled
// cable); while cut, nothing is written or read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "host/runner/transport.hpp"

namespace tauq::runner {

class SerialPort final : public Transport {
public:
    // Opens and configures the device; throws std::runtime_error naming it.
    SerialPort(std::string device, uint32_t baud, bool pace);
    ~SerialPort() override;
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    // All len bytes (paced, after the queue), waiting at most 1 s for room; throws otherwise.
    void write(const uint8_t* data, std::size_t len) override;
    // Paced like write(); false (nothing sent) when cut or the queue has no
    // room for the whole frame.
    bool try_write(const uint8_t* data, std::size_t len);
    // Bytes received within timeout_s (CLOCK_MONOTONIC, sub-millisecond); 0 on
    // timeout or while cut. Throws if the other end hung up for good (EIO
    // after a QEMU exit is reported as such).
    std::size_t read(uint8_t* buf, std::size_t cap, double timeout_s) override;
    std::string describe() const override;

    void cut();
    void reconnect();
    bool is_cut() const { return fd_ < 0; }
    uint32_t baud() const { return baud_; }

private:
    void open_device();
    // Sleeps until the frame's last byte would have arrived; marks the wire busy.
    void pace(std::size_t len);
    // Writes what the device takes now of the queue.
    void flush();
    static constexpr std::size_t kQueueBytes = 1024;

    std::string device_;
    uint32_t baud_;
    bool pace_;
    int fd_ = -1;
    int64_t wire_free_ns_ = 0;  // CLOCK_MONOTONIC when the wire has sent everything written
    std::vector<uint8_t> out_;  // bytes the device has not taken yet
};

}  // namespace tauq::runner
