// Gain design (firmware/control/gain_design.hpp): the decentralized PID of
// seed 002 (eq. 3-7) reproduces both of its gain tables (eq. 8: wn = 20,
// eq. 9: wn = 8, zeta = 1) to the 4 decimals printed there, from the Km, Tm
// those tables imply; second-order gains; invalid inputs rejected; Q16 vs double.
#include <cmath>

#include "control/gain_design.hpp"
#include "fx/eigen.hpp"
#include "robots/omni3.gen.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;

// Km, Tm implied by the tables: ki = wn^2 / Km (zeta = 1) in both tables
// gives Km = 1/F with F = 0.0089, 0.017, 0.0058 N m s/rad (exactly the
// omni3.urdf damping); kp = Kv (1 + Kp Tm) and kd = Kv Tm, each known to
// +-0.5e-4 in both tables, bound Tm to [0.8401510, 0.8401545],
// [0.3090956, 0.3091103], [0.2134267, 0.2134698] s: the values below are
// inside those intervals (worked out from the tables by hand, once).
constexpr double kF[3] = {0.0089, 0.017, 0.0058};
constexpr double kTm[3] = {0.840152, 0.309103, 0.213448};

struct Table {
    double wn;
    double kp[3], ki[3], kd[3];
};
constexpr Table kEq8 = {20, {3.3469, 2.7819, 0.7272}, {3.5600, 6.8000, 2.3200}, {0.2991, 0.2102, 0.0495}};
constexpr Table kEq9 = {8, {0.6210, 0.6083, 0.1720}, {0.5696, 1.0880, 0.3712}, {0.1196, 0.0841, 0.0198}};

void expect_4_decimals(const char* what, int joint, double got, double table) {
    // The table prints 4 decimals: the exact value is within 0.5e-4 of it.
    if (std::fabs(got - table) > 0.5e-4 + 1e-12)
        fail_msg("%s[%d] = %.6f, table %.4f (|diff| %.2e > 5e-5)", what, joint, got, table, std::fabs(got - table));
}

void check_table(const Table& t) {
    for (int j = 0; j < 3; ++j) {
        DecentralizedPidGains<double> g{};
        assert_int_equal(design_decentralized_pid(1.0 / kF[j], kTm[j], t.wn, 1.0, g), ControlStatus::kOk);
        print_message("wn %.0f joint %d: kp %.6f ki %.6f kd %.6f (table %.4f %.4f %.4f); ref_vel %.5f s ref_acc %.6f s^2\n",
                      t.wn, j + 1, g.kp, g.ki, g.kd, t.kp[j], t.ki[j], t.kd[j], g.ref_vel, g.ref_acc);
        expect_4_decimals("kp", j, g.kp, t.kp[j]);
        expect_4_decimals("ki", j, g.ki, t.ki[j]);
        expect_4_decimals("kd", j, g.kd, t.kd[j]);
        // eq. 6 / 7 identities
        assert_true(std::fabs(g.Kp - t.wn / 2) < 1e-12);
        assert_true(std::fabs(g.ref_vel - 2 / t.wn) < 1e-12);
        assert_true(std::fabs(g.ref_acc - 1 / (t.wn * t.wn)) < 1e-12);
    }
}

void test_seed002_eq8(void**) { check_table(kEq8); }
void test_seed002_eq9(void**) { check_table(kEq9); }

// Km, Tm from B_bar and F, then eq. 6 closes the loop: with the plant
// Km/(s(1+Tm s)) and the PID, the closed-loop characteristic polynomial
// s^3 Tm/Km... reduces to wn^2/(s^2 + 2 zeta wn s + wn^2): check the
// coefficient identities kd Km = 2 zeta wn Tm, ki Km = wn^2, kp Km = 2 zeta wn + wn^2 Tm.
void test_model_and_closed_loop_identities(void**) {
    JointMotorModel<double> m{0, 0};
    assert_int_equal(joint_motor_model(0.0074772, 0.0089, m), ControlStatus::kOk);
    assert_true(std::fabs(m.km - 1 / 0.0089) < 1e-9);
    assert_true(std::fabs(m.tm - 0.0074772 / 0.0089) < 1e-12);
    const double wn = 13, zeta = 0.7;
    DecentralizedPidGains<double> g{};
    assert_int_equal(design_decentralized_pid(m.km, m.tm, wn, zeta, g), ControlStatus::kOk);
    assert_true(std::fabs(g.kd * m.km - 2 * zeta * wn * m.tm) < 1e-9);
    assert_true(std::fabs(g.ki * m.km - wn * wn) < 1e-9);
    assert_true(std::fabs(g.kp * m.km - (2 * zeta * wn + wn * wn * m.tm)) < 1e-9);
    assert_true(std::fabs(shaped_reference(g, 1.0, 2.0, 3.0) - (1 + 2 / g.Kp + 3 / (wn * wn))) < 1e-12);

    SecondOrderGains<double> s{};
    assert_int_equal(second_order_gains(2 * M_PI * 2, 1.0, s), ControlStatus::kOk);  // seed 001: 2 Hz, zeta 1
    assert_true(std::fabs(s.kp - 16 * M_PI * M_PI) < 1e-12);
    assert_true(std::fabs(s.kd - 8 * M_PI) < 1e-12);
}

