#include "host/runner/pil_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/robot_id.hpp"
#include "host/runner/link_faults.hpp"
#include "host/runner/qemu_process.hpp"
#include "host/runner/run_plant.hpp"
#include "host/runner/scenario_program.hpp"
#include "proto/endpoint.hpp"

namespace tauq::runner {
namespace {

using scenario::Scenario;

constexpr uint8_t kProtocolVersion = 1;  // the HELLO version this host speaks
constexpr std::size_t kDumpFrames = 16;

const char* type_name(proto::MsgType t) {
    switch (t) {
        case proto::MsgType::kHello: return "HELLO";
        case proto::MsgType::kConfigure: return "CONFIGURE";
        case proto::MsgType::kTrajectory: return "TRAJECTORY";
        case proto::MsgType::kStart: return "START";
        case proto::MsgType::kStop: return "STOP";
        case proto::MsgType::kReset: return "RESET";
        case proto::MsgType::kStatus: return "STATUS";
        case proto::MsgType::kStatusReport: return "STATUS_REPORT";
        case proto::MsgType::kSensor: return "SENSOR";
        case proto::MsgType::kActuator: return "ACTUATOR";
        case proto::MsgType::kTelemetry: return "TELEMETRY";
        case proto::MsgType::kAck: return "ACK";
        case proto::MsgType::kNack: return "NACK";
    }
    return "?";
}

class Session {
public:
    Session(const Scenario& sc, const PilOptions& o) : sc_(sc), o_(o), link_(sc) {}

    PilResult go(void (*progress)(double)) {
        const ScenarioProgram program(sc_);
        RunPlant plant(sc_, program.q0(), program.qd0(), true);
        QemuOptions qo;
        qo.qemu = o_.qemu;
        qo.image = o_.image;
        qo.icount_shift = o_.icount_shift;
        qo.gdb = o_.gdb;
        qo.machine = o_.machine;
        QemuProcess qemu(qo);
        qemu_ = &qemu;
        n_ = sc_.dof;
        try {
            handshake();
            tick(plant, nullptr, LinkAction::kSend);  // the firmware's first look at the encoders (SIL does the same)
            for (const Command& c : program.commands()) command(c.message, c.what);

            const int64_t ticks = o_.duration_s ? std::min<int64_t>(sc_.ticks, std::llround(*o_.duration_s * sc_.rate_hz))
                                                : sc_.ticks;
            PilResult result(n_);
            result.notes = program.notes();
            uint64_t saturated_ticks = 0;
            std::string state = "idle";
            std::vector<int32_t> limit;
            for (const auto& j : sc_.chain.joints) limit.push_back(static_cast<int32_t>(std::llround(j.tau_max * 65536.0)));
            const auto t0 = std::chrono::steady_clock::now();
            for (int64_t k = 0; k < ticks; ++k) {
                const std::vector<double> q = plant.q(), qd = plant.qd();
                proto::Telemetry tel{};
                if (link_.releases(k)) exchange(plant, held_, "tick " + std::to_string(k) + " (delayed frame)", &tel_);
                const uint16_t cost = tick(plant, &tel, link_.action(k));
                if (o_.tick_cost && tel.state == static_cast<uint8_t>(app::State::kRun)) {
                    result.tick_counts.push_back(cost);
                    result.stack_bytes = std::max<uint32_t>(result.stack_bytes, tel.fault);
                }
                const sil::TickRecord r = program.record(k, q, qd, tel);
                state = r.state;
                bool sat = false;
                for (int j = 0; j < n_; ++j) sat = sat || std::llabs(tel.tau[j]) == limit[static_cast<size_t>(j)];
                saturated_ticks += sat ? 1 : 0;
                result.log.add(r);
                plant.tick();
                if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(ticks));
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            result.info = program.info(scenario::Scalar::kFixed, wall, state, saturated_ticks);
            result.info.ticks = static_cast<uint64_t>(ticks);
            result.info.duration_s = static_cast<double>(ticks) / sc_.rate_hz;
            result.injected = {dropped_, corrupted_, delayed_, duplicated_};
            result.firmware = status();
            const proto::StatusReport& f = result.firmware;
            if (!link_.empty())
                result.notes.push_back(
                    "link faults: " + std::to_string(dropped_) + " SENSOR frames dropped, " + std::to_string(corrupted_) +
                    " corrupted, " + std::to_string(delayed_) + " delayed, " + std::to_string(duplicated_) +
                    " duplicated; the image counted " + std::to_string(f.rx_rejected) + " refused, " +
                    std::to_string(f.seq_lost) + " lost in sequence gaps, " + std::to_string(f.seq_duplicates) +
                    " repeats, " + std::to_string(f.samples_lost) + " ticks without a sample");
            return result;
        } catch (const std::exception& e) {
            throw std::runtime_error(std::string(e.what()) + "\n" + dump());
        }
    }

private:
    // --- frames ------------------------------------------------------------------
    void note(const char* dir, const proto::Message& m, std::size_t bytes, const std::string& extra = "") {
        char line[160];
        std::snprintf(line, sizeof line, "%s %-10s seq %5u  %3zu B%s", dir, type_name(m.type), m.seq, bytes,
                      extra.c_str());
        frames_.push_back(line);
        if (frames_.size() > kDumpFrames) frames_.pop_front();
    }
    std::string dump() const {
        std::string s = "last frames (-> host to firmware, <- firmware to host):";
        for (const std::string& f : frames_) s += "\n  " + f;
        const proto::EndpointCounters& c = host_.counters();
        s += "\nhost endpoint: " + std::to_string(c.rx_messages) + " received, " + std::to_string(c.rx_rejected) +
             " rejected (" + std::to_string(c.rx_bad_crc) + " bad CRC)";
        s += "\nQEMU: " + qemu_->command_line();
        return s;
    }

