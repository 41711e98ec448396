// The plants' interfaces: encoder rounding and noise, the effort clamp and
// saturation report, the HAL backend adapter, option validation.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "plant/ode_plant.hpp"
#include "plant/plant_backend.hpp"
#include "plant/reference_plant.hpp"
#include "plant/urdf_chain.hpp"
#include "support/plant_support.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using namespace tauq::test;  // plant names, chain_of, vec

void test_encoder_rounding(void** /*state*/) {
    assert_int_equal(plant::to_counts(2.5), 3);
    assert_int_equal(plant::to_counts(-2.5), -3);
    assert_int_equal(plant::to_counts(2.4999), 2);
    assert_int_equal(plant::to_counts(1e12), INT32_MAX);
    assert_int_equal(plant::to_counts(-1e12), INT32_MIN);
    assert_int_equal(plant::to_counts(NAN), 0);
    PlantOptions opts;
    opts.counts_per_rev = 4096;
    const Chain chain = chain_of("rrr3");
    ReferencePlant ref(chain, opts);
    const double q0[3] = {2 * M_PI * (10.5 / 4096), -1.0, 0.1};
    ref.reset(q0);
    assert_int_equal(ref.encoders()[0], 11);
    assert_int_equal(ref.encoders()[1], -652);  // -1 rad · 4096/2π = -651.9
}

// Sensor noise: zero-mean, the configured standard deviation in counts,
// reproducible from the seed, different for another seed.
void test_encoder_noise(void** /*state*/) {
    PlantOptions opts;
    opts.noise_counts = 4;
    opts.seed = 7;
    const Chain chain = chain_of("rrr3");
    const double q0[3] = {0.3, 0.8, -0.5};
    auto samples = [&](uint64_t seed) {
        opts.seed = seed;
        ReferencePlant ref(chain, opts);
        ref.reset(q0);
        ref.set_brake(true);  // state frozen: only noise moves the counts
        std::vector<double> dev;
        const double zero[3] = {};
        for (int k = 0; k < 4000; ++k) {
            ref.step(zero, 3);
            dev.push_back(ref.encoders()[1] - q0[1] * ref.counts_per_unit(1));
        }
        return dev;
    };
    const std::vector<double> a = samples(7), b = samples(7), c = samples(8);
    double mean = 0, var = 0;
    for (double d : a) mean += d / a.size();
    for (double d : a) var += (d - mean) * (d - mean) / a.size();
    printf("[plant] encoder noise 4 counts: mean %.3f, std %.3f counts\n", mean, std::sqrt(var));
    assert_true(std::fabs(mean) < 0.3);
    assert_true(std::fabs(std::sqrt(var) - 4) < 0.3);  // rounding adds 1/12 count² of variance
    assert_true(a == b);
    assert_false(a == c);
}

void test_effort_clamp(void** /*state*/) {
    const Chain chain = chain_of("iiwa14");
    OdePlant ode(chain);
    ReferencePlant ref(chain);
    double tau[7] = {1e6, -1e6, 0, 0, 0, 0, 50};
    for (Plant* pl : {static_cast<Plant*>(&ode), static_cast<Plant*>(&ref)}) {
        pl->step(tau, 7);
        assert_true(pl->applied()[0] == chain.joints[0].tau_max);
        assert_true(pl->applied()[1] == -chain.joints[1].tau_max);
        assert_true(pl->applied()[6] == 40);  // effort limit of joint 7
        assert_true(pl->saturated()[0] && pl->saturated()[1] && !pl->saturated()[2] && pl->saturated()[6]);
        assert_int_equal(pl->saturated_ticks(), 1);
        const double fine[7] = {};
        pl->step(fine, 7);
        assert_int_equal(pl->saturated_ticks(), 1);
    }
}

// The HAL backend: Q16.16 torques in, the plant's counts out, disable and brake.
void test_backend(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    OdePlant ode(chain);
    const VecN<double, 3> q0(0.3, 0.8, -0.5);
    ode.reset(q0.data());
    plant::PlantBackend backend(ode);
    assert_int_equal(backend.joint_count(), 3);
    const VecN<double, 3> g = model::gravity(plant::to_params<3>(chain), q0);
    int32_t raw[3];
    for (int i = 0; i < 3; ++i) raw[i] = static_cast<int32_t>(std::lround(g(i) * 65536));
    backend.apply_torques(raw, 3);
    for (int i = 0; i < 3; ++i) assert_true(std::fabs(backend.torques()[static_cast<size_t>(i)] - g(i)) <= 1.0 / 65536);
    for (int k = 0; k < 100; ++k) backend.tick();
    int32_t counts[4] = {0, 0, 0, 77};
    backend.read_encoders(counts, 4);  // n beyond the joints: the rest untouched
    for (int i = 0; i < 3; ++i) assert_int_equal(counts[i], ode.encoders()[static_cast<size_t>(i)]);
    assert_int_equal(counts[3], 77);
    assert_true((vec<3>(ode.q()) - q0).cwiseAbs().maxCoeff() < 1e-4);  // Q16 rounding of g only
    backend.set_brake(true);
    assert_true(ode.brake());
    backend.set_brake(false);
    backend.disable();
    backend.apply_torques(raw, 3);  // ignored while disabled
    assert_true(backend.torques()[0] == 0 && backend.torques()[1] == 0);
    backend.enable();
    backend.apply_torques(raw, 3);
    assert_true(backend.torques()[1] != 0);
}

// A blown-up integration is reported: RK4 with 10 s steps on rrr3 under
// full torque overflows to inf/NaN within a few ticks.
void test_divergence_reported(void** /*state*/) {
    PlantOptions opts;
    opts.control_period = 10;
    opts.substeps = 1;
    ReferencePlant ref(chain_of("rrr3"), opts);
    const double q0[3] = {0.3, 0.8, -0.5}, tau[3] = {9000, -9000, 9000};
    ref.reset(q0);
    assert_false(ref.diverged());
    for (int k = 0; k < 50 && !ref.diverged(); ++k) ref.step(tau, 3);
    assert_true(ref.diverged());
    ref.reset(q0);
    assert_false(ref.diverged());
}

void test_bad_options(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    PlantOptions opts;
    opts.viscous = {1, 2};
    bool threw = false;
    try {
        OdePlant ode(chain, opts);
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    assert_true(threw);
    OdePlant ode(chain);
    const double tau[2] = {};
    threw = false;
    try {
        ode.step(tau, 2);
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    assert_true(threw);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_encoder_rounding),
        cmocka_unit_test(test_encoder_noise),
        cmocka_unit_test(test_effort_clamp),
        cmocka_unit_test(test_backend),
        cmocka_unit_test(test_divergence_reported),
        cmocka_unit_test(test_bad_options),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
