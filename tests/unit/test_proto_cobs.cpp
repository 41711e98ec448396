// COBS of the wire protocol: the Wikipedia example vectors, round trips on
// edge cases (empty, all zeros, runs of 253..256 non-zero bytes with and
// without zeros), and the streaming decoder on malformed input: overrun, a
// code past the end, a zero inside, the non-canonical spelling, and
// resynchronisation at the next 0x00. Guard bytes prove nothing is written
// past the receive buffer.
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "proto/cobs.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq::proto;
using Event = CobsDecoder::Event;

constexpr std::size_t kBig = 1024;

// Feeds `enc` (no delimiter) and a 0x00 to a fresh decoder; returns the final event.
Event stream_decode(const uint8_t* enc, std::size_t n, uint8_t* out, std::size_t cap, std::size_t* len,
                    Error* err) {
    CobsDecoder dec(out, cap);
    for (std::size_t i = 0; i < n; ++i) assert_int_equal(static_cast<int>(dec.push(enc[i])), static_cast<int>(Event::kNone));
    const Event ev = dec.push(0);
    *len = dec.size();
    *err = dec.error();
    return ev;
}

// Encode, check length bound and absence of 0x00, decode both ways, compare.
void round_trip(const uint8_t* data, std::size_t n) {
    uint8_t enc[kBig], dec[kBig];
    const std::size_t m = cobs_encode(data, n, enc, sizeof enc);
    assert_true(m >= 1 && m <= cobs_max_encoded(n));
    assert_null(std::memchr(enc, 0, m));
    std::size_t len = 0;
    assert_int_equal(static_cast<int>(cobs_decode(enc, m, dec, sizeof dec, &len)), 0);
    assert_int_equal(len, n);
    if (n) assert_memory_equal(dec, data, n);
    Error err;
    assert_int_equal(static_cast<int>(stream_decode(enc, m, dec, n, &len, &err)), static_cast<int>(Event::kFrame));
    assert_int_equal(len, n);
    if (n) assert_memory_equal(dec, data, n);
    // Exactly as large as needed: one byte less overruns (except for empty data).
    if (n) {
        assert_int_equal(static_cast<int>(stream_decode(enc, m, dec, n - 1, &len, &err)), static_cast<int>(Event::kError));
        assert_int_equal(static_cast<int>(err), static_cast<int>(Error::kOverrun));
    }
}

void expect_encoding(const uint8_t* data, std::size_t n, const uint8_t* want, std::size_t m) {
    uint8_t enc[kBig];
    assert_int_equal(cobs_encode(data, n, enc, sizeof enc), m);
    assert_memory_equal(enc, want, m);
    round_trip(data, n);
}

void test_wikipedia_short_examples(void**) {
    const uint8_t d1[] = {0x00}, e1[] = {0x01, 0x01};
    const uint8_t d2[] = {0x00, 0x00}, e2[] = {0x01, 0x01, 0x01};
    const uint8_t d3[] = {0x00, 0x11, 0x00}, e3[] = {0x01, 0x02, 0x11, 0x01};
    const uint8_t d4[] = {0x11, 0x22, 0x00, 0x33}, e4[] = {0x03, 0x11, 0x22, 0x02, 0x33};
    const uint8_t d5[] = {0x11, 0x22, 0x33, 0x44}, e5[] = {0x05, 0x11, 0x22, 0x33, 0x44};
    const uint8_t d6[] = {0x11, 0x00, 0x00, 0x00}, e6[] = {0x02, 0x11, 0x01, 0x01, 0x01};
    expect_encoding(d1, sizeof d1, e1, sizeof e1);
    expect_encoding(d2, sizeof d2, e2, sizeof e2);
    expect_encoding(d3, sizeof d3, e3, sizeof e3);
    expect_encoding(d4, sizeof d4, e4, sizeof e4);
    expect_encoding(d5, sizeof d5, e5, sizeof e5);
    expect_encoding(d6, sizeof d6, e6, sizeof e6);
}

// Wikipedia examples 7-11: ramps around the 254-byte block boundary, each
// spelled as prefix bytes, a ramp first, first+1, ..., and suffix bytes.
struct RampSpec {
    uint8_t pre[2], npre;
    int first, n;
    uint8_t post[2], npost;
};

