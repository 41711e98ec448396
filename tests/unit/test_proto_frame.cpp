// Frame and message layers of the wire protocol: every message type round
// trips through the wire bytes (COBS, CRC, header, payload) field for field;
// payload offsets match docs/protocol.md; every frame- and message-level
// error code is produced by a crafted frame (valid CRC where the check comes
// after the CRC); the per-type length checks refuse one byte more or less.
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "proto/bytes.hpp"
#include "proto/crc16.hpp"
#include "proto/messages.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq::proto;

// Wire bytes -> COBS-decoded frame -> message.
Error wire_decode(const uint8_t* wire, std::size_t n, Message* out) {
    uint8_t raw[kMaxRawFrame];
    CobsDecoder dec(raw, sizeof raw);
    for (std::size_t i = 0; i < n; ++i) {
        const CobsDecoder::Event ev = dec.push(wire[i]);
        if (ev == CobsDecoder::Event::kError) return dec.error();
        if (ev == CobsDecoder::Event::kFrame) {
            assert_int_equal(i, n - 1);  // one frame, ending at the delimiter
            return decode_message(dec.frame(), dec.size(), out);
        }
    }
    return Error::kTruncated;
}

Message make(MsgType type, uint16_t seq) {
    Message m;
    std::memset(static_cast<void*>(&m), 0, sizeof m);
    m.type = type;
    m.seq = seq;
    return m;
}

int32_t pattern(int i) { return static_cast<int32_t>(0x9E3779B9u * static_cast<uint32_t>(i + 1)); }

// One filled-in message of every type (joint arrays of n entries).
int sample_messages(Message* out, uint8_t n) {
    int k = 0;
    Message m = make(MsgType::kHello, 1);
    m.hello = {kProtocolVersion, n, 1000, 0xC0FFEE01u};
    out[k++] = m;
    m = make(MsgType::kConfigure, 2);
    m.configure.params.kind = 3;
    m.configure.params.count = kMaxParams;
    for (unsigned i = 0; i < kMaxParams; ++i) m.configure.params.values[i] = pattern(static_cast<int>(i));
    out[k++] = m;
    m = make(MsgType::kTrajectory, 3);
    m.trajectory.params.kind = 7;
    m.trajectory.params.count = 5;
    for (unsigned i = 0; i < 5; ++i) m.trajectory.params.values[i] = -pattern(static_cast<int>(i));
    out[k++] = m;
    out[k++] = make(MsgType::kStart, 4);
    m = make(MsgType::kStop, 5);
    m.stop.category = 1;
    out[k++] = m;
    out[k++] = make(MsgType::kReset, 6);
    m = make(MsgType::kSensor, 0xFFFF);
    m.sensor.tick = 123456;
    m.sensor.status = 0x80000001u;
    m.sensor.n = n;
    for (unsigned j = 0; j < n; ++j) m.sensor.counts[j] = pattern(static_cast<int>(j)) | (j == 0 ? INT32_MIN : 0);
    out[k++] = m;
    m = make(MsgType::kActuator, 0);
    m.actuator = Actuator{0xFFFF, 0x0102, 3, kActuatorSaturated, 0xABCD, n, {}};
    for (unsigned j = 0; j < n; ++j) m.actuator.tau[j] = j == 0 ? INT32_MIN : -pattern(static_cast<int>(j));
    out[k++] = m;
    m = make(MsgType::kTelemetry, 9);
    m.telemetry.tick = 0xFFFFFFFFu;
    m.telemetry.e_norm = 65536;
    m.telemetry.fault = 0xBEEF;
    m.telemetry.state = 2;
    m.telemetry.n = n;
    for (unsigned j = 0; j < n; ++j) {
        m.telemetry.q[j] = pattern(static_cast<int>(j));
        m.telemetry.qd[j] = pattern(static_cast<int>(j + 10));
        m.telemetry.q_des[j] = pattern(static_cast<int>(j + 20));
        m.telemetry.qd_des[j] = pattern(static_cast<int>(j + 30));
        m.telemetry.tau[j] = INT32_MAX - static_cast<int32_t>(j);
    }
    out[k++] = m;
    m = make(MsgType::kAck, 10);
    m.ack.acked_seq = 0x1234;
    out[k++] = m;
    m = make(MsgType::kNack, 11);
    m.nack = {0x4321, static_cast<uint8_t>(Error::kBadCrc)};
    out[k++] = m;
    out[k++] = make(MsgType::kStatus, 12);
    m = make(MsgType::kStatusReport, 13);
    uint32_t* counters = &m.status.acked;  // 24 consecutive u32 fields
    for (int i = 0; i < 24; ++i) counters[i] = static_cast<uint32_t>(pattern(i + 40));
    out[k++] = m;
    return k;
}

