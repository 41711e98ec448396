// What a free-running (HIL) session measured about time and the link
// (DIR/timing.json, docs/hil.md has every field): the host's period timing,
// the round trip SENSOR -> its ACTUATOR, what was late, lost and refused each
// way, and the firmware's faults as the ACTUATOR frames showed them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/runner/link_budget.hpp"
#include "proto/messages.hpp"

namespace tauq::runner {

struct HilTiming {
    int64_t period_ns = 0;
    // Per tick: |actual period - nominal| between SENSOR sends, and how late each send was on its absolute deadline.
    std::vector<int64_t> period_error_ns, lateness_ns;
    // Per answered SENSOR: sent (first byte on the wire) -> its ACTUATOR read by the host.
    std::vector<int64_t> round_trip_ns;
    struct ToFirmware {
        uint64_t sent = 0;        // SENSOR frames written
        uint64_t cut = 0;         // not written: the link was cut
        uint64_t refused = 0;     // not written: the device had no room (or NACKed by the firmware)
        uint64_t late = 0;        // written more than 10 % of a period after their deadline
        uint64_t unanswered = 0;  // written, never answered by an ACTUATOR ticked on them
    } to_firmware;
    struct ToHost {
        uint64_t actuator = 0, telemetry = 0;
        uint64_t stale = 0;     // ACTUATOR of a tick without a new sample (kActuatorStaleSample)
        uint64_t late = 0;      // ACTUATOR read after the period its torques were for had begun
        uint64_t lost = 0;      // frames missing in the firmware's sequence numbers
        uint64_t rejected = 0;  // corrupt frames
        uint64_t nack = 0;      // the firmware refused a SENSOR frame
        uint64_t other = 0;     // frames of no other type in the stream
    } to_host;
    uint16_t faults_seen = 0;     // every fault bit any ACTUATOR carried
    double first_fault_s = -1;    // run time (s) of the first ACTUATOR with a fault (-1: none)
    std::vector<std::string> states_seen;  // firmware states, in the order first seen
    double cut_at_s = -1, cut_s = 0;       // the cut link, if any
    std::string cut_how;
    bool gave_up = false;  // no frame from the firmware for give_up_s, or the link failed: the run ended early
    std::string ended;     // why it ended early
    double gave_up_at_s = 0, give_up_s = 0;
    bool sched_fifo = false;  // the loop ran SCHED_FIFO
    LinkBudget budget;
};

// DIR/timing.json text (with the firmware's STATUS_REPORT counters).
std::string timing_json(const HilTiming& t, const proto::StatusReport& firmware);

}  // namespace tauq::runner
