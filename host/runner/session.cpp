#include "host/runner/session.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/robot_id.hpp"
#include "host/runner/link_faults.hpp"
#include "host/runner/run_plant.hpp"
#include "host/runner/scenario_program.hpp"
#include "host/runner/monotonic_clock.hpp"
#include "host/runner/tick_sample.hpp"
#include "proto/configure_items.hpp"
#include "proto/endpoint.hpp"
#include "proto/param_codec.hpp"

namespace tauq::runner {
namespace {

using scenario::Scenario;

// The last frames both ways, for a failure's dump (formatted only then).
class FrameTrail {
public:
    void note(const char* dir, proto::MsgType type, uint16_t seq, std::size_t bytes, const char* extra = "") {
        notes_[next_ % notes_.size()] = {dir, type, seq, bytes, extra};
        ++next_;
    }
    std::string dump() const {
        std::string s = "last frames (-> host to firmware, <- firmware to host):";
        const std::size_t n = std::min(next_, notes_.size());
        for (std::size_t i = next_ - n; i < next_; ++i) {
            const Note& f = notes_[i % notes_.size()];
            char line[160];
            std::snprintf(line, sizeof line, "\n  %s %-10s seq %5u  %3zu B%s%s", f.dir, proto::type_name(f.type), f.seq,
                          f.bytes, *f.extra != '\0' ? "  " : "", f.extra);
            s += line;
        }
        return s;
    }

private:
    struct Note {
        const char* dir = "";
        proto::MsgType type{};
        uint16_t seq = 0;
        std::size_t bytes = 0;
        const char* extra = "";
    };
    std::array<Note, 16> notes_{};
    std::size_t next_ = 0;
};

class Session {
public:
    Session(const Scenario& sc, const SessionOptions& o, Transport& t)
        : sc_(sc), o_(o), transport_(t), n_(sc.dof), link_(sc) {}

    RunResult go(void (*progress)(double)) {
        const ScenarioProgram program(sc_);
        RunPlant plant(sc_, program.q0(), program.qd0());
        try {
            handshake();
            tick(plant, LinkAction::kSend);  // the firmware's first look at the encoders
            for (const Command& c : program.commands()) command(c.message, c.what);

            const int64_t ticks = o_.duration_s ? std::min<int64_t>(sc_.ticks, std::llround(*o_.duration_s * sc_.rate_hz))
                                                : sc_.ticks;
            RunResult result(n_);
            result.notes = program.notes();
            TickSamples samples(n_, ticks);
            const auto t0 = std::chrono::steady_clock::now();
            if (o_.realtime && !program.scheduled().empty())
                throw std::runtime_error("the scenario's timed commands (commands:) run in SIL and PIL, not yet in HIL");
            if (o_.realtime)
                free_running(plant, ticks, samples, result, progress);
            else
                lockstep(program, plant, ticks, samples, result, progress);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            result.log.reserve(samples.size());
            std::vector<double> q, qd;
            proto::Telemetry t{};
            std::string state = "idle";
            for (std::size_t k = 0; k < samples.size(); ++k) {
                samples.get(k, q, qd, t);
                result.log.add(program.record(static_cast<int64_t>(k), q, qd, t));
                if (k + 1 == samples.size()) state = app::state_name(static_cast<app::State>(t.state));
            }
            result.info = program.info(o_.scalar, wall, state, saturated_ticks_);
            result.info.ticks = static_cast<uint64_t>(samples.size());  // fewer when a free-running run gave up
            result.info.duration_s = static_cast<double>(samples.size()) / sc_.rate_hz;
            result.injected = {dropped_, corrupted_, delayed_, duplicated_};
            if (!result.timing || !result.timing->gave_up) result.firmware = status();
            result.stack_bytes = result.firmware.stack_bytes;
            const proto::StatusReport& f = result.firmware;
            if (!link_.empty())
                result.notes.push_back(
                    "link faults: " + std::to_string(dropped_) + " SENSOR frames dropped, " + std::to_string(corrupted_) +
                    " corrupted, " + std::to_string(delayed_) + " delayed, " + std::to_string(duplicated_) +
                    " duplicated; the firmware counted " + std::to_string(f.rx_rejected) + " refused, " +
                    std::to_string(f.seq_lost) + " lost in sequence gaps, " + std::to_string(f.seq_duplicates) +
                    " repeats, " + std::to_string(f.samples_lost) + " ticks without a sample");
            return result;
        } catch (const std::exception& e) {
            throw std::runtime_error(std::string(e.what()) + "\n" + dump());
        }
    }

private:
    std::string dump() const {
        std::string s = trail_.dump();
        const proto::EndpointCounters& c = host_.counters();
        s += "\nhost endpoint: " + std::to_string(c.rx_messages) + " received, " + std::to_string(c.rx_rejected) +
             " rejected (" + std::to_string(c.rx_bad_crc) + " bad CRC)";
        s += "\nfirmware: " + transport_.describe();
        return s;
    }
    // What a failure during tick k (or the set-up) is about.
    std::string at_tick() const { return tick_ < 0 ? std::string("the first tick") : "tick " + std::to_string(tick_); }

