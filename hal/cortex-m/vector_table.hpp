// The Cortex-M vector table. Each board's vector_table.cpp builds one with
// default_vector_table<its IRQ count>(), sets its own handlers and places it
// in .isr_vector (sections.ld puts that first in flash, where the core
// fetches SP and PC at reset).
#pragma once

#include <cstdint>

#include "fault.hpp"
#include "systick.hpp"

extern "C" {
extern uint32_t _estack;            // the board's linker.ld
[[noreturn]] void Reset_Handler();  // reset.cpp
}

namespace tauq::hal::cortex_m {

using Handler = void (*)();

template <unsigned IrqCount>
struct VectorTable {
    const void* initial_sp;
    Handler exceptions[15];  // exceptions 1 (Reset) .. 15 (SysTick): exceptions[number - 1]
    Handler irqs[IrqCount];
};

// Exception numbers (ARMv7-M ARM, B1.5.2).
constexpr unsigned kNmi = 2;

// Reset_Handler, SysTick_Handler, Default_Handler for every fault, NMI,
// SVCall, DebugMonitor, PendSV and IRQ; the reserved entries null.
template <unsigned IrqCount>
constexpr VectorTable<IrqCount> default_vector_table() {
    VectorTable<IrqCount> t{};
    t.initial_sp = &_estack;
    for (Handler& h : t.exceptions) h = Default_Handler;
    t.exceptions[0] = Reset_Handler;
    constexpr unsigned kReserved[] = {7, 8, 9, 10, 13};
    for (unsigned number : kReserved) t.exceptions[number - 1] = nullptr;
    t.exceptions[14] = SysTick_Handler;
    for (Handler& h : t.irqs) h = Default_Handler;
    return t;
}

}  // namespace tauq::hal::cortex_m
