// The NVIC's interrupt set-enable registers (ARMv7-M ARM, B3.4.4): one bit per IRQ.
#pragma once

#include <cstdint>

namespace tauq::hal::cortex_m::nvic {

inline void enable_irq(unsigned irq) {
    *reinterpret_cast<volatile uint32_t*>(0xE000E100u + 4u * (irq / 32u)) = 1u << (irq % 32u);
}

}  // namespace tauq::hal::cortex_m::nvic
