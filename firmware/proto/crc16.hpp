// CRC-16/IBM-3740 (also known as CRC-16/CCITT-FALSE): width 16, poly 0x1021,
// init 0xFFFF, no input/output reflection, xorout 0x0000, check 0x29B1
// ("123456789"). Byte-wise with a 256-entry table (512 bytes of flash, built
// at compile time): one lookup per byte. The 16-entry nibble table it
// replaced took two dependent lookups per byte, and the CRC was the largest
// part of a frame's cost (82-byte TELEMETRY: 415 of 765 ns to encode on the
// host).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace tauq::proto {

constexpr uint16_t kCrc16Init = 0xFFFF;
constexpr uint16_t kCrc16Poly = 0x1021;

namespace detail {
// Entry b: the CRC register change of shifting byte b out of its top, bit by bit.
constexpr std::array<uint16_t, 256> crc16_table() {
    std::array<uint16_t, 256> t{};
    for (unsigned b = 0; b < 256; ++b) {
        unsigned crc = b << 8;
        for (int bit = 0; bit < 8; ++bit) crc = (crc & 0x8000u) != 0 ? (crc << 1) ^ kCrc16Poly : crc << 1;
        t[b] = static_cast<uint16_t>(crc);
    }
    return t;
}
inline constexpr std::array<uint16_t, 256> kCrc16Table = crc16_table();
}  // namespace detail

// Feeds one byte into a running CRC (start from kCrc16Init).
constexpr uint16_t crc16_update(uint16_t crc, uint8_t byte) {
    return static_cast<uint16_t>((crc << 8) ^ detail::kCrc16Table[((crc >> 8) ^ byte) & 0xFFu]);
}

constexpr uint16_t crc16(const uint8_t* data, std::size_t len, uint16_t crc = kCrc16Init) {
    for (std::size_t i = 0; i < len; ++i) crc = crc16_update(crc, data[i]);
    return crc;
}

}  // namespace tauq::proto