void test_every_message_round_trips(void**) {
    Message msgs[16];
    int frames = 0;
    for (uint8_t n = 1; n <= kMaxJoints; ++n) {
        const int count = sample_messages(msgs, n);
        assert_int_equal(count, 13);
        for (int i = 0; i < count; ++i) {
            uint8_t wire[kMaxWireFrame];
            const std::size_t w = encode_message(msgs[i], wire, sizeof wire);
            assert_true(w > kHeaderSize + kCrcSize);
            assert_int_equal(wire[w - 1], 0);
            assert_null(std::memchr(wire, 0, w - 1));
            Message back;
            assert_int_equal(static_cast<int>(wire_decode(wire, w, &back)), 0);
            // parse_payload zeroes unused tails, and so did make(): whole structs compare.
            assert_memory_equal(&back, &msgs[i], sizeof back);
            ++frames;
        }
    }
    std::printf("# %d frames (13 types x n = 1..7) round-trip exactly\n", frames);
}

// Payload offsets as documented (docs/protocol.md), for two messages.
void test_documented_offsets(void**) {
    Message m = make(MsgType::kActuator, 0x0A0B);
    m.actuator = Actuator{0x1122, 0x3344, 0x55, 0x01, 0x6677, 2, {0x01020304, -2}};
    uint8_t p[kMaxPayload];
    std::size_t len = 0;
    Message status = make(MsgType::kStatusReport, 0);
    assert_true(serialize_payload(status, p, sizeof p, &len));
    assert_int_equal(len, kStatusReportBytes);
    assert_true(serialize_payload(m, p, sizeof p, &len));
    const uint8_t want[] = {0x22, 0x11, 0x44, 0x33, 0x55, 0x01, 0x77, 0x66, 0x02, 0x04, 0x03, 0x02, 0x01, 0xFE, 0xFF, 0xFF, 0xFF};
    assert_int_equal(len, sizeof want);
    assert_memory_equal(p, want, sizeof want);
    // Whole frame before COBS: header, payload, CRC little-endian.
    uint8_t wire[kMaxWireFrame], raw[kMaxRawFrame];
    const std::size_t w = encode_message(m, wire, sizeof wire);
    std::size_t n = 0;
    assert_int_equal(static_cast<int>(cobs_decode(wire, w - 1, raw, sizeof raw, &n)), 0);
    assert_int_equal(n, kHeaderSize + sizeof want + kCrcSize);
    const uint8_t head[] = {kProtocolVersion, 0x11, 0x0B, 0x0A, sizeof want, 0x00};
    assert_memory_equal(raw, head, sizeof head);
    assert_memory_equal(raw + kHeaderSize, want, sizeof want);
    assert_int_equal(get_u16(raw + n - 2), crc16(raw, n - 2));

    m = make(MsgType::kTelemetry, 0);
    m.telemetry.n = 1;
    m.telemetry.q[0] = 1;
    m.telemetry.qd[0] = 2;
    m.telemetry.q_des[0] = 3;
    m.telemetry.qd_des[0] = 4;
    m.telemetry.tau[0] = 5;
    assert_true(serialize_payload(m, p, sizeof p, &len));
    assert_int_equal(len, 12 + 20);
    for (int k = 0; k < 5; ++k) assert_int_equal(get_i32(p + 12 + 4 * k), k + 1);
}

// Builds a frame from a raw header and payload with a correct CRC.
std::size_t craft(uint8_t version, uint8_t type, uint16_t length, const uint8_t* payload, std::size_t len,
                  uint8_t* wire) {
    FrameHeader h;
    h.version = version;
    h.type = type;
    h.seq = 77;
    h.length = length;
    return encode_frame(h, payload, len, wire, kMaxWireFrame);
}

void expect_error(const uint8_t* wire, std::size_t n, Error want) {
    Message m;
    assert_int_equal(static_cast<int>(wire_decode(wire, n, &m)), static_cast<int>(want));
}

