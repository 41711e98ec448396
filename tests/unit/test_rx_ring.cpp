// The netduino2's receive ring (hal/netduino2/rx_ring.hpp): bytes come out
// in order across the index wrap, a full ring drops and counts what does
// not fit and keeps what it had, a short buffer takes part of what is there,
// and an empty ring gives nothing.
#include <cstdint>

#include "netduino2/rx_ring.hpp"
#include "support/cmocka.hpp"

namespace {

using tauq::hal::netduino2::RxRing;
constexpr uint32_t kSize = RxRing::kSize;

void test_empty_gives_nothing(void**) {
    static RxRing ring;
    uint8_t buf[4] = {0xA5, 0xA5, 0xA5, 0xA5};
    assert_int_equal(ring.pop(buf, sizeof buf), 0);
    assert_int_equal(buf[0], 0xA5);
    assert_int_equal(ring.dropped(), 0);
}

// 5 passes of 300 bytes through a 512-byte ring: the indices wrap twice.
void test_order_across_the_wrap(void**) {
    static RxRing ring;
    uint8_t next_in = 0, next_out = 0;
    for (int pass = 0; pass < 5; ++pass) {
        for (int i = 0; i < 300; ++i) assert_true(ring.push(next_in++));
        uint8_t buf[128];
        std::size_t total = 0, n = 0;
        while ((n = ring.pop(buf, sizeof buf)) > 0) {
            for (std::size_t i = 0; i < n; ++i) assert_int_equal(buf[i], next_out++);
            total += n;
        }
        assert_int_equal(total, 300);
    }
    assert_int_equal(ring.dropped(), 0);
}

void test_full_drops_and_counts(void**) {
    static RxRing ring;
    for (uint32_t i = 0; i < kSize; ++i) assert_true(ring.push(static_cast<uint8_t>(i)));
    assert_false(ring.push(0xEE));
    assert_false(ring.push(0xEF));
    assert_int_equal(ring.dropped(), 2);
    // A short buffer takes the oldest bytes; the space it frees takes new ones.
    uint8_t buf[kSize + 8];
    assert_int_equal(ring.pop(buf, 3), 3);
    assert_int_equal(buf[0], 0);
    assert_int_equal(buf[2], 2);
    assert_true(ring.push(0x77));
    assert_int_equal(ring.pop(buf, sizeof buf), kSize - 3 + 1);
    assert_int_equal(buf[0], 3);
    assert_int_equal(buf[kSize - 4], static_cast<uint8_t>(kSize - 1));
    assert_int_equal(buf[kSize - 3], 0x77);  // the dropped 0xEE/0xEF never appear
    assert_int_equal(ring.dropped(), 2);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty_gives_nothing),
        cmocka_unit_test(test_order_across_the_wrap),
        cmocka_unit_test(test_full_drops_and_counts),
    };
    return cmocka_run_group_tests_name("netduino2 receive ring", tests, nullptr, nullptr);
}
