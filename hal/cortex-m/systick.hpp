// The Cortex-M SysTick timer: a board's 1 kHz control tick, and on a board
// without another usable timer (netduino2) its clock for timing code too.
#pragma once

#include <cstdint>

namespace tauq::hal::cortex_m::systick {

constexpr uint32_t kTickHz = 1'000u;

// Resets the tick counter and starts the periodic interrupt, one every
// `counts_per_tick` processor clock counts (CLKSOURCE=1; <= 2^24).
void start(uint32_t counts_per_tick);
// Interrupts since start().
uint32_t ticks();

// Raw counter: counts down from reload() to 0, then reloads.
uint32_t current();
// The counter's period is reload() + 1 counts.
uint32_t reload();

// Processor clock counts since start(), modulo 2^32: ticks() periods plus
// the current one's progress, read consistently (a wrap whose interrupt has
// not run yet is counted through the pending bit). The difference of two
// values is the time between them for any interval below 2^32 counts.
uint32_t counts();

// Counts elapsed between two current() samples taken less than one period
// apart (handles one reload in between).
constexpr uint32_t elapsed(uint32_t earlier, uint32_t later, uint32_t reload_value) {
    return earlier >= later ? earlier - later : earlier + (reload_value + 1u) - later;
}

}  // namespace tauq::hal::cortex_m::systick

// Vector-table entry (each board's vector_table.cpp).
extern "C" void SysTick_Handler();
