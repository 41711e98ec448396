// Message type byte of the frame header. Wire format: never renumber.
// 0x0_: commands host -> firmware; 0x1_: per-tick traffic; 0x2_: replies.
#pragma once

#include <cstdint>

namespace tauq::proto {

enum class MsgType : uint8_t {
    kHello = 0x01,       // both ways: handshake (version, DOF, tick rate, robot id)
    kConfigure = 0x02,   // host -> fw: controller kind + gains
    kTrajectory = 0x03,  // host -> fw: generator kind + parameters
    kStart = 0x04,
    kStop = 0x05,
    kReset = 0x06,
    kStatus = 0x07,     // host -> fw: ask for the firmware's counters (no payload)
    kSensor = 0x10,     // plant -> fw: tick, encoder counts, status bits
    kActuator = 0x11,   // fw -> plant: echoed seq, torques, state, fault
    kTelemetry = 0x12,  // fw -> host: q, qd, references, torques, error, state
    kAck = 0x20,        // fw -> host: command accepted
    kNack = 0x21,       // fw -> host: command refused, with an Error code
    kStatusReport = 0x22,  // fw -> host: the counters (answers STATUS)
};

constexpr bool is_known_type(uint8_t t) {
    return (t >= 0x01 && t <= 0x07) || (t >= 0x10 && t <= 0x12) || (t >= 0x20 && t <= 0x22);
}

// The type's name as docs/protocol.md writes it.
constexpr const char* type_name(MsgType t) {
    switch (t) {
        case MsgType::kHello: return "HELLO";
        case MsgType::kConfigure: return "CONFIGURE";
        case MsgType::kTrajectory: return "TRAJECTORY";
        case MsgType::kStart: return "START";
        case MsgType::kStop: return "STOP";
        case MsgType::kReset: return "RESET";
        case MsgType::kStatus: return "STATUS";
        case MsgType::kSensor: return "SENSOR";
        case MsgType::kActuator: return "ACTUATOR";
        case MsgType::kTelemetry: return "TELEMETRY";
        case MsgType::kAck: return "ACK";
        case MsgType::kNack: return "NACK";
        case MsgType::kStatusReport: return "STATUS_REPORT";
    }
    return "?";
}

}  // namespace tauq::proto
