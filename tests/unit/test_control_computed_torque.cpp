// PD, PD + gravity and computed torque (full, gravity only, decentralized)
// on rrr3 with a perfect model: the reference plant is the model's forward
// dynamics under RK4 (tests/support/rk4_plant.hpp, h = 1 ms, controller
// evaluated at every stage). Full compensation must give the closed-form
// error of e'' + 2 zeta wn e' + wn^2 e = 0; gravity only must not (coupling);
// decentralized converges; PD settles where K_P e = g(q), PD + g at e = 0.
// Plus updates against the model terms, rejected configs, Q16 vs double.
#include <cmath>
#include <random>

#include "control/computed_torque.hpp"
#include "control/pd.hpp"
#include "fx/eigen.hpp"
#include "model/params_convert.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/rk4_plant.hpp"
#include "support/to_q16.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using V3 = tauq::model::VecN<double, 3>;
using tauq::test::PlantState;

const auto& kRrr3 = tauq::robots::rrr3::kParams;
const double kWn = 2 * 2 * M_PI;  // seed 001: 2 Hz, zeta = 1

ComputedTorqueConfig<double, 3> ct_config(ComputedTorqueVariant v, double wn, double zeta) {
    SecondOrderGains<double> g{};
    second_order_gains(wn, zeta, g);
    return {v, V3::Constant(g.kp), V3::Constant(g.kd), V3::Zero(), V3::Constant(1e7), &kRrr3};
}

