// CRC-16/IBM-3740 of the wire protocol: the catalogue check value, hand
// vectors (computed bit by bit, independently of the lookup table), the
// incremental form, and the zero residue of a non-reflected CRC.
#include <cstdio>
#include <cstring>

#include "proto/crc16.hpp"
#include "support/cmocka.hpp"

namespace {

using tauq::proto::crc16;
using tauq::proto::crc16_update;
using tauq::proto::kCrc16Init;

constexpr uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
static_assert(crc16(kCheck, sizeof kCheck) == 0x29B1, "catalogue check value at compile time");

void test_check_value(void**) {
    assert_int_equal(crc16(kCheck, sizeof kCheck), 0x29B1);
    std::printf("# CRC-16/IBM-3740(\"123456789\") = 0x%04X (catalogue 0x29B1)\n", crc16(kCheck, sizeof kCheck));
}

void test_hand_vectors(void**) {
    assert_int_equal(crc16(nullptr, 0), 0xFFFF);  // the init value
    const uint8_t a[] = {'A'};
    assert_int_equal(crc16(a, 1), 0xB915);
    uint8_t ramp[256];
    for (int i = 0; i < 256; ++i) ramp[i] = static_cast<uint8_t>(i);
    assert_int_equal(crc16(ramp, sizeof ramp), 0x3FBD);
    const uint8_t zeros[8] = {};
    assert_int_equal(crc16(zeros, sizeof zeros), 0x313E);
    const uint8_t ones[4] = {0xFF, 0xFF, 0xFF, 0xFF};
    assert_int_equal(crc16(ones, sizeof ones), 0x1D0F);
}

void test_incremental_matches_one_shot(void**) {
    uint16_t c = kCrc16Init;
    for (uint8_t b : kCheck) c = crc16_update(c, b);
    assert_int_equal(c, 0x29B1);
    assert_int_equal(crc16(kCheck + 4, 5, crc16(kCheck, 4)), 0x29B1);
}

void test_zero_residue_and_single_bit_errors(void**) {
    // data ‖ CRC (big-endian) has CRC 0 for a non-reflected CRC with xorout 0.
    uint8_t buf[sizeof kCheck + 2];
    std::memcpy(buf, kCheck, sizeof kCheck);
    buf[9] = 0x29;
    buf[10] = 0xB1;
    assert_int_equal(crc16(buf, sizeof buf), 0);
    // Every single-bit error in the message is detected.
    int detected = 0;
    for (unsigned bit = 0; bit < 8 * sizeof kCheck; ++bit) {
        buf[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
        detected += crc16(buf, sizeof buf) != 0;
        buf[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    }
    assert_int_equal(detected, 8 * sizeof kCheck);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_check_value),
        cmocka_unit_test(test_hand_vectors),
        cmocka_unit_test(test_incremental_matches_one_shot),
        cmocka_unit_test(test_zero_residue_and_single_bit_errors),
    };
    return cmocka_run_group_tests_name("proto CRC-16/IBM-3740", tests, nullptr, nullptr);
}
