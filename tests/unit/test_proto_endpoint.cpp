// The protocol endpoint over the HAL link: a loopback HAL binding (defined in
// this file: only link_read/link_write are needed) carries frames between two
// endpoints. Checks delivery of whole messages across read chunking and
// partial writes, sequence gap/duplicate/stale detection with counters, the
// HELLO resync, rejection (and counting) of bad frames with the header seq
// kept for a NACK, resynchronisation after garbage, and the HAL-free core.
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "proto/endpoint.hpp"
#include "support/cmocka.hpp"
#include "tauq/hal/hal.hpp"

namespace {

constexpr std::size_t kWire = 8192;
uint8_t g_wire[kWire];    // bytes written, not yet read
std::size_t g_head = 0;   // next byte to read
std::size_t g_tail = 0;   // next byte to write
std::size_t g_read_max = 1000;   // bytes per link_read call
std::size_t g_write_max = 1000;  // bytes per link_write call

void wire_reset() {
    g_head = g_tail = 0;
    g_read_max = g_write_max = 1000;
}
void wire_put(const uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n && g_tail < kWire; ++i) g_wire[g_tail++] = p[i];
}

}  // namespace

namespace tauq::hal {
std::size_t link_read(uint8_t* buf, std::size_t cap) {
    std::size_t n = 0;
    while (n < cap && n < g_read_max && g_head < g_tail) buf[n++] = g_wire[g_head++];
    return n;
}
std::size_t link_write(const uint8_t* data, std::size_t len) {
    const std::size_t n = len < g_write_max ? len : g_write_max;
    wire_put(data, n);
    return n;
}
}  // namespace tauq::hal

namespace {

using namespace tauq::proto;

Message make(MsgType type) {
    Message m;
    std::memset(static_cast<void*>(&m), 0, sizeof m);
    m.type = type;
    return m;
}

Message sensor(uint32_t tick) {
    Message m = make(MsgType::kSensor);
    m.sensor.tick = tick;
    m.sensor.n = 3;
    for (int j = 0; j < 3; ++j) m.sensor.counts[j] = static_cast<int32_t>(tick * 10 + j) - 1000;
    return m;
}

void test_messages_cross_chunked_reads_and_partial_writes(void**) {
    wire_reset();
    Endpoint tx;
    g_write_max = 7;  // the link takes 7 bytes per call
    for (uint32_t k = 0; k < 20; ++k) {
        Message m = sensor(k);
        assert_true(tx.send(&m));
        assert_int_equal(m.seq, k);
    }
    assert_int_equal(tx.counters().tx_frames, 20);
    for (std::size_t read_max : {std::size_t{1}, std::size_t{5}, std::size_t{32}}) {
        g_head = 0;  // replay the same bytes with another read size
        g_read_max = read_max;
        Endpoint r;
        Message got;
        for (uint32_t k = 0; k < 20; ++k) {
            assert_int_equal(static_cast<int>(r.poll(&got)), static_cast<int>(RxEvent::kMessage));
            assert_int_equal(static_cast<int>(got.type), static_cast<int>(MsgType::kSensor));
            assert_int_equal(got.seq, k);
            assert_int_equal(got.sensor.tick, k);
            assert_int_equal(got.sensor.counts[2], static_cast<int32_t>(k * 10 + 2) - 1000);
            assert_int_equal(static_cast<int>(r.seq_event()), static_cast<int>(k == 0 ? SeqEvent::kFirst : SeqEvent::kInOrder));
        }
        assert_int_equal(static_cast<int>(r.poll(&got)), static_cast<int>(RxEvent::kNone));
        assert_int_equal(r.counters().rx_messages, 20);
        assert_int_equal(r.counters().rx_rejected, 0);
        assert_int_equal(r.rx_seq().gaps(), 0);
    }
}

void test_link_refusing_bytes_counts_tx_failure(void**) {
    wire_reset();
    Endpoint tx;
    g_write_max = 0;
    Message m = make(MsgType::kStart);
    assert_false(tx.send(&m));
    assert_int_equal(tx.counters().tx_failed, 1);
    assert_int_equal(tx.next_tx_seq(), 1);  // the number is spent: the peer sees a gap
    m = make(MsgType::kSensor);  // n = 0: cannot be serialized
    g_write_max = 1000;
    assert_false(tx.send(&m));
    assert_int_equal(tx.counters().tx_failed, 2);
    assert_int_equal(tx.next_tx_seq(), 1);  // nothing was framed: number not spent
}

// The HAL-free core, as a host program would use it on a socket.
void test_core_without_the_hal_link(void**) {
    wire_reset();
    Endpoint a, b;
    Message got;
    for (uint32_t k = 0; k < 3; ++k) {
        Message m = sensor(k);
        const std::size_t n = a.encode_next(&m);
        assert_true(n > 0);
        for (std::size_t i = 0; i < n; ++i) {
            const RxEvent ev = b.feed(a.tx_data()[i], &got);
            assert_int_equal(static_cast<int>(ev), static_cast<int>(i + 1 == n ? RxEvent::kMessage : RxEvent::kNone));
        }
        assert_int_equal(got.seq, k);
        assert_int_equal(got.sensor.counts[1], static_cast<int32_t>(k * 10 + 1) - 1000);
    }
    assert_int_equal(g_tail, 0);  // the HAL link was not touched
    assert_int_equal(b.counters().rx_messages, 3);
}

// Frame with an explicit seq, straight onto the wire.
void put_frame(Message m, uint16_t seq) {
    uint8_t buf[kMaxWireFrame];
    m.seq = seq;
    const std::size_t n = encode_message(m, buf, sizeof buf);
    assert_true(n > 0);
    wire_put(buf, n);
}

void test_sequence_gaps_duplicates_stale_and_hello_resync(void**) {
    wire_reset();
    Endpoint rx;
    Message got;
    const uint16_t seqs[] = {100, 101, 101, 104, 103, 105, 0xFFFF};
    const RxEvent want[] = {RxEvent::kMessage, RxEvent::kMessage, RxEvent::kRepeat, RxEvent::kMessage,
                            RxEvent::kRepeat, RxEvent::kMessage, RxEvent::kRepeat};
    for (uint16_t s : seqs) put_frame(sensor(s), s);
    for (std::size_t i = 0; i < sizeof seqs / sizeof seqs[0]; ++i)
        assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(want[i]));
    assert_int_equal(rx.rx_seq().gaps(), 1);
    assert_int_equal(rx.rx_seq().lost(), 2);        // 102 and 103 missing at the time
    assert_int_equal(rx.rx_seq().duplicates(), 1);  // 101 again
    assert_int_equal(rx.rx_seq().stale(), 2);       // 103 after 104, 0xFFFF after 105
    assert_int_equal(rx.counters().rx_messages, 4);
    // Wrap-around is in order; a HELLO restarts the numbering.
    put_frame(sensor(1), 106);
    put_frame(make(MsgType::kHello), 7);
    put_frame(sensor(2), 8);
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kMessage));
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kMessage));
    assert_int_equal(static_cast<int>(rx.seq_event()), static_cast<int>(SeqEvent::kFirst));
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kMessage));
    assert_int_equal(static_cast<int>(rx.seq_event()), static_cast<int>(SeqEvent::kInOrder));
    SeqTracker t;
    t.observe(0xFFFF);
    assert_int_equal(static_cast<int>(t.observe(0)), static_cast<int>(SeqEvent::kInOrder));
    assert_int_equal(static_cast<int>(t.observe(0x8000)), static_cast<int>(SeqEvent::kGap));
    assert_int_equal(t.lost(), 0x7FFF);
}

