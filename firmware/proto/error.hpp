// Error codes of the wire protocol, one list for every layer (COBS, frame,
// message) and for NACK: a NACK carries one of these bytes. Values are wire
// format: never renumber, only append. Codes from 0x40 on belong to the
// command handler (firmware/app), which may define more in that range.
#pragma once

#include <cstdint>

namespace tauq::proto {

enum class Error : uint8_t {
    kNone = 0x00,
    // COBS layer (streaming decoder)
    kOverrun = 0x01,       // decoded frame longer than the receive buffer
    kCobsCode = 0x02,      // a code byte points past the end of the frame
    kCobsZero = 0x03,      // a 0x00 inside an encoded block (buffer decode only)
    kNonCanonical = 0x04,  // valid COBS but not the canonical encoding (see cobs.hpp)
    // frame layer
    kTruncated = 0x10,     // shorter than header + CRC
    kBadCrc = 0x11,        // CRC-16/IBM-3740 mismatch
    kWrongVersion = 0x12,  // header protocol version is not kProtocolVersion
    kWrongLength = 0x13,   // header payload length disagrees with the frame size
    kUnknownType = 0x14,   // header message type is not a known type
    // message layer
    kBadPayload = 0x20,    // payload length or a count field wrong for the type
    // command handler (firmware/app): reserved here so the codes never clash
    kBadState = 0x40,      // command not allowed in the current state
    kBadValue = 0x41,      // parameter out of range (e.g. gain <= 0, duration 0)
    kBusy = 0x42,          // command queue full: retry later, nothing dropped
    kUnknownKind = 0x43,   // controller / generator kind not known
    kStaleSample = 0x44,   // SENSOR sample not newer than the last one (tick number did not advance)
    // refinements of kBadValue: the lower layer's reason (counted as bad_value in STATUS_REPORT)
    kInfeasibleMove = 0x45,   // a move or path the generator cannot plan (limits, duration, frequency, segments)
    kBadGain = 0x46,          // gains the controller refuses (negative, zero where positive, invalid damping)
    kLimitOutOfRange = 0x47,  // a supervisor or effort limit outside its range
};

// An error code in words, for logs and host messages ("bad state", "bad CRC", ...).
constexpr const char* error_name(Error e) {
    switch (e) {
        case Error::kNone: return "none";
        case Error::kOverrun: return "frame overrun";
        case Error::kCobsCode:
        case Error::kCobsZero:
        case Error::kNonCanonical: return "bad COBS";
        case Error::kTruncated: return "truncated frame";
        case Error::kBadCrc: return "bad CRC";
        case Error::kWrongVersion: return "wrong version";
        case Error::kWrongLength: return "wrong length";
        case Error::kUnknownType: return "unknown type";
        case Error::kBadPayload: return "bad payload";
        case Error::kBadState: return "bad state";
        case Error::kBadValue: return "bad value";
        case Error::kBusy: return "busy";
        case Error::kUnknownKind: return "unknown kind";
        case Error::kStaleSample: return "stale sample";
        case Error::kInfeasibleMove: return "infeasible move";
        case Error::kBadGain: return "bad gain";
        case Error::kLimitOutOfRange: return "limit out of range";
    }
    return "protocol error";
}

}  // namespace tauq::proto
