// The ODE plant (plant/ode_plant.hpp) against the RK4 reference plant
// (plant/reference_plant.hpp) and the model: closed-loop tracking agreement,
// passive-swing energy drift, static holds under gravity and an ee wrench,
// payload, multi-turn unwrap, determinism, friction and brake. Prints the
// figures quoted in docs/plant.md. Interfaces (encoders, clamp, HAL
// adapter, options): test_plant_io.cpp.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "plant/ode_plant.hpp"
#include "plant/payload.hpp"
#include "plant/reference_plant.hpp"
#include "plant/urdf_chain.hpp"
#include "support/plant_support.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using namespace tauq::test;  // plant names, chain_of, vec

// Kinetic ½q̇ᵀMq̇ plus potential −Σ mᵢ g·cᵢ (COM from the model's FK).
template <int N>
double energy(const model::ChainParams<double, N>& p, const VecN<double, N>& q, const VecN<double, N>& qd) {
    const double kinetic = 0.5 * qd.dot(model::mass_matrix(p, q) * qd);
    const model::ChainPoses<double, N> poses = model::forward_kinematics(p, q);
    const model::Vec3<double> g = model::load_vec3(p.gravity);
    double potential = 0;
    for (int i = 0; i < N; ++i) {
        const model::Vec3<double> c = poses.link_pos[i] + poses.link_rot[i] * model::load_vec3(p.joints[i].com);
        potential -= p.joints[i].mass * g.dot(c);
    }
    return kinetic + potential;
}

// Σ mᵢ·|g|·lᵢ, lᵢ = distance of link i's COM from joint 1's origin at q:
// the energy scale of the drift bound.
template <int N>
double energy_scale(const model::ChainParams<double, N>& p, const VecN<double, N>& q) {
    const model::ChainPoses<double, N> poses = model::forward_kinematics(p, q);
    const model::Vec3<double> origin = model::load_vec3(p.joints[0].xyz);
    double s = 0;
    for (int i = 0; i < N; ++i) {
        const model::Vec3<double> c = poses.link_pos[i] + poses.link_rot[i] * model::load_vec3(p.joints[i].com);
        s += p.joints[i].mass * model::load_vec3(p.gravity).norm() * (c - origin).norm();
    }
    return s;
}

// Computed torque tracking q_ref(t) = q0 + A sin²(πt/2) (smooth, starts at
// rest), ωn = 30 rad/s, ζ = 1, model in double, exact plant state.
template <int N>
struct Tracker {
    model::ChainParams<double, N> p;
    VecN<double, N> q0, amp;

    VecN<double, N> torque(double t, const VecN<double, N>& q, const VecN<double, N>& qd) const {
        const double w = M_PI / 2, s = std::sin(w * t), c = std::cos(w * t);
        const VecN<double, N> qr = q0 + amp * (s * s);
        const VecN<double, N> qdr = amp * (2 * s * c * w);
        const VecN<double, N> qddr = amp * (2 * (c * c - s * s) * w * w);
        const double kp = 900, kd = 60;
        const VecN<double, N> a = qddr + kp * (qr - q) + kd * (qdr - qd);
        return model::rnea(p, q, qd, a);
    }
};

struct Comparison {
    double rms_rad, max_rad, wall_s_per_sim_s;
};

template <int N>
Comparison closed_loop(const char* robot, const VecN<double, N>& q0, const VecN<double, N>& amp,
                       int ode_substeps = PlantOptions().substeps) {
    const Chain chain = chain_of(robot);
    const Tracker<N> ctl{plant::to_params<N>(chain), q0, amp};
    PlantOptions opts;
    opts.substeps = ode_substeps;
    OdePlant ode(chain, opts);
    ReferencePlant ref(chain);
    ode.reset(q0.data());
    ref.reset(q0.data());
    double sum2 = 0, max_err = 0, ode_wall = 0;
    const int ticks = 2000;
    for (int k = 0; k < ticks; ++k) {
        const VecN<double, N> t_ode = ctl.torque(ode.time(), vec<N>(ode.q()), vec<N>(ode.qd()));
        const VecN<double, N> t_ref = ctl.torque(ref.time(), vec<N>(ref.q()), vec<N>(ref.qd()));
        const auto start = std::chrono::steady_clock::now();
        ode.step(t_ode.data(), N);
        ode_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ref.step(t_ref.data(), N);
        const VecN<double, N> e = vec<N>(ode.q()) - vec<N>(ref.q());
        sum2 += e.squaredNorm() / N;
        max_err = std::max(max_err, e.cwiseAbs().maxCoeff());
    }
    assert_int_equal(ode.saturated_ticks(), 0);
    const Comparison c{std::sqrt(sum2 / ticks), max_err, ode_wall / 2.0};
    printf("[plant] %s closed loop ODE at %d substep(s) per tick vs RK4 over 2 s: joint RMS %.4f mrad (mm), max %.4f mrad (mm); "
           "ODE %.2f ms per simulated s\n",
           robot, ode_substeps, c.rms_rad * 1e3, c.max_rad * 1e3, c.wall_s_per_sim_s * 1e3);
    return c;
}

