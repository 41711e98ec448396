// The firmware application (firmware/app/application.hpp) through the SIL
// HAL against the RK4 reference plant: computed torque on rrr3 tracks a
// quintic joint move (seed 001's q0 -> qf) with the error dynamics of its
// gains, in double and in Q16.16, from encoder counts; commands that are
// malformed or arrive in the wrong state are NACKed and change nothing;
// STOP turns the torque off and engages the brake. The firmware tick
// allocates nothing (counting allocator around every tick).
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/application.hpp"
#include "fx/eigen.hpp"
#include "model/params_convert.hpp"
#include "plant/plant_backend.hpp"
#include "plant/reference_plant.hpp"
#include "sil/sil.hpp"
#include "support/count_allocations.hpp"
#include "support/robots.hpp"
#include "support/traj_samples.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using app::Application;
using fx::q16;

proto::Message block(proto::MsgType type, uint8_t kind, const std::vector<int32_t>& values, uint16_t seq = 1) {
    proto::Message m{};
    m.type = type;
    m.seq = seq;
    proto::ParamBlock& b = type == proto::MsgType::kConfigure ? m.configure.params : m.trajectory.params;
    b.kind = kind;
    b.count = static_cast<uint8_t>(values.size());
    for (size_t i = 0; i < values.size(); ++i) b.values[i] = values[i];
    return m;
}
proto::Message command(proto::MsgType type, uint16_t seq = 1) {
    proto::Message m{};
    m.type = type;
    m.seq = seq;
    return m;
}
int32_t raw(double v) { return static_cast<int32_t>(std::lround(v * 65536)); }
std::vector<int32_t> raws(const std::vector<double>& v) {
    std::vector<int32_t> r;
    for (double x : v) r.push_back(raw(x));
    return r;
}

template <typename S>
bool acked(Application<S, 3>& a, const proto::Message& m) {
    proto::Message reply{};
    a.handle(m, &reply);
    return reply.type == proto::MsgType::kAck && reply.ack.acked_seq == m.seq;
}
template <typename S>
int nack_code(Application<S, 3>& a, const proto::Message& m) {
    proto::Message reply{};
    a.handle(m, &reply);
    return reply.type == proto::MsgType::kNack ? reply.nack.error : -1;
}

const double kQ0[3] = {0, M_PI / 4, -M_PI / 2};
const std::vector<double> kQf = {M_PI / 2, M_PI / 2, 0};

// Configures computed torque (wn = 4 pi, zeta = 1) and a 2 s quintic move,
// runs 2.5 s, returns the worst joint tracking error and the final error.
template <typename S>
void run_computed_torque(double& worst, double& final_err) {
    const model::ChainParams<double, 3> pd = test::robot<3>("rrr3");
    const model::ChainParams<S, 3> p = model::convert_params<S>(pd, [](double v) { return test::from_d<S>(v); });
    plant::PlantOptions opts;
    opts.counts_per_rev = 1 << 20;
    plant::ReferencePlant plant(plant::load_chain("plant/robots/rrr3.urdf"), opts);
    plant.reset(kQ0);
    plant::PlantBackend backend(plant);
    hal::sil::bind(&backend);
    Application<S, 3> a(p, 1000, 3);
    a.tick();  // first estimate of the start position
    const double wn = 4 * M_PI;
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), raws({wn * wn, wn * wn, wn * wn}))));
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Kd::kKind), raws({2 * wn, 2 * wn, 2 * wn}))));
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Sensors::kKind), {0, raw(200)})));
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {4, 0, 0})));
    std::vector<int32_t> move = {2, 2000};  // quintic, 2 s
    for (double v : kQf) move.push_back(raw(v));
    for (int k = 0; k < 9; ++k) move.push_back(raw(10));  // limits (unused with a duration... but checked > 0)
    assert_true(acked(a, block(proto::MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), move)));
    assert_true(acked(a, command(proto::MsgType::kStart)));
    assert_int_equal(static_cast<int>(a.state()), static_cast<int>(app::State::kRun));
    worst = 0;
    unsigned long firmware_allocations = 0;
    for (int k = 0; k < 2500; ++k) {
        const unsigned long before = test::g_allocations;
        a.tick();  // the firmware's control tick: must not allocate
        firmware_allocations += test::g_allocations - before;
        backend.tick();
        for (int i = 0; i < 3; ++i) {
            const double want = test::to_d(a.reference().q(i));
            worst = std::fmax(worst, std::fabs(plant.q()[static_cast<size_t>(i)] - want));
        }
    }
    assert_int_equal(firmware_allocations, 0);
    final_err = 0;
    for (int i = 0; i < 3; ++i) final_err = std::fmax(final_err, std::fabs(plant.q()[static_cast<size_t>(i)] - kQf[static_cast<size_t>(i)]));
    hal::sil::bind(nullptr);
}