    std::size_t encode(proto::Message& m) {
        const std::size_t len = host_.encode_next(&m);
        if (len == 0) throw std::runtime_error(std::string(proto::type_name(m.type)) + ": cannot encode the frame");
        return len;
    }
    void send(proto::Message m) {
        const std::size_t len = encode(m);
        trail_.note("->", m.type, m.seq, len);
        last_sent_seq_ = m.seq;
        transport_.write(host_.tx_data(), len);
    }

    // The next message from the firmware; every wait is bounded by the reply timeout.
    // `stream`: the firmware is free-running, so ACTUATOR and TELEMETRY frames
    // (and gaps in their numbers, counted by the endpoint) pass by unanswered.
    proto::Message receive(const char* what, bool stream = false) {
        proto::Message m{};
        std::chrono::steady_clock::time_point deadline{};
        bool waited = false;
        for (;;) {
            while (pos_ < len_) {
                const proto::RxEvent ev = host_.feed(rx_[pos_++], &m);
                if (ev == proto::RxEvent::kNone) continue;
                if (ev == proto::RxEvent::kRejected) {
                    trail_.note("<-", m.type, m.seq, 0, proto::error_name(host_.rx_error()));
                    throw std::runtime_error(std::string(what) + ": a corrupt frame from the firmware (" +
                                             proto::error_name(host_.rx_error()) + ")");
                }
                if (ev == proto::RxEvent::kRepeat) {
                    trail_.note("<-", m.type, m.seq, 0, "REPEAT");
                    throw std::runtime_error(std::string(what) + ": a repeated frame from the firmware");
                }
                trail_.note("<-", m.type, m.seq, 0);
                if (stream && (m.type == proto::MsgType::kActuator || m.type == proto::MsgType::kTelemetry)) continue;
                if (!stream && host_.seq_event() == proto::SeqEvent::kGap)
                    throw std::runtime_error(std::string(what) + ": a sequence gap in the firmware's frames");
                return m;
            }
            pos_ = len_ = 0;
            double left = o_.reply_timeout_s;
            if (!waited) {
                deadline = std::chrono::steady_clock::now() +
                           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(o_.reply_timeout_s));
                waited = true;
            } else {
                left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
                if (left <= 0) break;
            }
            len_ = transport_.read(rx_.data(), rx_.size(), left);
        }
        throw std::runtime_error(std::string(what) + ": no reply from the firmware within " +
                                 std::to_string(o_.reply_timeout_s) + " s");
    }

    proto::Message command(const proto::Message& m, const std::string& what, bool stream = false) {
        send(m);
        const proto::Message got = receive(what.c_str(), stream);
        if (got.type == proto::MsgType::kNack)
            throw std::runtime_error(what + ": the firmware refused it (NACK: " +
                                     proto::error_name(static_cast<proto::Error>(got.nack.error)) + ")");
        if (got.type == proto::MsgType::kAck && got.ack.acked_seq != last_sent_seq_)
            throw std::runtime_error(what + ": ACK of seq " + std::to_string(got.ack.acked_seq) + ", expected " +
                                     std::to_string(last_sent_seq_));
        if (got.type != proto::MsgType::kAck && got.type != proto::MsgType::kHello)
            throw std::runtime_error(what + ": unexpected reply " + proto::type_name(got.type));
        return got;
    }

