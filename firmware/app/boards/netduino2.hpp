// The control image's board on the netduino2 (STM32F205, QEMU netduino2):
// ticks timed with SysTick's count of the 120 MHz core clock (TIM2-5's
// periodic mode is broken in QEMU 7.2 and DWT CYCCNT reads 0 there). No
// watchdog: QEMU does not model the IWDG (an access is a bus fault); a real
// board would arm it here (docs/hil.md). USART1 receives by interrupt
// (always on): a byte in its ring ends the free-running loop's sleep.
#pragma once

#include <cstdint>

#include "app/boards/cortex_m_board.hpp"
#include "cortex-m/systick.hpp"
#include "netduino2/clock.hpp"
#include "netduino2/usart.hpp"

namespace tauq::app::boards {

struct Netduino2Devices {
    static constexpr uint32_t kTimerHz = hal::netduino2::kCoreClockHz;
    static uint32_t timer_count() { return hal::cortex_m::systick::counts(); }
    static void arm_watchdog(uint32_t) {}
    static constexpr uint32_t kSysTickHz = hal::netduino2::kCoreClockHz;
    static void enable_rx_wakeup() {}
    static bool rx_pending() { return !hal::netduino2::usart1_rx().empty(); }
};

template <int N>
using ControlBoard = CortexMBoard<N, Netduino2Devices>;

}  // namespace tauq::app::boards
