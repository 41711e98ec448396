// Identification (host/identify/): the regressor against the firmware's RNEA
// and the friction law, the base parameters against the full regressor, the
// firmware's Fourier series against its closed form, and a short noise-free
// identification on the ODE plant that must recover the base parameters and
// the plant's friction.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "fx/eigen.hpp"
#include "control/friction.hpp"
#include "traj/fourier.hpp"
#include "host/identify/base_params.hpp"
#include "host/identify/excitation.hpp"
#include "host/identify/identification.hpp"
#include "host/identify/regressor.hpp"
#include "host/identify/urdf_writer.hpp"
#include "plant/ode_plant.hpp"
#include "plant/urdf_chain.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq;

plant::Chain robot(const char* name) { return plant::load_chain(std::string("plant/robots/") + name + ".urdf"); }

struct State {
    std::vector<double> q, qd, qdd;
};

State random_state(const plant::Chain& c, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    State s;
    for (const auto& j : c.joints) {
        s.q.push_back(std::max(j.q_min, -3.0) + (std::min(j.q_max, 3.0) - std::max(j.q_min, -3.0)) * 0.5 * (1 + u(rng)));
        s.qd.push_back(j.qd_max * u(rng));
        s.qdd.push_back(5 * u(rng));
    }
    return s;
}

// The excitation's closed form at t (w = 2 pi / period).
State series_at(const identify::Excitation& ex, double w, double t) {
    State s;
    for (std::size_t i = 0; i < ex.offset.size(); ++i) {
        double q = ex.offset[i], qd = 0, qdd = 0;
        for (int l = 0; l < ex.harmonics; ++l) {
            const double wl = w * (l + 1), a = ex.a[i][static_cast<size_t>(l)], b = ex.b[i][static_cast<size_t>(l)];
            q += a / wl * std::sin(wl * t) - b / wl * std::cos(wl * t);
            qd += a * std::cos(wl * t) + b * std::sin(wl * t);
            qdd += wl * (b * std::cos(wl * t) - a * std::sin(wl * t));
        }
        s.q.push_back(q), s.qd.push_back(qd), s.qdd.push_back(qdd);
    }
    return s;
}

double dot(const double* a, const std::vector<double>& b) {
    double s = 0;
    for (size_t i = 0; i < b.size(); ++i) s += a[i] * b[i];
    return s;
}

// Y theta (friction zero) = RNEA, to 1e-9 relative to the torque scale.
void regressor_matches_rnea(const char* name) {
    const plant::Chain c = robot(name);
    const identify::Regressor y(c, 0.01);
    std::vector<double> theta = identify::parameters_of(c);
    const int n = c.dof(), p = y.columns();
    for (int k = identify::kInertialPerLink * n; k < p; ++k) theta[static_cast<size_t>(k)] = 0;
    std::mt19937 rng(7);
    std::vector<double> block(static_cast<size_t>(n * p)), tau(static_cast<size_t>(n));
    double worst = 0;
    for (int s = 0; s < 200; ++s) {
        const State x = random_state(c, rng);
        y.evaluate(x.q.data(), x.qd.data(), x.qdd.data(), block.data());
        y.rnea(x.q.data(), x.qd.data(), x.qdd.data(), tau.data());
        double scale = 1;
        for (double t : tau) scale = std::max(scale, std::fabs(t));
        for (int i = 0; i < n; ++i)
            worst = std::max(worst, std::fabs(dot(&block[static_cast<size_t>(i * p)], theta) - tau[static_cast<size_t>(i)]) / scale);
    }
    std::printf("[identify] %s: |Y theta - rnea| / max|tau| <= %.2e over 200 states\n", name, worst);
    assert_true(worst < 1e-9);
}

void test_regressor_rrr3(void**) { regressor_matches_rnea("rrr3"); }
void test_regressor_omni3(void**) { regressor_matches_rnea("omni3"); }
void test_regressor_iiwa14(void**) { regressor_matches_rnea("iiwa14"); }

