#include "watchdog.hpp"

#include "cortex-m/fault.hpp"
#include "cortex-m/lockstep.hpp"
#include "cortex-m/semihosting.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::hal::mps2::watchdog {

namespace {

// CMSDK APB watchdog registers (ARM DDI 0479, 4.6).
volatile uint32_t& reg(uintptr_t offset) {
    return *reinterpret_cast<volatile uint32_t*>(0x40008000u + offset);
}
constexpr uintptr_t kLoad = 0x000u;
constexpr uintptr_t kCtrl = 0x008u;    // bit 0 interrupt (NMI) enable, bit 1 reset enable
constexpr uintptr_t kIntClr = 0x00Cu;  // any write: clears the interrupt, reloads the counter
constexpr uintptr_t kLock = 0xC00u;    // 0x1ACCE551 unlocks the other registers; anything else locks
constexpr uint32_t kUnlock = 0x1ACCE551u;
constexpr uint32_t kCtrlIntEnable = 1u << 0;

bool g_armed = false;

}  // namespace

void start(uint32_t counts) {
    reg(kLock) = kUnlock;
    reg(kLoad) = counts;
    reg(kIntClr) = 1;
    reg(kCtrl) = kCtrlIntEnable;  // NMI only: the handler decides, no blind reset
    reg(kLock) = 0;
    g_armed = true;
}

void kick() {
    if (!g_armed) return;
    reg(kLock) = kUnlock;
    reg(kIntClr) = 1;
    reg(kLock) = 0;
}

bool armed() { return g_armed; }

}  // namespace tauq::hal::mps2::watchdog

extern "C" void NMI_Handler() {
    using namespace tauq::hal;
    motors_disable();
    set_brake(true);
    const cortex_m::lockstep::Actuation a = cortex_m::lockstep::actuation();
    cortex_m::semihosting::write0("\n*** watchdog: the main loop stopped kicking; power stage ");
    cortex_m::semihosting::write0(a.enabled ? "STILL ON" : "off");
    cortex_m::semihosting::write0(a.brake ? ", brake on\n" : ", brake OFF\n");
    cortex_m::fail("watchdog expired");
}
