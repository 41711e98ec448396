#include "host/runner/sil_runner.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/application.hpp"
#include "model/params_convert.hpp"
#include "proto/endpoint.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "host/runner/run_plant.hpp"
#include "host/runner/scenario_program.hpp"
#include "host/runner/tick_sample.hpp"
#include "plant/urdf_chain.hpp"
#include "sil/sil.hpp"

namespace tauq::runner {
namespace {

using scenario::Scenario;

// ---------------------------------------------------------------------------
// The in-memory link: bytes the host sends to the firmware and back.

class MemoryLink final : public hal::sil::Link {
public:
    // Bytes not yet read are [*_head, end): the buffers are emptied (capacity
    // kept) once read to the end, so a run reuses the same storage every tick.
    std::vector<uint8_t> to_firmware, to_host;
    std::size_t firmware_head = 0, host_head = 0;

    std::size_t read(uint8_t* buf, std::size_t cap) override {  // the firmware's link_read
        const std::size_t n = std::min(cap, to_firmware.size() - firmware_head);
        std::copy_n(to_firmware.begin() + static_cast<std::ptrdiff_t>(firmware_head), n, buf);
        firmware_head += n;
        if (firmware_head == to_firmware.size()) {
            to_firmware.clear();
            firmware_head = 0;
        }
        return n;
    }
    std::size_t write(const uint8_t* data, std::size_t len) override {  // the firmware's link_write
        to_host.insert(to_host.end(), data, data + len);
        return len;
    }
    // The next byte for the host; false when none is waiting.
    bool next_to_host(uint8_t* byte) {
        if (host_head == to_host.size()) {
            to_host.clear();
            host_head = 0;
            return false;
        }
        *byte = to_host[host_head++];
        return true;
    }
};

// ---------------------------------------------------------------------------

template <typename S, int N>
class Run {
public:
    Run(const Scenario& sc, scenario::Scalar scalar) : sc_(sc), scalar_(scalar) {}

    SilResult go(void (*progress)(double)) {
        const model::ChainParams<double, N> pd = plant::to_params<N>(sc_.chain);
        const model::ChainParams<S, N> ps = model::convert_params<S>(pd, [](double v) { return to_s(v); });
        const ScenarioProgram program(sc_);
        RunPlant plant(sc_, program.q0(), program.qd0());
        MemoryLink link;
        link_ = &link;
        hal::sil::bind(&plant.backend());
        hal::sil::bind_link(&link);
        hal::sil::set_tick_hz(sc_.rate_hz);
        struct Unbind {
            ~Unbind() {
                hal::sil::bind(nullptr);
                hal::sil::bind_link(nullptr);
            }
        } unbind;

        auto firmware = std::make_unique<app::Application<S, N>>(ps, sc_.rate_hz, 0);
        app_ = firmware.get();
        app_->tick();  // the firmware's first look at the encoders
        handshake();
        for (const Command& c : program.commands()) send(c.message, c.what);

        SilResult result(N);
        result.notes = program.notes();
        uint64_t saturated_ticks = 0;
        std::vector<TickSample<N>> samples;
        samples.reserve(static_cast<std::size_t>(sc_.ticks));
        const auto t0 = std::chrono::steady_clock::now();
        for (int64_t k = 0; k < sc_.ticks; ++k) {
            TickSample<N> s;
            s.keep_state(plant.q(), plant.qd());  // before plant.tick() moves it on
            app_->tick();
            proto::Message tel{};
            if (app_->telemetry(&tel)) fw_.send(&tel);
            s.keep(receive_telemetry());
            samples.push_back(s);
            if (app_->saturated() != 0) ++saturated_ticks;
            plant.tick();
            if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(sc_.ticks));
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        result.log.reserve(samples.size());
        std::vector<double> q(N), qd(N);
        for (std::size_t k = 0; k < samples.size(); ++k) {
            const TickSample<N>& s = samples[k];
            std::copy(s.q.begin(), s.q.end(), q.begin());
            std::copy(s.qd.begin(), s.qd.end(), qd.begin());
            result.log.add(program.record(static_cast<int64_t>(k), q, qd, s.telemetry()));
        }
        const std::string state =
            samples.empty() ? "idle" : app::state_name(static_cast<app::State>(samples.back().state));
        result.info = program.info(scalar_, wall, state, saturated_ticks);
        return result;
    }

private:
    static S to_s(double v) {
        if constexpr (fx::kIsFixed<S>) {
            return S::from_double(v);
        } else {
            return static_cast<S>(v);
        }
    }