std::size_t build(const RampSpec& s, uint8_t* out) {
    std::size_t k = 0;
    for (int i = 0; i < s.npre; ++i) out[k++] = s.pre[i];
    for (int i = 0; i < s.n; ++i) out[k++] = static_cast<uint8_t>(s.first + i);
    for (int i = 0; i < s.npost; ++i) out[k++] = s.post[i];
    return k;
}

void test_wikipedia_long_examples(void**) {
    const RampSpec cases[][2] = {
        {{{}, 0, 1, 254, {}, 0}, {{0xFF}, 1, 1, 254, {}, 0}},                   // 7: 01..FE
        {{{0x00}, 1, 1, 254, {}, 0}, {{0x01, 0xFF}, 2, 1, 254, {}, 0}},         // 8: 00 01..FE
        {{{}, 0, 1, 255, {}, 0}, {{0xFF}, 1, 1, 254, {0x02, 0xFF}, 2}},         // 9: 01..FF
        {{{}, 0, 2, 254, {0x00}, 1}, {{0xFF}, 1, 2, 254, {0x01, 0x01}, 2}},     // 10: 02..FF 00
        {{{}, 0, 3, 253, {0x00, 0x01}, 2}, {{0xFE}, 1, 3, 253, {0x02, 0x01}, 2}},  // 11: 03..FF 00 01
    };
    for (const auto& c : cases) {
        uint8_t d[300], e[300];
        const std::size_t n = build(c[0], d), m = build(c[1], e);
        expect_encoding(d, n, e, m);
    }
}

void test_edge_case_round_trips(void**) {
    uint8_t d[600] = {};
    round_trip(d, 0);
    const uint8_t empty_enc[] = {0x01};
    expect_encoding(d, 0, empty_enc, 1);
    std::memset(d, 0, sizeof d);
    for (std::size_t n : {1u, 2u, 253u, 254u, 255u, 256u, 600u}) {  // all zeros: n + 1 bytes of 0x01
        uint8_t enc[kBig];
        assert_int_equal(cobs_encode(d, n, enc, sizeof enc), n + 1);
        round_trip(d, n);
    }
    int cases = 0;
    for (std::size_t run : {253u, 254u, 255u, 256u, 508u, 509u}) {
        for (int zeros = 0; zeros < 8; ++zeros) {  // bit 0: leading zero, 1: middle, 2: trailing
            std::size_t n = 0;
            if (zeros & 1) d[n++] = 0;
            for (std::size_t i = 0; i < run; ++i) {
                d[n++] = static_cast<uint8_t>(1 + i % 255);
                if ((zeros & 2) && i == run / 2) d[n++] = 0;
            }
            if (zeros & 4) d[n++] = 0;
            round_trip(d, n);
            ++cases;
        }
    }
    std::printf("# %d run/zero-placement round trips (runs 253..256, 508, 509)\n", cases);
}

void test_encoder_refuses_small_buffer(void**) {
    uint8_t d[300], enc[301];
    std::memset(d, 0x55, sizeof d);
    assert_int_equal(cobs_encode(d, 300, enc, 301), 0);  // needs 302
    assert_int_equal(cobs_encode(d, 300, enc, 0), 0);
    uint8_t big[302 + 1];
    big[302] = 0xA5;
    assert_int_equal(cobs_encode(d, 300, big, 302), 302);
    assert_int_equal(big[302], 0xA5);
}

void test_malformed_inputs(void**) {
    uint8_t out[16];
    std::size_t len;
    Error err;
    const uint8_t past_end[] = {0x05, 0x11, 0x22};  // promises 4 bytes, has 2
    assert_int_equal(static_cast<int>(stream_decode(past_end, 3, out, sizeof out, &len, &err)), static_cast<int>(Event::kError));
    assert_int_equal(static_cast<int>(err), static_cast<int>(Error::kCobsCode));
    assert_int_equal(static_cast<int>(cobs_decode(past_end, 3, out, sizeof out, &len)), static_cast<int>(Error::kCobsCode));
    const uint8_t zero_inside[] = {0x03, 0x11, 0x00, 0x22};
    assert_int_equal(static_cast<int>(cobs_decode(zero_inside, 4, out, sizeof out, &len)), static_cast<int>(Error::kCobsZero));
    assert_int_equal(static_cast<int>(cobs_decode(zero_inside, 0, out, sizeof out, &len)), static_cast<int>(Error::kTruncated));
    // FF block then an empty final block: decodes to the same bytes as the
    // canonical FF block alone, so it is refused.
    uint8_t nc[256];
    nc[0] = 0xFF;
    for (int i = 1; i < 255; ++i) nc[i] = static_cast<uint8_t>(i);
    nc[255] = 0x01;
    uint8_t big[300];
    assert_int_equal(static_cast<int>(stream_decode(nc, 256, big, sizeof big, &len, &err)), static_cast<int>(Event::kError));
    assert_int_equal(static_cast<int>(err), static_cast<int>(Error::kNonCanonical));
    // ... but FF block, 01, 01 is the canonical encoding of 254 bytes + 0x00.
    uint8_t ok[257];
    std::memcpy(ok, nc, 256);
    ok[256] = 0x01;
    assert_int_equal(static_cast<int>(stream_decode(ok, 257, big, sizeof big, &len, &err)), static_cast<int>(Event::kFrame));
    assert_int_equal(len, 255);
    assert_int_equal(big[254], 0);
}

