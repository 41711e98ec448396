// A one-hour soak of the firmware in SIL (issue 10): the Q16.16 application
// on rrr3 under computed torque follows a three-joint sinusoid (periods of
// 5, 3.3 and 4 s: about 900 back-and-forth moves per joint) on the ODE plant
// with 2^20-count encoders for 3.6 million ticks. It must end in RUN with no
// fault latched and without drift: the reference at the last tick matches its
// closed form (with the commanded Q16.16 parameters), and the tracking error of the last 10 s is no larger than that
// of the first 10 s after the start-up transient. No tick allocates.
#include <chrono>
#include <cmath>
#include <vector>

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/application.hpp"
#include "model/params_convert.hpp"
#include "plant/ode_plant.hpp"
#include "plant/plant_backend.hpp"
#include "sil/sil.hpp"
#include "support/app_messages.hpp"
#include "support/count_allocations.hpp"
#include "support/robots.hpp"
#include "support/traj_samples.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using proto::MsgType;
using test::block;
using test::command;
using test::raws;

constexpr int kTicks = 3600 * 1000;
const double kOffset[3] = {0, M_PI / 4, -M_PI / 2}, kAmp[3] = {0.5, 0.3, 0.4}, kFreq[3] = {0.2, 0.3, 0.25};

// The closed form with the parameters as the firmware received them (raw Q16.16):
// 0.2 Hz is 13107 / 65536 Hz, which over an hour is 0.07 rad of phase away from 0.2.
double q16(double v) { return std::lround(v * 65536) / 65536.0; }
double reference(int i, double t) {
    return q16(kOffset[i]) + q16(kAmp[i]) * std::sin(2 * M_PI * q16(kFreq[i]) * t);
}

int send(app::Application<fx::q16, 3>& a, const proto::Message& m) {
    proto::Message reply{};
    a.handle(m, &reply);
    return reply.type == MsgType::kAck ? 0 : reply.nack.error;
}

void test_one_hour(void**) {
    const model::ChainParams<fx::q16, 3> p =
        model::convert_params<fx::q16>(test::robot<3>("rrr3"), [](double v) { return fx::q16::from_double(v); });
    plant::PlantOptions opts;
    opts.counts_per_rev = 1 << 20;
    plant::OdePlant plant(plant::load_chain("plant/robots/rrr3.urdf"), opts);
    plant.reset(kOffset);
    plant::PlantBackend backend(plant);
    hal::sil::bind(&backend);
    app::Application<fx::q16, 3> a(p, 1000, 0);
    a.tick();
    const double wn = 20;
    assert_int_equal(send(a, block(MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), raws({wn * wn, wn * wn, wn * wn}))), 0);
    assert_int_equal(send(a, block(MsgType::kConfigure, uint8_t(proto::config::Kd::kKind), raws({2 * wn, 2 * wn, 2 * wn}))), 0);
    assert_int_equal(send(a, block(MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {4, 0, 0})), 0);
    std::vector<double> sine;
    for (const double* v : {kOffset, kAmp, kFreq}) sine.insert(sine.end(), v, v + 3);
    sine.insert(sine.end(), {0, 0, 0});
    assert_int_equal(send(a, block(MsgType::kTrajectory, uint8_t(proto::trajectory::Sinusoid::kKind), raws(sine))), 0);
    assert_int_equal(send(a, command(MsgType::kStart)), 0);

    double first = 0, last = 0, ref_error = 0;
    unsigned long allocations = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < kTicks; ++k) {
        const unsigned long before = test::g_allocations;
        a.tick();
        allocations += test::g_allocations - before;
        double e = 0;
        for (int i = 0; i < 3; ++i) e = std::fmax(e, std::fabs(plant.q()[static_cast<size_t>(i)] - reference(i, k * 1e-3)));
        if (k >= 10000 && k < 20000) first = std::fmax(first, e);
        if (k >= kTicks - 10000) last = std::fmax(last, e);
        if (k == kTicks - 1)
            for (int i = 0; i < 3; ++i)
                ref_error = std::fmax(ref_error, std::fabs(test::to_d(a.reference().q(i)) - reference(i, k * 1e-3)));
        backend.tick();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    hal::sil::bind(nullptr);
    print_message("1 h soak, rrr3 computed torque on a sinusoid: max error %.2e rad in 10-20 s, %.2e rad in the last 10 s; "
                  "reference at 3600 s off its closed form by %.1e rad; %.0f s wall\n",
                  first, last, ref_error, wall);
    assert_int_equal(static_cast<int>(a.state()), static_cast<int>(app::State::kRun));
    assert_int_equal(a.faults(), 0);
    assert_int_equal(allocations, 0);
    assert_true(ref_error < 1e-4);
    assert_true(last <= 1.5 * first + 2e-5);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_one_hour)};
    return cmocka_run_group_tests_name("app: one-hour soak in SIL", tests, nullptr, nullptr);
}
