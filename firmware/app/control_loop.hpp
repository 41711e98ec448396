// The control program's main loop, without the board: what the target image
// (firmware/app/control_main.cpp) and the host's SIL session
// (host/runner/memory_transport.hpp) both run, so the same code answers the
// same frames under PIL, SIL, the sanitizers and the fuzzers.
//
// Lockstep: the host's HELLO sets the control rate and creates the
// application; every SENSOR frame hands its sample to the board's lockstep
// mailbox, runs one tick and answers ACTUATOR (then TELEMETRY when due);
// commands are answered ACK/NACK/HELLO; STATUS is answered with every
// counter. A refused frame is NACKed with its error code; a repeated one is
// dropped (counted by the endpoint).
//
// The loop's own monitors (docs/safety.md): the SENSOR tick numbers show
// lost samples (the tick is told how many periods passed; too many is comm
// loss) and a sample that did not advance is NACKed; the board times each
// tick against the control period (deadline).
//
// Free-running (CONFIGURE timing 1, docs/hil.md): the board's periodic timer
// interrupt at the HELLO rate starts each period; the first pass of the loop
// after it runs the tick on the newest SENSOR sample received (a SENSOR frame
// only replaces the waiting sample), answers ACTUATOR and TELEMETRY; with no
// new sample the tick holds the estimate and skips the sensor checks (the next
// sample is judged over the whole gap) and ACTUATOR says kActuatorStaleSample. Periods are counted from the first
// sample after the switch. A period with no tick, or a tick still running when
// the next period begins, is a deadline fault; more periods without a new
// sample than the comm timeout, or sample numbers jumping by more, comm loss.
//
// The board (a template parameter, so the target pays no indirection) offers:
//   void start(uint32_t rate_hz);            // at HELLO: the period, the watchdog
//   void deliver(const proto::Sensor& s);    // the sample to the HAL's lockstep mailbox
//   template <class F> uint32_t timed(F f);  // runs f, returns its cost in timer counts (0: not measured)
//   bool over_deadline(uint32_t counts);     // the tick overran its control period
//   uint16_t tick_cost(uint32_t counts);     // ACTUATOR.tick_cost: counts in bench images, else 0
//   uint32_t stack_bytes();                  // STATUS_REPORT.stack_bytes: the deepest stack seen, 0 if unknown
//   hal::LockstepMailbox::Actuation actuation();  // the mailbox's outgoing side: torques, power stage, brake
//   bool start_timer(uint32_t rate_hz);      // free-running: the periodic interrupt at rate_hz (false: no timer)
//   uint32_t timer_periods();                // interrupts since start_timer (modulo 2^32)
#pragma once

#include <cstdint>
#include <optional>

#include "app/application.hpp"
#include "app/fault_codes.hpp"
#include "proto/configure_items.hpp"
#include "proto/endpoint.hpp"
#include "proto/param_codec.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"

namespace tauq::app {

// SENSOR samples ticked, ticks lost between them, stale samples refused;
// free-running: ticks, timer periods without one, ticks that overran, ticks
// without a new sample, samples replaced before a tick used them (STATUS_REPORT).
struct SampleCounters {
    uint32_t samples = 0, lost = 0, stale = 0;
    uint32_t periods = 0, periods_missed = 0, ticks_late = 0, missing = 0, superseded = 0;
};

// How ticks are driven (CONFIGURE timing): one per SENSOR frame; the board's
// timer, waiting for the first sample; the board's timer.
enum class Timing : uint8_t { kLockstep, kArmed, kFreeRunning };

template <typename S, int N, class Board>
class ControlLoop {
public:
    using App = Application<S, N>;

    ControlLoop(const model::ChainParams<S, N>& robot, uint32_t robot_id, proto::Endpoint& link, Board& board)
        : robot_(robot), robot_id_(robot_id), link_(link), board_(board) {}

    // One pass of the main loop: at most one received frame answered; false
    // when the link had nothing more (every byte received has been handled).
    bool poll() {
        if (timing_ == Timing::kFreeRunning) run_due_tick();
        switch (link_.poll(&in_)) {
            case proto::RxEvent::kNone: return false;
            case proto::RxEvent::kMessage: on_message(); break;
            case proto::RxEvent::kRejected: nack(link_.rx_seq_valid() ? in_.seq : 0, link_.rx_error()); break;
            case proto::RxEvent::kRepeat: break;  // counted by the endpoint; the host sends none
        }
        return true;
    }