    void send(proto::Message m) {
        const std::size_t len = encode(m);
        note("->", m, len);
        last_sent_seq_ = m.seq;
        qemu_->write(host_.tx_data(), len);
    }

    // The next message from the firmware; every wait is bounded by the reply timeout.
    proto::Message receive(const std::string& what) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o_.reply_timeout_s);
        proto::Message m{};
        for (;;) {
            while (pos_ < rx_.size()) {
                const proto::RxEvent ev = host_.feed(rx_[pos_++], &m);
                if (ev == proto::RxEvent::kNone) continue;
                if (ev == proto::RxEvent::kRejected) {
                    note("<-", m, 0, std::string("  REJECTED: ") + error_text(static_cast<uint8_t>(host_.rx_error())));
                    throw std::runtime_error(what + ": a corrupt frame from the firmware (" +
                                             error_text(static_cast<uint8_t>(host_.rx_error())) + ")");
                }
                if (ev == proto::RxEvent::kRepeat) {
                    note("<-", m, 0, "  REPEAT");
                    throw std::runtime_error(what + ": a repeated frame from the firmware");
                }
                note("<-", m, 0);
                if (host_.seq_event() == proto::SeqEvent::kGap)
                    throw std::runtime_error(what + ": a sequence gap in the firmware's frames");
                return m;
            }
            rx_.clear();
            pos_ = 0;
            const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
            if (left <= 0) break;
            rx_ = qemu_->read(left);
        }
        throw std::runtime_error(what + ": no reply from the firmware within " + std::to_string(o_.reply_timeout_s) + " s");
    }

