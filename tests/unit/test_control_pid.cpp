// PID with feedforward (firmware/control/pid.hpp) and the torque limit
// helper: hand-computed updates, derivative on measurement (no kick),
// anti-windup (back-calculation steady state, conditional integration),
// integrator and output clamps, bumpless gain change, rejected configs leave
// everything untouched, Q16 against double on a tracking run.
#include <cmath>

#include "control/pid.hpp"
#include "control/torque_limit.hpp"
#include "fx/eigen.hpp"
#include "robots/iiwa14.gen.hpp"
#include "support/to_q16.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using V1 = tauq::model::VecN<double, 1>;
using V2 = tauq::model::VecN<double, 2>;

JointState<double, 1> at(double q) { return {V1::Constant(q), V1::Zero()}; }

JointReference<double, 1> ref1(double q, double qd = 0, double qdd = 0, double tau = 0) {
    return {V1::Constant(q), V1::Constant(qd), V1::Constant(qdd), V1::Constant(tau)};
}

PidConfig<double, 1> hand_config() {
    PidConfig<double, 1> c = pid_defaults<double, 1>(100, 100.0);
    c.kp(0) = 2;
    c.ki(0) = 1;
    c.kd(0) = 0.5;
    c.tf(0) = 0.01;
    c.ff_vel(0) = 0.3;
    c.ff_acc(0) = 0.1;
    return c;
}

void near(double got, double want, double tol, const char* what) {
    if (!(std::fabs(got - want) <= tol)) fail_msg("%s: %.12g, expected %.12g (tol %.1e)", what, got, want, tol);
}

// dt = 0.01, T_f = 0.01: a = 1/3, b = 200/3.
//   k=1: q = 0, e = 1, v = 0:  u = 2 + 0 + 0.3*2 + 0.1*3 + 0.1 = 3.0,  I = 0.01
//   k=2: q = 0.1, v = 200/3*0.1 = 6.6667, e = 0.9:
//        u = 1.8 + 0.01 - 0.5*6.6667 + 1.0 = -0.523333..., I = 0.019
//   k=3: q = 0.1, v = 6.6667/3 = 2.2222: u = 1.8 + 0.019 - 1.1111 + 1.0 = 1.707889
void test_hand_computed(void**) {
    Pid<double, 1> pid;
    assert_int_equal(pid.configure(hand_config()), ControlStatus::kOk);
    const JointReference<double, 1> r = ref1(1.0, 2.0, 3.0, 0.1);
    TorqueCommand<double, 1> u = pid.update(at(0.0), r);
    near(u.tau(0), 3.0, 1e-12, "k=1");
    assert_int_equal(u.saturated, 0);
    near(pid.integral(0), 0.01, 1e-15, "I1");
    u = pid.update(at(0.1), r);
    near(pid.filtered_velocity(0), 20.0 / 3.0, 1e-12, "v2");
    near(u.tau(0), 1.8 + 0.01 - 0.5 * 20.0 / 3.0 + 1.0, 1e-12, "k=2");
    near(pid.integral(0), 0.019, 1e-15, "I2");
    u = pid.update(at(0.1), r);
    near(u.tau(0), 1.8 + 0.019 - 0.5 * 20.0 / 9.0 + 1.0, 1e-12, "k=3");
}

// A step of the reference moves only the P term: no derivative kick.
void test_no_derivative_kick(void**) {
    PidConfig<double, 1> c = hand_config();
    c.ki(0) = 0;
    c.ff_vel(0) = c.ff_acc(0) = 0;
    Pid<double, 1> pid;
    pid.configure(c);
    pid.update(at(0.2), ref1(0.2));
    const TorqueCommand<double, 1> u = pid.update(at(0.2), ref1(1.2));
    near(u.tau(0), 2.0, 1e-12, "step in the reference -> kp * 1");
    near(pid.filtered_velocity(0), 0.0, 0.0, "v");
}

