// One SIL run: the firmware's control loop (firmware/app/control_loop.hpp,
// the code of the target image) in this process, in any scalar, against the
// scenario's plant, driven by the same session as a PIL run (session.hpp)
// over the in-memory transport (memory_transport.hpp): the same frames, the
// same link faults, the same STATUS counters as on the board.
#pragma once

#include "host/runner/session.hpp"
#include "host/scenario/scenario.hpp"

namespace tauq::runner {

// Runs `sc` in `scalar`. Throws std::runtime_error with a message naming
// what the firmware refused (NACK and its code) or what is not supported.
// progress(fraction) is called now and then (may be empty).
RunResult run_sil(const scenario::Scenario& sc, scenario::Scalar scalar, void (*progress)(double) = nullptr);

}  // namespace tauq::runner
