// The Cortex-M SysTick timer: the board's 1 kHz control tick.
#pragma once

#include <cstdint>

namespace tauq::hal::mps2::systick {

// SysTick counts the processor clock (CLKSOURCE=1). QEMU's mps2 drives the
// core at 25 MHz; its SysTick "reference clock" is a separate 1 MHz and is
// not used. Under `-icount shift=S` one instruction takes 2^S ns of virtual
// time, so one count is 40 / 2^S instructions.
constexpr uint32_t kClockHz = 25'000'000u;
constexpr uint32_t kTickHz = 1'000u;
constexpr uint32_t kCountsPerTick = kClockHz / kTickHz;

// Resets the tick counter and starts the periodic interrupt, at rate_hz
// (a divisor of kClockHz; the free-running control loop sets HELLO's rate).
void start(uint32_t rate_hz = kTickHz);
// Interrupts since start().
uint32_t ticks();

// Raw counter, for benchmarks: counts down from reload() to 0, then reloads.
uint32_t current();
// The counter's period is reload() + 1 counts.
uint32_t reload();

// Counts elapsed between two current() samples taken less than one period
// apart (handles one reload in between).
constexpr uint32_t elapsed(uint32_t earlier, uint32_t later, uint32_t reload_value) {
    return earlier >= later ? earlier - later : earlier + (reload_value + 1u) - later;
}

}  // namespace tauq::hal::mps2::systick

// Vector-table entry (startup.cpp).
extern "C" void SysTick_Handler();
