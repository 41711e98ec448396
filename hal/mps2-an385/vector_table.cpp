// The MPS2 AN385's vector table: its watchdog on NMI, 32 external interrupts
// (all unexpected: the board's peripherals are polled).
#include "cortex-m/vector_table.hpp"

#include "watchdog.hpp"

namespace {

constexpr unsigned kIrqCount = 32;

}  // namespace

// The core reads SP and PC from here at reset (linker.ld puts it at 0).
__attribute__((section(".isr_vector"), used))
constexpr tauq::hal::cortex_m::VectorTable<kIrqCount> g_vector_table = [] {
    auto t = tauq::hal::cortex_m::default_vector_table<kIrqCount>();
    t.exceptions[tauq::hal::cortex_m::kNmi - 1] = NMI_Handler;  // the watchdog (watchdog.cpp)
    return t;
}();
