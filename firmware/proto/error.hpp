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
};

}  // namespace tauq::proto
