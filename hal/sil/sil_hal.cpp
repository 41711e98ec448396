// tauq::hal implemented on the host, forwarding to the bound sil::Backend.
#include <cstdio>
#include <cstdlib>

#include "sil/sil.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::hal {

namespace {

struct SilState {
    sil::Backend* backend = nullptr;
    sil::Link* link = nullptr;
    uint32_t tick_hz = 1000;
    uint32_t ticks = 0;
    bool estop = false;
    unsigned kicks = 0;
};

SilState g_sil;

}  // namespace

void sil::bind(Backend* backend) { g_sil.backend = backend; }
void sil::bind_link(Link* link) { g_sil.link = link; }
void sil::set_tick_hz(uint32_t hz) { g_sil.tick_hz = hz; }
void sil::advance_tick() { ++g_sil.ticks; }
void sil::set_estop(bool active) { g_sil.estop = active; }
unsigned sil::watchdog_kicks() { return g_sil.kicks; }

void init() { g_sil.ticks = 0; }
uint32_t tick_hz() { return g_sil.tick_hz; }
uint32_t now_ticks() { return g_sil.ticks; }

unsigned joint_count() { return g_sil.backend ? g_sil.backend->joint_count() : 0; }

Status read_encoders(int32_t* counts, unsigned n) {
    if (counts == nullptr || n > joint_count()) return Status::kBadArgument;
    return g_sil.backend->read_encoders(counts, n) ? Status::kOk : Status::kFault;
}

Status command_torques(const int32_t* torque_raw, unsigned n) {
    if (torque_raw == nullptr || n > joint_count()) return Status::kBadArgument;
    g_sil.backend->apply_torques(torque_raw, n);
    return Status::kOk;
}

Status read_velocities(int32_t* rate_raw, unsigned n) {
    if (rate_raw == nullptr || n > joint_count()) return Status::kBadArgument;
    return g_sil.backend->read_velocities(rate_raw, n) ? Status::kOk : Status::kNotReady;
}
void motors_enable() {
    if (g_sil.backend) g_sil.backend->enable();
}
void motors_disable() {
    if (g_sil.backend) g_sil.backend->disable();
}

void set_brake(bool engaged) {
    if (g_sil.backend) g_sil.backend->set_brake(engaged);
}

void watchdog_kick() { ++g_sil.kicks; }
bool estop_active() { return g_sil.estop; }

std::size_t link_read(uint8_t* buf, std::size_t cap) { return g_sil.link ? g_sil.link->read(buf, cap) : 0; }

std::size_t link_write(const uint8_t* data, std::size_t len) {
    if (g_sil.link) return g_sil.link->write(data, len);
    const std::size_t n = std::fwrite(data, 1, len, stdout);
    std::fflush(stdout);
    return n;
}

void exit(int status) { std::exit(status); }

}  // namespace tauq::hal