void test_closed_loop_rrr3(void** /*state*/) {
    const Comparison c =
        closed_loop<3>("rrr3", VecN<double, 3>(0.3, 0.8, -0.5), VecN<double, 3>(0.6, -0.4, 0.5));
    assert_true(c.rms_rad <= 1e-3);
}

// A scenario may ask for fewer substeps (plant: substeps); rrr3 still meets
// the same bounds at one (docs/plant.md has what one costs on the violent
// seed steps).
void test_closed_loop_rrr3_one_substep(void** /*state*/) {
    const Comparison c =
        closed_loop<3>("rrr3", VecN<double, 3>(0.3, 0.8, -0.5), VecN<double, 3>(0.6, -0.4, 0.5), 1);
    assert_true(c.rms_rad <= 1e-3);
}

void test_closed_loop_iiwa14(void** /*state*/) {
    VecN<double, 7> q0, amp;
    q0 << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    amp << 0.4, -0.3, 0.4, 0.3, -0.4, 0.3, 0.5;
    const Comparison c = closed_loop<7>("iiwa14", q0, amp);
    assert_true(c.rms_rad <= 1e-3);
}

// Prismatic joints too (ODE sliders; the rate behind a turning link).
void test_closed_loop_rprp4(void** /*state*/) {
    VecN<double, 4> q0, amp;
    q0 << 0.2, 0.5, 0.3, 0.4;
    amp << 0.5, 0.2, -0.6, 0.15;
    const Comparison c = closed_loop<4>("rprp4", q0, amp);
    assert_true(c.rms_rad <= 1e-3);
}

// Zero torque from a non-equilibrium pose: max |E(t) − E(0)| over 2 s.
template <int N>
double swing_drift(Plant& plant, const char* label, const VecN<double, N>& q0) {
    const model::ChainParams<double, N> p = plant::to_params<N>(plant.chain());
    plant.reset(q0.data());
    const double e0 = energy<N>(p, q0, VecN<double, N>::Zero());
    const VecN<double, N> zero = VecN<double, N>::Zero();
    double drift = 0;
    for (int k = 0; k < 2000; ++k) {
        plant.step(zero.data(), N);
        drift = std::max(drift, std::fabs(energy<N>(p, vec<N>(plant.q()), vec<N>(plant.qd())) - e0));
    }
    const double rel = drift / energy_scale<N>(p, q0);
    printf("[plant] %s passive swing over 2 s: energy drift %.3e J = %.3e of sum m*g*l\n", label, drift, rel);
    return rel;
}

template <int N>
void swing_both(const char* robot, const VecN<double, N>& q0) {
    const Chain chain = chain_of(robot);
    OdePlant ode(chain);
    ReferencePlant ref(chain);
    assert_true(swing_drift<N>(ode, (std::string(robot) + " ODE").c_str(), q0) <= 1e-3);
    assert_true(swing_drift<N>(ref, (std::string(robot) + " RK4").c_str(), q0) <= 1e-3);
}

void test_energy_drift_rrr3(void** /*state*/) { swing_both<3>("rrr3", VecN<double, 3>(0.3, 0.8, -0.5)); }

void test_energy_drift_rrr3_one_substep(void** /*state*/) {
    PlantOptions opts;
    opts.substeps = 1;
    OdePlant ode(chain_of("rrr3"), opts);
    assert_true(swing_drift<3>(ode, "rrr3 ODE (1 substep)", VecN<double, 3>(0.3, 0.8, -0.5)) <= 1e-3);
}

