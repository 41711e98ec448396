// Deterministic fuzzing of the receive path (COBS decoder -> frame check ->
// payload parse) with a fixed-seed xorshift: random valid messages, then
// byte-level mutations of the wire bytes (bit flips, random bytes, inserted
// and deleted bytes, cuts, repeated tails), mutations of the decoded frame with the
// CRC recomputed (so they reach the header and payload checks), and pure
// noise. Invariants (tests/support/proto_stream_check.hpp): no write past the
// receive buffer, and every accepted message re-encodes to the exact bytes it
// came from. Unmutated frames must all be accepted as the message sent.
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "proto/crc16.hpp"
#include "proto/endpoint.hpp"
#include "proto/messages.hpp"
#include "support/proto_stream_check.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq::proto;

struct XorShift {
    uint64_t s;
    uint32_t next() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        return static_cast<uint32_t>(s >> 32);
    }
    uint32_t below(uint32_t n) { return next() % n; }
};

int32_t edgy(XorShift& r) {
    switch (r.below(6)) {
        case 0: return 0;
        case 1: return INT32_MIN;
        case 2: return INT32_MAX;
        case 3: return static_cast<int32_t>(r.below(512)) - 256;
        default: return static_cast<int32_t>(r.next());
    }
}

void fill(XorShift& r, int32_t* v, unsigned n) {
    for (unsigned i = 0; i < n; ++i) v[i] = edgy(r);
}

constexpr MsgType kTypes[] = {MsgType::kHello,  MsgType::kConfigure, MsgType::kTrajectory, MsgType::kStart,
                              MsgType::kStop,   MsgType::kReset,     MsgType::kSensor,     MsgType::kActuator,
                              MsgType::kTelemetry, MsgType::kAck,    MsgType::kNack};

Message random_message(XorShift& r) {
    Message m;
    std::memset(static_cast<void*>(&m), 0, sizeof m);
    m.type = kTypes[r.below(sizeof kTypes)];
    m.seq = static_cast<uint16_t>(r.next());
    const uint8_t n = static_cast<uint8_t>(1 + r.below(kMaxJoints));
    switch (m.type) {
        case MsgType::kHello: m.hello = {static_cast<uint8_t>(r.next()), n, r.next(), r.next()}; break;
        case MsgType::kConfigure:
        case MsgType::kTrajectory: {
            ParamBlock& p = m.type == MsgType::kConfigure ? m.configure.params : m.trajectory.params;
            p.kind = static_cast<uint8_t>(r.next());
            p.count = static_cast<uint8_t>(r.below(kMaxParams + 1));
            fill(r, p.values, p.count);
            break;
        }
        case MsgType::kStop: m.stop.category = static_cast<uint8_t>(r.below(3)); break;
        case MsgType::kSensor:
            m.sensor.tick = r.next();
            m.sensor.status = r.next();
            m.sensor.n = n;
            fill(r, m.sensor.counts, n);
            break;
        case MsgType::kActuator:
            m.actuator.echoed_seq = static_cast<uint16_t>(r.next());
            m.actuator.fault = static_cast<uint16_t>(r.next());
            m.actuator.state = static_cast<uint8_t>(r.next());
            m.actuator.n = n;
            fill(r, m.actuator.tau, n);
            break;
        case MsgType::kTelemetry: {
            Telemetry& t = m.telemetry;
            t.tick = r.next();
            t.e_norm = edgy(r);
            t.fault = static_cast<uint16_t>(r.next());
            t.state = static_cast<uint8_t>(r.next());
            t.n = n;
            fill(r, t.q, n);
            fill(r, t.qd, n);
            fill(r, t.q_des, n);
            fill(r, t.qd_des, n);
            fill(r, t.tau, n);
            break;
        }
        case MsgType::kAck: m.ack.acked_seq = static_cast<uint16_t>(r.next()); break;
        case MsgType::kNack: m.nack = {static_cast<uint16_t>(r.next()), static_cast<uint8_t>(r.next())}; break;
        default: break;
    }
    return m;
}

constexpr std::size_t kStream = 2 * kMaxWireFrame + 64;

