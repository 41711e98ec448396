// One HIL run (docs/hil.md): the free-running control image over a serial
// device, against the same session, plant and log as SIL and PIL
// (session.hpp, RealTimeOptions): a board on --port, or QEMU started here
// without -icount with its UART on a pty (--qemu-board; always reaped). The
// loop asks for SCHED_FIFO and says so when it is refused.
#pragma once

#include <optional>
#include <string>

#include "host/runner/session.hpp"
#include "host/runner/target_board.hpp"
#include "host/scenario/scenario.hpp"

namespace tauq::runner {

struct HilOptions {
    std::string port;        // a serial device; empty: start QEMU (board)
    const TargetBoard* board = nullptr;  // QEMU's machine (target_board.hpp)
    std::string qemu = "qemu-system-arm";
    std::string image;       // the robot's tauq-fw.elf (with board)
    uint32_t baud = 3'000'000;
    bool pace = true;        // the host paces its writes to the baud
    double reply_timeout_s = 5;  // each command's reply before the free-running part
    std::optional<double> duration_s;
    double give_up_s = 2;
    double cut_at_s = -1, cut_s = 0.05;
    std::string cut_how = "close";  // close: the port closed and reopened; sigstop: QEMU stopped and continued
    bool sched_fifo = true;         // ask for SCHED_FIFO (a warning on stderr when refused)
};

RunResult run_hil(const scenario::Scenario& sc, const HilOptions& o, void (*progress)(double) = nullptr);

}  // namespace tauq::runner
