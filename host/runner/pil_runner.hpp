// One PIL run: the cross-compiled control image (firmware/app/control_main.cpp)
// in QEMU against the same ODE plant, commands and log as a SIL run.
//
// The host does the HELLO handshake (protocol version, DOF, tick rate, robot
// id), sends the scenario's commands (ScenarioProgram) and waits for each ACK,
// then per tick sends a SENSOR frame (encoder counts and the plant's ideal
// rates), waits for the ACTUATOR answer and TELEMETRY, applies the torques
// and steps the plant (RunPlant). Any CRC error, sequence gap, NACK, reply
// that is not the expected one, or reply missing for reply_timeout_s (host
// wall clock) throws std::runtime_error with a dump of the last frames.
#pragma once

#include <optional>
#include <string>

#include "host/runner/sil_runner.hpp"
#include "proto/messages.hpp"

namespace tauq::runner {

struct PilOptions {
    std::string qemu = "qemu-system-arm";
    std::string image;              // the robot's tauq-fw.elf
    int icount_shift = 0;
    bool gdb = false;               // QEMU halted with a gdb server on :1234 (-s -S)
    double reply_timeout_s = 5;
    std::optional<double> duration_s;  // run only this long (shorter than the scenario)
    std::string machine = "mps2-an385";  // mps2-an386: the Cortex-M4F comparison build
    bool tick_cost = false;         // a bench image: ACTUATOR.fault = timer counts (25 MHz) of the tick
};

struct PilResult : SilResult {
    explicit PilResult(int dof) : SilResult(dof) {}
    // With tick_cost: per tick in RUN, the timer counts of the firmware's
    // tick (ACTUATOR.fault; 65535 = at least that), and the deepest stack
    // (bytes) the image saw (TELEMETRY.fault).
    std::vector<uint32_t> tick_counts;
    uint32_t stack_bytes = 0;
    // SENSOR frames the host's link faults dropped, corrupted, held back and duplicated.
    struct Injected {
        uint64_t dropped = 0, corrupted = 0, delayed = 0, duplicated = 0;
    } injected;
    // The image's counters at the end of the run (its STATUS report).
    proto::StatusReport firmware{};
};

PilResult run_pil(const scenario::Scenario& sc, const PilOptions& o, void (*progress)(double) = nullptr);

}  // namespace tauq::runner