void test_each_error_code_from_a_crafted_frame(void**) {
    uint8_t wire[kMaxWireFrame * 2];
    const uint8_t ack[2] = {0x34, 0x12};
    std::size_t n = craft(kProtocolVersion, 0x20, 2, ack, 2, wire);
    expect_error(wire, n, Error::kNone);
    Message m;
    assert_int_equal(static_cast<int>(wire_decode(wire, n, &m)), 0);
    assert_int_equal(m.ack.acked_seq, 0x1234);
    assert_int_equal(m.seq, 77);

    // kWrongVersion, kWrongLength, kUnknownType: CRC valid, header wrong; the
    // sequence number is still reported for the NACK.
    n = craft(kProtocolVersion + 1, 0x20, 2, ack, 2, wire);
    expect_error(wire, n, Error::kWrongVersion);
    wire_decode(wire, n, &m);
    assert_int_equal(m.seq, 77);
    n = craft(kProtocolVersion, 0x20, 3, ack, 2, wire);
    expect_error(wire, n, Error::kWrongLength);
    n = craft(kProtocolVersion, 0x20, 1, ack, 2, wire);
    expect_error(wire, n, Error::kWrongLength);
    for (uint8_t t : {uint8_t{0x00}, uint8_t{0x08}, uint8_t{0x13}, uint8_t{0x23}, uint8_t{0xFF}}) {
        n = craft(kProtocolVersion, t, 2, ack, 2, wire);
        expect_error(wire, n, Error::kUnknownType);
    }
    // kBadPayload: a good frame whose payload is wrong for its type.
    n = craft(kProtocolVersion, 0x20, 1, ack, 1, wire);  // ACK with 1 byte
    expect_error(wire, n, Error::kBadPayload);
    n = craft(kProtocolVersion, 0x04, 2, ack, 2, wire);  // START with a payload
    expect_error(wire, n, Error::kBadPayload);
    // kBadCrc: flip one payload bit after encoding (re-COBS the raw bytes).
    uint8_t raw[kMaxRawFrame];
    std::size_t r = 0;
    n = craft(kProtocolVersion, 0x20, 2, ack, 2, wire);
    assert_int_equal(static_cast<int>(cobs_decode(wire, n - 1, raw, sizeof raw, &r)), 0);
    raw[kHeaderSize] ^= 0x01;
    n = cobs_encode(raw, r, wire, sizeof wire);
    wire[n++] = 0;
    expect_error(wire, n, Error::kBadCrc);
    // kTruncated: fewer than header + CRC bytes (1..7 bytes, CRC checked after size).
    for (std::size_t len = 1; len < kHeaderSize + kCrcSize; ++len) {
        if (len >= 2) put_u16(raw + len - 2, crc16(raw, len - 2));  // even a "valid" CRC
        n = cobs_encode(raw, len, wire, sizeof wire);
        wire[n++] = 0;
        expect_error(wire, n, Error::kTruncated);
    }
    // kOverrun: a decoded frame longer than kMaxRawFrame.
    uint8_t big[kMaxRawFrame + 1];
    std::memset(big, 0x42, sizeof big);
    n = cobs_encode(big, sizeof big, wire, sizeof wire);
    wire[n++] = 0;
    expect_error(wire, n, Error::kOverrun);
    // COBS-level: a code past the end and the non-canonical spelling.
    const uint8_t cut[] = {0x09, 0x01, 0x20, 0x00};
    expect_error(cut, sizeof cut, Error::kCobsCode);
    uint8_t nc[kMaxWireFrame];
    nc[0] = 0xFF;
    std::memset(nc + 1, 0x42, 254);
    nc[255] = 0x01;
    nc[256] = 0x00;
    expect_error(nc, 257, Error::kNonCanonical);
    // The encoder refuses oversize payloads and short buffers.
    assert_int_equal(encode_frame(0x20, 0, big, kMaxPayload + 1, wire, sizeof wire), 0);
    assert_int_equal(encode_frame(0x20, 0, ack, 2, wire, 9), 0);  // needs 1 + 10 + 0x00 = 12
    assert_int_equal(encode_frame(0x20, 0, ack, 2, wire, 12), 12);
}

// Every type with a payload refuses one byte more and one byte less, and
// joint/parameter counts out of range.
void test_length_checked_per_type(void**) {
    Message msgs[16];
    const int count = sample_messages(msgs, 3);
    int refused = 0;
    for (int i = 0; i < count; ++i) {
        uint8_t p[kMaxPayload + 1];
        std::size_t len = 0;
        assert_true(serialize_payload(msgs[i], p, sizeof p, &len));
        Message back;
        assert_int_equal(static_cast<int>(parse_payload(msgs[i].type, p, len, &back)), 0);
        p[len] = 0;
        assert_int_equal(static_cast<int>(parse_payload(msgs[i].type, p, len + 1, &back)), static_cast<int>(Error::kBadPayload));
        ++refused;
        if (len > 0) {
            assert_int_equal(static_cast<int>(parse_payload(msgs[i].type, p, len - 1, &back)), static_cast<int>(Error::kBadPayload));
            ++refused;
        }
    }
    // Joint count 0 and 8, parameter count 61: refused both ways.
    Message m = msgs[6];  // SENSOR
    uint8_t p[kMaxPayload];
    std::size_t len = 0;
    for (uint8_t n : {uint8_t{0}, uint8_t{8}}) {
        m.sensor.n = n;
        assert_false(serialize_payload(m, p, sizeof p, &len));
        uint8_t forged[9 + 4 * 8] = {};
        forged[8] = n;
        Message back;
        assert_int_equal(static_cast<int>(parse_payload(MsgType::kSensor, forged, 9 + 4 * n, &back)), static_cast<int>(Error::kBadPayload));
    }
    m = msgs[1];  // CONFIGURE
    m.configure.params.count = kMaxParams + 1;
    assert_false(serialize_payload(m, p, sizeof p, &len));
    std::printf("# %d off-by-one payload lengths refused\n", refused);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_message_round_trips),
        cmocka_unit_test(test_documented_offsets),
        cmocka_unit_test(test_each_error_code_from_a_crafted_frame),
        cmocka_unit_test(test_length_checked_per_type),
    };
    return cmocka_run_group_tests_name("proto frame and messages", tests, nullptr, nullptr);
}
