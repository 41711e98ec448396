// One PIL run: the cross-compiled control image (firmware/app/control_main.cpp)
// in QEMU, its UART0 on a UNIX socket (qemu_process.hpp), driven by the same
// session as a SIL run (session.hpp): the same plant, commands, link faults
// and log.
#pragma once

#include <optional>
#include <string>

#include "host/runner/session.hpp"
#include "host/scenario/scenario.hpp"

namespace tauq::runner {

struct PilOptions {
    std::string qemu = "qemu-system-arm";
    std::string image;              // the robot's tauq-fw.elf
    int icount_shift = 0;
    bool gdb = false;               // QEMU halted with a gdb server on :1234 (-s -S)
    double reply_timeout_s = 5;
    std::optional<double> duration_s;  // run only this long (shorter than the scenario)
    std::string machine = "mps2-an385";
    bool wait_ready_byte = false;   // the board announces its UART (TargetBoard::announces_ready)  // QEMU -M: the board's (target_board.hpp); mps2-an386: the Cortex-M4F comparison build
    bool tick_cost = false;         // a bench image: keep ACTUATOR tick_cost (the board's timer counts) per tick
};

RunResult run_pil(const scenario::Scenario& sc, const PilOptions& o, void (*progress)(double) = nullptr);

}  // namespace tauq::runner