void test_rejected_frames_are_counted_and_resynchronised(void**) {
    wire_reset();
    Endpoint rx;
    Message got;
    const uint8_t garbage[] = {0x13, 0x37, 0xFF, 0x01, 0x00};  // COBS code past the end
    wire_put(garbage, sizeof garbage);
    uint8_t buf[kMaxWireFrame];
    Message m = sensor(5);
    m.seq = 42;
    std::size_t n = encode_message(m, buf, sizeof buf);
    buf[3] ^= 0x10;  // corrupt a COBS data byte: bad CRC (or a COBS error)
    wire_put(buf, n);
    FrameHeader h;
    h.version = 9;
    h.type = static_cast<uint8_t>(MsgType::kStart);
    h.seq = 43;
    n = encode_frame(h, nullptr, 0, buf, sizeof buf);
    wire_put(buf, n);
    const uint8_t idle[] = {0x00, 0x00};
    wire_put(idle, 2);
    put_frame(sensor(6), 44);

    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kRejected));
    assert_int_equal(static_cast<int>(rx.rx_error()), static_cast<int>(Error::kCobsCode));
    assert_false(rx.rx_seq_valid());
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kRejected));
    assert_false(rx.rx_seq_valid());
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kRejected));
    assert_int_equal(static_cast<int>(rx.rx_error()), static_cast<int>(Error::kWrongVersion));
    assert_true(rx.rx_seq_valid());
    assert_int_equal(got.seq, 43);  // for the NACK
    assert_int_equal(static_cast<int>(rx.poll(&got)), static_cast<int>(RxEvent::kMessage));
    assert_int_equal(got.sensor.tick, 6);
    assert_int_equal(got.seq, 44);
    const EndpointCounters& c = rx.counters();
    assert_int_equal(c.rx_rejected, 3);
    assert_int_equal(c.rx_cobs + c.rx_bad_crc, 2);
    assert_int_equal(c.rx_wrong_version, 1);
    assert_int_equal(c.rx_empty, 2);
    assert_int_equal(c.rx_messages, 1);
    std::printf("# rejected %u (cobs %u, crc %u, version %u), empty %u, delivered %u\n", c.rx_rejected, c.rx_cobs,
                c.rx_bad_crc, c.rx_wrong_version, c.rx_empty, c.rx_messages);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_messages_cross_chunked_reads_and_partial_writes),
        cmocka_unit_test(test_link_refusing_bytes_counts_tx_failure),
        cmocka_unit_test(test_core_without_the_hal_link),
        cmocka_unit_test(test_sequence_gaps_duplicates_stale_and_hello_resync),
        cmocka_unit_test(test_rejected_frames_are_counted_and_resynchronised),
    };
    return cmocka_run_group_tests_name("proto endpoint", tests, nullptr, nullptr);
}