// A finer encoder configured after the first sample (as tauq sil does): the
// sample before read 0.79 rad as 3.14 in the default 2^20 scale, which is no
// encoder jump (it latched one before Supervisor::forget_sensors()).
template <typename S>
void finer_encoder_configured(int32_t counts_per_rev) {
    const model::ChainParams<double, 3> pd = test::robot<3>("rrr3");
    const model::ChainParams<S, 3> p = model::convert_params<S>(pd, [](double v) { return test::from_d<S>(v); });
    plant::PlantOptions opts;
    opts.counts_per_rev = counts_per_rev;
    plant::ReferencePlant plant(plant::load_chain("plant/robots/rrr3.urdf"), opts);
    plant.reset(kQ0);
    plant::PlantBackend backend(plant);
    hal::sil::bind(&backend);
    Application<S, 3> a(p, 1000, 3);
    a.tick();
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Encoders::kKind),
                               {counts_per_rev, counts_per_rev, counts_per_rev})));
    assert_true(std::fabs(test::to_d(a.q()(1)) - kQ0[1]) < 1e-4);  // at once, from the last counts
    for (int k = 0; k < 5; ++k) {
        a.tick();
        backend.tick();
    }
    assert_int_equal(a.faults(), 0);
    assert_true(std::fabs(test::to_d(a.q()(1)) - kQ0[1]) < 1e-4);
    hal::sil::bind(nullptr);
}

void test_finer_encoder_no_jump(void**) {
    finer_encoder_configured<double>(1 << 24);
    finer_encoder_configured<q16>(1 << 22);
}

void test_computed_torque_tracks(void**) {
    double wd, fd, wf, ff;
    run_computed_torque<double>(wd, fd);
    run_computed_torque<q16>(wf, ff);
    print_message("rrr3 computed torque, quintic 2 s move, encoders 2^20/rev: worst error %.2e rad (double), %.2e rad (Q16); "
                  "final %.2e / %.2e rad\n",
                  wd, wf, fd, ff);
    assert_true(wd < 2e-3 && wf < 2e-3);
    assert_true(fd < 1e-4 && ff < 1e-4);
}

void test_commands_validated(void**) {
    const model::ChainParams<double, 3> p = test::robot<3>("rrr3");
    plant::ReferencePlant plant(plant::load_chain("plant/robots/rrr3.urdf"));
    plant.reset(kQ0);
    plant::PlantBackend backend(plant);
    hal::sil::bind(&backend);
    Application<double, 3> a(p, 1000, 3);
    a.tick();
    const int bad_value = static_cast<int>(proto::Error::kBadValue), bad_state = static_cast<int>(proto::Error::kBadState),
              bad_payload = static_cast<int>(proto::Error::kBadPayload), unknown = static_cast<int>(proto::Error::kUnknownKind);
    // START without a controller, a gain vector of the wrong length, an unknown item, negative gains.
    assert_int_equal(nack_code(a, command(proto::MsgType::kStart)), bad_state);
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), {1, 2})), bad_payload);
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, 99, {1, 2, 3})), unknown);
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), raws({-1, 1, 1}))));
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {2, 0, 0})),
                     static_cast<int>(proto::Error::kBadGain));
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {9, 0, 0})), unknown);
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Sensors::kKind), {0, raw(600)})), bad_value);
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Encoders::kKind), {0, 100, 100})), bad_value);
    // A joint move too short for its limits is refused at START, and nothing runs.
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Kp::kKind), raws({100, 100, 100}))));
    assert_true(acked(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {2, 0, 0})));
    std::vector<int32_t> move = {0, 10};
    for (double v : kQf) move.push_back(raw(v));
    for (int k = 0; k < 9; ++k) move.push_back(raw(1));
    assert_true(acked(a, block(proto::MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), move)));
    assert_int_equal(nack_code(a, command(proto::MsgType::kStart)), static_cast<int>(proto::Error::kInfeasibleMove));
    assert_int_equal(static_cast<int>(a.state()), static_cast<int>(app::State::kIdle));
    move[1] = 0;  // minimum time: fine
    assert_true(acked(a, block(proto::MsgType::kTrajectory, uint8_t(proto::trajectory::JointMove::kKind), move)));
    assert_true(acked(a, command(proto::MsgType::kStart)));
    // While running: no reconfiguration, no new trajectory, no RESET.
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, uint8_t(proto::config::Controller::kKind), {3, 0, 0})), bad_state);
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, uint8_t(proto::trajectory::Hold::kKind), raws({0, 0, 0}))), bad_state);
    assert_int_equal(nack_code(a, command(proto::MsgType::kReset)), bad_state);
    for (int k = 0; k < 10; ++k) {
        a.tick();
        backend.tick();
    }
    assert_true(a.tau().norm() > 0);
    proto::Message stop = command(proto::MsgType::kStop);
    stop.stop.category = 2;
    assert_int_equal(nack_code(a, stop), bad_value);
    stop.stop.category = 0;
    assert_true(acked(a, stop));
    assert_true(backend.disabled() && plant.brake());
    a.tick();
    assert_true(a.tau().isZero());
    assert_true(acked(a, command(proto::MsgType::kReset)));
    assert_int_equal(static_cast<int>(a.state()), static_cast<int>(app::State::kIdle));
    proto::Message hello = command(proto::MsgType::kHello), reply{};
    a.handle(hello, &reply);
    assert_true(reply.type == proto::MsgType::kHello && reply.hello.dof == 3 && reply.hello.tick_hz == 1000);
    hal::sil::bind(nullptr);
}

}  // namespace

