#include "proto/frame.hpp"

#include "proto/bytes.hpp"
#include "proto/crc16.hpp"
#include "proto/msg_type.hpp"

namespace tauq::proto {

std::size_t encode_frame(const FrameHeader& header, const uint8_t* payload, std::size_t len, uint8_t* out,
                         std::size_t cap) {
    if (len > kMaxPayload || (len > 0 && payload == nullptr) || cap == 0) return 0;
    uint8_t head[kHeaderSize];
    head[0] = header.version;
    head[1] = header.type;
    put_u16(head + 2, header.seq);
    put_u16(head + 4, header.length);
    uint8_t crc_bytes[kCrcSize];
    put_u16(crc_bytes, crc16(payload, len, crc16(head, kHeaderSize)));

    CobsEncoder enc(out, cap - 1);  // keep one byte for the delimiter
    enc.put(head, kHeaderSize);
    enc.put(payload, len);
    enc.put(crc_bytes, kCrcSize);
    const std::size_t n = enc.finish();
    if (n == 0) return 0;
    out[n] = 0x00;
    return n + 1;
}

std::size_t encode_frame(uint8_t type, uint16_t seq, const uint8_t* payload, std::size_t len, uint8_t* out,
                         std::size_t cap) {
    FrameHeader h;
    h.type = type;
    h.seq = seq;
    h.length = static_cast<uint16_t>(len);
    return encode_frame(h, payload, len, out, cap);
}

Error decode_frame(const uint8_t* raw, std::size_t n, FrameView* out) {
    *out = FrameView{};
    if (n < kHeaderSize + kCrcSize) return Error::kTruncated;
    const std::size_t body = n - kCrcSize;
    if (crc16(raw, body) != get_u16(raw + body)) return Error::kBadCrc;
    out->header.version = raw[0];
    out->header.type = raw[1];
    out->header.seq = get_u16(raw + 2);
    out->header.length = get_u16(raw + 4);
    if (raw[0] != kProtocolVersion) return Error::kWrongVersion;
    if (out->header.length != body - kHeaderSize || body - kHeaderSize > kMaxPayload) return Error::kWrongLength;
    if (!is_known_type(raw[1])) return Error::kUnknownType;
    out->payload = raw + kHeaderSize;
    return Error::kNone;
}

}  // namespace tauq::proto
