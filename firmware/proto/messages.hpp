// Messages of the wire protocol and their payload layouts (all little-endian,
// packed byte by byte; docs/protocol.md has the offsets). Raw Q16.16 means
// value·65536 in SI units (rad, rad/s, N·m, m). Per-joint arrays carry their
// joint count n (1..kMaxJoints) and the payload length must be exactly the
// one n implies: anything else is Error::kBadPayload.
//
// Parameter payloads of CONFIGURE and TRAJECTORY are generic (kind byte,
// count, int32 values) so that controllers and generators define their kinds
// and value order in their own headers; this layer only moves the numbers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "proto/error.hpp"
#include "proto/frame.hpp"
#include "proto/msg_type.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::proto {

constexpr unsigned kMaxJoints = hal::kMaxJoints;
// int32 values in a ParamBlock: fills kMaxPayload (2 + 4·60 = 242 bytes).
constexpr unsigned kMaxParams = 60;

struct Hello {
    uint8_t protocol_version;
    uint8_t dof;
    uint32_t tick_hz;
    uint32_t robot_id;
};

struct ParamBlock {
    uint8_t kind;   // controller or generator kind (defined by firmware/control, firmware/traj)
    uint8_t count;  // values used, <= kMaxParams
    int32_t values[kMaxParams];  // raw Q16.16, or int32 ticks, as the kind defines
};
struct Configure {
    ParamBlock params;
};
struct Trajectory {
    ParamBlock params;
};

struct Stop {
    uint8_t category;  // IEC 60204-1 stop category: 0 or 1 (checked by the command handler)
};

// SENSOR status bit: joint rates follow the counts (the plant's ideal
// velocity sensors, which the SIL HAL serves through read_velocities).
constexpr uint32_t kSensorHasRates = 1u << 8;
// SENSOR status bit: the encoders flag this sample invalid (read_encoders answers kFault).
constexpr uint32_t kSensorEncoderFault = 1u << 0;

struct Sensor {
    uint32_t tick;
    uint32_t status;  // status bits of the plant/sensors (kSensorHasRates)
    uint8_t n;
    int32_t counts[kMaxJoints];  // encoder counts, multi-turn
    int32_t rates[kMaxJoints];   // raw Q16.16 rad/s (m/s); on the wire only with kSensorHasRates
};

// ACTUATOR flags bits: the controller clamped a torque to its limit this
// tick; the power stage is closed; the brake is engaged (the plant's drive
// and brake follow these, as they follow the HAL calls on a board).
constexpr uint8_t kActuatorSaturated = 1u << 0;
constexpr uint8_t kActuatorEnabled = 1u << 1;
constexpr uint8_t kActuatorBrake = 1u << 2;

struct Actuator {
    uint16_t echoed_seq;  // sequence number of the SENSOR frame this answers
    uint16_t fault;       // latched fault bits (app/fault_codes.hpp)
    uint8_t state;
    uint8_t flags;        // kActuatorSaturated, kActuatorEnabled, kActuatorBrake
    uint16_t tick_cost;   // timer counts (25 MHz) of the tick in bench images (65535: at least that); 0: not measured
    uint8_t n;
    int32_t tau[kMaxJoints];  // raw Q16.16 N·m
};

struct Telemetry {
    uint32_t tick;
    int32_t e_norm;  // raw Q16.16 (rad or m, as the controller defines)
    uint16_t fault;
    uint8_t state;
    uint8_t n;
    int32_t q[kMaxJoints];  // raw Q16.16 rad (or m)
    int32_t qd[kMaxJoints];
    int32_t q_des[kMaxJoints];
    int32_t qd_des[kMaxJoints];
    int32_t tau[kMaxJoints];  // raw Q16.16 N·m, as sent to the motors
};

struct Ack {
    uint16_t acked_seq;
};

struct Nack {
    uint16_t acked_seq;
    uint8_t error;  // an Error code
};

// The firmware's counters, in answer to STATUS: nothing it refused, dropped
// or missed goes uncounted. All counts since start-up.
struct StatusReport {
    // commands, by the application's answer (app::CommandCounters)
    uint32_t acked, bad_payload, bad_state, bad_value, busy, unknown_kind;
    // frames received: messages delivered, and refused by code (EndpointCounters)
    uint32_t rx_messages, rx_rejected, rx_overrun, rx_cobs, rx_truncated, rx_bad_crc, rx_wrong_version,
        rx_wrong_length, rx_unknown_type, rx_bad_payload;
    // the host's sequence numbers: gaps, frames lost in them, repeats dropped (SeqTracker)
    uint32_t seq_gaps, seq_lost, seq_duplicates, seq_stale;
    // sensor samples ticked, ticks lost between them, stale samples refused (control program)
    uint32_t samples, samples_lost, samples_stale;
    // the deepest stack the program has used, bytes (bench images; 0: not measured)
    uint32_t stack_bytes;
};
constexpr std::size_t kStatusReportBytes = 96;  // 24 u32 on the wire, in the order above
static_assert(sizeof(StatusReport) == kStatusReportBytes, "StatusReport: 24 u32 fields, no padding");

// One received or to-be-sent message; `type` selects the union member.
// START and RESET have no payload.
struct Message {
    MsgType type;
    uint16_t seq;  // frame sequence number (set by the sender's endpoint)
    union {
        Hello hello;
        Configure configure;
        Trajectory trajectory;
        Stop stop;
        Sensor sensor;
        Actuator actuator;
        Telemetry telemetry;
        Ack ack;
        Nack nack;
        StatusReport status;
    };
};

// Payload bytes of m (0 for START/RESET); false if a count is out of range or
// `cap` is too small.
bool serialize_payload(const Message& m, uint8_t* out, std::size_t cap, std::size_t* len);
// Fills *out (type and fields; not seq) from a payload of `type`.
Error parse_payload(MsgType type, const uint8_t* p, std::size_t len, Message* out);

// Whole wire frame of m with sequence number m.seq; 0 if it does not fit.
std::size_t encode_message(const Message& m, uint8_t* out, std::size_t cap);
// Frame check and payload parse of one COBS-decoded frame. On a frame-level
// error out->seq still holds the header's sequence number when the CRC passed.
Error decode_message(const uint8_t* raw, std::size_t n, Message* out);

}  // namespace tauq::proto
