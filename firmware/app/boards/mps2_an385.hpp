// The control image's board on the MPS2 AN385 (QEMU mps2-an385): ticks timed
// with the free-running CMSDK APB Timer0 (25 MHz), the CMSDK watchdog armed
// at HELLO for 50 control periods (hung, not slow: torque off).
#pragma once

#include <cstdint>

#include "app/boards/cortex_m_board.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "mps2-an385/watchdog.hpp"

namespace tauq::app::boards {

struct Mps2Devices {
    static constexpr uint32_t kTimerHz = hal::mps2::apb_timer::kClockHz;
    static uint32_t timer_count() { return hal::mps2::apb_timer::count(); }
    static void arm_watchdog(uint32_t rate_hz) {
        hal::mps2::watchdog::start(hal::mps2::watchdog::kClockHz / rate_hz * 50u);
    }
};

template <int N>
using ControlBoard = CortexMBoard<N, Mps2Devices>;

}  // namespace tauq::app::boards
