// Vector table and reset code for the MPS2 AN385 (Cortex-M3).
#include <cstdint>

#include "fault.hpp"
#include "semihosting.hpp"
#include "idle.hpp"
#include "systick.hpp"
#include "watchdog.hpp"

// Provided by linker.ld.
extern "C" {
extern uint32_t _estack;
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

using Handler = void (*)();

// AN385 wires 32 external interrupts into the NVIC.
constexpr unsigned kIrqCount = 32;

struct VectorTable {
    const void* initial_sp;
    Handler exceptions[15];  // exceptions 1 (Reset) .. 15 (SysTick)
    Handler irqs[kIrqCount];
};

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

// The core reads SP and PC from here at reset (linker.ld puts it at 0).
__attribute__((section(".isr_vector"), used))
const VectorTable g_vector_table = {
    &_estack,
    {
        Reset_Handler,
        NMI_Handler,      // the watchdog (watchdog.cpp)
        Default_Handler,  // HardFault
        Default_Handler,  // MemManage
        Default_Handler,  // BusFault
        Default_Handler,  // UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Default_Handler,  // SVCall
        Default_Handler,  // DebugMonitor
        nullptr,
        Default_Handler,  // PendSV
        SysTick_Handler,
    },
    {
        Uart0Rx_Handler /* IRQ 0: UART0 RX (idle.hpp) */, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
        Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    },
};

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
    tauq::hal::mps2::semihosting::exit(application_main());
}
