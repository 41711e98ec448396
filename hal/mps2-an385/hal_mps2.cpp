// tauq::hal bound to the MPS2 AN385 board (QEMU mps2-an385); the encoder,
// motor and brake calls are the shared lockstep ones (cortex-m/lockstep_hal.cpp).
#include "tauq/hal/hal.hpp"

#include "apb_timer.hpp"
#include "clock.hpp"
#include "cortex-m/semihosting.hpp"
#include "cortex-m/systick.hpp"
#include "uart_cmsdk.hpp"
#include "watchdog.hpp"

namespace tauq::hal {

using mps2::kUart0;

void init() {
    kUart0.enable(mps2::kUart0BaudDiv);
    cortex_m::systick::start(mps2::kCoreClockHz / cortex_m::systick::kTickHz);
    mps2::apb_timer::start();
}

uint32_t tick_hz() { return cortex_m::systick::kTickHz; }

uint32_t now_ticks() { return cortex_m::systick::ticks(); }

// Reloads the board's watchdog once a program has armed it (watchdog.hpp).
void watchdog_kick() { mps2::watchdog::kick(); }

// No e-stop input is wired on this board.
bool estop_active() { return false; }

std::size_t link_read(uint8_t* buf, std::size_t cap) {
    if (buf == nullptr) {
        return 0;
    }
    std::size_t n = 0;
    while (n < cap && kUart0.getc(buf[n])) {
        ++n;
    }
    return n;
}

std::size_t link_write(const uint8_t* data, std::size_t len) {
    if (data == nullptr) {
        return 0;
    }
    for (std::size_t i = 0; i < len; ++i) {
        kUart0.putc(data[i]);
    }
    return len;
}

void exit(int status) { cortex_m::semihosting::exit(status); }

}  // namespace tauq::hal