void test_invalid_inputs(void**) {
    DecentralizedPidGains<double> g{1, 2, 3, 4, 5, 6, 7, 8};
    const DecentralizedPidGains<double> before = g;
    assert_int_equal(design_decentralized_pid(-1.0, 0.5, 20.0, 1.0, g), ControlStatus::kInvalidModel);
    assert_int_equal(design_decentralized_pid(100.0, 0.0, 20.0, 1.0, g), ControlStatus::kInvalidModel);
    assert_int_equal(design_decentralized_pid(100.0, 0.5, std::nan(""), 1.0, g), ControlStatus::kInvalidGain);
    assert_int_equal(design_decentralized_pid(100.0, 0.5, 20.0, 0.0, g), ControlStatus::kInvalidGain);
    assert_int_equal(design_decentralized_pid(100.0, 0.5, 20.0, -1.0, g), ControlStatus::kInvalidGain);
    assert_int_equal(design_decentralized_pid(HUGE_VAL, 0.5, 20.0, 1.0, g), ControlStatus::kInvalidModel);
    assert_true(g.kp == before.kp && g.ki == before.ki && g.kd == before.kd && g.ref_acc == before.ref_acc);
    JointMotorModel<double> m{9, 9};
    assert_int_equal(joint_motor_model(0.0, 0.01, m), ControlStatus::kInvalidModel);
    assert_int_equal(joint_motor_model(0.01, std::nan(""), m), ControlStatus::kInvalidModel);
    assert_true(m.km == 9 && m.tm == 9);
    SecondOrderGains<double> s{5, 6};
    assert_int_equal(second_order_gains(0.0, 1.0, s), ControlStatus::kInvalidGain);
    assert_int_equal(second_order_gains(10.0, -0.1, s), ControlStatus::kInvalidGain);
    assert_true(s.kp == 5 && s.kd == 6);
}

// Q16.16 design against double for the eq. 8/9 inputs: relative error of
// kp, ki, kd. Km ~ 100..170 and wn^2 = 400 are far inside Q16's range; the
// error comes from Kv = 2 wn / Km (~0.1..0.7, 4 significant digits in Q16).
void test_q16_vs_double(void**) {
    double worst = 0;
    for (const Table* t : {&kEq8, &kEq9})
        for (int j = 0; j < 3; ++j) {
            DecentralizedPidGains<double> gd{};
            DecentralizedPidGains<q16> gf{};
            design_decentralized_pid(1.0 / kF[j], kTm[j], t->wn, 1.0, gd);
            assert_int_equal(design_decentralized_pid(q16::from_double(1.0 / kF[j]), q16::from_double(kTm[j]),
                                                      q16::from_double(t->wn), q16(1), gf),
                             ControlStatus::kOk);
            const double e[3] = {gf.kp.to_double() / gd.kp - 1, gf.ki.to_double() / gd.ki - 1,
                                 gf.kd.to_double() / gd.kd - 1};
            for (double v : e) worst = std::fmax(worst, std::fabs(v));
        }
    print_message("Q16 gain design vs double: worst relative error of kp, ki, kd %.2e (bound 2e-3)\n", worst);
    assert_true(worst < 2e-3);
}

// omni3.urdf: B_bar = diag M(0), F = damping -> Km, Tm (what `tauq gains
// --robot omni3` prints); Km must be exactly 1/F of the URDF.
void test_omni3_model(void**) {
    const auto& p = tauq::robots::omni3::kParams;
    const tauq::model::VecN<double, 3> b = mass_diagonal_at_zero(p);
    for (int j = 0; j < 3; ++j) {
        JointMotorModel<double> m{0, 0};
        assert_int_equal(joint_motor_model(b(j), p.joints[j].viscous, m), ControlStatus::kOk);
        print_message("omni3 joint %d: B_bar %.6g kg m^2, F %.4g -> Km %.5g, Tm %.5g s\n", j + 1, b(j),
                      p.joints[j].viscous, m.km, m.tm);
        assert_true(std::fabs(m.km * kF[j] - 1) < 1e-12);
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seed002_eq8),
        cmocka_unit_test(test_seed002_eq9),
        cmocka_unit_test(test_model_and_closed_loop_identities),
        cmocka_unit_test(test_invalid_inputs),
        cmocka_unit_test(test_q16_vs_double),
        cmocka_unit_test(test_omni3_model),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