    // The application once HELLO created it (null before).
    const App* app() const { return app_ ? &*app_ : nullptr; }
    const SampleCounters& sample_counters() const { return counters_; }
    Timing timing() const { return timing_; }

private:
    void send() { link_.send(&out_); }
    void nack(uint16_t seq, proto::Error e) {
        out_ = {};
        out_.type = proto::MsgType::kNack;
        out_.nack = {seq, static_cast<uint8_t>(e)};
        send();
    }

    void on_message() {
        switch (in_.type) {
            case proto::MsgType::kSensor: on_sensor(in_.sensor); return;
            case proto::MsgType::kStatus: on_status(); return;
            case proto::MsgType::kConfigure:
                if (in_.configure.params.kind == proto::config::Timing::kKind) {
                    on_timing();
                    return;
                }
                break;
            case proto::MsgType::kHello:
                if (!app_) {
                    const uint32_t rate = in_.hello.tick_hz != 0 ? in_.hello.tick_hz : hal::tick_hz();
                    app_.emplace(robot_, rate, robot_id_);
                    rate_ = rate;
                    sampled_ = false;
                    board_.start(rate);
                }
                break;
            default: break;
        }
        if (!app_) {
            nack(in_.seq, proto::Error::kBadState);
            return;
        }
        out_ = {};
        app_->handle(in_, &out_);
        send();
    }

    void on_sensor(const proto::Sensor& s) {
        if (!app_ || s.n != N) {
            nack(in_.seq, !app_ ? proto::Error::kBadState : proto::Error::kBadPayload);
            return;
        }
        // Periods since the last sample: 1, or more after lost frames. A number
        // that did not advance (modulo 2^32) is refused and runs no tick.
        const uint32_t elapsed = sampled_ ? s.tick - last_tick_ : 1u;
        if (elapsed == 0 || elapsed > 0x80000000u) {
            ++counters_.stale;
            nack(in_.seq, proto::Error::kStaleSample);
            return;
        }
        counters_.lost += elapsed - 1;
        sampled_ = true;
        last_tick_ = s.tick;
        if (timing_ != Timing::kLockstep) {
            // The timer ticks on it: it waits, replacing any sample no tick used.
            if (pending_fresh_) ++counters_.superseded;
            pending_ = s;
            pending_seq_ = in_.seq;
            pending_fresh_ = true;
            if (timing_ == Timing::kArmed) {
                timing_ = Timing::kFreeRunning;
                period_ = board_.timer_periods();
                ticked_ = false;
            }
            return;
        }
        ++counters_.samples;
        board_.deliver(s);
        App& a = *app_;
        const uint32_t counts = board_.timed([&a, elapsed] { a.tick(elapsed); });
        if (board_.over_deadline(counts)) a.report_fault(kFaultDeadline);  // acts at the next tick
        answer(in_.seq, counts, 0);
    }

    // Free-running: the tick of a period the timer began since the last one.
    void run_due_tick() {
        const uint32_t now = board_.timer_periods();
        if (now == period_) return;
        const uint32_t elapsed = now - period_;  // 1, more when whole periods passed without a tick
        period_ = now;
        App& a = *app_;
        ++counters_.periods;
        if (elapsed > 1) {
            counters_.periods_missed += elapsed - 1;
            a.report_fault(kFaultDeadline);
        }
        const uint32_t timeout = a.supervisor_limits().comm_timeout_ticks;
        const bool fresh = pending_fresh_;
        // Sample periods since the last sample ticked on: the supervisor judges the
        // jump and the comm timeout over them (sample numbers jumping: lost on the link).
        uint32_t gap = 1;
        if (fresh) {
            ++counters_.samples;
            if (ticked_) gap = pending_.tick - ticked_tick_;
            ticked_tick_ = pending_.tick;
            ticked_ = true;
            pending_fresh_ = false;
            without_sample_ = 0;
            board_.deliver(pending_);
        } else {
            ++counters_.missing;
            without_sample_ += elapsed;
            if (timeout != 0 && without_sample_ > timeout) a.report_fault(kFaultCommLoss);
        }
        const uint32_t counts = board_.timed([&a, elapsed, gap, fresh] { a.tick(elapsed, gap, fresh); });
        answer(pending_seq_, counts, fresh ? 0 : proto::kActuatorStaleSample);
        if (board_.timer_periods() != now) {  // the next period began before the tick ended
            ++counters_.ticks_late;
            a.report_fault(kFaultDeadline);
        }
    }

