// Sticky status flags of the fixed-point library: set by any operation that
// saturated, divided by zero or left its domain; cleared only on request, so a
// test (or the supervisor) can ask "did anything overflow since I last looked?".
#pragma once

#include <cstdint>

namespace tauq::fx {

enum StatusFlag : uint32_t {
    kSaturated = 1u << 0,  // a result did not fit and was clamped
    kDivByZero = 1u << 1,  // x / 0: result saturated by the sign of x
    kDomain = 1u << 2,     // e.g. sqrt of a negative number: result 0
};

// One flag word for the whole program (the firmware is single-threaded).
inline uint32_t g_status = 0;

inline uint32_t status() { return g_status; }
inline void clear_status() { g_status = 0; }
inline void raise(uint32_t flags) { g_status |= flags; }

}  // namespace tauq::fx
