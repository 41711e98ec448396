// The MPS2 AN385's vector table: its watchdog on NMI, 32 external interrupts,
// of which only UART0's receive interrupt is used (a wake-up: the board's
// peripherals are polled).
#include "cortex-m/vector_table.hpp"

#include "uart0_wakeup.hpp"
#include "uart_cmsdk.hpp"
#include "watchdog.hpp"

namespace {

constexpr unsigned kIrqCount = 32;

}  // namespace

// The core reads SP and PC from here at reset (linker.ld puts it at 0).
__attribute__((section(".isr_vector"), used))
constexpr tauq::hal::cortex_m::VectorTable<kIrqCount> g_vector_table = [] {
    auto t = tauq::hal::cortex_m::default_vector_table<kIrqCount>();
    t.exceptions[tauq::hal::cortex_m::kNmi - 1] = NMI_Handler;  // the watchdog (watchdog.cpp)
    t.irqs[tauq::hal::mps2::kUart0RxIrq] = Uart0Rx_Handler;  // free-running: ends the idle sleep
    return t;
}();