    // The firmware's counters (STATUS -> STATUS_REPORT).
    proto::StatusReport status() {
        proto::Message m{};
        m.type = proto::MsgType::kStatus;
        send(m);
        const proto::Message r = receive("STATUS");
        if (r.type != proto::MsgType::kStatusReport)
            throw std::runtime_error(std::string("STATUS: expected STATUS_REPORT, got ") + proto::type_name(r.type));
        return r.status;
    }

    void handshake() {
        proto::Message h{};
        h.type = proto::MsgType::kHello;
        h.hello = {proto::kProtocolVersion, static_cast<uint8_t>(sc_.dof), sc_.rate_hz, 0};
        const proto::Message r = command(h, "HELLO");
        const uint32_t id = app::robot_id(sc_.robot.c_str());
        if (r.type != proto::MsgType::kHello || r.hello.protocol_version != proto::kProtocolVersion ||
            r.hello.dof != sc_.dof || r.hello.tick_hz != sc_.rate_hz || r.hello.robot_id != id)
            throw std::runtime_error("HELLO: the firmware does not match the scenario (version " +
                                     std::to_string(r.hello.protocol_version) + ", " + std::to_string(r.hello.dof) +
                                     " joints, " + std::to_string(r.hello.tick_hz) + " Hz, robot id " +
                                     std::to_string(r.hello.robot_id) + "; want version " +
                                     std::to_string(proto::kProtocolVersion) + ", " + std::to_string(sc_.dof) +
                                     " joints, " + std::to_string(sc_.rate_hz) + " Hz, robot " + sc_.robot + " id " +
                                     std::to_string(id) + ")");
    }

    // One lockstep tick: SENSOR -> ACTUATOR (+ TELEMETRY), torques to the
    // plant, with what the link does to the SENSOR frame. When no answer
    // comes (the frame lost, refused or held back) the plant keeps the
    // torques last applied and tel_ the last telemetry.
    void tick(RunPlant& plant, LinkAction act) {
        proto::Message s = sensor_message(plant);
        const std::size_t len = encode(s);
        switch (act) {
            case LinkAction::kSend: exchange(plant, host_.tx_data(), len, s.seq); break;
            case LinkAction::kDuplicate: {
                const std::vector<uint8_t> frame(host_.tx_data(), host_.tx_data() + len);
                exchange(plant, frame.data(), len, s.seq);
                trail_.note("->", s.type, s.seq, len, "DUPLICATE (injected)");
                transport_.write(frame.data(), len);  // the firmware must drop it: no answer
                ++duplicated_;
                break;
            }
            case LinkAction::kDrop:
                trail_.note("->", s.type, s.seq, len, "DROPPED (injected)");
                ++dropped_;
                break;
            case LinkAction::kHold:
                trail_.note("->", s.type, s.seq, len, "HELD BACK (injected)");
                held_ = {std::vector<uint8_t>(host_.tx_data(), host_.tx_data() + len), s.seq};
                ++delayed_;
                break;
            case LinkAction::kCorrupt: {
                std::vector<uint8_t> frame(host_.tx_data(), host_.tx_data() + len);
                corrupt_frame(frame.data(), len);
                trail_.note("->", s.type, s.seq, len, "CORRUPTED (injected)");
                transport_.write(frame.data(), len);
                const proto::Message r = receive(at_tick().c_str());
                if (r.type != proto::MsgType::kNack || r.nack.error >= 0x20)
                    throw std::runtime_error(at_tick() +
                                             ": the corrupted SENSOR frame was not refused with a frame error (got " +
                                             proto::type_name(r.type) + ")");
                ++corrupted_;
                break;
            }
        }
    }