// Closed-form error of e'' + 2 zeta wn e' + wn^2 e = 0, e(0) = e0, e'(0) = 0.
double closed_form(double e0, double wn, double zeta, double t) {
    if (zeta == 1) return e0 * (1 + wn * t) * std::exp(-wn * t);
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return e0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

struct Run {
    double worst_vs_closed_form;  // max over t, joints of |e - e_closed|
    V3 final_error;
};

// Seed 001's step: q0 = [0, pi/4, -pi/2] -> qf = [pi, pi, pi/2], T seconds.
Run simulate(const ComputedTorque<double, 3>& ct, double wn, double zeta, double t_end, const V3& qf) {
    PlantState<3> x{V3(0, M_PI / 4, -M_PI / 2), V3::Zero()};
    const V3 e0 = qf - x.q;
    const JointReference<double, 3> ref = JointReference<double, 3>::hold(qf);
    const double h = 1e-3;
    Run r{0, V3::Zero()};
    for (int k = 1; k * h <= t_end + 1e-9; ++k) {
        tauq::test::rk4_step(kRrr3, x, h, [&](const V3& q, const V3& qd) { return ct.update({q, qd}, ref).tau; });
        for (int j = 0; j < 3; ++j)
            r.worst_vs_closed_form =
                std::fmax(r.worst_vs_closed_form, std::fabs((qf(j) - x.q(j)) - closed_form(e0(j), wn, zeta, k * h)));
    }
    r.final_error = qf - x.q;
    return r;
}

const V3 kQf(M_PI, M_PI, M_PI / 2);

void test_full_matches_closed_form(void**) {
    for (double zeta : {1.0, 0.5}) {
        ComputedTorque<double, 3> ct;
        assert_int_equal(ct.configure(ct_config(ComputedTorqueVariant::kFull, kWn, zeta)), ControlStatus::kOk);
        const Run r = simulate(ct, kWn, zeta, 2.0, kQf);
        print_message("full computed torque, wn %.3f zeta %.1f, seed 001 step: max |e - e_closed| %.2e rad over 2 s\n",
                      kWn, zeta, r.worst_vs_closed_form);
        assert_true(r.worst_vs_closed_form < 1e-6);
    }
}

void test_gravity_only_shows_coupling(void**) {
    ComputedTorque<double, 3> ct;
    assert_int_equal(ct.configure(ct_config(ComputedTorqueVariant::kGravityOnly, kWn, 1.0)), ControlStatus::kOk);
    const Run r = simulate(ct, kWn, 1.0, 3.0, kQf);
    print_message("gravity-only computed torque: max |e - e_closed| %.3f rad (coupling), |e(3 s)| %.2e rad\n",
                  r.worst_vs_closed_form, r.final_error.norm());
    assert_true(r.worst_vs_closed_form > 0.05);  // visibly not the decoupled response
    assert_true(r.final_error.norm() < 1e-3);    // at rest, C qd vanishes: it still converges
}

void test_decentralized_converges(void**) {
    ComputedTorque<double, 3> ct;
    assert_int_equal(ct.configure(ct_config(ComputedTorqueVariant::kDecentralized, kWn, 1.0)), ControlStatus::kOk);
    const V3 d = ct.config().mass_diag;
    const Eigen::Matrix3d m0 = tauq::model::mass_matrix(kRrr3, V3::Zero().eval());
    for (int j = 0; j < 3; ++j) assert_true(d(j) == m0(j, j));
    const Run r = simulate(ct, kWn, 1.0, 3.0, kQf);
    print_message("decentralized (D = diag M(0) = %.3f %.3f %.3f): max |e - e_closed| %.3f rad, |e(3 s)| %.2e rad\n",
                  d(0), d(1), d(2), r.worst_vs_closed_form, r.final_error.norm());
    assert_true(r.final_error.norm() < 1e-4);
}

// Update against the model terms at a hand-picked state.
void test_update_terms(void**) {
    const JointState<double, 3> s{V3(0.1, 0.7, -0.4), V3(0.5, -0.3, 0.8)};
    const JointReference<double, 3> r{V3(0.3, 0.6, -0.2), V3(0.2, 0.1, -0.1), V3(1, -2, 0.5), V3::Zero()};
    const V3 kp(100, 150, 200), kd(20, 25, 30);
    const V3 y = r.qdd + kd.cwiseProduct(r.qd - s.qd) + kp.cwiseProduct(r.q - s.q);
    const Eigen::Matrix3d m = tauq::model::mass_matrix(kRrr3, s.q);
    const V3 g = tauq::model::gravity(kRrr3, s.q);
    const V3 c = tauq::model::coriolis(kRrr3, s.q, s.qd);
    const V3 lim = V3::Constant(1e6);
    ComputedTorque<double, 3> full, grav, dec;
    full.configure({ComputedTorqueVariant::kFull, kp, kd, V3::Zero(), lim, &kRrr3});
    grav.configure({ComputedTorqueVariant::kGravityOnly, kp, kd, V3::Zero(), lim, &kRrr3});
    assert_int_equal(dec.configure({ComputedTorqueVariant::kDecentralized, kp, kd, V3(2, 3, 4), lim, &kRrr3}),
                     ControlStatus::kOk);
    const V3 want_full = m * y + c + g, want_grav = m * y + g, want_dec = V3(2, 3, 4).cwiseProduct(y) + c + g;
    assert_true((full.update(s, r).tau - want_full).norm() < 1e-9);
    assert_true((grav.update(s, r).tau - want_grav).norm() < 1e-9);
    assert_true((dec.update(s, r).tau - want_dec).norm() < 1e-9);
    // y(0) by hand: 1 + 20 (0.2 - 0.5) + 100 (0.3 - 0.1) = 15.
    assert_true(std::fabs(y(0) - 15) < 1e-12);
    // Limits: clamp and flag.
    ComputedTorque<double, 3> limited;
    limited.configure({ComputedTorqueVariant::kFull, kp, kd, V3::Zero(), V3::Constant(1.0), &kRrr3});
    const TorqueCommand<double, 3> t = limited.update(s, r);
    for (int j = 0; j < 3; ++j) assert_true(std::fabs(t.tau(j)) <= 1.0);
    assert_true(t.saturated != 0);

    Pd<double, 3> pd, pdg;
    pd.configure({kp, kd, false, lim, nullptr});
    pdg.configure({kp, kd, true, lim, &kRrr3});
    const V3 pd_want = kp.cwiseProduct(r.q - s.q) + kd.cwiseProduct(r.qd - s.qd);
    assert_true((pd.update(s, r).tau - pd_want).norm() < 1e-12);
    assert_true((pdg.update(s, r).tau - (pd_want + g)).norm() < 1e-9);
}

// PD alone settles with K_P e = g(q); PD + g settles at e = 0 (seed 003).
void test_pd_steady_state(void**) {
    const V3 kp = V3::Constant(2000), kd = V3::Constant(400);
    for (bool gc : {false, true}) {
        Pd<double, 3> pd;
        assert_int_equal(pd.configure({kp, kd, gc, V3::Constant(1e6), &kRrr3}), ControlStatus::kOk);
        PlantState<3> x{V3(0, M_PI / 4, -M_PI / 2), V3::Zero()};
        const JointReference<double, 3> ref = JointReference<double, 3>::hold(V3(0.5, 1.0, -0.5));
        for (int k = 0; k < 20000; ++k)
            tauq::test::rk4_step(kRrr3, x, 1e-3, [&](const V3& q, const V3& qd) { return pd.update({q, qd}, ref).tau; });
        const V3 e = ref.q - x.q;
        if (gc) {
            print_message("PD + g: |e(20 s)| %.2e rad\n", e.norm());
            assert_true(e.norm() < 1e-6);
        } else {
            const V3 residual = kp.cwiseProduct(e) - tauq::model::gravity(kRrr3, x.q);
            print_message("PD: steady error %.4f %.4f %.4f rad, |K_P e - g(q)| %.2e N m\n", e(0), e(1), e(2),
                          residual.norm());
            assert_true(e.norm() > 1e-3);
            assert_true(residual.norm() < 1e-6);
        }
    }
}

void test_invalid_config_untouched(void**) {
    ComputedTorque<double, 3> ct;
    const ComputedTorqueConfig<double, 3> good = ct_config(ComputedTorqueVariant::kFull, 10, 1);
    assert_int_equal(ct.configure(good), ControlStatus::kOk);
    ComputedTorqueConfig<double, 3> bad = good;
    bad.kp(1) = -1;
    assert_int_equal(ct.configure(bad), ControlStatus::kInvalidGain);
    bad = good;
    bad.kd(2) = std::nan("");
    assert_int_equal(ct.configure(bad), ControlStatus::kInvalidGain);
    bad = good;
    bad.tau_max(0) = 0;
    assert_int_equal(ct.configure(bad), ControlStatus::kInvalidLimit);
    bad = good;
    bad.model = nullptr;
    assert_int_equal(ct.configure(bad), ControlStatus::kMissingModel);
    bad = good;
    bad.variant = ComputedTorqueVariant::kDecentralized;
    bad.mass_diag = V3(1, -1, 1);
    assert_int_equal(ct.configure(bad), ControlStatus::kInvalidModel);
    assert_true(ct.config().kp == good.kp && ct.config().kd == good.kd &&
                ct.config().variant == ComputedTorqueVariant::kFull);
    Pd<double, 3> pd;
    assert_int_equal(pd.configure({V3::Ones(), V3::Ones(), true, V3::Ones(), &kRrr3}), ControlStatus::kOk);
    assert_int_equal(pd.configure({V3::Ones() * 5, V3::Ones(), true, V3::Ones(), nullptr}), ControlStatus::kMissingModel);
    assert_int_equal(pd.configure({V3(-1, 1, 1), V3::Ones(), false, V3::Ones(), nullptr}), ControlStatus::kInvalidGain);
    assert_true(pd.config().kp == V3::Ones() && pd.config().model == &kRrr3);
    SecondOrderGains<double> g{};
    assert_int_equal(second_order_gains(-1.0, 1.0, g), ControlStatus::kInvalidGain);
}

// Q16.16 (rrr3's generated Q16 table) vs double at random states within
// +-pi, +-2 rad/s, errors of +-0.2 rad: worst |tau_q16 - tau_double| relative
// to the largest |tau_double| of the state. Gains wn = 4 pi, zeta = 1.
void test_q16_vs_double(void**) {
    using F3 = tauq::model::VecN<q16, 3>;
    SecondOrderGains<double> g{};
    second_order_gains(kWn, 1.0, g);
    const F3 kpf = F3::Constant(q16::from_double(g.kp)), kdf = F3::Constant(q16::from_double(g.kd));
    const F3 lim = F3::Constant(q16(30000));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (ComputedTorqueVariant v :
         {ComputedTorqueVariant::kFull, ComputedTorqueVariant::kGravityOnly, ComputedTorqueVariant::kDecentralized}) {
        ComputedTorque<double, 3> cd;
        ComputedTorque<q16, 3> cf;
        cd.configure(ct_config(v, kWn, 1.0));
        assert_int_equal(cf.configure({v, kpf, kdf, F3::Zero(), lim, &tauq::robots::rrr3::q16_raw::kParamsQ16}),
                         ControlStatus::kOk);
        double worst = 0;
        tauq::fx::clear_status();
        for (int n = 0; n < 300; ++n) {
            const V3 q(M_PI * u(rng), M_PI * u(rng), M_PI * u(rng)), qd(2 * u(rng), 2 * u(rng), 2 * u(rng));
            const V3 qr = q + 0.2 * V3(u(rng), u(rng), u(rng));
            const JointReference<double, 3> rd = JointReference<double, 3>::hold(qr);
            const JointReference<q16, 3> rf = JointReference<q16, 3>::hold(tauq::test::to_q16(qr));
            const V3 td = cd.update({q, qd}, rd).tau;
            const F3 tf = cf.update({tauq::test::to_q16(q), tauq::test::to_q16(qd)}, rf).tau;
            double err = 0;
            for (int j = 0; j < 3; ++j) err = std::fmax(err, std::fabs(tf(j).to_double() - td(j)));
            worst = std::fmax(worst, err / td.cwiseAbs().maxCoeff());
        }
        print_message("computed torque variant %d, Q16 vs double over 300 states: worst relative error %.2e (bound 2e-3)\n",
                      static_cast<int>(v), worst);
        assert_true(worst < 2e-3);
        assert_int_equal(tauq::fx::status() & tauq::fx::kSaturated, 0);
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full_matches_closed_form),
        cmocka_unit_test(test_gravity_only_shows_coupling),
        cmocka_unit_test(test_decentralized_converges),
        cmocka_unit_test(test_update_terms),
        cmocka_unit_test(test_pd_steady_state),
        cmocka_unit_test(test_invalid_config_untouched),
        cmocka_unit_test(test_q16_vs_double),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
