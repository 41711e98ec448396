#include "systick.hpp"

#include <atomic>

namespace tauq::hal::cortex_m::systick {

namespace {

// System Control Space registers (ARMv7-M ARM, B3.3, B3.2.4).
volatile uint32_t& reg(uintptr_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);
}
constexpr uintptr_t kCsr = 0xE000E010u;  // control and status
constexpr uintptr_t kRvr = 0xE000E014u;  // reload value
constexpr uintptr_t kCvr = 0xE000E018u;  // current value
constexpr uintptr_t kIcsr = 0xE000ED04u;  // interrupt control and state
constexpr uint32_t kCsrEnable = 1u << 0;
constexpr uint32_t kCsrTickInt = 1u << 1;
constexpr uint32_t kCsrClkSourceCpu = 1u << 2;
constexpr uint32_t kIcsrPendStSet = 1u << 26;  // SysTick pending

// Written only by the interrupt; aligned 32-bit loads and stores are single
// instructions on the M3, so relaxed atomics cost nothing.
std::atomic<uint32_t> g_ticks{0};

}  // namespace

void start(uint32_t counts_per_tick) {
    reg(kCsr) = 0;
    g_ticks.store(0, std::memory_order_relaxed);
    reg(kRvr) = counts_per_tick - 1u;
    reg(kCvr) = 0;  // any write clears the counter, so the first period is full
    reg(kCsr) = kCsrEnable | kCsrTickInt | kCsrClkSourceCpu;
}

uint32_t ticks() { return g_ticks.load(std::memory_order_relaxed); }

uint32_t current() { return reg(kCvr); }

uint32_t reload() { return reg(kRvr); }

uint32_t counts() {
    const uint32_t period = reg(kRvr) + 1u;
    for (;;) {
        const uint32_t t = ticks();
        const uint32_t before = reg(kCvr);
        const bool pending = (reg(kIcsr) & kIcsrPendStSet) != 0;
        const uint32_t after = reg(kCvr);
        if (ticks() != t) continue;  // the interrupt ran in between: read again
        // Not pending: no wrap since t was counted, so `before` belongs to
        // period t. Pending: the counter wrapped (before or after `before`
        // was read) and `after`, read later, belongs to period t + 1.
        if (!pending) return t * period + (period - 1u - before);
        return (t + 1u) * period + (period - 1u - after);
    }
}

}  // namespace tauq::hal::cortex_m::systick

extern "C" void SysTick_Handler() {
    using tauq::hal::cortex_m::systick::g_ticks;
    // Single writer, so load+store needs no read-modify-write loop.
    g_ticks.store(g_ticks.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
}
