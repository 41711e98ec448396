// tauq::hal bound to the MPS2 AN385 board (QEMU mps2-an385).
#include "tauq/hal/hal.hpp"

#include "apb_timer.hpp"
#include "lockstep.hpp"
#include "semihosting.hpp"
#include "systick.hpp"
#include "uart_cmsdk.hpp"
#include "watchdog.hpp"

namespace tauq::hal {

using mps2::kUart0;

void init() {
    kUart0.enable(mps2::kUart0BaudDiv);
    mps2::systick::start();
    mps2::apb_timer::start();
}

uint32_t tick_hz() { return mps2::systick::kTickHz; }

uint32_t now_ticks() { return mps2::systick::ticks(); }

namespace {
// The lockstep mailbox (lockstep.hpp, tauq/hal/lockstep_mailbox.hpp).
LockstepMailbox g_lockstep;
}  // namespace

void mps2::lockstep::serve(unsigned joints) { g_lockstep.serve(joints); }
void mps2::lockstep::deliver(const int32_t* counts, const int32_t* rates, unsigned n, bool valid) {
    g_lockstep.deliver(counts, rates, n, valid);
}
mps2::lockstep::Actuation mps2::lockstep::actuation() { return g_lockstep.actuation(); }

// Joints served: those of the lockstep plant (0 for the self-test image).
unsigned joint_count() { return g_lockstep.joints(); }
Status read_encoders(int32_t* counts, unsigned n) { return g_lockstep.read_encoders(counts, n); }
Status command_torques(const int32_t* torque_raw, unsigned n) { return g_lockstep.command_torques(torque_raw, n); }
Status read_velocities(int32_t* rate_raw, unsigned n) { return g_lockstep.read_velocities(rate_raw, n); }
void motors_disable() { g_lockstep.motors_disable(); }
void motors_enable() { g_lockstep.motors_enable(); }
void set_brake(bool engaged) { g_lockstep.set_brake(engaged); }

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

void exit(int status) { mps2::semihosting::exit(status); }

}  // namespace tauq::hal
