// Model mismatch reaches both plants (plant/perturbation.hpp, the friction
// of plant/plant_options.hpp): a one-joint pendulum, perturbed, against its
// closed forms, on the ODE plant and the RK4 reference plant.
//   mass_scale k:     holding torque k·m·g·d; the nominal one lets it fall at
//                     (k − 1)·m·g·d / (I + k·m·d²)
//   inertia_scale k:  q = ½·τ / (k·I + m·d²)·t² without gravity
//   com_offset e:     holding torque m·g·(d + e)
//   viscous b:        ω = ω0·exp(−b·t / J), J = I + m·d²
//   coulomb c:        ω = ω0 − c·t / J until it stops
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "plant/ode_plant.hpp"
#include "plant/perturbation.hpp"
#include "plant/reference_plant.hpp"
#include "plant/urdf_chain.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using plant::Chain;

constexpr double kMass = 2.0, kArm = 0.3, kInertia = 0.05, kG = 9.81;  // kg, m, kg·m², m/s²

// Revolute joint about y at the base; the COM kArm along x (horizontal at q = 0).
Chain pendulum(bool gravity) {
    Chain c;
    c.name = "pendulum";
    c.base_link = "base";
    c.ee_link = "tip";
    c.joint_names = {"j1"};
    model::JointParams<double> j{};
    j.type = model::JointType::kRevolute;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) j.rot[r][k] = r == k ? 1 : 0, j.inertia[r][k] = r == k ? kInertia : 0;
    j.axis[1] = 1;
    j.mass = kMass;
    j.com[0] = kArm;
    j.q_min = -10;
    j.q_max = 10;
    j.qd_max = 100;
    j.tau_max = 100;
    c.joints = {j};
    c.ee_xyz[0] = 2 * kArm;
    c.ee_xyz[1] = c.ee_xyz[2] = 0;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) c.ee_rot[r][k] = r == k ? 1 : 0;
    c.gravity[2] = gravity ? -kG : 0;
    return c;
}

// Both plants of a body under the same options.
struct Plants {
    Plants(const Chain& c, const plant::PlantOptions& o)
        : ode(std::make_unique<plant::OdePlant>(c, o)), rk4(std::make_unique<plant::ReferencePlant>(c, o)) {}
    std::unique_ptr<plant::Plant> ode, rk4;
};

// q after `seconds` under constant tau from q0, qd0.
double run(plant::Plant& p, double tau, double seconds, double q0 = 0, double qd0 = 0) {
    p.reset(&q0, &qd0);
    const int ticks = static_cast<int>(seconds / p.options().control_period + 0.5);
    for (int k = 0; k < ticks; ++k) p.step(&tau, 1);
    return p.q()[0];
}

// The pendulum's gravity torque about +y at q = 0 is +m·g·d (COM on +x, gravity −z): hold with −m·g·d.
void test_mass_scale(void** /*state*/) {
    const double k = 1.3;
    plant::Perturbation pert;
    pert.mass_scale = {k};
    const Plants pl(plant::perturbed(pendulum(true), pert), {});
    const double hold = -k * kMass * kG * kArm, nominal = -kMass * kG * kArm, t = 0.05;
    const double alpha = (k - 1) * kMass * kG * kArm / (kInertia + k * kMass * kArm * kArm);
    for (plant::Plant* p : {pl.ode.get(), pl.rk4.get()}) {
        const double held = run(*p, hold, 0.2), fell = run(*p, nominal, t);
        printf("[mismatch] mass x%.1f %s: k·m·g·d holds it (|q| %.1e rad over 0.2 s); m·g·d lets it fall %.4e rad in %.2f s, "
               "closed form %.4e\n", k, p == pl.ode.get() ? "ODE" : "RK4", std::fabs(held), fell, t, 0.5 * alpha * t * t);
        assert_true(std::fabs(held) < 1e-6);
        assert_true(std::fabs(fell - 0.5 * alpha * t * t) < 2e-3 * std::fabs(0.5 * alpha * t * t));
    }
}

