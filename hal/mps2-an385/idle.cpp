#include "idle.hpp"

#include "systick.hpp"
#include "uart_cmsdk.hpp"

namespace tauq::hal::mps2::idle {
namespace {
constexpr uintptr_t kNvicIser0 = 0xE000E100u;  // interrupt set-enable, IRQ 0..31
constexpr uint32_t kUart0RxIrq = 0;
}  // namespace

void start() {
    kUart0.enable_rx_interrupt();
    *reinterpret_cast<volatile uint32_t*>(kNvicIser0) = 1u << kUart0RxIrq;
}

void wait(uint32_t seen_ticks) {
    // PRIMASK set: an interrupt that comes after the checks stays pending and
    // ends the WFI at once (WFI wakes on it whatever PRIMASK says).
    __asm volatile("cpsid i" ::: "memory");
    if (!kUart0.rx_ready() && systick::ticks() == seen_ticks) __asm volatile("wfi" ::: "memory");
    __asm volatile("cpsie i" ::: "memory");
}

}  // namespace tauq::hal::mps2::idle

// The byte stays in the UART for the main loop's getc: only the interrupt is cleared.
extern "C" void Uart0Rx_Handler() { tauq::hal::mps2::kUart0.clear_rx_interrupt(); }
