// The Board of app::ControlLoop (control_loop.hpp) on a Cortex-M board
// (lockstep timing): each SENSOR sample goes to the HAL's lockstep mailbox
// (hal/cortex-m/lockstep.hpp), each tick is timed with the board's timer
// against the control period (the deadline monitor), and in bench images
// (TAUQ_BENCH) the cost goes out in ACTUATOR.tick_cost and the painted
// stack's high-water mark in STATUS_REPORT.
//
// What differs between boards is in Devices (boards/<board>.hpp):
//   static constexpr uint32_t kTimerHz;        // the timer's counting rate
//   static uint32_t timer_count();             // free-running, counting up, modulo 2^32
//   static void arm_watchdog(uint32_t rate_hz);  // at HELLO (nothing on a board without one)
// A timing mode that needs more of the board (a periodic tick) adds its
// member here and what it needs of the board to Devices.
#pragma once

#include <cstdint>

#include "cortex-m/lockstep.hpp"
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
        hal::cortex_m::lockstep::deliver(s.counts, (s.status & proto::kSensorHasRates) != 0 ? s.rates : nullptr, N,
                                         (s.status & proto::kSensorEncoderFault) == 0);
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
};

}  // namespace tauq::app::boards