// Byte-level mutations of the wire bytes; returns the new length.
std::size_t mutate_wire(XorShift& r, uint8_t* w, std::size_t n) {
    const unsigned count = 1 + r.below(4);
    for (unsigned k = 0; k < count && n > 0; ++k) {
        const std::size_t at = r.below(static_cast<uint32_t>(n));
        switch (r.below(6)) {
            case 0: w[at] ^= static_cast<uint8_t>(1u << r.below(8)); break;
            case 1: w[at] = static_cast<uint8_t>(r.next()); break;
            case 2:  // insert a byte (often a 0x00: splits the frame)
                if (n < kStream) {
                    std::memmove(w + at + 1, w + at, n - at);
                    w[at] = r.below(2) ? 0 : static_cast<uint8_t>(r.next());
                    ++n;
                }
                break;
            case 3:  // delete a byte
                std::memmove(w + at, w + at + 1, n - at - 1);
                --n;
                break;
            case 4: n = at; break;  // cut
            default:  // splice: repeat the tail from `at` until the stream buffer is full
                for (std::size_t i = at; i < n && n < kStream; ++i) w[n++] = w[i];
                break;
        }
    }
    return n;
}

// Mutates the decoded frame, recomputes the CRC, re-encodes: reaches the
// header and payload checks. Returns the wire length.
std::size_t mutate_with_valid_crc(XorShift& r, const Message& m, uint8_t* w) {
    uint8_t raw[kMaxRawFrame + 8];
    uint8_t payload[kMaxPayload];
    std::size_t len = 0;
    serialize_payload(m, payload, sizeof payload, &len);
    raw[0] = kProtocolVersion;
    raw[1] = static_cast<uint8_t>(m.type);
    raw[2] = static_cast<uint8_t>(m.seq);
    raw[3] = static_cast<uint8_t>(m.seq >> 8);
    std::memcpy(raw + kHeaderSize, payload, len);
    std::size_t body = kHeaderSize + len;
    switch (r.below(5)) {
        case 0: raw[r.below(2)] = static_cast<uint8_t>(r.next()); break;  // version or type
        case 1: if (len) raw[kHeaderSize + r.below(static_cast<uint32_t>(len))] = static_cast<uint8_t>(r.next()); break;
        case 2: if (body < kMaxRawFrame - kCrcSize + 4) raw[body++] = static_cast<uint8_t>(r.next()); break;  // extra byte
        case 3: if (len) --body; break;  // one byte short
        default: len = r.below(kMaxPayload + 8); break;  // length field only
    }
    const uint16_t length_field = static_cast<uint16_t>(r.below(4) ? body - kHeaderSize : len);
    raw[4] = static_cast<uint8_t>(length_field);
    raw[5] = static_cast<uint8_t>(length_field >> 8);
    const uint16_t crc = crc16(raw, body);
    raw[body++] = static_cast<uint8_t>(crc);
    raw[body++] = static_cast<uint8_t>(crc >> 8);
    const std::size_t k = cobs_encode(raw, body, w, kStream - 1);
    w[k] = 0;
    return k + 1;
}