// Back-calculation: with e = 1 held and the output clamped at 1, I settles
// where ki e + kt (tau_max - u) = 0: u = 1 + ki/kt, I = 1 + ki/kt - kp e.
void test_back_calculation_steady_state(void**) {
    PidConfig<double, 1> c = pid_defaults<double, 1>(100, 1.0);
    c.kp(0) = 10;
    c.ki(0) = 1;
    c.kt(0) = 10;
    c.i_max(0) = 20;
    c.anti_windup = AntiWindup::kBackCalculation;
    Pid<double, 1> pid;
    pid.configure(c);
    TorqueCommand<double, 1> u{};
    for (int k = 0; k < 1000; ++k) u = pid.update(at(0.0), ref1(1.0));
    near(pid.integral(0), 1 + 0.1 - 10, 1e-9, "back-calculation I");
    near(u.tau(0), 1.0, 0.0, "clamped output");
    assert_int_equal(u.saturated, 1);
    // Error reverses: the output leaves saturation at once (I was not wound up).
    u = pid.update(at(0.0), ref1(-0.01));
    assert_true(u.tau(0) < 0);
}

// kt = 0: no anti-windup, the integrator clamp alone bounds I.
void test_integrator_clamp(void**) {
    PidConfig<double, 1> c = pid_defaults<double, 1>(100, 1.0);
    c.kp(0) = 10;
    c.ki(0) = 5;
    c.i_max(0) = 0.5;
    c.anti_windup = AntiWindup::kBackCalculation;
    Pid<double, 1> pid;
    pid.configure(c);
    for (int k = 0; k < 100; ++k) pid.update(at(0.0), ref1(1.0));
    near(pid.integral(0), 0.5, 0.0, "I clamped at i_max");
    for (int k = 0; k < 100; ++k) pid.update(at(0.0), ref1(-1.0));
    near(pid.integral(0), -0.5, 0.0, "I clamped at -i_max");
}

// Conditional integration: saturated with an error pushing further out, I
// freezes; an error pulling back in integrates again.
void test_conditional_integration(void**) {
    PidConfig<double, 1> c = pid_defaults<double, 1>(100, 1.0);
    c.kp(0) = 10;
    c.ki(0) = 2;
    c.anti_windup = AntiWindup::kConditional;
    Pid<double, 1> pid;
    pid.configure(c);
    pid.update(at(0.0), ref1(0.01));  // u = 0.1: unsaturated, I = 2*0.01*0.01
    near(pid.integral(0), 2e-4, 1e-15, "I unsaturated");
    for (int k = 0; k < 100; ++k) {
        const TorqueCommand<double, 1> u = pid.update(at(0.0), ref1(1.0));
        assert_int_equal(u.saturated, 1);
    }
    near(pid.integral(0), 2e-4, 1e-15, "I frozen while saturated");
    // Measurement overshoots far: u = 10 (-1) + I saturates at -1 but e < 0
    // and u < -tau_max pushes further out: frozen again.
    pid.update(at(1.0), ref1(0.0));
    near(pid.integral(0), 2e-4, 1e-15, "frozen at the lower clamp");
}

// Conditional: saturated high but the error already negative (I large,
// kp e small): integrating brings it back, so it integrates.
void test_conditional_unwinds(void**) {
    PidConfig<double, 1> c = pid_defaults<double, 1>(100, 1.0);
    c.kp(0) = 0.1;
    c.ki(0) = 100;
    c.i_max(0) = 5;
    c.anti_windup = AntiWindup::kConditional;
    Pid<double, 1> pid;
    pid.configure(c);
    for (int k = 0; k < 10; ++k) pid.update(at(0.0), ref1(0.5));  // I += 0.5 per tick until u saturates: I = 1
    const double i0 = pid.integral(0);
    near(i0, 1.0, 1e-12, "I frozen at saturation");
    c.tau_max(0) = 0.5;  // lower the clamp: now saturated high with I = 1
    assert_int_equal(pid.configure(c), ControlStatus::kOk);
    near(pid.integral(0), i0 - 0.0, 1e-12, "kp, kd unchanged: I unchanged");
    const TorqueCommand<double, 1> u = pid.update(at(0.0), ref1(-0.1));  // u = -0.01 + 1 > 0.5: saturated, e < 0
    assert_int_equal(u.saturated, 1);
    near(pid.integral(0), i0 - 100 * 0.01 * 0.1, 1e-12, "integrates back");
}

