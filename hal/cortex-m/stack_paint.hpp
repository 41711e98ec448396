// Stack painting for the benchmark images: fill the unused stack with a
// pattern at boot, later find the deepest word that was overwritten. The
// stack grows down from _estack (the board's linker.ld); painting stops 256 bytes below
// the caller's frame so it never touches live data.
#pragma once

#include <cstdint>

namespace tauq::hal::cortex_m::stack_paint {

// The region painted and searched: this many bytes below _estack.
constexpr uint32_t kSpanBytes = 32 * 1024;

void paint();
// Bytes of stack ever used since paint() (within kSpanBytes).
uint32_t high_water_bytes();

}  // namespace tauq::hal::cortex_m::stack_paint
