// QEMU running one firmware image with UART0 on a UNIX-domain socket: the
// host listens on DIR/uart0.sock before QEMU starts, QEMU connects as the
// chardev client, and the host reads and writes the UART's bytes on the
// accepted connection (no network, no port numbers). QEMU's own output goes
// to DIR/qemu.log. The process is always reaped: by the destructor (also on
// exceptions), by reap_all() from a signal handler, and by the kernel if the
// host dies (PR_SET_PDEATHSIG).
//
// For HIL (QemuOptions::pty): no -icount (the guest's clock is the host's
// wall clock) and the UART on a pty (`-serial pty`): pty() names the device
// for a SerialPort, and this object only owns the process (pause() / resume()
// stop and continue it: a frozen board). QEMU starts halted there and
// run_guest() starts the guest once the pty is open: QEMU drops what the
// guest sends while nobody holds the pty (netduino2's ready byte).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "host/runner/transport.hpp"

namespace tauq::runner {

struct QemuOptions {
    std::string qemu = "qemu-system-arm";
    std::string machine = "mps2-an385";
    std::string image;          // ELF
    int icount_shift = 0;       // -icount shift=S: one instruction = 2^S ns of virtual time
    bool gdb = false;           // -s -S: halted, gdb server on :1234
    double connect_timeout_s = 5;
    bool pty = false;           // HIL: no -icount, the UART on a pty (read and write it through pty())
    // HIL: QEMU's threads at this SCHED_FIFO priority (0: the normal policy;
    // refused silently where not allowed). Its UART takes one byte per main-loop
    // wake-up, and on a loaded host each wake-up otherwise waits for a CPU.
    int fifo_priority = 0;
    // Wait (at most ready_timeout_s) for the image's one 0x00 saying its UART
    // receives (TargetBoard::announces_ready), and consume it.
    bool wait_ready_byte = false;
    double ready_timeout_s = 5;
};

// The PIL transport: the image's UART0.
class QemuProcess final : public Transport {
public:
    // Starts QEMU and waits (at most connect_timeout_s) for its UART to
    // connect; throws std::runtime_error with QEMU's log if it does not.
    explicit QemuProcess(const QemuOptions& o);
    ~QemuProcess() override;
    QemuProcess(const QemuProcess&) = delete;
    QemuProcess& operator=(const QemuProcess&) = delete;

    void write(const uint8_t* data, std::size_t len) override;
    // Bytes received within timeout_s (host wall clock); 0 on timeout.
    // Throws if QEMU closed the UART (it exited).
    std::size_t read(uint8_t* buf, std::size_t cap, double timeout_s) override;
    std::string describe() const override { return "QEMU: " + command_line_; }

    // The command line, for messages.
    const std::string& command_line() const { return command_line_; }
    // QEMU's stderr/stdout so far (for a diagnosis).
    std::string log_tail() const;
    // Kills and reaps QEMU now; later calls do nothing.
    void stop();

    // HIL: the pty's device (/dev/pts/N); the halted guest started (through
    // QEMU's monitor; throws if it cannot be reached); QEMU stopped (SIGSTOP)
    // and continued (SIGCONT).
    const std::string& pty() const { return pty_; }
    void run_guest();
    void pause();
    void resume();

    // Async-signal-safe: SIGKILL to every live QEMU this process started.
    static void kill_all_from_signal();

private:
    std::string dir_, command_line_, pty_;
    int listen_fd_ = -1, fd_ = -1;
    int pid_ = -1;
};

}  // namespace tauq::runner
