// Frame layer: wire frame = COBS(header ‖ payload ‖ CRC-16) ‖ 0x00.
//
// Header (6 bytes, little-endian):
//   [0] u8  protocol version (kProtocolVersion)
//   [1] u8  message type (MsgType)
//   [2] u16 sequence number (per sender and direction, +1 per frame, wraps)
//   [4] u16 payload length in bytes (<= kMaxPayload)
// then the payload, then CRC-16/IBM-3740 of header ‖ payload, little-endian.
// docs/protocol.md has the full layout.
#pragma once

#include <cstddef>
#include <cstdint>

#include "proto/cobs.hpp"
#include "proto/error.hpp"

namespace tauq::proto {

constexpr uint8_t kProtocolVersion = 4;  // 2: ACTUATOR flags and tick_cost, STATUS_REPORT stack_bytes;
                                         // 3: free-running timing (CONFIGURE timing, its STATUS_REPORT counters, ACTUATOR stale flag)
                                         // 4: the Cartesian paths' geometry in Q11.20 (Q16.16 rounded a 0.1 m radius by 6 µm)
constexpr std::size_t kHeaderSize = 6;
constexpr std::size_t kCrcSize = 2;
constexpr std::size_t kMaxPayload = 248;
// Decoded frame (header ‖ payload ‖ CRC): the size of a receive buffer.
constexpr std::size_t kMaxRawFrame = kHeaderSize + kMaxPayload + kCrcSize;
// Encoded frame with its delimiter: the size of a transmit buffer.
constexpr std::size_t kMaxWireFrame = cobs_max_encoded(kMaxRawFrame) + 1;

struct FrameHeader {
    uint8_t version = kProtocolVersion;
    uint8_t type = 0;
    uint16_t seq = 0;
    uint16_t length = 0;  // payload bytes
};

struct FrameView {
    FrameHeader header;
    const uint8_t* payload = nullptr;  // points into the decoded buffer
};

// Writes the wire frame for `header` as given (tests use it to craft wrong
// versions or lengths with a valid CRC) and `len` payload bytes. Returns the
// bytes written including the 0x00 delimiter, 0 if `cap` is too small or
// len > kMaxPayload.
std::size_t encode_frame(const FrameHeader& header, const uint8_t* payload, std::size_t len, uint8_t* out,
                         std::size_t cap);
// The usual case: current version, header.length = len.
std::size_t encode_frame(uint8_t type, uint16_t seq, const uint8_t* payload, std::size_t len, uint8_t* out,
                         std::size_t cap);

// Checks a COBS-decoded frame, in this order: size (kTruncated), CRC
// (kBadCrc), version (kWrongVersion), length field (kWrongLength), type
// (kUnknownType). The header is filled in from the first check that the CRC
// passed, so a NACK can name the sequence number of a refused frame.
Error decode_frame(const uint8_t* raw, std::size_t n, FrameView* out);

}  // namespace tauq::proto