void test_energy_drift_iiwa14(void** /*state*/) {
    VecN<double, 7> q0;
    q0 << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    swing_both<7>("iiwa14", q0);
}

// reset(q0, qd0) with joint rates: the ODE bodies start with the right
// velocities (their free motion follows the reference plant's).
template <int N>
double free_motion_difference(const char* robot, const VecN<double, N>& q0, const VecN<double, N>& qd0) {
    const Chain chain = chain_of(robot);
    OdePlant ode(chain);
    ReferencePlant ref(chain);
    ode.reset(q0.data(), qd0.data());
    ref.reset(q0.data(), qd0.data());
    const VecN<double, N> zero = VecN<double, N>::Zero();
    double diff = 0;
    for (int k = 0; k < 300; ++k) {
        ode.step(zero.data(), N);
        ref.step(zero.data(), N);
        diff = std::max(diff, (vec<N>(ode.q()) - vec<N>(ref.q())).cwiseAbs().maxCoeff());
    }
    printf("[plant] %s free motion from q0, qd0 over 0.3 s: ODE vs RK4 max %.3e rad (m)\n", robot, diff);
    return diff;
}

void test_initial_velocity(void** /*state*/) {
    VecN<double, 7> q7, qd7;
    q7 << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    qd7 << 0.5, -0.4, 0.8, 0.3, -1.0, 0.7, 1.2;
    assert_true(free_motion_difference<7>("iiwa14", q7, qd7) < 1e-4);
    VecN<double, 4> q4, qd4;
    q4 << 0.2, 0.5, 0.3, 0.4;
    qd4 << 0.8, 0.2, -0.6, -0.3;
    assert_true(free_motion_difference<4>("rprp4", q4, qd4) < 1e-4);
}

// Holding torques from the model (gravity, optionally against an ee wrench)
// keep the arm still: max |q − q0| over `seconds`.
template <int N>
double hold_error(Plant& plant, const VecN<double, N>& q0, const model::Wrench<double>* w, double seconds) {
    const model::ChainParams<double, N> p = plant::to_params<N>(plant.chain());
    const VecN<double, N> zero = VecN<double, N>::Zero();
    const VecN<double, N> tau = model::rnea(p, q0, zero, zero, w);
    plant.reset(q0.data());
    double err = 0;
    const int ticks = static_cast<int>(seconds / plant.options().control_period + 0.5);
    for (int k = 0; k < ticks; ++k) {
        plant.step(tau.data(), N);
        err = std::max(err, (vec<N>(plant.q()) - q0).cwiseAbs().maxCoeff());
    }
    return err;
}

void test_static_gravity_hold(void** /*state*/) {
    VecN<double, 7> q7;
    q7 << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    const VecN<double, 3> q3(0.3, 0.8, -0.5);
    OdePlant rrr3(chain_of("rrr3"));
    OdePlant iiwa(chain_of("iiwa14"));
    ReferencePlant rrr3_ref(chain_of("rrr3"));
    const double e3 = hold_error<3>(rrr3, q3, nullptr, 0.5);
    const double e7 = hold_error<7>(iiwa, q7, nullptr, 0.5);
    const double e3r = hold_error<3>(rrr3_ref, q3, nullptr, 0.5);
    printf("[plant] gravity hold (model g(q) applied open loop) 0.5 s: rrr3 ODE %.2e rad, iiwa14 ODE %.2e rad, rrr3 RK4 %.2e rad\n",
           e3, e7, e3r);
    assert_true(e3 < 1e-5);
    assert_true(e7 < 1e-5);
    assert_true(e3r < 1e-5);
    // Without the holding torque the arm falls far more than that.
    const VecN<double, 3> zero = VecN<double, 3>::Zero();
    rrr3.reset(q3.data());
    for (int k = 0; k < 100; ++k) rrr3.step(zero.data(), 3);
    assert_true((vec<3>(rrr3.q()) - q3).cwiseAbs().maxCoeff() > 1e-2);
}

