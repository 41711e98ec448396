// Reset code for a Cortex-M3 (or M4F) board: copies .data, clears .bss,
// enables the configurable faults and the divide-by-zero trap, runs the
// constructors and main(), and ends the run with main()'s status. Each
// board's vector_table.cpp points the reset vector here.
#include <cstdint>

#include "semihosting.hpp"

// Provided by the board's linker.ld (sections.ld).
extern "C" {
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void Reset_Handler();
}

// The application's main(), reached through its symbol: ISO C++ forbids
// calling ::main, and -Wpedantic would say so.
extern "C" int application_main() __asm__("main");

namespace {

// SCB registers.
volatile uint32_t& scb(uintptr_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);
}
constexpr uintptr_t kCcr = 0xE000ED14u;
constexpr uintptr_t kShcsr = 0xE000ED24u;
constexpr uint32_t kCcrDiv0Trap = 1u << 4;
constexpr uint32_t kShcsrFaultsEnable = (1u << 16) | (1u << 17) | (1u << 18);
constexpr uintptr_t kCpacr = 0xE000ED88u;
constexpr uint32_t kCpacrCp10Cp11Full = 0xFu << 20;

void run(void (**first)(), void (**last)()) {
    for (; first != last; ++first) {
        (*first)();
    }
}

}  // namespace

void Reset_Handler() {
#if defined(__ARM_FP)
    // Hard-float comparison builds (Cortex-M4F on mps2-an386): the FPU is
    // off at reset, and the first FP instruction would fault without this.
    scb(kCpacr) |= kCpacrCp10Cp11Full;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) {
        *dst++ = *src++;
    }
    for (uint32_t* dst = _sbss; dst < _ebss;) {
        *dst++ = 0;
    }
    // Report MemManage/BusFault/UsageFault as themselves rather than as an
    // escalated HardFault, and trap integer division by zero like the host
    // build does (SIGFPE) instead of silently yielding 0.
    scb(kShcsr) |= kShcsrFaultsEnable;
    scb(kCcr) |= kCcrDiv0Trap;

    run(__preinit_array_start, __preinit_array_end);
    run(__init_array_start, __init_array_end);
    tauq::hal::cortex_m::semihosting::exit(application_main());
}