    // The host holds the clock: one SENSOR exchange per tick, the timed
    // commands sent before their tick.
    void lockstep(const ScenarioProgram& program, RunPlant& plant, int64_t ticks, TickSamples& samples,
                  RunResult& result, void (*progress)(double)) {
        std::size_t next_command = 0;  // of program.scheduled()
        for (int64_t k = 0; k < ticks; ++k) {
            tick_ = k;
            for (; next_command < program.scheduled().size() && program.scheduled()[next_command].tick <= k;
                 ++next_command) {
                const Command& c = program.scheduled()[next_command].command;
                command(c.message, c.what);
            }
            const std::vector<double>& q = plant.q();
            const std::vector<double>& qd = plant.qd();
            if (link_.releases(k)) exchange(plant, held_.bytes.data(), held_.bytes.size(), held_.seq);
            answered_ = false;
            tick(plant, link_.action(k));
            if (o_.tick_cost && answered_ && tel_.state == static_cast<uint8_t>(app::State::kRun))
                result.tick_counts.push_back(cost_);
            samples.add(q, qd, tel_);  // before plant.tick() moves the state on
            plant.tick();
            if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(ticks));
        }
    }

    // --- free-running (HIL) --------------------------------------------------------
    // The firmware on its own timer and the plant in wall-clock time, one
    // period per absolute deadline (RealTimeOptions in session.hpp).
    void free_running(RunPlant& plant, int64_t ticks, TickSamples& samples, RunResult& result,
                      void (*progress)(double)) {
        const RealTimeOptions& rt = *o_.realtime;
        HilTiming& tm = result.timing.emplace();
        tm.budget = rt.budget;
        tm.sched_fifo = rt.sched_fifo;
        tm.give_up_s = rt.give_up_s;
        tm.cut_how = rt.cut_how;
        timing_ = &tm;
        plant_ = &plant;
        const auto k_ticks = static_cast<std::size_t>(std::max<int64_t>(ticks, 0));
        period_ns_ = static_cast<int64_t>(std::llround(1e9 / sc_.rate_hz));
        tm.period_ns = period_ns_;
        tm.period_error_ns.reserve(k_ticks);
        tm.lateness_ns.reserve(k_ticks);
        tm.round_trip_ns.reserve(k_ticks);
        sample_k_.assign(65536, -1);
        sent_ns_.assign(65536, 0);
        answered_k_.assign(k_ticks, 0);
        tels_.assign(k_ticks, proto::Telemetry{});
        have_tel_.assign(k_ticks, 0);
        std::vector<double> states;
        states.reserve(k_ticks * 2 * static_cast<std::size_t>(n_));

        const proto::Telemetry before = tel_;  // the log's rows until the first free-running tick's
        proto::Message timing{};
        timing.type = proto::MsgType::kConfigure;
        encode_item(proto::config::Timing{1}, timing.configure.params);
        command(timing, "timing free-running (CONFIGURE timing 1)");

        const int64_t cut_at = rt.cut_at_s >= 0 ? std::llround(rt.cut_at_s * sc_.rate_hz) : -1;
        const int64_t cut_end = cut_at + std::max<int64_t>(1, std::llround(rt.cut_s * sc_.rate_hz));
        const auto give_up_ns = static_cast<int64_t>(rt.give_up_s * 1e9);
        const int64_t t0 = monotonic_ns() + period_ns_;
        last_rx_ns_ = rx_ns_ = t0;
        int64_t last_send = 0;
        int64_t k = 0;
        for (; k < ticks; ++k) try {
            tick_ = k;
            const int64_t deadline = t0 + k * period_ns_;
            take_in_until(deadline);
            if (k == cut_at && rt.cut) {
                rt.cut();
                tm.cut_at_s = static_cast<double>(k) / sc_.rate_hz;
                tm.cut_s = static_cast<double>(cut_end - cut_at) / sc_.rate_hz;
            }
            if (k == cut_end && cut_at >= 0 && rt.restore) rt.restore();
            const bool cut = cut_at >= 0 && k >= cut_at && k < cut_end;
            // The plant's state of this tick, then its SENSOR frame at once.
            const std::vector<double>& q = plant.q();
            const std::vector<double>& qd = plant.qd();
            states.insert(states.end(), q.begin(), q.begin() + n_);
            states.insert(states.end(), qd.begin(), qd.begin() + n_);
            proto::Message s = sensor_message(plant);
            const std::size_t len = encode(s);
            const int64_t now = monotonic_ns();
            tm.lateness_ns.push_back(now - deadline);
            if (k > 0) tm.period_error_ns.push_back(std::llabs(now - last_send - period_ns_));
            last_send = now;
            if (now - deadline > period_ns_ / 10) ++tm.to_firmware.late;
            if (cut) {
                trail_.note("->", s.type, s.seq, len, "LINK CUT");
                ++tm.to_firmware.cut;
            } else if (!transport_.try_write(host_.tx_data(), len)) {
                trail_.note("->", s.type, s.seq, len, "REFUSED (no room)");
                ++tm.to_firmware.refused;
            } else {
                trail_.note("->", s.type, s.seq, len);
                ++tm.to_firmware.sent;
                sample_k_[s.seq] = k;
                sent_ns_[s.seq] = now;
            }
            plant.tick();
            if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(ticks));
            if (monotonic_ns() - last_rx_ns_ > give_up_ns) {
                tm.gave_up = true;
                tm.gave_up_at_s = static_cast<double>(k) / sc_.rate_hz;
                tm.ended = "the firmware sent nothing for " + std::to_string(rt.give_up_s) + " s";
                result.notes.push_back(tm.ended + ": the run ended at " + std::to_string(tm.gave_up_at_s) + " s");
                ++k;
                break;
            }
        } catch (const std::exception& e) {
            // The link closed under the run (a board reset, QEMU exited): the run so far is the result.
            tm.gave_up = true;
            tm.gave_up_at_s = static_cast<double>(k) / sc_.rate_hz;
            tm.ended = std::string("the link failed: ") + e.what();
            result.notes.push_back(tm.ended + " (at " + std::to_string(tm.gave_up_at_s) + " s)");
            if (sample_k_.size() > 0 && static_cast<std::size_t>(k) * 2 * static_cast<std::size_t>(n_) > states.size())
                k = static_cast<int64_t>(states.size() / (2 * static_cast<std::size_t>(n_)));
            break;
        }
        if (cut_at >= 0 && k < cut_end && rt.restore) rt.restore();
        if (!tm.gave_up) take_in_until(monotonic_ns() + period_ns_);  // the last period's answers
        for (int64_t i = 0; i < k; ++i)
            if (answered_k_[static_cast<std::size_t>(i)] == 0) ++tm.to_firmware.unanswered;
        tm.to_firmware.unanswered -= std::min(tm.to_firmware.unanswered, tm.to_firmware.cut + tm.to_firmware.refused);
        tm.to_host.lost = host_.rx_seq().lost();
        // The log: tick k's plant state with the telemetry of the firmware's tick on sample k (the latest before when none).
        const proto::Telemetry last = tel_;
        proto::Telemetry t = before;
        std::vector<double> qv(static_cast<std::size_t>(n_)), qdv(static_cast<std::size_t>(n_));
        for (int64_t i = 0; i < k; ++i) {
            const auto u = static_cast<std::size_t>(i);
            if (have_tel_[u] != 0) t = tels_[u];
            const double* st = states.data() + u * 2 * static_cast<std::size_t>(n_);
            qv.assign(st, st + n_);
            qdv.assign(st + n_, st + 2 * n_);
            samples.add(qv, qdv, t);
        }
        tel_ = last;
        if (!tm.gave_up) {
            timing.configure = {};
            encode_item(proto::config::Timing{0}, timing.configure.params);
            command(timing, "timing lockstep (CONFIGURE timing 0)", true);
        }
        timing_ = nullptr;
    }

    // SENSOR of the plant's encoders and ideal rates now.
    proto::Message sensor_message(RunPlant& plant) {
        hal::sil::Backend& b = plant.backend();
        proto::Message s{};
        s.type = proto::MsgType::kSensor;
        s.sensor.tick = sensor_tick_++;
        s.sensor.n = static_cast<uint8_t>(n_);
        if (!b.read_encoders(s.sensor.counts, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorEncoderFault;
        if (b.read_velocities(s.sensor.rates, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorHasRates;
        return s;
    }

    template <class Item>
    static void encode_item(const Item& item, proto::ParamBlock& b) {
        if (!proto::encode_item(item, static_cast<unsigned>(proto::kMaxJoints), &b))
            throw std::runtime_error(std::string(Item::kName) + ": cannot encode the item");
    }

    // Takes in the firmware's frames until CLOCK_MONOTONIC reaches `until`:
    // ACTUATOR to the plant at once (the next step uses it), TELEMETRY to its sample's log row.
    static constexpr int64_t kReadBatchNs = 100'000;  // the round trip's resolution
    void take_in_until(int64_t until) {
        HilTiming& tm = *timing_;
        for (;;) {
            while (pos_ < len_) {
                proto::Message m{};
                const proto::RxEvent ev = host_.feed(rx_[pos_++], &m);
                if (ev == proto::RxEvent::kNone) continue;
                last_rx_ns_ = rx_ns_;
                if (ev == proto::RxEvent::kRejected) {
                    trail_.note("<-", m.type, m.seq, 0, proto::error_name(host_.rx_error()));
                    ++tm.to_host.rejected;
                    continue;
                }
                if (ev == proto::RxEvent::kRepeat) {
                    ++tm.to_host.other;
                    continue;
                }
                trail_.note("<-", m.type, m.seq, 0);
                on_streamed(m);
            }
            pos_ = len_ = 0;
            int64_t now = monotonic_ns();
            if (rx_ns_ > 0 && now - rx_ns_ < kReadBatchNs && until - now > kReadBatchNs) {
                // A real-time reader woken by every byte would preempt the writer that sends
                // them one at a time (QEMU's UART): let a batch come in first.
                sleep_until_ns(rx_ns_ + kReadBatchNs);
                now = monotonic_ns();
            }
            const int64_t left = until - now;
            if (left <= 0) return;
            len_ = transport_.read(rx_.data(), rx_.size(), static_cast<double>(left) / 1e9);
            rx_ns_ = monotonic_ns();
        }
    }

    void on_streamed(const proto::Message& m) {
        HilTiming& tm = *timing_;
        switch (m.type) {
            case proto::MsgType::kActuator: {
                const proto::Actuator& a = m.actuator;
                ++tm.to_host.actuator;
                if (a.n != n_) throw std::runtime_error(at_tick() + ": ACTUATOR for " + std::to_string(a.n) + " joints");
                const int64_t k = sample_k_[a.echoed_seq];
                streamed_k_ = k;
                if ((a.flags & proto::kActuatorStaleSample) != 0) {
                    ++tm.to_host.stale;
                } else if (k >= 0 && answered_k_[static_cast<std::size_t>(k)] == 0) {
                    answered_k_[static_cast<std::size_t>(k)] = 1;
                    tm.round_trip_ns.push_back(rx_ns_ - sent_ns_[a.echoed_seq]);
                    // Its torques are for period k + 1: late once the wait for that period's deadline is over.
                    if (k + 1 < tick_) ++tm.to_host.late;
                }
                if (a.fault != 0 && tm.faults_seen == 0) tm.first_fault_s = static_cast<double>(tick_) / sc_.rate_hz;
                tm.faults_seen = static_cast<uint16_t>(tm.faults_seen | a.fault);
                const std::string state = app::state_name(static_cast<app::State>(a.state));
                if (std::find(tm.states_seen.begin(), tm.states_seen.end(), state) == tm.states_seen.end())
                    tm.states_seen.push_back(state);
                actuate(*plant_, a);
                return;
            }
            case proto::MsgType::kTelemetry:
                ++tm.to_host.telemetry;
                tel_ = m.telemetry;
                if (streamed_k_ >= 0 && static_cast<std::size_t>(streamed_k_) < have_tel_.size() &&
                    have_tel_[static_cast<std::size_t>(streamed_k_)] == 0) {
                    have_tel_[static_cast<std::size_t>(streamed_k_)] = 1;
                    tels_[static_cast<std::size_t>(streamed_k_)] = m.telemetry;
                }
                return;
            case proto::MsgType::kNack:
                ++tm.to_host.nack;
                return;
            default: ++tm.to_host.other; return;
        }
    }

    struct Frame {
        std::vector<uint8_t> bytes;  // the wire frame
        uint16_t seq = 0;
    };

    // Sends the SENSOR frame and applies the firmware's answer: ACTUATOR (the
    // torques, the power stage and the brake), then TELEMETRY into tel_.
    void exchange(RunPlant& plant, const uint8_t* frame, std::size_t len, uint16_t seq) {
        trail_.note("->", proto::MsgType::kSensor, seq, len);
        last_sent_seq_ = seq;
        transport_.write(frame, len);
        const proto::Message a = receive("SENSOR");
        if (a.type != proto::MsgType::kActuator || a.actuator.echoed_seq != seq || a.actuator.n != n_)
            throw std::runtime_error(
                at_tick() + ": expected the ACTUATOR answer to SENSOR seq " + std::to_string(seq) + ", got " +
                proto::type_name(a.type) +
                (a.type == proto::MsgType::kNack
                     ? std::string(" (") + proto::error_name(static_cast<proto::Error>(a.nack.error)) + ")"
                     : std::string()));
        actuate(plant, a.actuator);
        const proto::Message t = receive("SENSOR");
        if (t.type != proto::MsgType::kTelemetry)
            throw std::runtime_error(at_tick() + ": expected TELEMETRY, got " + proto::type_name(t.type));
        tel_ = t.telemetry;
    }

    // The firmware's ACTUATOR to the plant: the torques, the power stage and the brake.
    void actuate(RunPlant& plant, const proto::Actuator& a) {
        hal::sil::Backend& b = plant.backend();
        const bool enabled = (a.flags & proto::kActuatorEnabled) != 0;
        const bool brake = (a.flags & proto::kActuatorBrake) != 0;
        if (enabled != enabled_) {
            if (enabled) {
                b.enable();
            } else {
                b.disable();
            }
            enabled_ = enabled;
        }
        if (brake != brake_) {
            b.set_brake(brake);
            brake_ = brake;
        }
        b.apply_torques(a.tau, static_cast<unsigned>(n_));
        if ((a.flags & proto::kActuatorSaturated) != 0) ++saturated_ticks_;
        cost_ = a.tick_cost;
        answered_ = true;
    }

    const Scenario& sc_;
    const SessionOptions& o_;
    Transport& transport_;
    int n_ = 0;
    LinkFaults link_;
    proto::Endpoint host_;
    std::array<uint8_t, 4096> rx_{};
    std::size_t pos_ = 0, len_ = 0;
    FrameTrail trail_;
    int64_t tick_ = -1;
    uint16_t last_sent_seq_ = 0;
    uint32_t sensor_tick_ = 0;
    bool enabled_ = true, brake_ = false;  // the plant's drive and brake as last set (the firmware's at start-up)
    bool answered_ = false;                // this tick's SENSOR got its ACTUATOR
    uint16_t cost_ = 0;
    uint64_t saturated_ticks_ = 0;
    Frame held_;              // the frame frame_delay holds back
    proto::Telemetry tel_{};  // the last telemetry received
    uint64_t dropped_ = 0, corrupted_ = 0, delayed_ = 0, duplicated_ = 0;
    // Free-running: the timing being measured, the plant, the period; per SENSOR seq the
    // tick it sampled and when it was sent; per tick whether an ACTUATOR ticked on its
    // sample and that tick's TELEMETRY; when the last bytes came and the last frame.
    HilTiming* timing_ = nullptr;
    RunPlant* plant_ = nullptr;
    int64_t period_ns_ = 0;
    std::vector<int64_t> sample_k_, sent_ns_;
    std::vector<uint8_t> answered_k_, have_tel_;
    std::vector<proto::Telemetry> tels_;
    int64_t streamed_k_ = -1;
    int64_t rx_ns_ = 0, last_rx_ns_ = 0;
};

}  // namespace

RunResult run_session(const Scenario& sc, const SessionOptions& o, Transport& transport, void (*progress)(double)) {
    return Session(sc, o, transport).go(progress);
}

}  // namespace tauq::runner
