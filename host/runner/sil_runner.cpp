#include "host/runner/sil_runner.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/application.hpp"
#include "model/params_convert.hpp"
#include "proto/endpoint.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <stdexcept>

#include "host/runner/run_plant.hpp"
#include "host/runner/scenario_program.hpp"
#include "plant/urdf_chain.hpp"
#include "sil/sil.hpp"

namespace tauq::runner {
namespace {

using scenario::Scenario;

// ---------------------------------------------------------------------------
// The in-memory link: bytes the host sends to the firmware and back.

class MemoryLink final : public hal::sil::Link {
public:
    std::deque<uint8_t> to_firmware, to_host;
    std::size_t read(uint8_t* buf, std::size_t cap) override {  // the firmware's link_read
        std::size_t n = 0;
        for (; n < cap && !to_firmware.empty(); ++n) {
            buf[n] = to_firmware.front();
            to_firmware.pop_front();
        }
        return n;
    }
    std::size_t write(const uint8_t* data, std::size_t len) override {  // the firmware's link_write
        to_host.insert(to_host.end(), data, data + len);
        return len;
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
        std::string state = "idle";
        const auto t0 = std::chrono::steady_clock::now();
        for (int64_t k = 0; k < sc_.ticks; ++k) {
            const std::vector<double> q = plant.q(), qd = plant.qd();
            app_->tick();
            proto::Message tel{};
            if (app_->telemetry(&tel)) fw_.send(&tel);
            const sil::TickRecord r = program.record(k, q, qd, receive_telemetry());
            state = r.state;
            if (app_->saturated() != 0) ++saturated_ticks;
            result.log.add(r);
            plant.tick();
            if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(sc_.ticks));
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
        while (!link_->to_host.empty()) {
            const uint8_t byte = link_->to_host.front();
            link_->to_host.pop_front();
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