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
// The board (a template parameter, so the target pays no indirection) offers:
//   void start(uint32_t rate_hz);            // at HELLO: the period, the watchdog
//   void deliver(const proto::Sensor& s);    // the sample to the HAL's lockstep mailbox
//   template <class F> uint32_t timed(F f);  // runs f, returns its cost in timer counts (0: not measured)
//   bool over_deadline(uint32_t counts);     // the tick overran its control period
//   uint16_t tick_cost(uint32_t counts);     // ACTUATOR.tick_cost: counts in bench images, else 0
//   uint32_t stack_bytes();                  // STATUS_REPORT.stack_bytes: the deepest stack seen, 0 if unknown
//   hal::LockstepMailbox::Actuation actuation();  // the mailbox's outgoing side: torques, power stage, brake
#pragma once

#include <cstdint>
#include <optional>

#include "app/application.hpp"
#include "proto/endpoint.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"

namespace tauq::app {

// SENSOR samples ticked, ticks lost between them, stale samples refused (STATUS_REPORT).
struct SampleCounters {
    uint32_t samples = 0, lost = 0, stale = 0;
};

template <typename S, int N, class Board>
class ControlLoop {
public:
    using App = Application<S, N>;

    ControlLoop(const model::ChainParams<S, N>& robot, uint32_t robot_id, proto::Endpoint& link, Board& board)
        : robot_(robot), robot_id_(robot_id), link_(link), board_(board) {}

    // One pass of the main loop: at most one received frame answered; false
    // when the link had nothing more (every byte received has been handled).
    bool poll() {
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
            case proto::MsgType::kHello:
                if (!app_) {
                    const uint32_t rate = in_.hello.tick_hz != 0 ? in_.hello.tick_hz : hal::tick_hz();
                    app_.emplace(robot_, rate, robot_id_);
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
        ++counters_.samples;
        counters_.lost += elapsed - 1;
        sampled_ = true;
        last_tick_ = s.tick;
        board_.deliver(s);
        App& a = *app_;
        const uint32_t counts = board_.timed([&a, elapsed] { a.tick(elapsed); });
        if (board_.over_deadline(counts)) a.report_fault(kFaultDeadline);  // acts at the next tick
        out_ = {};
        out_.type = proto::MsgType::kActuator;
        proto::Actuator& act = out_.actuator;
        act.echoed_seq = in_.seq;
        act.fault = a.faults();
        act.state = static_cast<uint8_t>(a.state());
        const hal::LockstepMailbox::Actuation out = board_.actuation();
        act.flags = static_cast<uint8_t>((a.saturated() != 0 ? proto::kActuatorSaturated : 0) |
                                         (out.enabled ? proto::kActuatorEnabled : 0) |
                                         (out.brake ? proto::kActuatorBrake : 0));
        act.tick_cost = board_.tick_cost(counts);
        act.n = N;
        for (int j = 0; j < N; ++j) act.tau[j] = out.torques[j];
        send();
        out_ = {};
        if (a.telemetry(&out_)) send();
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
};

}  // namespace tauq::app
