// The firmware application's whole control tick (firmware/app/application.hpp
// Application<S, N>::tick: encoders -> estimate -> reference sample ->
// controller -> limits -> motors) for the main controllers, in double, float
// and Q16.16, through the SIL HAL bound to an arm that stays still at a
// state of bench_states.hpp (so only firmware time is measured). Configured
// by the same CONFIGURE / TRAJECTORY / START messages the SIL runner sends;
// the run is restarted every kRestart ticks so the reference keeps moving.
// Names ROBOT.app_tick.CONTROLLER.SCALAR.
#include "fx/eigen.hpp"
// after fx/eigen.hpp (the firmware's Eigen configuration comes first)
#include <cstdio>
#include <benchmark/benchmark.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>

#include "app/application.hpp"
#include "bench/bench_controllers.hpp"
#include "bench/bench_states.hpp"
#include "bench/robot_tables.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/omni3.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "sil/sil.hpp"
#include "tauq/hal/hal.hpp"

namespace {

using namespace tauq;

constexpr int32_t kCountsPerRev = 1 << 18;
constexpr int kRestart = 2000;  // ticks: longer than the moves' acceleration phase

// Encoders read a fixed pose, ideal rate sensors read zero, torques are dropped.
class StillArm final : public hal::sil::Backend {
public:
    StillArm(unsigned n, const double* q) : n_(n) {
        for (unsigned i = 0; i < n; ++i) counts_[i] = static_cast<int32_t>(std::lround(q[i] * kCountsPerRev / (2 * M_PI)));
    }
    unsigned joint_count() const override { return n_; }
    bool read_encoders(int32_t* counts, unsigned n) const override {
        for (unsigned i = 0; i < n; ++i) counts[i] = counts_[i];
        return true;
    }
    bool read_velocities(int32_t* rate_raw, unsigned n) const override {
        for (unsigned i = 0; i < n; ++i) rate_raw[i] = 0;
        return true;
    }
    void apply_torques(const int32_t*, unsigned) override {}
    void disable() override {}
    void set_brake(bool) override {}

private:
    unsigned n_;
    int32_t counts_[hal::kMaxJoints] = {};
};

int32_t raw(double v) { return static_cast<int32_t>(std::lround(v * 65536)); }

proto::Message block(proto::MsgType type, uint8_t kind, std::initializer_list<int32_t> values) {
    proto::Message m{};
    m.type = type;
    proto::ParamBlock& b = type == proto::MsgType::kConfigure ? m.configure.params : m.trajectory.params;
    b.kind = kind;
    for (int32_t v : values) b.values[b.count++] = v;
    return m;
}

// Sends m; a NACK means the set-up is wrong, which makes the figure meaningless.
template <typename S, int N>
void send(app::Application<S, N>& a, const proto::Message& m) {
    proto::Message reply{};
    a.handle(m, &reply);
    if (reply.type != proto::MsgType::kAck) {
        std::fprintf(stderr, "bench_app_tick: message %d refused in state %d, faults 0x%x\n", static_cast<int>(m.type),
                     static_cast<int>(a.state()), static_cast<unsigned>(a.faults()));
        __builtin_trap();
    }
}
template <typename S, int N>
void configure(app::Application<S, N>& a, uint8_t item, std::initializer_list<int32_t> v) {
    send(a, block(proto::MsgType::kConfigure, static_cast<uint8_t>(item), v));
}
template <typename S, int N>
void per_joint(app::Application<S, N>& a, uint8_t item, double value) {
    proto::Message m = block(proto::MsgType::kConfigure, static_cast<uint8_t>(item), {});
    for (int i = 0; i < N; ++i) m.configure.params.values[m.configure.params.count++] = raw(value);
    send(a, m);
}
proto::Message command(proto::MsgType type) {
    proto::Message m{};
    m.type = type;
    return m;
}

enum class Setup { kPid, kComputedTorque, kOpSpace, kImpedance, kClik };

template <typename S, int N>
void bench_tick(benchmark::State& st, const model::ChainParams<double, N>& pd, const model::ChainParams<S, N>& p,
                Setup setup) {
    const bench::StateRing<N> ring = bench::make_states(pd);
    StillArm arm(N, ring.q[0]);
    hal::sil::bind(&arm);
    hal::sil::bind_link(nullptr);
    auto a = std::make_unique<app::Application<S, N>>(p, 1000, 0);
    a->tick();  // the first encoder reading
    proto::Message enc = block(proto::MsgType::kConfigure, static_cast<uint8_t>(proto::config::Encoders::kKind), {});
    for (int i = 0; i < N; ++i) enc.configure.params.values[enc.configure.params.count++] = kCountsPerRev;
    send(*a, enc);
    configure(*a, proto::config::Sensors::kKind, {1, raw(200)});
    // The arm stays still, so the supervisor's following-error and
    // frozen-encoder monitors would latch a fault within a few ticks, and the
    // encoder-jump monitor sees the first reading (taken before the encoder
    // resolution is set) jump; the restart below would then be refused. Those
    // monitors, torque saturation and the arithmetic monitor are off (0) here,
    // the others on.
    for (uint8_t item : {proto::config::LimitFollowing::kKind, proto::config::LimitEncoderJump::kKind}) {
        proto::Message m = block(proto::MsgType::kConfigure, static_cast<uint8_t>(item), {});
        for (int i = 0; i < N; ++i) m.configure.params.values[m.configure.params.count++] = 0;
        send(*a, m);
    }
    {
        configure(*a, proto::config::LimitTaskFollowing::kKind, {0});
        configure(*a, proto::config::LimitSaturation::kKind, {0});    // the still arm's error grows: torque clamps
        configure(*a, proto::config::ArithmeticMonitor::kKind, {0});  // and Q16.16 terms of the op-space laws saturate
        proto::Message m = block(proto::MsgType::kConfigure, static_cast<uint8_t>(proto::config::LimitEncoderStuck::kKind), {0});
        for (int i = 0; i < N; ++i) m.configure.params.values[m.configure.params.count++] = raw(1);
        send(*a, m);
    }
    const double wn = 10;
    app::ControllerKind kind = app::ControllerKind::kPid;
    int32_t variant = 0;
    if (setup == Setup::kPid) {
        per_joint(*a, proto::config::Kp::kKind, 100);
        per_joint(*a, proto::config::Ki::kKind, 10);
        per_joint(*a, proto::config::Kd::kKind, 10);
    } else if (setup == Setup::kComputedTorque || setup == Setup::kClik) {
        per_joint(*a, proto::config::Kp::kKind, wn * wn);
        per_joint(*a, proto::config::Kd::kKind, 2 * wn);
        kind = app::ControllerKind::kComputedTorque;
    }
    if (setup == Setup::kOpSpace || setup == Setup::kImpedance || setup == Setup::kClik) {
        const int32_t kp = raw(wn * wn), kd = raw(2 * wn);
        configure(*a, proto::config::TaskKp::kKind, {kp, kp, kp, kp, kp, kp});
        configure(*a, proto::config::TaskKd::kKind, {kd, kd, kd, kd, kd, kd});
        configure(*a, proto::config::NullDamping::kKind, {raw(5)});
        kind = setup == Setup::kOpSpace   ? app::ControllerKind::kOpSpace
               : setup == Setup::kClik    ? app::ControllerKind::kIkComputedTorque
                                          : app::ControllerKind::kImpedance;
        if (setup == Setup::kImpedance) configure(*a, proto::config::TaskMd::kKind, {raw(1), raw(1), raw(1)});
        if (setup == Setup::kClik) variant = 1;
    }
    configure(*a, proto::config::Controller::kKind, {static_cast<int32_t>(kind), variant, 0});
    if (!app::is_task_space(kind)) {  // app/controller_kinds.hpp: a joint reference
        // A 2 s quintic joint move to the next state of the ring.
        proto::Message m = block(proto::MsgType::kTrajectory, static_cast<uint8_t>(proto::trajectory::JointMove::kKind), {2, 2000});
        proto::ParamBlock& b = m.trajectory.params;
        for (int i = 0; i < N; ++i) b.values[b.count++] = raw(ring.q[1][i]);
        for (int i = 0; i < 3 * N; ++i) b.values[b.count++] = raw(10);  // v, a, j limits (the duration sets the pace)
        send(*a, m);
    } else {
        // A 5 s cubic circle of radius 5 cm from the end effector's pose at START.
        send(*a, block(proto::MsgType::kTrajectory, static_cast<uint8_t>(proto::trajectory::Circle::kKind),
                       {1, 5000, 0, 0, raw(0.05), 0, 0, 0, raw(1), 0, 0}));
    }
    const proto::Message start = command(proto::MsgType::kStart), stop = command(proto::MsgType::kStop);
    send(*a, start);
    int k = 0;
    for (auto _ : st) {
        a->tick();
        benchmark::DoNotOptimize(a->tau_raw());
        if (++k == kRestart) {
            send(*a, stop);
            send(*a, start);
            k = 0;
        }
    }
    hal::sil::bind(nullptr);
}

template <typename S>
void register_ticks() {
    namespace r = robots;
    const std::string post = std::string(".") + bench::scalar_name<S>();
    const auto& rrr3 = bench::robot_tables<S>(r::rrr3::kParams, r::rrr3::kParamsQ16);
    const auto& omni3 = bench::robot_tables<S>(r::omni3::kParams, r::omni3::kParamsQ16);
    const auto& iiwa14 = bench::robot_tables<S>(r::iiwa14::kParams, r::iiwa14::kParamsQ16);
    const auto reg3 = [&](const char* name, const model::ChainParams<double, 3>& pd, const model::ChainParams<S, 3>& p,
                          Setup s) {
        benchmark::RegisterBenchmark((std::string(name) + post).c_str(),
                                     [&pd, &p, s](benchmark::State& st) { bench_tick<S, 3>(st, pd, p, s); });
    };
    const auto reg7 = [&](const char* name, Setup s) {
        benchmark::RegisterBenchmark((std::string(name) + post).c_str(), [&iiwa14, s](benchmark::State& st) {
            bench_tick<S, 7>(st, r::iiwa14::kParams, iiwa14, s);
        });
    };
    reg3("rrr3.app_tick.computed_torque", r::rrr3::kParams, rrr3, Setup::kComputedTorque);
    reg3("rrr3.app_tick.op_space", r::rrr3::kParams, rrr3, Setup::kOpSpace);
    reg3("omni3.app_tick.pid", r::omni3::kParams, omni3, Setup::kPid);
    reg3("omni3.app_tick.impedance", r::omni3::kParams, omni3, Setup::kImpedance);
    reg7("iiwa14.app_tick.op_space_pose", Setup::kOpSpace);
    reg7("iiwa14.app_tick.clik", Setup::kClik);
}

const bool registered = [] {
    register_ticks<double>();
    register_ticks<float>();
    register_ticks<fx::q16>();
    return true;
}();

}  // namespace
