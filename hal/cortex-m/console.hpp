// The board's diagnostic output for fault reports: its link UART, polled.
// Declared here for the shared fault path (fault.cpp); each board defines
// these three in its own console.cpp (hal/<board>/console.cpp).
#pragma once

#include <cstdint>

namespace tauq::hal::cortex_m::console {

// Makes the UART usable for output. Idempotent: a fault may come before
// hal::init() or after it.
void enable();
// Blocks until the byte is accepted by the transmitter.
void putc(uint8_t byte);
void puts(const char* text);

}  // namespace tauq::hal::cortex_m::console
