// tauq::hal bound to the MPS2 AN385 board (QEMU mps2-an385).
#include "tauq/hal/hal.hpp"

#include "semihosting.hpp"
#include "systick.hpp"
#include "uart_cmsdk.hpp"

namespace tauq::hal {

using mps2::kUart0;

void init() {
    kUart0.enable(mps2::kUart0BaudDiv);
    mps2::systick::start();
}

uint32_t tick_hz() { return mps2::systick::kTickHz; }

uint32_t now_ticks() { return mps2::systick::ticks(); }

// No motors or encoders on this board yet.
unsigned joint_count() { return 0; }

Status read_encoders(int32_t* counts, unsigned n) {
    if (n > joint_count() || (n > 0 && counts == nullptr)) {
        return Status::kBadArgument;
    }
    for (unsigned i = 0; i < n; ++i) counts[i] = 0;  // every count asked for is defined (none today)
    return Status::kOk;
}

Status command_torques(const int32_t* torque_raw, unsigned n) {
    if (n > joint_count() || (n > 0 && torque_raw == nullptr)) {
        return Status::kBadArgument;
    }
    return Status::kOk;
}

// No velocity sensor: rates come from the encoders.
Status read_velocities(int32_t*, unsigned) { return Status::kNotReady; }

// No power stage to open: the board has no motors.
void motors_disable() {}
void motors_enable() {}

// No brake hardware on this board.
void set_brake(bool) {}

// No watchdog is armed, so there is nothing to kick.
void watchdog_kick() {}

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