// The ee wrench has the model's convention: rnea with the wrench holds both plants.
void test_ee_wrench_hold(void** /*state*/) {
    PlantOptions opts;
    opts.wrench = {{5, -8, 12}, {1.5, -0.5, 2}, 0, 10};
    const model::Wrench<double> w{model::Vec3<double>(5, -8, 12), model::Vec3<double>(1.5, -0.5, 2)};
    const VecN<double, 3> q3(0.3, 0.8, -0.5);
    OdePlant ode(chain_of("rrr3"), opts);
    ReferencePlant ref(chain_of("rrr3"), opts);
    const double eo = hold_error<3>(ode, q3, &w, 0.5), er = hold_error<3>(ref, q3, &w, 0.5);
    printf("[plant] ee wrench hold 0.5 s: rrr3 ODE %.2e rad, RK4 %.2e rad\n", eo, er);
    assert_true(eo < 1e-5);
    assert_true(er < 1e-5);
    // Outside the window the wrench is gone: the same torques no longer hold.
    opts.wrench.t_start = 5;
    OdePlant late(chain_of("rrr3"), opts);
    assert_true(hold_error<3>(late, q3, &w, 0.5) > 1e-3);
}

// A payload point mass: the merged chain's gravity torque = the bare
// chain's plus the payload's weight through the Jacobian.
void test_payload(void** /*state*/) {
    const Chain bare = chain_of("iiwa14");
    const double offset[3] = {0, 0, 0.05};
    const Chain loaded = plant::with_payload(bare, 2.0, offset);
    const model::ChainParams<double, 7> pb = plant::to_params<7>(bare), pl = plant::to_params<7>(loaded);
    VecN<double, 7> q;
    q << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    const model::ChainPoses<double, 7> poses = model::forward_kinematics(pb, q);
    const model::Vec3<double> at = poses.ee_pos + poses.ee_rot * model::Vec3<double>(0, 0, 0.05);
    // The payload's weight as an ee wrench: force m·g, moment (at − ee) × m·g.
    const model::Vec3<double> f = 2.0 * model::load_vec3(pb.gravity);
    const model::Wrench<double> w{f, model::Vec3<double>((at - poses.ee_pos).cross(f))};
    const VecN<double, 7> zero = VecN<double, 7>::Zero();
    const VecN<double, 7> expect = model::rnea(pb, q, zero, zero, &w);
    const VecN<double, 7> got = model::gravity(pl, q);
    assert_true((got - expect).cwiseAbs().maxCoeff() < 1e-9);
    OdePlant ode(loaded);
    assert_true(hold_error<7>(ode, q, nullptr, 0.3) < 1e-5);
}

// Joint 1 of rrr3 (vertical axis) driven out through several turns and back
// (q1_ref = 12(1 − cos(πt/2)) rad, peak 24 rad ≈ 3.8 turns at t = 2 s)
// while joints 2 and 3 hold: the ODE hinge angle unwraps, the counts follow
// it, and q agrees with the reference plant.
void test_encoder_multi_turn(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    const model::ChainParams<double, 3> p = plant::to_params<3>(chain);
    OdePlant ode(chain);
    ReferencePlant ref(chain);
    const VecN<double, 3> q0(0, 0.5, 0.3);
    ode.reset(q0.data());
    ref.reset(q0.data());
    auto torque = [&](const Plant& pl) {
        const double w = M_PI / 2, t = pl.time();
        const VecN<double, 3> qr(12 * (1 - std::cos(w * t)), q0(1), q0(2));
        const VecN<double, 3> qdr(12 * w * std::sin(w * t), 0, 0), qddr(12 * w * w * std::cos(w * t), 0, 0);
        const VecN<double, 3> q = vec<3>(pl.q()), qd = vec<3>(pl.qd());
        const VecN<double, 3> a = qddr + 900 * (qr - q) + 60 * (qdr - qd);
        return VecN<double, 3>(model::rnea(p, q, qd, a));
    };
    double max_jump = 0, max_diff = 0, peak = 0;
    int32_t peak_counts = 0;
    for (int k = 0; k < 4000; ++k) {
        const double before = ode.q()[0];
        const VecN<double, 3> to = torque(ode), tr = torque(ref);
        ode.step(to.data(), 3);
        ref.step(tr.data(), 3);
        max_jump = std::max(max_jump, std::fabs(ode.q()[0] - before));
        max_diff = std::max(max_diff, (vec<3>(ode.q()) - vec<3>(ref.q())).cwiseAbs().maxCoeff());
        if (ode.q()[0] > peak) peak = ode.q()[0], peak_counts = ode.encoders()[0];
        assert_int_equal(ode.encoders()[0], plant::to_counts(ode.q()[0] * ode.counts_per_unit(0)));
    }
    printf("[plant] multi-turn: q1 peak %.3f rad (%.2f turns, %d counts), final %.2e rad; ODE vs RK4 max %.3e rad\n", peak,
           peak / (2 * M_PI), peak_counts, ode.q()[0], max_diff);
    assert_true(max_jump < 0.03);  // ≤ 19 rad/s · 1 ms: no 2π jumps
    assert_true(peak > 23.9);
    assert_int_equal(ode.saturated_ticks(), 0);
    assert_true(std::fabs(ode.q()[0]) < 1e-3);  // back at 0, not at 0 mod 2π
    assert_true(peak_counts > 262144 * 3);
    assert_true(max_diff < 1e-3);
}

