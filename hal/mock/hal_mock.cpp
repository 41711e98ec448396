// Include order matters: cmocka needs these before cmocka.h.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

extern "C" {  // cmocka 1.1 headers declare no C linkage
#include <cmocka.h>
}

#include "mock/hal_mock.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::hal {

namespace {

constexpr std::size_t kCaptureBytes = 8192;
char g_capture[kCaptureBytes + 1];
std::size_t g_captured = 0;
unsigned g_joints = 0;
uint32_t g_ticks = 0;

}  // namespace

void mock::set_joint_count(unsigned n) { g_joints = n; }
const char* mock::link_output() { return g_capture; }
std::size_t mock::link_output_size() { return g_captured; }
void mock::reset() {
    g_captured = 0;
    g_capture[0] = '\0';
    g_joints = 0;
    g_ticks = 0;
}

void init() {}
uint32_t tick_hz() { return 1000; }
uint32_t now_ticks() { return g_ticks++; }
unsigned joint_count() { return g_joints; }

Status read_encoders(int32_t* counts, unsigned n) {
    if (counts == nullptr || n > g_joints) return Status::kBadArgument;
    for (unsigned j = 0; j < n; ++j) counts[j] = mock_type(int32_t);
    return Status::kOk;
}

Status command_torques(const int32_t* torque_raw, unsigned n) {
    if (torque_raw == nullptr || n > g_joints) return Status::kBadArgument;
    for (unsigned j = 0; j < n; ++j) {
        const int32_t torque = torque_raw[j];
        check_expected(torque);
    }
    return Status::kOk;
}

Status read_velocities(int32_t*, unsigned) { return Status::kNotReady; }
void motors_disable() { function_called(); }
void motors_enable() { function_called(); }
void set_brake(bool engaged) { check_expected(engaged); }
void watchdog_kick() {}
bool estop_active() { return false; }

std::size_t link_read(uint8_t*, std::size_t) { return 0; }

std::size_t link_write(const uint8_t* data, std::size_t len) {
    std::size_t n = 0;
    for (; n < len && g_captured < kCaptureBytes; ++n) g_capture[g_captured++] = static_cast<char>(data[n]);
    g_capture[g_captured] = '\0';
    return n;
}

void exit(int status) {
    fail_msg("firmware called hal::exit(%d) under test", status);
    __builtin_unreachable();
}

}  // namespace tauq::hal