// The friction columns: viscous qd, Coulomb sgn_band(qd), offset 1, on the joint's own row.
void test_regressor_friction(void**) {
    const plant::Chain c = robot("rrr3");
    const identify::Regressor y(c, 0.5);
    const int n = c.dof(), p = y.columns();
    std::vector<double> block(static_cast<size_t>(n * p));
    const double q[3] = {0.1, 0.2, 0.3}, qd[3] = {2.0, -0.25, 0}, qdd[3] = {0, 0, 0};
    y.evaluate(q, qd, qdd, block.data());
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double* f = &block[static_cast<size_t>(i * p + identify::kInertialPerLink * n + 3 * j)];
            const double sgn = j == 0 ? 1.0 : (j == 1 ? -0.5 : 0.0);
            assert_true(f[0] == (i == j ? qd[j] : 0.0));
            assert_true(f[1] == (i == j ? sgn : 0.0));
            assert_true(f[2] == (i == j ? 1.0 : 0.0));
        }
}

// Y_base beta(theta) = Y theta for random theta; and the expected base counts.
void base_reproduces(const char* name, int expected_rank) {
    const plant::Chain c = robot(name);
    const identify::Regressor y(c, 0.01);
    const identify::BaseParameters b = identify::find_base_parameters(c, y);
    std::printf("[identify] %s: %d base parameters of %d\n", name, b.rank(), b.full);
    assert_int_equal(b.rank(), expected_rank);
    const int n = c.dof(), p = y.columns();
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0, 1);
    std::vector<double> theta(static_cast<size_t>(p));
    for (double& t : theta) t = g(rng);
    const std::vector<double> beta = b.of(theta);
    std::vector<double> block(static_cast<size_t>(n * p));
    double worst = 0;
    for (int s = 0; s < 50; ++s) {
        const State x = random_state(c, rng);
        y.evaluate(x.q.data(), x.qd.data(), x.qdd.data(), block.data());
        for (int i = 0; i < n; ++i) {
            const double* row = &block[static_cast<size_t>(i * p)];
            double base = 0;
            for (int k = 0; k < b.rank(); ++k) base += row[b.independent[static_cast<size_t>(k)]] * beta[static_cast<size_t>(k)];
            worst = std::max(worst, std::fabs(base - dot(row, theta)));
        }
    }
    assert_true(worst < 1e-8);
    // nearest_theta keeps beta.
    const std::vector<double> t2 = b.nearest_theta(beta, std::vector<double>(static_cast<size_t>(p), 0.0));
    const std::vector<double> beta2 = b.of(t2);
    for (int k = 0; k < b.rank(); ++k) assert_true(std::fabs(beta2[static_cast<size_t>(k)] - beta[static_cast<size_t>(k)]) < 1e-8);
}

// The counts: 3 friction parameters per joint plus the inertial base
// parameters, the same rank for tolerances 1e-6 .. 1e-12 (a clear gap).
void test_base_rrr3(void**) { base_reproduces("rrr3", 9 + 16); }
void test_base_iiwa14(void**) { base_reproduces("iiwa14", 21 + 44); }

// The URDF writer round-trips through the loader.
void test_urdf_round_trip(void**) {
    const plant::Chain c = robot("iiwa14");
    const std::string text = identify::urdf_text(c, "copy", "round trip");
    const std::string path = std::string(P_tmpdir) + "/tauq-test-identify-" + std::to_string(getpid()) + ".urdf";
    FILE* f = std::fopen(path.c_str(), "w");
    assert_non_null(f);
    std::fputs(text.c_str(), f);
    std::fclose(f);
    const plant::Chain d = plant::load_chain(path);
    std::remove(path.c_str());
    const std::vector<double> a = identify::parameters_of(c), b = identify::parameters_of(d);
    for (size_t i = 0; i < a.size(); ++i) assert_true(std::fabs(a[i] - b[i]) < 1e-12);
    // the kinematics too: the same torques at a state
    const identify::Regressor ya(c, 0.01), yb(d, 0.01);
    const double q[7] = {0.1, -0.4, 0.3, -1.2, 0.5, 0.9, -0.2}, qd[7] = {0.3, 0.1, -0.2, 0.5, 0.1, -0.4, 0.2},
                 qdd[7] = {1, -1, 0.5, 0.3, -0.2, 0.1, 2};
    double ta[7], tb[7];
    ya.rnea(q, qd, qdd, ta);
    yb.rnea(q, qd, qdd, tb);
    for (int i = 0; i < 7; ++i) assert_true(std::fabs(ta[i] - tb[i]) < 1e-9);
}

