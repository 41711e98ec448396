// The netduino2's (STM32F205RF) clocks.
#pragma once

#include <cstdint>

namespace tauq::hal::netduino2 {

// The core clock, which SysTick counts (CLKSOURCE=1). QEMU models the chip
// after its clock tree is set up (HCLK 120 MHz) and has no RCC: the QEMU
// build never programs one. A real board must first start the HSE and the
// PLL (docs/hil.md, "The netduino2 board"). Under `-icount shift=S` one
// instruction takes 2^S ns, so one count is 25 / (3 * 2^S) instructions.
constexpr uint32_t kCoreClockHz = 120'000'000u;

}  // namespace tauq::hal::netduino2
