// The MPS2 AN385's clocks as QEMU models them.
#pragma once

#include <cstdint>

namespace tauq::hal::mps2 {

// The core (SysTick with CLKSOURCE=1) and the APB peripherals run at 25 MHz;
// SysTick's separate 1 MHz reference clock is not used. Under `-icount
// shift=S` one instruction takes 2^S ns, so one count is 40 / 2^S instructions.
constexpr uint32_t kCoreClockHz = 25'000'000u;

}  // namespace tauq::hal::mps2
