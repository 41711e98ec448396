// The application's answers and states as the host sees them. The command
// payloads (CONFIGURE items, TRAJECTORY kinds) are the codec of
// proto/configure_items.hpp and proto/trajectory_items.hpp; the controller
// kinds are app/controller_kinds.hpp. Staging items only store values; an
// "apply" item validates everything it uses and takes effect atomically, or
// is NACKed with the firmware's state unchanged.
#pragma once

#include <cstdint>

#include "app/controller_kinds.hpp"

namespace tauq::app {

// Commands the application answered, by answer: every command is counted
// once, ACKed or by the code of its NACK (firmware/proto/error.hpp). Frames
// refused before they reach the application are counted by the endpoint
// (proto::EndpointCounters).
struct CommandCounters {
    uint32_t acked = 0;
    uint32_t bad_payload = 0;   // 0x20
    uint32_t bad_state = 0;     // 0x40
    uint32_t bad_value = 0;     // 0x41 and its refinements 0x45 infeasible move, 0x46 bad gain, 0x47 limit out of range
    uint32_t busy = 0;          // 0x42
    uint32_t unknown_kind = 0;  // 0x43
};

// Supervisor states as reported in ACTUATOR / TELEMETRY (app/application.hpp).
enum class State : uint8_t { kBoot = 0, kIdle = 1, kRun = 2, kStopping = 3, kStopped = 4, kFault = 5 };

constexpr const char* state_name(State s) {
    switch (s) {
        case State::kBoot: return "boot";
        case State::kIdle: return "idle";
        case State::kRun: return "run";
        case State::kStopping: return "stopping";
        case State::kStopped: return "stopped";
        case State::kFault: return "fault";
    }
    return "unknown";
}

}  // namespace tauq::app