// Friction, noise and a wrench on: two ODE runs are bit-identical, from
// fresh plants or from one plant reset.
void test_determinism(void** /*state*/) {
    PlantOptions opts;
    opts.viscous = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
    opts.coulomb = {1, 1, 1, 0.5, 0.5, 0.2, 0.2};
    opts.noise_counts = 3;
    opts.seed = 42;
    opts.wrench = {{0, 10, -5}, {0, 0, 1}, 0.2, 0.6};
    const Chain chain = chain_of("iiwa14");
    const model::ChainParams<double, 7> p = plant::to_params<7>(chain);
    VecN<double, 7> q0;
    q0 << 0.2, 0.7, -0.3, -1.0, 0.4, 0.6, 0.1;
    auto run = [&](std::vector<double>& qs, std::vector<int32_t>& counts, OdePlant* reuse) {
        std::unique_ptr<OdePlant> own;
        if (reuse == nullptr) own = std::make_unique<OdePlant>(chain, opts);
        OdePlant& ode = reuse != nullptr ? *reuse : *own;
        ode.reset(q0.data());
        for (int k = 0; k < 800; ++k) {
            const VecN<double, 7> q = vec<7>(ode.q());
            const VecN<double, 7> tau = model::gravity(p, q) + 50 * (q0 - q) - 5 * vec<7>(ode.qd());
            ode.step(tau.data(), 7);
            qs.insert(qs.end(), ode.q().begin(), ode.q().end());
            counts.insert(counts.end(), ode.encoders().begin(), ode.encoders().end());
        }
    };
    OdePlant reused(chain, opts);
    std::vector<double> qa, qb, qc;
    std::vector<int32_t> ca, cb, cc;
    run(qa, ca, nullptr);
    run(qb, cb, nullptr);
    run(qc, cc, &reused);
    qc.clear(), cc.clear();
    run(qc, cc, &reused);  // after a reset, the same object repeats too
    assert_int_equal(qa.size(), qb.size());
    assert_int_equal(qa.size(), qc.size());
    assert_memory_equal(qa.data(), qb.data(), qa.size() * sizeof(double));
    assert_memory_equal(ca.data(), cb.data(), ca.size() * sizeof(int32_t));
    assert_memory_equal(qa.data(), qc.data(), qa.size() * sizeof(double));
    assert_memory_equal(ca.data(), cc.data(), ca.size() * sizeof(int32_t));
    // Noise is on: counts differ from the noiseless rounding somewhere.
    OdePlant clean(chain);
    bool differs = false;
    for (size_t i = 0; i < 7; ++i) differs = differs || ca[i] != plant::to_counts(qa[i] * clean.counts_per_unit(0));
    assert_true(differs);
}

