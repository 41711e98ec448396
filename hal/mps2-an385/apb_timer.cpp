#include "apb_timer.hpp"

namespace tauq::hal::mps2::apb_timer {

namespace {

// CMSDK APB timer registers (ARM DDI 0479, Cortex-M System Design Kit, 4.4).
volatile uint32_t& reg(uintptr_t offset) {
    return *reinterpret_cast<volatile uint32_t*>(0x40000000u + offset);
}
constexpr uintptr_t kCtrl = 0x00u;    // bit 0 enable, bit 3 interrupt enable
constexpr uintptr_t kValue = 0x04u;   // current value, counts down
constexpr uintptr_t kReload = 0x08u;  // loaded when the value reaches 0
constexpr uint32_t kCtrlEnable = 1u << 0;

}  // namespace

void start() {
    reg(kCtrl) = 0;
    reg(kReload) = 0xFFFFFFFFu;
    reg(kValue) = 0xFFFFFFFFu;
    reg(kCtrl) = kCtrlEnable;
}

uint32_t count() { return 0xFFFFFFFFu - reg(kValue); }

}  // namespace tauq::hal::mps2::apb_timer
