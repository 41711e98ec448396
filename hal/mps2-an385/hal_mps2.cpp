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

// The lockstep mailbox (lockstep.hpp): the last SENSOR sample and the torques
// the firmware commanded in answer to it.
struct Lockstep {
    unsigned joints = 0;
    int32_t counts[kMaxJoints] = {};
    int32_t rates[kMaxJoints] = {};
    bool have_rates = false;
    bool valid = true;
    int32_t torques[kMaxJoints] = {};
    bool commanded = false;
    bool enabled = true;
    bool brake = false;
};
Lockstep g_lockstep;

}  // namespace

void mps2::lockstep::serve(unsigned joints) { g_lockstep.joints = joints < kMaxJoints ? joints : kMaxJoints; }

void mps2::lockstep::deliver(const int32_t* counts, const int32_t* rates, unsigned n, bool valid) {
    g_lockstep.valid = valid;
    for (unsigned j = 0; j < n && j < g_lockstep.joints; ++j) {
        g_lockstep.counts[j] = counts[j];
        g_lockstep.rates[j] = rates != nullptr ? rates[j] : 0;
    }
    g_lockstep.have_rates = rates != nullptr;
    g_lockstep.commanded = false;
}

mps2::lockstep::Actuation mps2::lockstep::actuation() {
    return {g_lockstep.torques, g_lockstep.commanded, g_lockstep.enabled, g_lockstep.brake};
}

// Joints served: those of the lockstep plant (0 for the self-test image).
unsigned joint_count() { return g_lockstep.joints; }

Status read_encoders(int32_t* counts, unsigned n) {
    if (n > joint_count() || (n > 0 && counts == nullptr)) {
        return Status::kBadArgument;
    }
    for (unsigned j = 0; j < n; ++j) {
        counts[j] = g_lockstep.counts[j];
    }
    return g_lockstep.valid ? Status::kOk : Status::kFault;
}

Status command_torques(const int32_t* torque_raw, unsigned n) {
    if (n > joint_count() || (n > 0 && torque_raw == nullptr)) {
        return Status::kBadArgument;
    }
    // An open power stage passes no torque, as the SIL plant backend does.
    for (unsigned j = 0; j < n; ++j) {
        g_lockstep.torques[j] = g_lockstep.enabled ? torque_raw[j] : 0;
    }
    g_lockstep.commanded = true;
    return Status::kOk;
}

// The plant's ideal rates when the SENSOR frame carried them.
Status read_velocities(int32_t* rate_raw, unsigned n) {
    if (n > joint_count() || (n > 0 && rate_raw == nullptr)) {
        return Status::kBadArgument;
    }
    if (!g_lockstep.have_rates) {
        return Status::kNotReady;
    }
    for (unsigned j = 0; j < n; ++j) {
        rate_raw[j] = g_lockstep.rates[j];
    }
    return Status::kOk;
}

// The power stage and brake are the host plant's: their state travels in ACTUATOR.
void motors_disable() {
    g_lockstep.enabled = false;
    for (int32_t& t : g_lockstep.torques) {
        t = 0;
    }
}
void motors_enable() { g_lockstep.enabled = true; }

void set_brake(bool engaged) { g_lockstep.brake = engaged; }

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
