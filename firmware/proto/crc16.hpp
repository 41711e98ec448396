// CRC-16/IBM-3740 (also known as CRC-16/CCITT-FALSE): width 16, poly 0x1021,
// init 0xFFFF, no input/output reflection, xorout 0x0000, check 0x29B1
// ("123456789"). Nibble-wise with a 16-entry table (32 bytes of flash, two
// lookups per byte): a middle ground between bitwise and a 512-byte table.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauq::proto {

constexpr uint16_t kCrc16Init = 0xFFFF;

namespace detail {
// kCrc16Nibble[n] = CRC register change of shifting nibble n out of the top.
constexpr uint16_t kCrc16Nibble[16] = {
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
    0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
};
}  // namespace detail

// Feeds one byte into a running CRC (start from kCrc16Init).
constexpr uint16_t crc16_update(uint16_t crc, uint8_t byte) {
    crc = static_cast<uint16_t>((crc << 4) ^ detail::kCrc16Nibble[((crc >> 12) ^ (byte >> 4)) & 0xF]);
    crc = static_cast<uint16_t>((crc << 4) ^ detail::kCrc16Nibble[((crc >> 12) ^ byte) & 0xF]);
    return crc;
}

constexpr uint16_t crc16(const uint8_t* data, std::size_t len, uint16_t crc = kCrc16Init) {
    for (std::size_t i = 0; i < len; ++i) crc = crc16_update(crc, data[i]);
    return crc;
}

}  // namespace tauq::proto