    // ACTUATOR for the tick just run on the sample of SENSOR seq, then TELEMETRY when due.
    void answer(uint16_t seq, uint32_t counts, uint8_t extra_flags) {
        const App& a = *app_;
        out_ = {};
        out_.type = proto::MsgType::kActuator;
        proto::Actuator& act = out_.actuator;
        act.echoed_seq = seq;
        act.fault = a.faults();
        act.state = static_cast<uint8_t>(a.state());
        const hal::LockstepMailbox::Actuation out = board_.actuation();
        act.flags = static_cast<uint8_t>((a.saturated() != 0 ? proto::kActuatorSaturated : 0) |
                                         (out.enabled ? proto::kActuatorEnabled : 0) |
                                         (out.brake ? proto::kActuatorBrake : 0) | extra_flags);
        act.tick_cost = board_.tick_cost(counts);
        act.n = N;
        for (int j = 0; j < N; ++j) act.tau[j] = out.torques[j];
        send();
        out_ = {};
        if (a.telemetry(&out_)) send();
    }

    // CONFIGURE timing: answered here, in any state (the application has no timer).
    void on_timing() {
        const uint16_t seq = in_.seq;
        // Decoded as the one item it is (the whole table's decoders would cost 1 KB of flash).
        const proto::Error e = proto::dispatch_item<proto::ItemList<proto::config::Timing>>(
            in_.configure.params, N, [this](const proto::config::Timing& item) { return set_timing(item); });
        if (e != proto::Error::kNone) {
            nack(seq, e);
            return;
        }
        out_ = {};
        out_.type = proto::MsgType::kAck;
        out_.ack.acked_seq = seq;
        send();
    }
    proto::Error set_timing(const proto::config::Timing& t) {
        if (!app_) return proto::Error::kBadState;
        if (t.mode == 0) {
            timing_ = Timing::kLockstep;
            return proto::Error::kNone;
        }
        if (t.mode != 1 || !board_.start_timer(rate_)) return proto::Error::kBadValue;
        timing_ = Timing::kArmed;
        pending_fresh_ = false;
        without_sample_ = 0;
        return proto::Error::kNone;
    }

    // STATUS: every counter of the program (proto::StatusReport).
    void on_status() {
        out_ = {};
        out_.type = proto::MsgType::kStatusReport;
        proto::StatusReport& s = out_.status;
        if (app_) {
            const CommandCounters& c = app_->command_counters();
            s.acked = c.acked, s.bad_payload = c.bad_payload, s.bad_state = c.bad_state, s.bad_value = c.bad_value;
            s.busy = c.busy, s.unknown_kind = c.unknown_kind;
        }
        const proto::EndpointCounters& e = link_.counters();
        s.rx_messages = e.rx_messages, s.rx_rejected = e.rx_rejected, s.rx_overrun = e.rx_overrun, s.rx_cobs = e.rx_cobs;
        s.rx_truncated = e.rx_truncated, s.rx_bad_crc = e.rx_bad_crc, s.rx_wrong_version = e.rx_wrong_version;
        s.rx_wrong_length = e.rx_wrong_length, s.rx_unknown_type = e.rx_unknown_type, s.rx_bad_payload = e.rx_bad_payload;
        const proto::SeqTracker& q = link_.rx_seq();
        s.seq_gaps = q.gaps(), s.seq_lost = q.lost(), s.seq_duplicates = q.duplicates(), s.seq_stale = q.stale();
        s.samples = counters_.samples, s.samples_lost = counters_.lost, s.samples_stale = counters_.stale;
        s.stack_bytes = board_.stack_bytes();
        s.periods = counters_.periods, s.periods_missed = counters_.periods_missed, s.ticks_late = counters_.ticks_late;
        s.samples_missing = counters_.missing, s.samples_superseded = counters_.superseded;
        send();
    }

    const model::ChainParams<S, N>& robot_;
    uint32_t robot_id_;
    proto::Endpoint& link_;
    Board& board_;
    std::optional<App> app_;
    proto::Message in_{}, out_{};
    bool sampled_ = false;   // a SENSOR sample has been ticked since HELLO
    uint32_t last_tick_ = 0;  // its tick number
    SampleCounters counters_;
    uint32_t rate_ = 0;  // HELLO's control rate
    // Free-running: the waiting sample and its SENSOR seq, whether a tick has
    // used it, the timer periods at the last tick, the number of the last
    // sample ticked on, periods since a new sample.
    Timing timing_ = Timing::kLockstep;
    proto::Sensor pending_{};
    uint16_t pending_seq_ = 0;
    bool pending_fresh_ = false;
    uint32_t period_ = 0;
    bool ticked_ = false;
    uint32_t ticked_tick_ = 0;
    uint32_t without_sample_ = 0;
};

}  // namespace tauq::app
