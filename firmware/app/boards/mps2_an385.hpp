// The control image's board on the MPS2 AN385 (QEMU mps2-an385): ticks timed
// with the free-running CMSDK APB Timer0 (25 MHz), the CMSDK watchdog armed
// at HELLO for 50 control periods (hung, not slow: torque off); free-running,
// UART0's receive interrupt wakes the core.
#pragma once

#include <cstdint>

#include "app/boards/cortex_m_board.hpp"
#include "mps2-an385/apb_timer.hpp"
#include "mps2-an385/clock.hpp"
#include "mps2-an385/uart0_wakeup.hpp"
#include "mps2-an385/watchdog.hpp"

namespace tauq::app::boards {

struct Mps2Devices {
    static constexpr uint32_t kTimerHz = hal::mps2::apb_timer::kClockHz;
    static uint32_t timer_count() { return hal::mps2::apb_timer::count(); }
    static void arm_watchdog(uint32_t rate_hz) {
        hal::mps2::watchdog::start(hal::mps2::watchdog::kClockHz / rate_hz * 50u);
    }
    static constexpr uint32_t kSysTickHz = hal::mps2::kCoreClockHz;
    static void enable_rx_wakeup() { hal::mps2::uart0_wakeup::start(); }
    static bool rx_pending() { return hal::mps2::uart0_wakeup::pending(); }
};

template <int N>
using ControlBoard = CortexMBoard<N, Mps2Devices>;

}  // namespace tauq::app::boards
