// Where a SIL tick's host time goes, part by part (the whole loop's real-time
// factor comes from `tauq sil` itself, see host/tools/bench_report.py):
//  - ROBOT.plant_tick.substepsK: one control period of the ODE plant
//    (plant/ode_plant.cpp, K dWorldStep substeps; 4 is the default) through
//    its HAL backend, under constant torques;
//  - ROBOT.telemetry_frame: one TELEMETRY message encoded by the
//    firmware's endpoint and decoded byte by byte by the host's;
//  - ROBOT.tick_sample: what the session's run loop keeps of a tick, the
//    plant state and the telemetry added to runner::TickSamples, reserved
//    for the run (host/runner/tick_sample.hpp);
//  - ROBOT.log_record: one tick's sil::TickRecord filled and added to the
//    run log (host/sil/run_log.cpp), which the runner does after the loop.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host/runner/tick_sample.hpp"
#include "host/sil/run_log.hpp"
#include "plant/ode_plant.hpp"
#include "plant/plant_backend.hpp"
#include "plant/urdf_chain.hpp"
#include "proto/endpoint.hpp"

namespace {

using namespace tauq;

constexpr int kRestartTicks = 5000;  // the free-swinging arm is reset to its start pose this often

// Start poses away from singular and limit configurations.
std::vector<double> start_pose(const std::string& robot) {
    if (robot == "rrr3") return {0, 0.785398, -1.570796};
    if (robot == "omni3") return {0, 0.3, -0.3};
    return {0, 0.5, 0, -1, 0, 0.5, 0};
}

void plant_tick(benchmark::State& st, const std::string& robot, int substeps) {
    const plant::Chain chain = plant::load_chain("plant/robots/" + robot + ".urdf");
    plant::PlantOptions opts;
    opts.substeps = substeps;
    plant::OdePlant plant(chain, opts);
    const std::vector<double> q0 = start_pose(robot);
    plant.reset(q0.data());
    plant::PlantBackend backend(plant);
    std::vector<int32_t> tau(q0.size(), 1 << 16);  // 1 N·m on every joint
    backend.apply_torques(tau.data(), static_cast<unsigned>(tau.size()));
    int k = 0;
    for (auto _ : st) {
        backend.tick();
        benchmark::DoNotOptimize(plant.q().data());
        if (++k == kRestartTicks) {
            plant.reset(q0.data());
            k = 0;
        }
    }
}

void telemetry_frame(benchmark::State& st, int dof) {
    proto::Endpoint firmware, host;
    proto::Message tel{};
    tel.type = proto::MsgType::kTelemetry;
    tel.telemetry.n = static_cast<uint8_t>(dof);
    for (int i = 0; i < dof; ++i) {
        tel.telemetry.q[i] = 1000 * (i + 1);
        tel.telemetry.qd[i] = -300 * i;
        tel.telemetry.tau[i] = 70000 + i;
    }
    proto::Message got{};
    for (auto _ : st) {
        ++tel.telemetry.tick;
        const std::size_t len = firmware.encode_next(&tel);
        const uint8_t* bytes = firmware.tx_data();
        proto::RxEvent ev = proto::RxEvent::kNone;
        for (std::size_t i = 0; i < len; ++i) ev = host.feed(bytes[i], &got);
        if (ev != proto::RxEvent::kMessage) st.SkipWithError("the telemetry frame did not decode");
        benchmark::DoNotOptimize(got);
    }
}

// The log grows as in a run; a new one is made every kRestartTicks records
// (not timed) to bound memory, so its pages are mostly reused: a real run
// also pays for first touching them (about 13 us per 4 KiB page on the build
// machine, a VM).
void log_record(benchmark::State& st, int dof) {
    const std::vector<double> q(static_cast<size_t>(dof), 0.5), qd(static_cast<size_t>(dof), -0.1);
    const auto fresh_log = [&] {
        auto log = std::make_unique<sil::RunLog>(dof);
        log->reserve(kRestartTicks);
        return log;
    };
    auto log = fresh_log();
    int64_t k = 0;
    for (auto _ : st) {
        sil::TickRecord r;
        r.t = static_cast<double>(k) / 1000;
        r.q = q;
        r.qd = qd;
        r.q_des.assign(static_cast<size_t>(dof), 0.25);
        r.qd_des.assign(static_cast<size_t>(dof), 0.5);
        r.tau.assign(static_cast<size_t>(dof), 1.5);
        r.tau_raw.assign(static_cast<size_t>(dof), 98304);
        r.e_norm = 1e-3;
        r.state = "run";
        log->add(std::move(r));
        if (++k % kRestartTicks == 0) {
            st.PauseTiming();
            log = fresh_log();
            st.ResumeTiming();
        }
    }
}

// The same growth for what the run loop keeps (runner::TickSamples).
template <int N>
void tick_sample(benchmark::State& st) {
    const std::vector<double> q(N, 0.5), qd(N, -0.1);
    proto::Telemetry tel{};
    tel.n = N;
    for (int i = 0; i < N; ++i) tel.q_des[i] = tel.qd_des[i] = tel.tau[i] = 98304 + i;
    auto samples = std::make_unique<runner::TickSamples>(N, kRestartTicks);
    for (auto _ : st) {
        samples->add(q, qd, tel);
        if (samples->size() == static_cast<std::size_t>(kRestartTicks)) {
            st.PauseTiming();
            samples = std::make_unique<runner::TickSamples>(N, kRestartTicks);
            st.ResumeTiming();
        }
    }
    benchmark::DoNotOptimize(samples.get());
}

const bool registered = [] {
    for (const char* robot : {"rrr3", "omni3", "iiwa14"}) {
        for (int substeps : {1, 2, 4}) {
            benchmark::RegisterBenchmark((std::string(robot) + ".plant_tick.substeps" + std::to_string(substeps)).c_str(),
                                         [robot, substeps](benchmark::State& st) { plant_tick(st, robot, substeps); });
        }
        const int dof = std::string(robot) == "iiwa14" ? 7 : 3;
        benchmark::RegisterBenchmark((std::string(robot) + ".telemetry_frame").c_str(),
                                     [dof](benchmark::State& st) { telemetry_frame(st, dof); });
        benchmark::RegisterBenchmark((std::string(robot) + ".log_record").c_str(),
                                     [dof](benchmark::State& st) { log_record(st, dof); });
        benchmark::RegisterBenchmark((std::string(robot) + ".tick_sample").c_str(),
                                     dof == 7 ? tick_sample<7> : tick_sample<3>);
    }
    return true;
}();

}  // namespace
