// The Board of app::ControlLoop (control_loop.hpp) on a Cortex-M board: each
// SENSOR sample goes to the HAL's lockstep mailbox (hal/cortex-m/lockstep.hpp),
// each tick is timed with the board's timer against the control period (the
// deadline monitor), and in bench images (TAUQ_BENCH) the cost goes out in
// ACTUATOR.tick_cost and the painted stack's high-water mark in
// STATUS_REPORT. Free-running timing (CONFIGURE timing=1) ticks on SysTick
// at the control rate, and the main loop sleeps between passes (idle()).
//
// What differs between boards is in Devices (boards/<board>.hpp):
//   static constexpr uint32_t kTimerHz;        // the timer's counting rate
//   static uint32_t timer_count();             // free-running, counting up, modulo 2^32
//   static void arm_watchdog(uint32_t rate_hz);  // at HELLO (nothing on a board without one)
//   static constexpr uint32_t kSysTickHz;      // SysTick's clock (the core's, CLKSOURCE=1)
//   static void enable_rx_wakeup();            // a received byte ends idle()'s sleep
//   static bool rx_pending();                  // a received byte waits for link_read
#pragma once

#include <cstdint>

#include "cortex-m/idle.hpp"
#include "cortex-m/lockstep.hpp"
#include "cortex-m/systick.hpp"
#include "proto/messages.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"
#ifdef TAUQ_BENCH
#include "cortex-m/stack_paint.hpp"
#endif

namespace tauq::app::boards {

template <int N, class Devices>
struct CortexMBoard {
    uint32_t period_counts = 0;  // timer counts per control period (HELLO's rate)

    void start(uint32_t rate_hz) {
        period_counts = Devices::kTimerHz / rate_hz;
        Devices::arm_watchdog(rate_hz);
    }
    void deliver(const proto::Sensor& s) {
        hal::cortex_m::lockstep::deliver(s.counts, s.rates_or_null(), N, s.encoders_ok());
    }
    template <typename F>
    uint32_t timed(F&& f) {
        const uint32_t c0 = Devices::timer_count();
        f();
        return Devices::timer_count() - c0;
    }
#ifdef TAUQ_BENCH
    // The bench measures the cost: no deadline there.
    bool over_deadline(uint32_t) const { return false; }
    uint16_t tick_cost(uint32_t counts) const { return counts > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(counts); }
    uint32_t stack_bytes() const { return hal::cortex_m::stack_paint::high_water_bytes(); }
#else
    bool over_deadline(uint32_t counts) const { return counts > period_counts; }
    uint16_t tick_cost(uint32_t) const { return 0; }
    uint32_t stack_bytes() const { return 0; }
#endif
    hal::LockstepMailbox::Actuation actuation() const { return hal::cortex_m::lockstep::actuation(); }

    // Free-running timing: SysTick at the control rate (up to 25 kHz, a
    // period within its 24-bit reload). On a board that times its ticks with
    // SysTick too (netduino2) timer_count() follows the new period.
    bool start_timer(uint32_t rate_hz) {
        if (rate_hz == 0 || rate_hz > 25'000u || Devices::kSysTickHz / rate_hz > (1u << 24)) return false;
        hal::cortex_m::systick::start(Devices::kSysTickHz / rate_hz);
        Devices::enable_rx_wakeup();
        return true;
    }
    uint32_t timer_periods() const { return hal::cortex_m::systick::ticks(); }
    // The main loop had nothing to do: sleeps until a byte arrives or a
    // period after seen_periods begins (cortex-m/idle.hpp).
    void idle(uint32_t seen_periods) const {
        hal::cortex_m::idle::wait_unless(
            [seen_periods] { return Devices::rx_pending() || hal::cortex_m::systick::ticks() != seen_periods; });
    }
};

}  // namespace tauq::app::boards
