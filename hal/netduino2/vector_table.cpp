// The netduino2's (STM32F205) vector table: 81 external interrupts (RM0033,
// table 30), of which only USART1's receive interrupt is used.
#include "cortex-m/vector_table.hpp"

#include "usart.hpp"

namespace {

constexpr unsigned kIrqCount = 81;

}  // namespace

// The core reads SP and PC from here at reset: linker.ld puts it at the
// start of flash (0x08000000), which the chip aliases at 0.
__attribute__((section(".isr_vector"), used))
constexpr tauq::hal::cortex_m::VectorTable<kIrqCount> g_vector_table = [] {
    auto t = tauq::hal::cortex_m::default_vector_table<kIrqCount>();
    t.irqs[tauq::hal::netduino2::kUsart1.irq()] = USART1_IRQHandler;
    return t;
}();