// Issue 24's items through the application: CONFIGURE friction refuses a
// Coulomb/band ratio that does not fit (0x46 bad gain; Q16.16's slope format
// holds 2^21) and a bad on
// flag (0x41); a Fourier series is staged harmonic by harmonic, the last one
// checks the joint limits (0x41, that harmonic sent again is taken).
void test_friction_and_fourier_items(void**) {
    using S = q16;
    const model::ChainParams<S, 3> p =
        model::convert_params<S>(test::robot<3>("rrr3"), [](double v) { return test::from_d<S>(v); });
    Application<S, 3> a(p, 1000, 3);
    const uint8_t friction = proto::config::Friction::kKind, begin = proto::trajectory::FourierBegin::kKind,
                  harmonic = proto::trajectory::FourierHarmonic::kKind;
    const auto friction_block = [&](int32_t on, double coulomb, double band) {
        std::vector<int32_t> v = {on};
        for (double x : {0.5, coulomb, 0.0, band})
            for (int j = 0; j < 3; ++j) v.push_back(raw(x));
        return block(proto::MsgType::kConfigure, friction, v);
    };
    assert_true(acked(a, friction_block(1, 300, 0.01)));
    assert_int_equal(nack_code(a, friction_block(1, 30000, 0.01)), static_cast<int>(proto::Error::kBadGain));
    assert_int_equal(nack_code(a, friction_block(1, 1, 0)), static_cast<int>(proto::Error::kBadGain));
    assert_int_equal(nack_code(a, friction_block(2, 1, 0.01)), static_cast<int>(proto::Error::kBadValue));
    assert_true(acked(a, friction_block(0, 0, 0)));
    const int bad_value = static_cast<int>(proto::Error::kBadValue);
    // A harmonic before any begin, a period of one tick, seven harmonics.
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, harmonic, {0, 0, 0, 0, 0, 0, 0})), bad_value);
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, begin, {1, 2, 0, 0, 0})), bad_value);
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, begin, {1000, 7, 0, 0, 0})), bad_value);
    assert_true(acked(a, block(proto::MsgType::kTrajectory, begin, {1000, 2, 0, 0, 0})));
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, harmonic, {2, 0, 0, 0, 0, 0, 0})), bad_value);
    assert_true(acked(a, block(proto::MsgType::kTrajectory, harmonic, {0, raw(1), raw(1), raw(1), 0, 0, 0})));
    // 100 rad/s at 2 Hz (harmonic index 1): an amplitude of 8 rad, beyond rrr3's 2 pi.
    assert_int_equal(nack_code(a, block(proto::MsgType::kTrajectory, harmonic, {1, raw(100), 0, 0, 0, 0, 0})), bad_value);
    assert_true(acked(a, block(proto::MsgType::kTrajectory, harmonic, {1, raw(1), 0, 0, 0, 0, 0})));
}

// A scalar finer than the wire's (Q11.20, the iiwa14 and omni3 format)
// refuses a value beyond its range whole (0x41) instead of clamping it, and
// takes one inside.
void test_values_beyond_the_format_refused(void**) {
    using S = fx::Fixed<20>;
    const model::ChainParams<S, 3> p =
        model::convert_params<S>(test::robot<3>("omni3"), [](double v) { return test::from_d<S>(v); });
    Application<S, 3> a(p, 1000, 3);
    const uint8_t kp = proto::config::Kp::kKind;
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, kp, raws({100, 2048.5, 100}))),
                     static_cast<int>(proto::Error::kBadValue));
    assert_int_equal(nack_code(a, block(proto::MsgType::kConfigure, kp, raws({100, 100, -2049}))),
                     static_cast<int>(proto::Error::kBadValue));
    assert_true(acked(a, block(proto::MsgType::kConfigure, kp, raws({2047, 100, -2047}))));
}

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_computed_torque_tracks),
        cmocka_unit_test(test_finer_encoder_no_jump),
        cmocka_unit_test(test_commands_validated),
        cmocka_unit_test(test_friction_and_fourier_items),
        cmocka_unit_test(test_values_beyond_the_format_refused),
    };
    return cmocka_run_group_tests_name("app: application loop on the reference plant", tests, nullptr, nullptr);
}