void test_fuzz_decoder(void**) {
    XorShift r{0x7A0C0FFEE1234567ull};
    tauq::test::StreamStats stats;
    const unsigned long kIterations = 200000;
    unsigned long clean = 0, wire_mut = 0, crc_mut = 0, noise = 0, crc_mut_accepted = 0;
    uint8_t w[kStream + 1];  // + the closing delimiter
    for (unsigned long it = 0; it < kIterations; ++it) {
        const Message m = random_message(r);
        std::size_t n = encode_message(m, w, sizeof w);
        assert_true(n > 0);
        const unsigned kind = r.below(10);
        Message got;
        const unsigned long before = stats.accepted;
        if (kind == 0) {  // unmutated: accepted as sent
            ++clean;
            const char* why = tauq::test::check_stream(w, n, &stats, &got);
            if (why) fail_msg("iteration %lu: %s", it, why);
            assert_int_equal(stats.accepted, before + 1);
            uint8_t a[kMaxWireFrame], b[kMaxWireFrame];
            assert_int_equal(encode_message(got, a, sizeof a), encode_message(m, b, sizeof b));
            assert_memory_equal(a, b, n);
            continue;
        }
        if (kind <= 5) {
            ++wire_mut;
            n = mutate_wire(r, w, n);
        } else if (kind <= 8) {
            ++crc_mut;
            n = mutate_with_valid_crc(r, m, w);
        } else {
            ++noise;
            n = r.below(kStream);
            for (std::size_t i = 0; i < n; ++i) w[i] = r.below(8) ? static_cast<uint8_t>(r.next()) : 0;
        }
        w[n++] = 0;  // always end the stream with a delimiter
        const char* why = tauq::test::check_stream(w, n, &stats);
        if (why) fail_msg("iteration %lu (kind %u): %s", it, kind, why);
        if (kind >= 6 && kind <= 8) crc_mut_accepted += stats.accepted - before;
    }
    std::printf("# fuzz: %lu iterations (seed 0x7A0C0FFEE1234567): %lu clean, %lu wire-mutated, "
                "%lu CRC-valid mutants, %lu noise\n", kIterations, clean, wire_mut, crc_mut, noise);
    std::printf("# fuzz: %lu frames decoded, %lu accepted (all re-encode exactly; %lu CRC-valid mutants "
                "accepted as other valid messages), %lu empty\n", stats.frames, stats.accepted, crc_mut_accepted,
                stats.empty);
    std::printf("# fuzz: rejected by code:");
    for (int c = 0; c < 256; ++c)
        if (stats.rejected[c]) std::printf(" 0x%02X=%lu", c, stats.rejected[c]);
    std::printf("\n");
    assert_int_equal(stats.accepted >= clean, 1);
    // Every frame-level check was reached.
    for (Error e : {Error::kOverrun, Error::kCobsCode, Error::kTruncated, Error::kBadCrc, Error::kWrongVersion,
                    Error::kWrongLength, Error::kUnknownType, Error::kBadPayload})
        assert_true(stats.rejected[static_cast<uint8_t>(e)] > 0);
}

// One long-lived endpoint takes a stream of clean and mutated frames: every
// non-empty chunk ending at a 0x00 gives exactly one event (message, rejected
// or repeat), and the counters add up to the events: nothing is lost silently.
void test_fuzz_endpoint_accounts_for_every_frame(void**) {
    XorShift r{0x5EED0F00DCAFEull};
    Endpoint ep;
    const unsigned long kIterations = 50000;
    unsigned long chunks = 0, messages = 0, rejected = 0, repeats = 0;
    uint8_t w[kStream + 1];
    for (unsigned long it = 0; it < kIterations; ++it) {
        Message m = random_message(r);
        m.seq = static_cast<uint16_t>(it - r.below(3));  // mostly in order, some repeats and gaps
        std::size_t n = encode_message(m, w, sizeof w);
        if (r.below(2)) n = mutate_wire(r, w, n);
        w[n++] = 0;
        bool in_chunk = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (w[i] != 0) in_chunk = true;
            Message got;
            const RxEvent ev = ep.feed(w[i], &got);
            if (w[i] != 0) {
                assert_int_equal(static_cast<int>(ev), static_cast<int>(RxEvent::kNone));
                continue;
            }
            if (!in_chunk) {
                assert_int_equal(static_cast<int>(ev), static_cast<int>(RxEvent::kNone));
                continue;
            }
            in_chunk = false;
            ++chunks;
            messages += ev == RxEvent::kMessage;
            rejected += ev == RxEvent::kRejected;
            repeats += ev == RxEvent::kRepeat;
            assert_true(ev != RxEvent::kNone);
        }
    }
    const EndpointCounters& c = ep.counters();
    assert_int_equal(messages + rejected + repeats, chunks);
    assert_int_equal(c.rx_messages, messages);
    assert_int_equal(c.rx_rejected, rejected);
    assert_int_equal(ep.rx_seq().duplicates() + ep.rx_seq().stale(), repeats);
    assert_int_equal(c.rx_overrun + c.rx_cobs + c.rx_truncated + c.rx_bad_crc + c.rx_wrong_version + c.rx_wrong_length +
                         c.rx_unknown_type + c.rx_bad_payload, c.rx_rejected);
    std::printf("# endpoint fuzz: %lu iterations, %lu frames: %lu delivered (%u gaps, %u lost), %lu rejected, "
                "%lu repeats dropped (%u duplicate, %u stale)\n", kIterations, chunks, messages, ep.rx_seq().gaps(),
                ep.rx_seq().lost(), rejected, repeats, ep.rx_seq().duplicates(), ep.rx_seq().stale());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fuzz_decoder),
        cmocka_unit_test(test_fuzz_endpoint_accounts_for_every_frame),
    };
    return cmocka_run_group_tests_name("proto fuzz", tests, nullptr, nullptr);
}