// A short excitation: 4 s, 4 harmonics, `evaluations` of the optimiser.
identify::ExcitationOptions short_excitation(int evaluations) {
    identify::ExcitationOptions eo;
    eo.period_s = 4;
    eo.harmonics = 4;
    eo.evaluations = evaluations;
    return eo;
}

// A short excitation on the ODE plant (rrr3, viscous and Coulomb friction,
// exact q logged): the identified base parameters within 1 %, friction within 2 %.
void test_identify_rrr3_ode(void**) {
    const plant::Chain c = robot("rrr3");
    identify::ExcitationOptions eo = short_excitation(60);
    eo.amax = {8, 8, 8};
    const identify::Excitation ex = identify::design_excitation(c, eo);
    plant::PlantOptions po;
    po.viscous = {0.8, 1.2, 0.5};
    po.coulomb = {1.5, 2.0, 0.7};
    po.substeps = 32;  // ODE is first order: its torque-to-motion error falls as 1 / substeps
    plant::OdePlant plant(c, po);
    plant.reset(ex.q_start.data());
    const int n = c.dof();
    const double w = 2 * M_PI / eo.period_s;
    identify::Log log;
    log.file = "ode";
    log.dof = n;
    // Computed torque on the exact model plus friction feedforward: tight tracking; the log is what the plant got.
    const identify::Regressor y(c, 0.01);
    std::vector<double> theta = identify::parameters_of(c);
    for (int j = 0; j < n; ++j) {
        theta[static_cast<size_t>(10 * n + 3 * j)] = po.viscous[static_cast<size_t>(j)];
        theta[static_cast<size_t>(10 * n + 3 * j + 1)] = po.coulomb[static_cast<size_t>(j)];
    }
    const int ticks = static_cast<int>(2 * eo.period_s * 1000);
    std::vector<double> block(static_cast<size_t>(n * y.columns())), qr(3), qdr(3), qddr(3), tau(3);
    for (int k = 0; k < ticks; ++k) {
        const double t = k / 1000.0;
        const State ref = series_at(ex, w, t);
        for (int i = 0; i < n; ++i) {
            const auto u = static_cast<size_t>(i);
            qddr[u] = ref.qdd[u] + 400 * (ref.q[u] - plant.q()[u]) + 40 * (ref.qd[u] - plant.qd()[u]);
            qdr[u] = plant.qd()[u];
        }
        y.evaluate(plant.q().data(), qdr.data(), qddr.data(), block.data());
        for (int i = 0; i < n; ++i) tau[static_cast<size_t>(i)] = dot(&block[static_cast<size_t>(i * y.columns())], theta);
        log.t.push_back(t);
        for (int i = 0; i < n; ++i) log.q.push_back(plant.q()[static_cast<size_t>(i)]);
        for (int i = 0; i < n; ++i) log.tau.push_back(tau[static_cast<size_t>(i)]);
        plant.step(tau.data(), n);
    }
    const identify::BaseParameters base = identify::find_base_parameters(c, y);
    const identify::Trajectory tr = identify::prepare(log, identify::FilterOptions{});
    // A wrong prior (masses x 1.3): only the unidentifiable part may come from it.
    std::vector<double> prior = identify::parameters_of(c);
    for (double& v : prior) v *= 1.3;
    const identify::Estimate e = identify::fit(y, base, {tr}, prior, identify::FitOptions{});
    const std::vector<double> truth = base.of(theta);
    const std::vector<double> err = identify::relative_errors(y, base, {tr}, e.beta, truth);
    double worst = 0;
    for (double x : err) worst = std::max(worst, x);
    double fworst = 0;
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < 2; ++k) {
            const auto idx = static_cast<size_t>(10 * n + 3 * j + k);
            fworst = std::max(fworst, std::fabs(e.theta[idx] - theta[idx]) / theta[idx]);
        }
    std::printf("[identify] rrr3 on ODE, %.0f s, cond %.1f: base parameters within %.3f %%, friction within %.3f %%\n",
                2 * eo.period_s, e.condition, 100 * worst, 100 * fworst);
    assert_true(worst < 0.01);
    assert_true(fworst < 0.02);
}

