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
#include "host/runner/tick_sample.hpp"
#include "proto/endpoint.hpp"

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
            result.info.ticks = static_cast<uint64_t>(ticks);
            result.info.duration_s = static_cast<double>(ticks) / sc_.rate_hz;
            result.injected = {dropped_, corrupted_, delayed_, duplicated_};
            result.firmware = status();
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
    proto::Message receive(const char* what) {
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
                if (host_.seq_event() == proto::SeqEvent::kGap)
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

    proto::Message command(const proto::Message& m, const std::string& what) {
        send(m);
        const proto::Message got = receive(what.c_str());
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
        hal::sil::Backend& b = plant.backend();
        proto::Message s{};
        s.type = proto::MsgType::kSensor;
        s.sensor.tick = sensor_tick_++;
        s.sensor.n = static_cast<uint8_t>(n_);
        if (!b.read_encoders(s.sensor.counts, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorEncoderFault;
        if (b.read_velocities(s.sensor.rates, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorHasRates;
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
        hal::sil::Backend& b = plant.backend();
        const bool enabled = (a.actuator.flags & proto::kActuatorEnabled) != 0;
        const bool brake = (a.actuator.flags & proto::kActuatorBrake) != 0;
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
        b.apply_torques(a.actuator.tau, static_cast<unsigned>(n_));
        if ((a.actuator.flags & proto::kActuatorSaturated) != 0) ++saturated_ticks_;
        cost_ = a.actuator.tick_cost;
        answered_ = true;
        const proto::Message t = receive("SENSOR");
        if (t.type != proto::MsgType::kTelemetry)
            throw std::runtime_error(at_tick() + ": expected TELEMETRY, got " + proto::type_name(t.type));
        tel_ = t.telemetry;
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
};

}  // namespace

RunResult run_session(const Scenario& sc, const SessionOptions& o, Transport& transport, void (*progress)(double)) {
    return Session(sc, o, transport).go(progress);
}

}  // namespace tauq::runner