// Gain change on a running controller: the last output is preserved, i.e.
// kp' e + I' - kd' v = kp e + I - kd v; then the next output continues smoothly.
void test_bumpless_gain_change(void**) {
    PidConfig<double, 1> c = hand_config();
    Pid<double, 1> pid, same;
    pid.configure(c);
    same.configure(c);
    double q = 0;
    for (int k = 0; k < 20; ++k) {
        q += 0.01;
        pid.update(at(q), ref1(1.0));
        same.update(at(q), ref1(1.0));
    }
    const double e = 1.0 - q, v = pid.filtered_velocity(0), i_old = pid.integral(0);
    const double before = c.kp(0) * e + i_old - c.kd(0) * v;
    PidConfig<double, 1> c2 = c;
    c2.kp(0) = 7;
    c2.kd(0) = 0.2;
    assert_int_equal(pid.configure(c2), ControlStatus::kOk);
    near(c2.kp(0) * e + pid.integral(0) - c2.kd(0) * v, before, 1e-12, "bumpless");
    // Same sample again: the new controller's output differs from the old
    // gains' only through the filter's decay of v: (kd' - kd)(1 - a) v.
    const double a = 1.0 / 3.0;
    const double u_new = pid.update(at(q), ref1(1.0)).tau(0);
    const double u_old = same.update(at(q), ref1(1.0)).tau(0);
    near(u_new - u_old, (c2.kd(0) - c.kd(0)) * (1 - a) * v, 1e-12, "jump");
}

void test_invalid_config_untouched(void**) {
    Pid<double, 2> pid;
    PidConfig<double, 2> c = pid_defaults<double, 2>(1000, 5.0);
    c.kp = V2(10, 20);
    c.ki = V2(1, 2);
    assert_int_equal(pid.configure(c), ControlStatus::kOk);
    const JointState<double, 2> s{V2(0.1, 0.2), V2::Zero()};
    const JointReference<double, 2> r = JointReference<double, 2>::hold(V2(0.3, -0.1));
    for (int k = 0; k < 5; ++k) pid.update(s, r);
    const double i0 = pid.integral(0), i1 = pid.integral(1);
    struct Case {
        int field;
        double value;
        ControlStatus want;
    };
    const Case cases[] = {
        {0, -1, ControlStatus::kInvalidGain},        {1, std::nan(""), ControlStatus::kInvalidGain},
        {2, -0.1, ControlStatus::kInvalidGain},      {3, 0, ControlStatus::kInvalidFilter},
        {4, 0, ControlStatus::kInvalidTimeStep},     {5, -1, ControlStatus::kInvalidGain},
        {6, -1, ControlStatus::kInvalidLimit},       {7, 0, ControlStatus::kInvalidLimit},
        {8, HUGE_VAL, ControlStatus::kInvalidGain},  {4, -1, ControlStatus::kInvalidTimeStep},
        {0, HUGE_VAL, ControlStatus::kInvalidGain},
    };
    for (const Case& k : cases) {
        PidConfig<double, 2> bad = c;
        bad.kp(0) = 99;  // a valid change that must not leak through
        switch (k.field) {
            case 0: bad.kp(1) = k.value; break;
            case 1: bad.ki(1) = k.value; break;
            case 2: bad.kd(0) = k.value; break;
            case 3: bad.tf(1) = k.value; break;
            case 4: bad.rate_hz = k.value == 0 ? 0 : -1; break;
            case 5: bad.kt(0) = k.value; break;
            case 6: bad.i_max(1) = k.value; break;
            case 7: bad.tau_max(0) = k.value; break;
            case 8: bad.ff_vel(1) = k.value; break;
        }
        assert_int_equal(pid.configure(bad), k.want);
        assert_true(pid.config().kp(0) == 10 && pid.config().ki(1) == 2 && pid.config().rate_hz == 1000);
        assert_true(pid.integral(0) == i0 && pid.integral(1) == i1);
    }
}

void test_torque_limit_helper(void**) {
    using V3 = tauq::model::VecN<double, 3>;
    const TorqueCommand<double, 3> t = limit_torque(V3(5, -7, 0.5), V3(4, 6, 1));
    assert_true(t.tau == V3(4, -6, 0.5));
    assert_int_equal(t.saturated, 0x3);
    const TorqueCommand<double, 3> z = limit_torque(V3(4, -6, -1), V3(4, 6, 1));  // on the limit: not clamped
    assert_int_equal(z.saturated, 0);
    // The robot description's effort limits: iiwa14's datasheet values.
    const tauq::model::VecN<double, 7> e = effort_limits(tauq::robots::iiwa14::kParams);
    const double want[7] = {320, 320, 176, 176, 110, 40, 40};
    for (int i = 0; i < 7; ++i) assert_true(e(i) == want[i]);
}

