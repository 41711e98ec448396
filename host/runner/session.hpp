// One run of a scenario against the firmware, whatever runs the firmware: the
// host side of SIL and PIL, over a Transport (transport.hpp).
//
// The session does the HELLO handshake (protocol version, DOF, tick rate,
// robot id), sends the scenario's commands (ScenarioProgram) and waits for
// each ACK (the scenario's `commands:` before their tick), then per tick sends a SENSOR frame (encoder counts and the
// plant's ideal rates), with what the scenario's link faults do to it
// (link_faults.hpp), waits for the ACTUATOR answer and TELEMETRY, applies the
// torques, the power stage and the brake as ACTUATOR says, and steps the
// plant (RunPlant). At the end it asks for the firmware's counters (STATUS).
// Saturated ticks are the firmware's own flag (ACTUATOR flags). Any CRC
// error, sequence gap, NACK, reply that is not the expected one, or reply
// missing for reply_timeout_s (host wall clock) throws std::runtime_error
// with a dump of the last frames.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "host/runner/hil_timing.hpp"
#include "host/runner/transport.hpp"
#include "host/scenario/scenario.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"
#include "proto/messages.hpp"

namespace tauq::runner {

struct RunResult {
    explicit RunResult(int dof) : log(dof) {}
    sil::RunLog log;
    sil::RunInfo info;
    std::vector<std::string> notes;  // e.g. "initial.ee solved by IK: q = ..."
    // With tick_cost (a bench image): per tick in RUN, the timer counts of the
    // firmware's tick (ACTUATOR tick_cost; 65535 = at least that), and the
    // deepest stack (bytes) the image used (STATUS_REPORT stack_bytes).
    std::vector<uint32_t> tick_counts;
    uint32_t stack_bytes = 0;
    // SENSOR frames the host's link faults dropped, corrupted, held back and duplicated.
    struct Injected {
        uint64_t dropped = 0, corrupted = 0, delayed = 0, duplicated = 0;
    } injected;
    // The firmware's counters at the end of the run (its STATUS report).
    proto::StatusReport firmware{};
    // A free-running run's timing and link (SessionOptions::realtime).
    std::optional<HilTiming> timing;
};

// Free-running HIL (docs/hil.md): after the commands the session switches
// the firmware to its own timer (CONFIGURE timing 1) and runs the plant in
// wall-clock time, one period per absolute CLOCK_MONOTONIC deadline: at each
// it sends the SENSOR sample and steps the plant with the newest torques the
// firmware answered, taking in ACTUATOR and TELEMETRY as they arrive (one
// period of latency: the pipelining). Link faults of the scenario do not
// apply; a cut link does.
struct RealTimeOptions {
    double give_up_s = 2;   // no frame from the firmware this long: the run ends there (recorded)
    double cut_at_s = -1;   // run time (s) at which the link is cut (< 0: never) ...
    double cut_s = 0.05;    // ... for this long
    std::string cut_how;    // what cut and restore do, for timing.json
    std::function<void()> cut, restore;
    LinkBudget budget;      // for timing.json
    bool sched_fifo = false;
};

struct SessionOptions {
    scenario::Scalar scalar = scenario::Scalar::kFixed;  // what the firmware computes in (for metrics.json)
    double reply_timeout_s = 5;
    std::optional<double> duration_s;  // run only this long (shorter than the scenario)
    bool tick_cost = false;            // keep ACTUATOR tick_cost per tick in RUN
    std::optional<RealTimeOptions> realtime;  // free-running HIL instead of lockstep
};

// Runs `sc` against the firmware behind `transport`. progress(fraction) is
// called now and then (may be null).
RunResult run_session(const scenario::Scenario& sc, const SessionOptions& o, Transport& transport,
                      void (*progress)(double) = nullptr);

}  // namespace tauq::runner
