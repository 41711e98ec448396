// The control loop's board when the host holds the clock and there is no
// timer to measure with: the HAL contract's lockstep mailbox, read and
// written in place. No deadline, no tick cost, no stack paint, and no
// periodic timer, so CONFIGURE timing 1 (free-running) is refused. SIL, the
// unit tests, the fuzzers and the lint unit run the loop on it; the boards
// with a timer (hal/) provide their own.
#pragma once

#include <cstdint>

#include "proto/messages.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"

namespace tauq::app {

struct LockstepBoard {
    hal::LockstepMailbox& box;

    void start(uint32_t) {}
    void deliver(const proto::Sensor& s) { box.deliver(s.counts, s.rates_or_null(), s.n, s.encoders_ok()); }
    template <typename F>
    uint32_t timed(F&& f) {
        f();
        return 0;
    }
    bool over_deadline(uint32_t) const { return false; }
    uint16_t tick_cost(uint32_t) const { return 0; }
    uint32_t stack_bytes() const { return 0; }
    hal::LockstepMailbox::Actuation actuation() const { return box.actuation(); }
    bool start_timer(uint32_t) { return false; }
    uint32_t timer_periods() const { return 0; }
};

}  // namespace tauq::app