// The validation's comparison on a log of the model itself (rrr3, a sharp
// 0.001 rad/s Coulomb band, one period of an excitation with a free start
// acceleration, so the log starts and ends accelerating): q's end padding keeps
// that acceleration, and the prediction with its Coulomb terms filtered like
// the measured torques matches them where the unfiltered one misses the
// filter's spread of each Coulomb step; the fit with its Coulomb column
// filtered the same way recovers the parameters the raw column biases.
void test_validation_filtering(void**) {
    const plant::Chain c = robot("rrr3");
    identify::ExcitationOptions eo = short_excitation(30);
    eo.free_start_acceleration = true;
    const identify::Excitation ex = identify::design_excitation(c, eo);
    const int n = c.dof();
    const double w = 2 * M_PI / eo.period_s;
    const identify::Regressor y(c, 0.001);
    std::vector<double> theta = identify::parameters_of(c);
    for (int j = 0; j < n; ++j) theta[static_cast<size_t>(10 * n + 3 * j + 1)] = 1.0 + j;  // Coulomb, N m
    identify::Log log;
    log.file = "model";
    log.dof = n;
    std::vector<double> block(static_cast<size_t>(n * y.columns())), qdd_start, qdd_end;
    const int ticks = static_cast<int>(eo.period_s * 1000);
    for (int k = 0; k <= ticks; ++k) {
        const double t = k / 1000.0;
        const State x = series_at(ex, w, t);
        if (k == 0) qdd_start = x.qdd, assert_true(std::fabs(x.qd[0]) + std::fabs(x.qd[1]) + std::fabs(x.qd[2]) < 1e-9);
        if (k == ticks) qdd_end = x.qdd;
        y.evaluate(x.q.data(), x.qd.data(), x.qdd.data(), block.data());
        log.t.push_back(t);
        for (int i = 0; i < n; ++i) log.q.push_back(x.q[static_cast<size_t>(i)]);
        for (int i = 0; i < n; ++i) log.tau.push_back(dot(&block[static_cast<size_t>(i * y.columns())], theta));
    }
    identify::FilterOptions fo;
    fo.torque_hold = false;
    const identify::Trajectory tr = identify::prepare(log, fo);
    const std::size_t last = (tr.size() - 1) * static_cast<size_t>(n);
    double start_err = 0, end_err = 0, start_acc = 0;
    for (int i = 0; i < n; ++i) {
        const auto u = static_cast<size_t>(i);
        start_err = std::max(start_err, std::fabs(tr.qdd[u] - qdd_start[u]));
        end_err = std::max(end_err, std::fabs(tr.qdd[last + u] - qdd_end[u]));
        start_acc = std::max(start_acc, std::fabs(qdd_start[u]));
    }
    const std::vector<double> raw = identify::predict(y, tr, theta);
    const std::vector<double> filtered = identify::predict_filtered(y, log, theta, fo);
    assert_int_equal(filtered.size(), raw.size());
    double e_raw = 0, e_filtered = 0, rms = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
        e_raw += (raw[k] - tr.tau[k]) * (raw[k] - tr.tau[k]);
        e_filtered += (filtered[k] - tr.tau[k]) * (filtered[k] - tr.tau[k]);
        rms += tr.tau[k] * tr.tau[k];
    }
    e_raw = std::sqrt(e_raw / rms), e_filtered = std::sqrt(e_filtered / rms);
    std::printf("[identify] free start acceleration (largest %.3g rad/s^2): filtered qdd at the ends within %.3g, %.3g "
                "rad/s^2; all-samples torque error, prediction filtered %.3f %%, unfiltered %.3f %%\n",
                start_acc, start_err, end_err, 100 * e_filtered, 100 * e_raw);
    assert_true(start_acc > 0.1);
    assert_true(start_err < 0.04 * start_acc);  // measured 1.0 % and 2.7 %; odd reflection alone filters it towards 0
    assert_true(end_err < 0.04 * start_acc);
    assert_true(e_filtered < 0.001);  // measured 0.080 %, unfiltered 0.186 %
    assert_true(e_filtered < 0.6 * e_raw);
    // The fit from the same log: the Coulomb column filtered like the torques
    // (identify::filtered_coulomb, as tauq identify does) against the raw one.
    const identify::BaseParameters base = identify::find_base_parameters(c, y);
    const std::vector<double> truth = base.of(theta);
    double worst[2] = {0, 0};
    for (int filtered_column = 0; filtered_column < 2; ++filtered_column) {
        identify::Trajectory fit_data = tr;
        if (filtered_column) fit_data.coulomb = identify::filtered_coulomb(y, log, fo);
        const identify::Estimate e = identify::fit(y, base, {fit_data}, identify::parameters_of(c), identify::FitOptions{});
        for (double x : identify::relative_errors(y, base, {fit_data}, e.beta, truth))
            worst[filtered_column] = std::max(worst[filtered_column], x);
    }
    std::printf("[identify] fit from that log: base parameters within %.3f %% (Coulomb column filtered), %.3f %% (raw)\n",
                100 * worst[1], 100 * worst[0]);
    assert_true(worst[1] < 0.002);  // measured 0.045 %, raw column 0.951 %
    assert_true(worst[1] < 0.2 * worst[0]);
}