void test_friction_loses_energy(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    const model::ChainParams<double, 3> p = plant::to_params<3>(chain);
    const VecN<double, 3> q0(0.3, 0.8, -0.5), zero = VecN<double, 3>::Zero();
    const double e0 = energy<3>(p, q0, zero);
    auto final_energy = [&](Plant& pl) {
        pl.reset(q0.data());
        for (int k = 0; k < 2000; ++k) pl.step(zero.data(), 3);
        return energy<3>(p, vec<3>(pl.q()), vec<3>(pl.qd()));
    };
    PlantOptions viscous;
    viscous.viscous = {2, 2, 2};
    PlantOptions coulomb;
    coulomb.coulomb = {5, 5, 5};
    OdePlant ov(chain, viscous), oc(chain, coulomb);
    ReferencePlant rv(chain, viscous);
    const double lost_ov = e0 - final_energy(ov), lost_oc = e0 - final_energy(oc), lost_rv = e0 - final_energy(rv);
    const double scale = energy_scale<3>(p, q0);
    printf("[plant] rrr3 swing 2 s energy lost: viscous 2 N·m·s/rad ODE %.3f J, RK4 %.3f J; Coulomb 5 N·m ODE %.3f J\n",
           lost_ov, lost_rv, lost_oc);
    assert_true(lost_ov > 1e-2 * scale);
    assert_true(lost_rv > 1e-2 * scale);
    assert_true(lost_oc > 1e-2 * scale);
    assert_true(std::fabs(lost_ov - lost_rv) < 0.05 * lost_rv);  // same viscous model
}

// Coulomb friction is stiction too: on rrr3's vertical joint 1 (no gravity
// load; joints 2 and 3 held by the model's gravity torque) a torque below
// the friction level moves nothing, one above it accelerates the joint.
void test_coulomb_stiction(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    const model::ChainParams<double, 3> p = plant::to_params<3>(chain);
    PlantOptions opts;
    opts.coulomb = {5, 0, 0};
    OdePlant ode(chain, opts);
    const VecN<double, 3> q0(0, 0.4, 0.3);
    auto run = [&](double tau1) {
        ode.reset(q0.data());
        for (int k = 0; k < 500; ++k) {
            VecN<double, 3> tau = model::gravity(p, vec<3>(ode.q()));
            tau(0) = tau1;
            ode.step(tau.data(), 3);
        }
        return ode.q()[0];
    };
    const double below = run(4.5), above = run(6.0);
    printf("[plant] Coulomb 5 N·m on rrr3 joint 1, 0.5 s: 4.5 N·m moves it %.2e rad, 6 N·m %.3f rad\n", below, above);
    assert_true(std::fabs(below) < 1e-6);
    assert_true(above > 1e-3);
}

void test_brake_holds(void** /*state*/) {
    const Chain chain = chain_of("rrr3");
    const VecN<double, 3> q0(0.3, 0.8, -0.5), zero = VecN<double, 3>::Zero();
    OdePlant ode(chain);
    ReferencePlant ref(chain);
    for (Plant* pl : {static_cast<Plant*>(&ode), static_cast<Plant*>(&ref)}) {
        pl->reset(q0.data());
        pl->set_brake(true);
        for (int k = 0; k < 1000; ++k) pl->step(zero.data(), 3);
        const double held = (vec<3>(pl->q()) - q0).cwiseAbs().maxCoeff();
        printf("[plant] %s brake on, 1 s under gravity: drift %.2e rad\n", pl == &ode ? "ODE" : "RK4", held);
        assert_true(held < 1e-4);
        pl->set_brake(false);
        for (int k = 0; k < 100; ++k) pl->step(zero.data(), 3);
        assert_true((vec<3>(pl->q()) - q0).cwiseAbs().maxCoeff() > 1e-2);
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_loop_rrr3),
        cmocka_unit_test(test_closed_loop_rrr3_one_substep),
        cmocka_unit_test(test_closed_loop_iiwa14),
        cmocka_unit_test(test_closed_loop_rprp4),
        cmocka_unit_test(test_energy_drift_rrr3),
        cmocka_unit_test(test_energy_drift_rrr3_one_substep),
        cmocka_unit_test(test_energy_drift_iiwa14),
        cmocka_unit_test(test_initial_velocity),
        cmocka_unit_test(test_static_gravity_hold),
        cmocka_unit_test(test_ee_wrench_hold),
        cmocka_unit_test(test_payload),
        cmocka_unit_test(test_encoder_multi_turn),
        cmocka_unit_test(test_determinism),
        cmocka_unit_test(test_friction_loses_energy),
        cmocka_unit_test(test_coulomb_stiction),
        cmocka_unit_test(test_brake_holds),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
