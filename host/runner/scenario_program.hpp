// What a SIL and a PIL run of one scenario share, whatever runs the firmware:
// the scenario turned into protocol commands (CONFIGURE, TRAJECTORY, START,
// in order, each to be ACKed), the initial joint state (IK when the scenario
// gives an end-effector start), and the per-tick log record built from the
// firmware's TELEMETRY and the plant's true state.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"
#include "proto/messages.hpp"

namespace tauq::runner {

// One command of the run and what to call it in an error message.
struct Command {
    proto::Message message;
    std::string what;  // e.g. "CONFIGURE kp"
};

// A command of the scenario's `commands:`, sent (and ACKed) before tick
// `tick` of the run (0: the first tick after START).
struct ScheduledCommand {
    int64_t tick = 0;
    Command command;
};

class ScenarioProgram {
public:
    // Throws std::runtime_error naming what the scenario asks that cannot be
    // run (an unknown controller, IK that does not converge, ...).
    explicit ScenarioProgram(const scenario::Scenario& sc);
    ~ScenarioProgram();

    const std::vector<double>& q0() const;
    const std::vector<double>& qd0() const;  // empty: at rest
    // After the HELLO handshake, in this order; START is the last.
    const std::vector<Command>& commands() const;
    // During the run, in tick order.
    const std::vector<ScheduledCommand>& scheduled() const;
    const std::vector<std::string>& notes() const;  // e.g. "initial.ee solved by IK: q = ..."

    // The log record of tick k: the plant's state q, qd before the tick and
    // what the firmware reported for it.
    sil::TickRecord record(int64_t k, const std::vector<double>& q, const std::vector<double>& qd,
                           const proto::Telemetry& t) const;
    // The run's summary for metrics.json.
    sil::RunInfo info(scenario::Scalar scalar, double wall_time_s, const std::string& final_state,
                      uint64_t torque_saturation_ticks) const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// A protocol error code as words ("bad state", "bad CRC", ...).
const char* error_text(uint8_t code);

}  // namespace tauq::runner
