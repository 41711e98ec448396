// One SIL run: the unmodified firmware application (firmware/app) against
// the ODE plant through the SIL HAL, in lockstep, driven by a scenario.
//
// The scenario becomes protocol messages (CONFIGURE, TRAJECTORY, START),
// encoded by a host endpoint and carried to the firmware's endpoint over an
// in-memory link, exactly the frames a board would receive; the firmware
// answers ACK/NACK and sends TELEMETRY the same way. Each tick: the
// firmware reads the encoders and commands torques through the HAL, then the
// plant advances one control period. The log holds the plant's true joint
// state and what the firmware reported (references, raw torques, state).
#pragma once

#include <string>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::runner {

struct SilResult {
    explicit SilResult(int dof) : log(dof) {}
    sil::RunLog log;
    sil::RunInfo info;
    std::vector<std::string> notes;  // e.g. "initial.ee solved by IK: q = ..."
};

// Runs `sc` in `scalar`. Throws std::runtime_error with a message naming
// what the firmware refused (NACK and its code) or what is not supported.
// progress(fraction) is called now and then (may be empty).
SilResult run_sil(const scenario::Scenario& sc, scenario::Scalar scalar, void (*progress)(double) = nullptr);

}  // namespace tauq::runner