void test_inertia_scale(void** /*state*/) {
    const double k = 2.0, tau = 1.0, t = 0.5;
    plant::Perturbation pert;
    pert.inertia_scale = {k};
    const Plants pl(plant::perturbed(pendulum(false), pert), {});
    const double expected = 0.5 * tau / (k * kInertia + kMass * kArm * kArm) * t * t;
    const double nominal = 0.5 * tau / (kInertia + kMass * kArm * kArm) * t * t;
    for (plant::Plant* p : {pl.ode.get(), pl.rk4.get()}) {
        const double q = run(*p, tau, t);
        printf("[mismatch] inertia x%.0f %s: q(%.1f s) %.6f rad, closed form %.6f (unperturbed %.6f)\n", k,
               p == pl.ode.get() ? "ODE" : "RK4", t, q, expected, nominal);
        assert_true(std::fabs(q - expected) < 1e-4 * expected);
    }
}

void test_com_offset(void** /*state*/) {
    const double e = 0.05;
    plant::Perturbation pert;
    pert.com_offset = {{e, 0, 0}};
    const Plants pl(plant::perturbed(pendulum(true), pert), {});
    for (plant::Plant* p : {pl.ode.get(), pl.rk4.get()}) {
        const double held = run(*p, -kMass * kG * (kArm + e), 0.2), fell = run(*p, -kMass * kG * kArm, 0.2);
        printf("[mismatch] COM +%.2f m %s: m·g·(d+e) holds it (|q| %.1e rad), m·g·d does not (%.2e rad in 0.2 s)\n", e,
               p == pl.ode.get() ? "ODE" : "RK4", std::fabs(held), fell);
        assert_true(std::fabs(held) < 1e-6);
        assert_true(std::fabs(fell) > 1e-2);
    }
}

void test_viscous(void** /*state*/) {
    plant::PlantOptions o;
    o.viscous = {0.05};
    const Plants pl(pendulum(false), o);
    const double w0 = 2.0, t = 1.0, inertia = kInertia + kMass * kArm * kArm;
    const double expected = w0 * std::exp(-o.viscous[0] * t / inertia);
    for (plant::Plant* p : {pl.ode.get(), pl.rk4.get()}) {
        run(*p, 0, t, 0, w0);
        printf("[mismatch] viscous %.2f N·m·s/rad %s: ω(%.0f s) %.6f rad/s, closed form %.6f\n", o.viscous[0],
               p == pl.ode.get() ? "ODE" : "RK4", t, p->qd()[0], expected);
        assert_true(std::fabs(p->qd()[0] - expected) < 1e-3 * expected);
    }
}

void test_coulomb(void** /*state*/) {
    plant::PlantOptions o;
    o.coulomb = {0.2};
    const Plants pl(pendulum(false), o);
    const double w0 = 2.0, t = 1.0, inertia = kInertia + kMass * kArm * kArm;
    const double expected = w0 - o.coulomb[0] * t / inertia, stop = w0 * inertia / o.coulomb[0];
    for (plant::Plant* p : {pl.ode.get(), pl.rk4.get()}) {
        run(*p, 0, t, 0, w0);
        const double w = p->qd()[0];
        run(*p, 0, stop + 0.5, 0, w0);
        printf("[mismatch] Coulomb %.1f N·m %s: ω(%.0f s) %.5f rad/s, closed form %.5f; %.2f s after the stop: %.1e rad/s\n",
               o.coulomb[0], p == pl.ode.get() ? "ODE" : "RK4", t, w, expected, 0.5, p->qd()[0]);
        assert_true(std::fabs(w - expected) < 1e-3 * expected);
        assert_true(std::fabs(p->qd()[0]) < 1e-3);
    }
}

void test_bad_perturbation(void** /*state*/) {
    const Chain c = pendulum(true);
    plant::Perturbation two;
    two.mass_scale = {1, 1};
    plant::Perturbation zero;
    zero.inertia_scale = {0};
    for (const plant::Perturbation& p : {two, zero}) {
        bool threw = false;
        try {
            plant::perturbed(c, p);
        } catch (const std::invalid_argument&) {
            threw = true;
        }
        assert_true(threw);
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mass_scale), cmocka_unit_test(test_inertia_scale), cmocka_unit_test(test_com_offset),
        cmocka_unit_test(test_viscous),    cmocka_unit_test(test_coulomb),       cmocka_unit_test(test_bad_perturbation),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