// The firmware's Fourier series in Q16.16 against its closed form in double
// over a whole period, and its start at rest; and the friction law in Q16.16.
void test_fourier_and_friction_q16(void**) {
    using Q = fx::q16;
    traj::FourierParams<Q, 2> p;
    traj::FourierParams<double, 2> pd;
    p.period_ticks = pd.period_ticks = 5000;  // 5 s at 1 kHz
    p.harmonics = pd.harmonics = 3;
    const double a[2][3] = {{0.4, -0.1, -0.3}, {-0.2, 0.5, -0.3}}, b[2][3] = {{0.3, 0.0, -0.1}, {0.6, -0.6, 0.2}};
    for (int i = 0; i < 2; ++i) {
        pd.offset[i] = 0.2 * (i + 1);
        p.offset[i] = Q::from_double(pd.offset[i]);
        for (int l = 0; l < 3; ++l) {
            pd.a[i][l] = a[i][l], pd.b[i][l] = b[i][l];
            p.a[i][l] = Q::from_double(a[i][l]), p.b[i][l] = Q::from_double(b[i][l]);
        }
    }
    traj::FourierSeries<Q, 2> fq;
    assert_true(fq.configure(p, 1000) == traj::TrajError::kOk);
    const double w = 2 * M_PI / 5.0;
    double eq = 0, ev = 0, ea = 0;
    for (uint64_t k = 0; k <= 10000; k += 7) {
        const traj::JointSample<Q, 2> x = fq.sample(k);
        const double t = static_cast<double>(k) / 1000;
        for (int i = 0; i < 2; ++i) {
            double q = pd.offset[i], qd = 0, qdd = 0;
            for (int l = 0; l < 3; ++l) {
                const double wl = w * (l + 1);
                q += a[i][l] / wl * std::sin(wl * t) - b[i][l] / wl * std::cos(wl * t);
                qd += a[i][l] * std::cos(wl * t) + b[i][l] * std::sin(wl * t);
                qdd += wl * (b[i][l] * std::cos(wl * t) - a[i][l] * std::sin(wl * t));
            }
            eq = std::max(eq, std::fabs(x.q(i).to_double() - q));
            ev = std::max(ev, std::fabs(x.qd(i).to_double() - qd));
            ea = std::max(ea, std::fabs(x.qdd(i).to_double() - qdd));
        }
    }
    std::printf("[identify] Fourier series Q16.16 vs double over 2 periods: |q| %.2e rad, |qd| %.2e rad/s, |qdd| %.2e rad/s^2\n",
                eq, ev, ea);
    assert_true(eq < 2e-4 && ev < 2e-4 && ea < 5e-4);
    // a period later, the same sample exactly (integer phase)
    assert_true(fq.sample(123).q(1) == fq.sample(123 + 5000).q(1));
    traj::FourierParams<Q, 2> bad = p;
    bad.harmonics = 7;
    assert_true(fq.configure(bad, 1000) == traj::TrajError::kBadKind);

    control::FrictionModel<Q, 2> fm;
    control::JointFriction<Q, 2> f{model::VecN<Q, 2>(Q::from_double(0.8), Q::from_double(1.5)),
                                   model::VecN<Q, 2>(Q::from_double(2.0), Q::from_double(0.7)),
                                   model::VecN<Q, 2>(Q::from_double(0.1), Q::from_double(-0.2)),
                                   model::VecN<Q, 2>(Q::from_double(0.01), Q::from_double(0.05))};
    assert_true(fm.configure(f) == control::ControlStatus::kOk);
    double ef = 0;
    for (double v = -2; v <= 2; v += 0.001) {
        const model::VecN<Q, 2> t = fm.torque(model::VecN<Q, 2>(Q::from_double(v), Q::from_double(v)));
        const double want0 = 0.8 * v + 2.0 * control::smooth_sign(v, 0.01) + 0.1;
        const double want1 = 1.5 * v + 0.7 * control::smooth_sign(v, 0.05) - 0.2;
        ef = std::max(ef, std::max(std::fabs(t(0).to_double() - want0), std::fabs(t(1).to_double() - want1)));
    }
    std::printf("[identify] friction law Q16.16 vs double, |qd| <= 2 rad/s: %.2e N m\n", ef);
    assert_true(ef < 4e-3);  // one LSB of qd (1.5e-5 rad/s) times coulomb / band (200 N m s/rad) is 3e-3
    control::JointFriction<Q, 2> g = f;
    g.band(0) = Q(0);
    assert_true(fm.configure(g) == control::ControlStatus::kInvalidModel);  // refused, unchanged
    g = f;
    g.coulomb(0) = Q(30000);  // 30000 / 0.01 does not fit Q16.16's slope format (< 2^21)
    assert_true(fm.configure(g) == control::ControlStatus::kInvalidModel);
    assert_true(fm.params().coulomb(0) == f.coulomb(0));

    // Q11.20 (iiwa14's format) under pass 2's narrow band: a slope of 6,667 N m s/rad,
    // beyond the scalar's 2048, and a fast joint: +-coulomb, nothing saturated.
    using F = fx::Fixed<20>;
    control::FrictionModel<F, 2> fine;
    const control::JointFriction<F, 2> narrow{model::VecN<F, 2>(F::from_double(0.8), F::from_double(0.8)),
                                              model::VecN<F, 2>(F(2), F(2)), model::VecN<F, 2>(F(0), F(0)),
                                              model::VecN<F, 2>(F::from_double(0.0003), F::from_double(0.0003))};
    assert_true(fine.configure(narrow) == control::ControlStatus::kOk);
    fx::clear_status();
    const F half = F::from_double(0.00015);  // about half the band: about half coulomb
    const model::VecN<F, 2> tf = fine.torque(model::VecN<F, 2>(F(4), half));
    assert_true(fx::status() == 0);
    assert_true(std::fabs(tf(0).to_double() - (0.8 * 4 + 2)) < 1e-5);
    const double want = narrow.viscous(1).to_double() * half.to_double() + 2 * half.to_double() / narrow.band(1).to_double();
    assert_true(std::fabs(tf(1).to_double() - want) < 1e-5);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_regressor_rrr3),   cmocka_unit_test(test_regressor_omni3),
        cmocka_unit_test(test_regressor_iiwa14), cmocka_unit_test(test_regressor_friction),
        cmocka_unit_test(test_base_rrr3),        cmocka_unit_test(test_base_iiwa14),
        cmocka_unit_test(test_urdf_round_trip),  cmocka_unit_test(test_identify_rrr3_ode),
        cmocka_unit_test(test_fourier_and_friction_q16), cmocka_unit_test(test_validation_filtering),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
