// The SIL HAL binding with the fake plant: torques reach the plant, encoders
// report what it did (against the closed form of symplectic Euler), time
// moves only in lockstep, bad arguments are refused.
#include <cmath>

#include "sil/fake_plant.hpp"
#include "sil/sil.hpp"
#include "support/cmocka.hpp"
#include "tauq/hal/hal.hpp"

namespace {

namespace hal = tauq::hal;

void test_unbound_serves_no_joints(void**) {
    hal::sil::bind(nullptr);
    int32_t counts[1];
    assert_int_equal(hal::joint_count(), 0);
    assert_int_equal(static_cast<int>(hal::read_encoders(counts, 1)), static_cast<int>(hal::Status::kBadArgument));
}

void test_torque_to_encoder_closed_form(void**) {
    const double dt = 1e-3, cpr = 1e5;  // counts per radian
    hal::sil::FakePlant plant(2, cpr, dt);
    hal::sil::bind(&plant);
    hal::init();
    const int32_t tau[2] = {1 << 16, -(1 << 15)};  // 1 and -0.5 N·m
    assert_int_equal(static_cast<int>(hal::command_torques(tau, 2)), 0);
    const int n = 1000;
    for (int k = 0; k < n; ++k) {
        plant.step();
        hal::sil::advance_tick();
    }
    assert_int_equal(hal::now_ticks(), n);
    int32_t counts[2];
    assert_int_equal(static_cast<int>(hal::read_encoders(counts, 2)), 0);
    // Symplectic Euler with constant tau: q_n = tau dt^2 n (n + 1) / 2.
    const double q0 = 1.0 * dt * dt * n * (n + 1) / 2, q1 = -0.5 * dt * dt * n * (n + 1) / 2;
    assert_int_equal(counts[0], static_cast<int32_t>(std::floor(q0 * cpr)));
    assert_int_equal(counts[1], static_cast<int32_t>(std::floor(q1 * cpr)));
    assert_int_equal(static_cast<int>(hal::command_torques(tau, 3)), static_cast<int>(hal::Status::kBadArgument));
    assert_int_equal(static_cast<int>(hal::command_torques(nullptr, 1)), static_cast<int>(hal::Status::kBadArgument));
    hal::sil::bind(nullptr);
}

void test_brake_holds_and_disable_zeroes(void**) {
    hal::sil::FakePlant plant(1, 1e5, 1e-3);
    hal::sil::bind(&plant);
    const int32_t tau[1] = {1 << 16};
    hal::command_torques(tau, 1);
    hal::set_brake(true);
    for (int k = 0; k < 100; ++k) plant.step();
    assert_true(plant.position(0) == 0.0);
    hal::set_brake(false);
    hal::motors_disable();
    for (int k = 0; k < 100; ++k) plant.step();
    assert_true(plant.position(0) == 0.0);
    hal::sil::bind(nullptr);
}

void test_estop_and_watchdog(void**) {
    hal::sil::set_estop(true);
    assert_true(hal::estop_active());
    hal::sil::set_estop(false);
    assert_false(hal::estop_active());
    const unsigned before = hal::sil::watchdog_kicks();
    hal::watchdog_kick();
    assert_int_equal(hal::sil::watchdog_kicks(), before + 1);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_unbound_serves_no_joints),
        cmocka_unit_test(test_torque_to_encoder_closed_form),
        cmocka_unit_test(test_brake_holds_and_disable_zeroes),
        cmocka_unit_test(test_estop_and_watchdog),
    };
    return cmocka_run_group_tests_name("SIL HAL", tests, nullptr, nullptr);
}