    proto::Message command(const proto::Message& m, const std::string& what) {
        send(m);
        const proto::Message got = receive(what);
        if (got.type == proto::MsgType::kNack)
            throw std::runtime_error(what + ": the firmware refused it (NACK: " + error_text(got.nack.error) + ")");
        if (got.type == proto::MsgType::kAck && got.ack.acked_seq != last_sent_seq_)
            throw std::runtime_error(what + ": ACK of seq " + std::to_string(got.ack.acked_seq) + ", expected " +
                                     std::to_string(last_sent_seq_));
        if (got.type != proto::MsgType::kAck && got.type != proto::MsgType::kHello)
            throw std::runtime_error(what + ": unexpected reply " + type_name(got.type));
        return got;
    }

    // The image's counters (STATUS -> STATUS_REPORT).
    proto::StatusReport status() {
        proto::Message m{};
        m.type = proto::MsgType::kStatus;
        send(m);
        const proto::Message r = receive("STATUS");
        if (r.type != proto::MsgType::kStatusReport)
            throw std::runtime_error(std::string("STATUS: expected STATUS_REPORT, got ") + type_name(r.type));
        return r.status;
    }

    void handshake() {
        proto::Message h{};
        h.type = proto::MsgType::kHello;
        h.hello = {kProtocolVersion, static_cast<uint8_t>(sc_.dof), sc_.rate_hz, 0};
        const proto::Message r = command(h, "HELLO");
        const uint32_t id = app::robot_id(sc_.robot.c_str());
        if (r.type != proto::MsgType::kHello || r.hello.protocol_version != kProtocolVersion ||
            r.hello.dof != sc_.dof || r.hello.tick_hz != sc_.rate_hz || r.hello.robot_id != id)
            throw std::runtime_error("HELLO: the image " + o_.image + " does not match the scenario (version " +
                                     std::to_string(r.hello.protocol_version) + ", " + std::to_string(r.hello.dof) +
                                     " joints, " + std::to_string(r.hello.tick_hz) + " Hz, robot id " +
                                     std::to_string(r.hello.robot_id) + "; want version " +
                                     std::to_string(kProtocolVersion) + ", " + std::to_string(sc_.dof) + " joints, " +
                                     std::to_string(sc_.rate_hz) + " Hz, robot " + sc_.robot + " id " +
                                     std::to_string(id) + ")");
    }

