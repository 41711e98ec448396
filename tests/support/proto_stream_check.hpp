// The decoder invariants that fuzzing checks, shared by the in-test fuzz loop
// (tests/unit/test_proto_fuzz.cpp) and the libFuzzer harness
// (tests/fuzz/fuzz_frame.cpp): a byte stream goes through the streaming COBS
// decoder (its buffer between guard bytes) and the frame/message decode;
// - nothing is written past the receive buffer (guards, and ASan),
// - a decoded frame is never longer than kMaxRawFrame,
// - every accepted message re-encodes to exactly the bytes it came from
//   (no two wire spellings for one message, no accept-invalid).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "proto/messages.hpp"

namespace tauq::test {

struct StreamStats {
    unsigned long frames = 0;    // frames that reached decode_message
    unsigned long accepted = 0;  // ... and were accepted
    unsigned long rejected[256] = {};  // by Error code (COBS and frame/message)
    unsigned long empty = 0;
};

// Returns nullptr if every invariant held, else a description of the first violation.
inline const char* check_stream(const uint8_t* data, std::size_t n, StreamStats* stats,
                                proto::Message* last = nullptr) {
    using namespace tauq::proto;
    constexpr std::size_t kGuard = 16;
    constexpr uint8_t kGuardByte = 0xA5;
    uint8_t mem[kGuard + kMaxRawFrame + kGuard];
    std::memset(mem, kGuardByte, sizeof mem);
    uint8_t* buf = mem + kGuard;
    CobsDecoder dec(buf, kMaxRawFrame);
    std::size_t seg_start = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const CobsDecoder::Event ev = dec.push(data[i]);
        if (ev == CobsDecoder::Event::kNone) continue;
        const std::size_t seg = seg_start;
        seg_start = i + 1;
        if (ev == CobsDecoder::Event::kEmpty) {
            ++stats->empty;
            continue;
        }
        if (ev == CobsDecoder::Event::kError) {
            ++stats->rejected[static_cast<uint8_t>(dec.error())];
            continue;
        }
        if (dec.size() > kMaxRawFrame) return "decoded frame longer than the buffer";
        ++stats->frames;
        Message m;
        const Error e = decode_message(dec.frame(), dec.size(), &m);
        if (e != Error::kNone) {
            ++stats->rejected[static_cast<uint8_t>(e)];
            continue;
        }
        ++stats->accepted;
        uint8_t again[kMaxWireFrame];
        const std::size_t k = encode_message(m, again, sizeof again);
        if (k != i + 1 - seg || std::memcmp(again, data + seg, k) != 0)
            return "accepted frame re-encodes differently";
        if (last) *last = m;
    }
    for (std::size_t g = 0; g < kGuard; ++g)
        if (mem[g] != kGuardByte || mem[kGuard + kMaxRawFrame + g] != kGuardByte) return "guard byte overwritten";
    return nullptr;
}

}  // namespace tauq::test
