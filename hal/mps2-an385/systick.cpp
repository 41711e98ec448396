#include "systick.hpp"

#include <atomic>

namespace tauq::hal::mps2::systick {

namespace {

// System Control Space registers (ARMv7-M ARM, B3.3).
volatile uint32_t& reg(uintptr_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);
}
constexpr uintptr_t kCsr = 0xE000E010u;  // control and status
constexpr uintptr_t kRvr = 0xE000E014u;  // reload value
constexpr uintptr_t kCvr = 0xE000E018u;  // current value
constexpr uint32_t kCsrEnable = 1u << 0;
constexpr uint32_t kCsrTickInt = 1u << 1;
constexpr uint32_t kCsrClkSourceCpu = 1u << 2;

// Written only by the interrupt; aligned 32-bit loads and stores are single
// instructions on the M3, so relaxed atomics cost nothing.
std::atomic<uint32_t> g_ticks{0};

}  // namespace

void start(uint32_t rate_hz) {
    reg(kCsr) = 0;
    g_ticks.store(0, std::memory_order_relaxed);
    reg(kRvr) = kClockHz / rate_hz - 1u;
    reg(kCvr) = 0;  // any write clears the counter, so the first period is full
    reg(kCsr) = kCsrEnable | kCsrTickInt | kCsrClkSourceCpu;
}

uint32_t ticks() { return g_ticks.load(std::memory_order_relaxed); }

uint32_t current() { return reg(kCvr); }

uint32_t reload() { return reg(kRvr); }

}  // namespace tauq::hal::mps2::systick

extern "C" void SysTick_Handler() {
    using tauq::hal::mps2::systick::g_ticks;
    // Single writer, so load+store needs no read-modify-write loop.
    g_ticks.store(g_ticks.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
}