    static proto::Message command(proto::MsgType type) {
        proto::Message m{};
        m.type = type;
        return m;
    }


    // Host -> firmware -> host: the firmware handles every whole frame it
    // received and answers; returns the reply.
    proto::Message send(proto::Message m, const std::string& what) {
        const std::size_t len = host_.encode_next(&m);
        if (len == 0) throw std::runtime_error(what + ": cannot encode the frame");
        link_->to_firmware.insert(link_->to_firmware.end(), host_.tx_data(), host_.tx_data() + len);
        proto::Message in{}, reply{};
        for (;;) {
            const proto::RxEvent ev = fw_.poll(&in);
            if (ev == proto::RxEvent::kNone) break;
            if (ev == proto::RxEvent::kMessage) {
                app_->handle(in, &reply);
                fw_.send(&reply);
            } else if (ev == proto::RxEvent::kRejected) {
                throw std::runtime_error(what + ": the firmware rejected the frame (" +
                                         error_text(static_cast<uint8_t>(fw_.rx_error())) + ")");
            }
        }
        proto::Message got{};
        if (!next_from_firmware(&got)) throw std::runtime_error(what + ": no reply from the firmware");
        if (got.type == proto::MsgType::kNack)
            throw std::runtime_error(what + ": the firmware refused it (NACK: " + error_text(got.nack.error) + ")");
        if (got.type != proto::MsgType::kAck && got.type != proto::MsgType::kHello)
            throw std::runtime_error(what + ": unexpected reply");
        return got;
    }

    bool next_from_firmware(proto::Message* out) {
        uint8_t byte = 0;
        while (link_->next_to_host(&byte)) {
            const proto::RxEvent ev = host_.feed(byte, out);
            if (ev == proto::RxEvent::kMessage) return true;
            if (ev == proto::RxEvent::kRejected) throw std::runtime_error("a corrupt frame from the firmware");
            if (ev == proto::RxEvent::kRepeat) throw std::runtime_error("a repeated frame from the firmware");
        }
        return false;
    }

    proto::Telemetry receive_telemetry() {
        proto::Message m{};
        if (!next_from_firmware(&m) || m.type != proto::MsgType::kTelemetry)
            throw std::runtime_error("tick " + std::to_string(app_->ticks()) + ": no TELEMETRY from the firmware");
        if (host_.seq_event() == proto::SeqEvent::kGap) throw std::runtime_error("a sequence gap in the telemetry");
        return m.telemetry;
    }

    void handshake() {
        const proto::Message h = send(command(proto::MsgType::kHello), "HELLO");
        if (h.type != proto::MsgType::kHello || h.hello.dof != N || h.hello.tick_hz != sc_.rate_hz)
            throw std::runtime_error("HELLO: the firmware does not match the scenario (DOF, rate)");
    }

    const Scenario& sc_;
    scenario::Scalar scalar_;
    MemoryLink* link_ = nullptr;
    app::Application<S, N>* app_ = nullptr;
    proto::Endpoint host_, fw_;
};

template <int N>
SilResult run_n(const Scenario& sc, scenario::Scalar scalar, void (*progress)(double)) {
    switch (scalar) {
        case scenario::Scalar::kDouble: return Run<double, N>(sc, scalar).go(progress);
        case scenario::Scalar::kFloat: return Run<float, N>(sc, scalar).go(progress);
        case scenario::Scalar::kFixed: break;
    }
    return Run<fx::q16, N>(sc, scalar).go(progress);
}

}  // namespace

SilResult run_sil(const Scenario& sc, scenario::Scalar scalar, void (*progress)(double)) {
    switch (sc.dof) {
        case 2: return run_n<2>(sc, scalar, progress);
        case 3: return run_n<3>(sc, scalar, progress);
        case 4: return run_n<4>(sc, scalar, progress);
        case 7: return run_n<7>(sc, scalar, progress);
        default: throw std::runtime_error("tauq sil runs robots of 2, 3, 4 or 7 joints; " + sc.robot + " has " +
                                          std::to_string(sc.dof));
    }
}

}  // namespace tauq::runner