// Q16.16 against double: 3 joints tracking a sine with measurement lag,
// dt = 1 ms, back-calculation; worst |tau_q16 - tau_double| over 2000 ticks.
// Bound 3e-3 N m: the derivative on the measurement turns 1 LSB of q
// (1.5e-5 rad) into b kd = 182/s * 0.3 N m s = 8e-4 N m, summed over the
// filter's memory (a = 0.82) and the three rounded inputs (q, q_prev, q_ref).
void test_q16_vs_double(void**) {
    using V3 = tauq::model::VecN<double, 3>;
    using F3 = tauq::model::VecN<q16, 3>;
    PidConfig<double, 3> cd = pid_defaults<double, 3>(1000, 2.0);
    cd.kp = V3(3.3469, 2.7819, 0.7272);  // seed 002 eq. 8
    cd.ki = V3(3.56, 6.8, 2.32);
    cd.kd = V3(0.2991, 0.2102, 0.0495);
    cd.tf = V3::Constant(0.005);
    cd.kt = V3::Constant(5);
    cd.anti_windup = AntiWindup::kBackCalculation;
    cd.ff_vel = V3(0.01, 0.02, 0.005);
    PidConfig<q16, 3> cf{tauq::test::to_q16(cd.kp), tauq::test::to_q16(cd.ki), tauq::test::to_q16(cd.kd), tauq::test::to_q16(cd.tf), cd.rate_hz,
                         cd.anti_windup, tauq::test::to_q16(cd.kt), tauq::test::to_q16(cd.i_max), tauq::test::to_q16(cd.tau_max), tauq::test::to_q16(cd.ff_vel),
                         tauq::test::to_q16(cd.ff_acc)};
    Pid<double, 3> pd;
    Pid<q16, 3> pf;
    assert_int_equal(pd.configure(cd), ControlStatus::kOk);
    assert_int_equal(pf.configure(cf), ControlStatus::kOk);
    double worst = 0, peak = 0;
    tauq::fx::clear_status();
    for (int k = 0; k < 2000; ++k) {
        const double t = k * 0.001;
        V3 qr, qdr, qm;
        for (int j = 0; j < 3; ++j) {
            qr(j) = 0.5 * std::sin(2 * t + j);
            qdr(j) = std::cos(2 * t + j);
            qm(j) = 0.5 * std::sin(2 * (t - 0.05) + j) + (k > 1000 ? 0.3 : 0.0);  // lag, then a disturbance
        }
        const JointReference<double, 3> rd{qr, qdr, V3::Zero(), V3::Zero()};
        const JointReference<q16, 3> rf{tauq::test::to_q16(qr), tauq::test::to_q16(qdr), F3::Zero(), F3::Zero()};
        const V3 ud = pd.update({qm, V3::Zero()}, rd).tau;
        const F3 uf = pf.update({tauq::test::to_q16(qm), F3::Zero()}, rf).tau;
        for (int j = 0; j < 3; ++j) {
            worst = std::fmax(worst, std::fabs(uf(j).to_double() - ud(j)));
            peak = std::fmax(peak, std::fabs(ud(j)));
        }
    }
    print_message("PID Q16 vs double, 3 joints x 2000 ticks at 1 ms: worst |dtau| %.2e N m (peak |tau| %.2f N m, bound 3e-3)\n",
                  worst, peak);
    assert_true(worst < 3e-3);
    assert_int_equal(tauq::fx::status() & tauq::fx::kSaturated, 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_computed),
        cmocka_unit_test(test_no_derivative_kick),
        cmocka_unit_test(test_back_calculation_steady_state),
        cmocka_unit_test(test_integrator_clamp),
        cmocka_unit_test(test_conditional_integration),
        cmocka_unit_test(test_conditional_unwinds),
        cmocka_unit_test(test_bumpless_gain_change),
        cmocka_unit_test(test_invalid_config_untouched),
        cmocka_unit_test(test_torque_limit_helper),
        cmocka_unit_test(test_q16_vs_double),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
