// A CMSDK APB timer (Timer0, AN385 at 0x40000000) left free-running as the
// board's clock for timing code: 32 bits down at the 25 MHz peripheral clock,
// wrapping every 171 s, no interrupt. The difference of two count() values
// (modulo 2^32) is the time between them, exactly, for any interval below
// the wrap, whatever interrupts are pending: SysTick's own count needs its
// interrupt to have run, and QEMU may run that handler late.
#pragma once

#include <cstdint>

namespace tauq::hal::mps2::apb_timer {

constexpr uint32_t kClockHz = 25'000'000u;

// Starts Timer0 from 0xFFFFFFFF, reloading there after 0.
void start();
// Counts since start() (modulo 2^32), counting up.
uint32_t count();

}  // namespace tauq::hal::mps2::apb_timer