void test_resynchronises_and_guards_buffer(void**) {
    uint8_t mem[8 + 4];
    std::memset(mem, 0xA5, sizeof mem);
    CobsDecoder dec(mem, 8);
    auto feed = [&](const uint8_t* b, std::size_t n) {
        Event last = Event::kNone;
        for (std::size_t i = 0; i < n; ++i) {
            const Event ev = dec.push(b[i]);
            if (i + 1 < n) assert_int_equal(static_cast<int>(ev), static_cast<int>(Event::kNone));
            last = ev;
        }
        return last;
    };
    const uint8_t idle[] = {0x00};
    assert_int_equal(static_cast<int>(feed(idle, 1)), static_cast<int>(Event::kEmpty));
    // 20 non-zero bytes of garbage: overruns the 8-byte buffer.
    uint8_t garbage[21];
    for (int i = 0; i < 20; ++i) garbage[i] = static_cast<uint8_t>(0x20 + i);
    garbage[0] = 0x15;  // code: 20 data bytes
    garbage[20] = 0x00;
    assert_int_equal(static_cast<int>(feed(garbage, 21)), static_cast<int>(Event::kError));
    assert_int_equal(static_cast<int>(dec.error()), static_cast<int>(Error::kOverrun));
    for (int i = 8; i < 12; ++i) assert_int_equal(mem[i], 0xA5);
    // A cut frame (code past end) and then a good one, back to back.
    const uint8_t stream[] = {0x05, 0x01, 0x00, 0x03, 0x11, 0x22, 0x02, 0x33, 0x00};
    assert_int_equal(static_cast<int>(feed(stream, 3)), static_cast<int>(Event::kError));
    assert_int_equal(static_cast<int>(dec.error()), static_cast<int>(Error::kCobsCode));
    assert_int_equal(static_cast<int>(feed(stream + 3, 6)), static_cast<int>(Event::kFrame));
    const uint8_t want[] = {0x11, 0x22, 0x00, 0x33};
    assert_int_equal(dec.size(), 4);
    assert_memory_equal(dec.frame(), want, 4);
    assert_int_equal(static_cast<int>(dec.error()), 0);
    // Exactly 8 bytes fit; 9 overrun; the next frame after that is fine again.
    const uint8_t eight[] = {0x09, 1, 2, 3, 4, 5, 6, 7, 8, 0x00};
    assert_int_equal(static_cast<int>(feed(eight, 10)), static_cast<int>(Event::kFrame));
    const uint8_t nine[] = {0x0A, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0x00};
    assert_int_equal(static_cast<int>(feed(nine, 11)), static_cast<int>(Event::kError));
    assert_int_equal(static_cast<int>(dec.error()), static_cast<int>(Error::kOverrun));
    assert_int_equal(static_cast<int>(feed(eight, 10)), static_cast<int>(Event::kFrame));
    for (int i = 8; i < 12; ++i) assert_int_equal(mem[i], 0xA5);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wikipedia_short_examples),
        cmocka_unit_test(test_wikipedia_long_examples),
        cmocka_unit_test(test_edge_case_round_trips),
        cmocka_unit_test(test_encoder_refuses_small_buffer),
        cmocka_unit_test(test_malformed_inputs),
        cmocka_unit_test(test_resynchronises_and_guards_buffer),
    };
    return cmocka_run_group_tests_name("proto COBS", tests, nullptr, nullptr);
}
