// Where a SIL tick's host time goes, part by part (the whole loop's real-time
// factor comes from `tauq sil` itself, see host/tools/bench_report.py):
//  - ROBOT.plant_tick.substepsK: one control period of the ODE plant
//    (plant/ode_plant.cpp, K dWorldStep substeps; 4 is the default) through
//    its HAL backend, under constant torques;
//  - ROBOT.telemetry_frame: one TELEMETRY message encoded by the
//    firmware's endpoint and decoded byte by byte by the host's;
//  - ROBOT.log_record: one tick's sil::TickRecord filled as the SIL runner
//    fills it and added to the run log (host/sil/run_log.cpp);
//    ROBOT.log_record_moved: the same with reserved vectors, moved into a
//    reserved log (what the runner could do).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

// As host/runner/sil_runner.cpp fills a record per tick (vectors pushed back
// joint by joint), then RunLog::add; `moved`: the same with the vectors
// reserved, the log reserved for the run and the record moved into it. The
// log grows as in a run; a new one is made every kRestartTicks records (not
// timed) to bound memory.
void log_record(benchmark::State& st, int dof, bool moved) {
    const std::vector<double> q(static_cast<size_t>(dof), 0.5), qd(static_cast<size_t>(dof), -0.1);
    const auto fresh_log = [&] {
        auto log = std::make_unique<sil::RunLog>(dof);
        if (moved) log->reserve(kRestartTicks);
        return log;
    };
    auto log = fresh_log();
    int64_t k = 0;
    for (auto _ : st) {
        sil::TickRecord r;
        r.t = static_cast<double>(k) / 1000;
        r.q = q;
        r.qd = qd;
        if (moved) {
            for (std::vector<double>* v : {&r.q_des, &r.qd_des, &r.tau}) v->reserve(static_cast<size_t>(dof));
            r.tau_raw.reserve(static_cast<size_t>(dof));
        }
        for (int i = 0; i < dof; ++i) {
            r.q_des.push_back(0.25 * i);
            r.qd_des.push_back(0.5);
            r.tau.push_back(1.5);
            r.tau_raw.push_back(98304);
        }
        r.e_norm = 1e-3;
        r.state = "run";
        if (moved) {
            log->add(std::move(r));
        } else {
            log->add(r);
        }
        if (++k % kRestartTicks == 0) {
            st.PauseTiming();
            log = fresh_log();
            st.ResumeTiming();
        }
    }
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
        for (const bool moved : {false, true}) {
            benchmark::RegisterBenchmark((std::string(robot) + (moved ? ".log_record_moved" : ".log_record")).c_str(),
                                         [dof, moved](benchmark::State& st) { log_record(st, dof, moved); });
        }
    }
    return true;
}();

}  // namespace