    // One lockstep tick: SENSOR -> ACTUATOR (+ TELEMETRY), torques to the plant,
    // with what the link does to the SENSOR frame (link_faults.hpp). When no
    // answer comes (the frame lost, refused or held back) the plant keeps the
    // torques last applied and *telemetry the last telemetry. Returns
    // ACTUATOR.fault (the tick's cost in bench images).
    uint16_t tick(RunPlant& plant, proto::Telemetry* telemetry, LinkAction act) {
        hal::sil::Backend& b = plant.backend();
        proto::Message s{};
        s.type = proto::MsgType::kSensor;
        s.sensor.tick = sensor_tick_++;
        s.sensor.n = static_cast<uint8_t>(n_);
        if (!b.read_encoders(s.sensor.counts, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorEncoderFault;
        if (b.read_velocities(s.sensor.rates, static_cast<unsigned>(n_))) s.sensor.status |= proto::kSensorHasRates;
        const std::string what = "tick " + std::to_string(s.sensor.tick);
        const std::size_t len = encode(s);
        Frame f{std::vector<uint8_t>(host_.tx_data(), host_.tx_data() + len), s.seq};
        uint16_t cost = 0;
        switch (act) {
            case LinkAction::kSend:
                cost = exchange(plant, f, what, &tel_);
                break;
            case LinkAction::kDuplicate:
                cost = exchange(plant, f, what, &tel_);
                note("->", s, len, "  DUPLICATE (injected)");
                qemu_->write(f.bytes.data(), f.bytes.size());  // the image must drop it: no answer
                ++duplicated_;
                break;
            case LinkAction::kDrop:
                note("->", s, len, "  DROPPED (injected)");
                ++dropped_;
                break;
            case LinkAction::kHold:
                note("->", s, len, "  HELD BACK (injected)");
                held_ = f;
                ++delayed_;
                break;
            case LinkAction::kCorrupt: {
                corrupt_frame(f.bytes.data(), f.bytes.size());
                note("->", s, len, "  CORRUPTED (injected)");
                qemu_->write(f.bytes.data(), f.bytes.size());
                const proto::Message r = receive(what);
                if (r.type != proto::MsgType::kNack || r.nack.error >= 0x20)
                    throw std::runtime_error(what + ": the corrupted SENSOR frame was not refused with a frame error (got " +
                                             type_name(r.type) + ")");
                ++corrupted_;
                break;
            }
        }
        if (telemetry != nullptr) *telemetry = tel_;
        return cost;
    }

    struct Frame {
        std::vector<uint8_t> bytes;  // the wire frame
        uint16_t seq = 0;
    };
    std::size_t encode(proto::Message& m) {
        const std::size_t len = host_.encode_next(&m);
        if (len == 0) throw std::runtime_error(std::string(type_name(m.type)) + ": cannot encode the frame");
        return len;
    }

    // Sends SENSOR frame f and applies the firmware's answer: ACTUATOR (the
    // torques; the power stage and brake follow its state, as the HAL calls
    // do in SIL), then TELEMETRY into *telemetry.
    uint16_t exchange(RunPlant& plant, const Frame& f, const std::string& what, proto::Telemetry* telemetry) {
        hal::sil::Backend& b = plant.backend();
        proto::Message shown{};
        shown.type = proto::MsgType::kSensor;
        shown.seq = f.seq;
        note("->", shown, f.bytes.size());
        last_sent_seq_ = f.seq;
        qemu_->write(f.bytes.data(), f.bytes.size());
        const proto::Message a = receive(what);
        if (a.type != proto::MsgType::kActuator || a.actuator.echoed_seq != f.seq || a.actuator.n != n_)
            throw std::runtime_error(what + ": expected the ACTUATOR answer to SENSOR seq " + std::to_string(f.seq) +
                                     ", got " + type_name(a.type) +
                                     (a.type == proto::MsgType::kNack ? std::string(" (") + error_text(a.nack.error) + ")"
                                                                      : std::string()));
        const auto st = static_cast<app::State>(a.actuator.state);
        const bool off = st == app::State::kStopped || st == app::State::kFault;
        if (off) {
            b.disable();
            b.set_brake(true);
        } else if (st == app::State::kRun && stopped_) {
            b.set_brake(false);
            b.enable();
        }
        stopped_ = off;
        if (!off) b.apply_torques(a.actuator.tau, static_cast<unsigned>(n_));
        const proto::Message t = receive(what);
        if (t.type != proto::MsgType::kTelemetry) throw std::runtime_error(what + ": expected TELEMETRY, got " + type_name(t.type));
        *telemetry = t.telemetry;
        return a.actuator.fault;
    }

    const Scenario& sc_;
    const PilOptions& o_;
    QemuProcess* qemu_ = nullptr;
    int n_ = 0;
    proto::Endpoint host_;
    std::vector<uint8_t> rx_;
    std::size_t pos_ = 0;
    uint16_t last_sent_seq_ = 0;
    uint32_t sensor_tick_ = 0;
    bool stopped_ = false;
    LinkFaults link_;
    Frame held_;               // the frame frame_delay holds back
    proto::Telemetry tel_{};   // the last telemetry received
    uint64_t dropped_ = 0, corrupted_ = 0, delayed_ = 0, duplicated_ = 0;
    std::deque<std::string> frames_;
};

}  // namespace

PilResult run_pil(const Scenario& sc, const PilOptions& o, void (*progress)(double)) {
    if (sc.dof != 2 && sc.dof != 3 && sc.dof != 4 && sc.dof != 7)
        throw std::runtime_error("tauq pil runs robots of 2, 3, 4 or 7 joints; " + sc.robot + " has " +
                                 std::to_string(sc.dof));
    return Session(sc, o).go(progress);
}

}  // namespace tauq::runner
