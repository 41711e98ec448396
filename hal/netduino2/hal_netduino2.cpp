// tauq::hal bound to the netduino2 board (STM32F205, QEMU netduino2); the
// encoder, motor and brake calls are the shared lockstep ones
// (cortex-m/lockstep_hal.cpp).
//
// The QEMU build touches only what QEMU 7.2 models: the core (SysTick,
// NVIC, SCB) and USART1. RCC, GPIO, FLASH, DMA and the watchdogs are not
// modelled there (Debian's 7.2.22 drops the writes and reads 0, so a wait
// for PLL-ready would spin forever; the issue saw bus faults), so clock, pin
// and watchdog set-up are left to a real board's start-up (docs/hil.md).
#include "tauq/hal/hal.hpp"

#include "clock.hpp"
#include "cortex-m/semihosting.hpp"
#include "cortex-m/systick.hpp"
#include "usart.hpp"

namespace tauq::hal {

using netduino2::kUsart1;

void init() {
    kUsart1.enable(netduino2::kUsart1Brr);
    kUsart1.enable_rx_interrupt();
    cortex_m::systick::start(netduino2::kCoreClockHz / cortex_m::systick::kTickHz);
    // "Listening": QEMU's USART drops what arrives before the receiver is
    // enabled, so a host waits for this byte before it sends (and a peer's
    // frame decoder ignores a lone delimiter).
    kUsart1.putc(netduino2::kReadyByte);
}

uint32_t tick_hz() { return cortex_m::systick::kTickHz; }

uint32_t now_ticks() { return cortex_m::systick::ticks(); }

// The independent watchdog is not modelled by QEMU (docs/hil.md): nothing to kick.
void watchdog_kick() {}

// No e-stop input is wired on this board.
bool estop_active() { return false; }

std::size_t link_read(uint8_t* buf, std::size_t cap) {
    if (buf == nullptr) {
        return 0;
    }
    return netduino2::usart1_rx().pop(buf, cap);
}

std::size_t link_write(const uint8_t* data, std::size_t len) {
    if (data == nullptr) {
        return 0;
    }
    for (std::size_t i = 0; i < len; ++i) {
        kUsart1.putc(data[i]);
    }
    return len;
}

void exit(int status) { cortex_m::semihosting::exit(status); }

}  // namespace tauq::hal
