// SIL run metrics (host/sil/metrics.*, docs/metrics.md) against closed forms
// on synthetic logs: an underdamped second-order step (overshoot
// exp(-zeta pi / sqrt(1 - zeta^2))), first-order steps (settling time
// tau ln(step / band), with the 2 % and the 1 mrad band), a sinusoidal
// tracking error (RMS A / sqrt 2), an end effector at constant speed
// (peak speed, time to within 1 mm / 3 mm), NaN handling, the JSON round
// trip and the JSON reader, the expect: conversion, and the atomic CSV /
// JSON writes.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "host/sil/json.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"

#include "support/cmocka.hpp"

namespace sil = tauq::sil;
namespace sc = tauq::scenario;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

sil::TickRecord tick(int dof, double t) {
    sil::TickRecord r;
    r.t = t;
    r.q.assign(dof, 0.0);
    r.qd.assign(dof, 0.0);
    r.q_des.assign(dof, 0.0);
    r.qd_des.assign(dof, 0.0);
    r.tau.assign(dof, 0.0);
    r.tau_raw.assign(dof, 0);
    for (int a = 0; a < 3; ++a) r.x[a] = r.x_des[a] = kNaN;
    r.state = "run";
    return r;
}

void near(const char* what, double got, double want, double tol) {
    std::printf("# %-34s %.9g (closed form %.9g, tolerance %.1e)\n", what, got, want, tol);
    if (!(std::fabs(got - want) <= tol)) {
        std::fprintf(stderr, "%s: got %.12g, want %.12g (tolerance %g)\n", what, got, want, tol);
        fail();
    }
}

// A scratch directory, removed at the end of the test.
struct Scratch {
    fs::path dir;
    Scratch() {
        char tmpl[] = "/tmp/test_sil_metrics.XXXXXX";
        dir = mkdtemp(tmpl);
    }
    ~Scratch() { fs::remove_all(dir); }
};

// Underdamped step q(t) = qf - s e(t), e(t) = exp(-zeta wn t) (cos wd t +
// zeta / sqrt(1 - zeta^2) sin wd t), on joint 1 (up) and joint 3 (down);
// joint 2 holds still on its target.
constexpr double kZeta = 0.3, kWn = 10, kDt = 1e-4, kT = 3;
double e2(double t) {
    const double wd = kWn * std::sqrt(1 - kZeta * kZeta);
    return std::exp(-kZeta * kWn * t) * (std::cos(wd * t) + kZeta / std::sqrt(1 - kZeta * kZeta) * std::sin(wd * t));
}

// The last time |s e2(t)| crosses `band`, by a 1e-5 s scan then bisection
// (an independent reference: e2 has no closed-form last crossing).
double last_crossing(double s, double band) {
    double t = kT;
    while (t > 0 && std::fabs(s * e2(t)) <= band) t -= 1e-5;
    double lo = t, hi = t + 1e-5;
    for (int i = 0; i < 60; ++i) {
        const double mid = (lo + hi) / 2;
        (std::fabs(s * e2(mid)) > band ? lo : hi) = mid;
    }
    return lo;
}

void underdamped_step(void** /*state*/) {
    const std::vector<double> q0{0.0, 0.5, 2.0}, qf{1.0, 0.5, 0.0};
    sil::RunLog log(3);
    for (int k = 0; k <= static_cast<int>(std::lround(kT / kDt)); ++k) {
        const double t = k * kDt;
        sil::TickRecord r = tick(3, t);
        for (size_t i = 0; i < 3; ++i) {
            r.q[i] = qf[i] - (qf[i] - q0[i]) * e2(t);
            r.q_des[i] = qf[i];
        }
        log.add(r);
    }
    sil::RunInfo info;
    info.step_reference = true;
    info.q_start = q0;
    info.q_target = qf;
    const sil::RunMetrics m = sil::compute_metrics(log, info);
    const double os = 100 * std::exp(-kZeta * M_PI / std::sqrt(1 - kZeta * kZeta));
    near("overshoot q1 (zeta 0.3), %", m.overshoot_pct[0], os, 1e-4);
    near("overshoot q2 (no move), %", m.overshoot_pct[1], 0, 0);
    near("overshoot q3 (step -2), %", m.overshoot_pct[2], os, 1e-4);
    // Joint 3's step is twice as large, its band too: both settle together.
    near("settling time (2 % band), s", m.settling_time_s, last_crossing(1.0, 0.02), 1e-6);
    near("max joint error q3 (= step), rad", m.max_joint_error_rad[2], 2.0, 0);
    assert_true(std::isnan(m.rms_ee_error_m) && std::isnan(m.time_to_within_1mm_s));
}

// First order q(t) = qf - s exp(-t / tau): settles at tau ln(s / band).
void first_order_settling(void** /*state*/) {
    const double tau = 0.2;
    for (const double s : {1.0, 0.01}) {
        sil::RunLog log(1);
        for (int k = 0; k <= 2000; ++k) {
            sil::TickRecord r = tick(1, k * 1e-3);
            r.q[0] = s - s * std::exp(-r.t / tau);
            r.q_des[0] = s;
            log.add(r);
        }
        sil::RunInfo info;
        info.step_reference = true;
        info.q_start = {0};
        info.q_target = {s};
        const sil::RunMetrics m = sil::compute_metrics(log, info);
        const double band = std::max(0.02 * s, 1e-3);  // 0.01 rad step: the 1 mrad floor
        // Linear interpolation between 1 ms samples: off by <= dt^2 / (8 tau) = 6.3e-7 s.
        near(s == 1 ? "settling, 1 rad step, s" : "settling, 10 mrad step, s", m.settling_time_s,
             tau * std::log(s / band), 1e-6);
        near("no overshoot, %", m.overshoot_pct[0], 0, 0);
    }
    // A log that ends outside the band never settled: NaN.
    sil::RunLog log(1);
    for (int k = 0; k <= 100; ++k) {
        sil::TickRecord r = tick(1, k * 1e-3);
        r.q_des[0] = 1;
        log.add(r);
    }
    sil::RunInfo info;
    info.step_reference = true;
    info.q_start = {0};
    info.q_target = {1};
    assert_true(std::isnan(sil::compute_metrics(log, info).settling_time_s));
}

// Tracking error A sin(2 pi f t) over 4 whole periods, 100 samples each:
// RMS exactly A / sqrt 2, max A; torque 3 cos: peak 3; not a step.
void sinusoid_tracking(void** /*state*/) {
    const double a = 0.05, f = 2;
    sil::RunLog log(2);
    for (int k = 0; k < 400; ++k) {
        sil::TickRecord r = tick(2, k / (100 * f));
        r.q_des[0] = a * std::sin(2 * M_PI * f * r.t);
        r.q[1] = r.q_des[1] = 1;
        r.tau[0] = -3 * std::cos(2 * M_PI * f * r.t);
        r.tau[1] = 0.5;
        log.add(r);
    }
    sil::RunInfo info;
    info.duration_s = 2;
    info.wall_time_s = 0.01;
    const sil::RunMetrics m = sil::compute_metrics(log, info);
    near("rms joint error q1, rad", m.rms_joint_error_rad[0], a / std::sqrt(2), 1e-15);
    near("rms joint error q2, rad", m.rms_joint_error_rad[1], 0, 0);
    near("max joint error q1, rad", m.max_joint_error_rad[0], a, 1e-15);
    near("peak torque q1, N m", m.peak_torque_nm[0], 3, 1e-15);
    near("peak torque q2, N m", m.peak_torque_nm[1], 0.5, 0);
    near("real-time factor", m.real_time_factor, 200, 1e-12);
    assert_true(m.overshoot_pct.empty());
    assert_true(std::isnan(m.settling_time_s));
    assert_string_equal(m.final_state.c_str(), "run");  // from the last tick when RunInfo has none
}

// End effector at v = 0.5 m/s along (3, 4, 0) / 5 to a target L = 0.2 m
// away, then at rest; the reference is the target throughout.
void ee_constant_speed(void** /*state*/) {
    const double v = 0.5, l = 0.2, dt = 1e-4, u[3] = {0.6, 0.8, 0}, p0[3] = {0.1, -0.2, 0.3};
    sil::RunLog log(1);
    for (int k = 0; k <= 10000; ++k) {
        sil::TickRecord r = tick(1, k * dt);
        const double s = std::min(v * r.t, l);
        for (int a = 0; a < 3; ++a) {
            r.x[a] = p0[a] + s * u[a];
            r.x_des[a] = p0[a] + l * u[a];
        }
        log.add(r);
    }
    const sil::RunMetrics m = sil::compute_metrics(log, sil::RunInfo{});
    near("peak EE speed, m/s", m.peak_ee_speed_mps, v, 1e-9);
    near("time to within 1 mm, s", m.time_to_within_1mm_s, (l - 1e-3) / v, 1e-9);
    near("time to within 3 mm, s", m.time_to_within_3mm_s, (l - 3e-3) / v, 1e-9);
    near("max EE error, m", m.max_ee_error_m, l, 1e-12);
    near("final EE error, m", m.final_ee_error_m, 0, 1e-15);
    // RMS over the 10001 samples: the error is v dt j, j = K..0 (K = L / (v dt) = 4000), then 0,
    // so the sum of squares is (v dt)^2 K (K + 1) (2K + 1) / 6 (the integral L^3 / (3 v) is 1.4e-4 off).
    const double kk = 4000, sum = (v * dt) * (v * dt) * kk * (kk + 1) * (2 * kk + 1) / 6;
    near("rms EE error, m", m.rms_ee_error_m, std::sqrt(sum / 10001), 1e-12);
}

// Ticks without a Cartesian reference (NaN x_des) do not count; a log with
// none leaves the EE errors NaN, and expect: bounds on them fail as not measured.
void nan_handling(void** /*state*/) {
    sil::RunLog log(1);
    for (int k = 0; k < 10; ++k) {
        sil::TickRecord r = tick(1, k * 0.1);
        if (k >= 5) {
            r.x[0] = 0.01 * k;
            r.x[1] = r.x[2] = 0;
            r.x_des[0] = 0.06;
            r.x_des[1] = r.x_des[2] = 0;
        }
        log.add(r);
    }
    sil::RunMetrics m = sil::compute_metrics(log, sil::RunInfo{});
    near("max EE error, only ticks 5..9, m", m.max_ee_error_m, 0.03, 1e-15);
    near("final EE error, m", m.final_ee_error_m, 0.03, 1e-15);
    near("peak EE speed, only finite x, m/s", m.peak_ee_speed_mps, 0.1, 1e-12);
    assert_true(std::isnan(m.time_to_within_1mm_s));  // ends 30 mm away

    sil::RunLog none(1);
    none.add(tick(1, 0));
    none.add(tick(1, 0.001));
    m = sil::compute_metrics(none, sil::RunInfo{});
    assert_true(std::isnan(m.rms_ee_error_m) && std::isnan(m.max_ee_error_m) && std::isnan(m.final_ee_error_m));
    assert_true(std::isnan(m.peak_ee_speed_mps) && std::isnan(m.real_time_factor));

    sc::Expectation e;
    e.metric = "rms_ee_error_m";
    e.kind = sc::BoundKind::kMax;
    e.hi = {0.001};
    const std::vector<sc::CheckResult> r = sc::evaluate({e}, sil::to_expectation_metrics(m));
    assert_int_equal(static_cast<int>(r.size()), 1);
    std::printf("# %s\n", r[0].line.c_str());
    assert_false(r[0].pass);
    assert_non_null(std::strstr(r[0].line.c_str(), "not measured"));
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (!same(a[i], b[i])) return false;
    }
    return true;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// metrics.json: every value back bit for bit (%.17g), NaN as null, no .tmp left.
void json_round_trip(void** /*state*/) {
    sil::RunMetrics m;
    m.scenario = "rrr3_js_full";
    m.robot = "rrr3";
    m.controller = "computed_torque/full";
    m.scalar = "fixed";
    m.duration_s = 3;
    m.ticks = 3000;
    m.rms_joint_error_rad = {0.1, 1.0 / 3, 2e-17};
    m.max_joint_error_rad = {M_PI, kNaN, 0};
    m.settling_time_s = kNaN;
    m.rms_ee_error_m = 1e-300;
    m.max_ee_error_m = 0.123456789012345678;
    m.final_ee_error_m = kNaN;
    m.peak_ee_speed_mps = 12.5;
    m.time_to_within_1mm_s = 1.01;
    m.time_to_within_3mm_s = kNaN;
    m.peak_torque_nm = {9000, -0.0, 1};
    m.torque_saturation_ticks = 17;
    m.final_state = "stopped";
    m.faults = {"joint_limit", "quote\"back\\slash"};
    m.wall_time_s = 0.015;
    m.real_time_factor = 200;
    Scratch s;
    const std::string path = (s.dir / "metrics.json").string();
    m.write_metrics_json(path);
    assert_false(fs::exists(path + ".tmp"));
    const std::string text = slurp(path);
    assert_non_null(std::strstr(text.c_str(), "\"settling_time_s\": null,"));
    assert_non_null(std::strstr(text.c_str(), "\"overshoot_pct\": null,"));
    assert_non_null(std::strstr(text.c_str(), "\"max_joint_error_rad\": [3.1415926535897931, null, 0],"));
    const sil::RunMetrics b = sil::read_metrics_json(path);
    assert_string_equal(b.scenario.c_str(), m.scenario.c_str());
    assert_string_equal(b.controller.c_str(), m.controller.c_str());
    assert_string_equal(b.final_state.c_str(), "stopped");
    assert_true(b.faults == m.faults);
    assert_true(b.ticks == 3000 && b.torque_saturation_ticks == 17);
    assert_true(same(b.rms_joint_error_rad, m.rms_joint_error_rad) && same(b.max_joint_error_rad, m.max_joint_error_rad));
    assert_true(b.overshoot_pct.empty() && same(b.peak_torque_nm, m.peak_torque_nm));
    for (const auto& [x, y] : {std::pair{b.settling_time_s, m.settling_time_s}, {b.rms_ee_error_m, m.rms_ee_error_m},
                               {b.max_ee_error_m, m.max_ee_error_m}, {b.final_ee_error_m, m.final_ee_error_m},
                               {b.peak_ee_speed_mps, m.peak_ee_speed_mps}, {b.time_to_within_1mm_s, m.time_to_within_1mm_s},
                               {b.time_to_within_3mm_s, m.time_to_within_3mm_s}, {b.wall_time_s, m.wall_time_s},
                               {b.real_time_factor, m.real_time_factor}, {b.duration_s, m.duration_s}}) {
        assert_true(same(x, y));
    }
    std::printf("# metrics.json round trip: %zu bytes, every value identical\n", text.size());

    // The expect: form: names of the catalog, NaN left out.
    const sc::Metrics em = sil::to_expectation_metrics(b);
    assert_int_equal(static_cast<int>(em.values.count("settling_time_s")), 0);
    assert_int_equal(static_cast<int>(em.values.count("overshoot_pct")), 0);
    assert_true(em.values.at("peak_ee_speed_mps") == std::vector<double>{12.5});
    assert_true(em.values.at("torque_saturation_ticks") == std::vector<double>{17});
    sc::Expectation e;
    e.metric = "peak_ee_speed_mps";
    e.kind = sc::BoundKind::kBetween;
    e.lo = {9};
    e.hi = {15};
    assert_true(sc::all_pass(sc::evaluate({e}, em)));

    // Unreadable, not JSON, or a key missing: errors naming the file.
    for (const char* bad : {"{\"scenario\": ", "{\"scenario\": \"x\"}", "[1, 2]"}) {
        std::ofstream(path) << bad;
        try {
            sil::read_metrics_json(path);
            fail();
        } catch (const std::runtime_error& err) {
            std::printf("# %s\n", err.what());
            assert_non_null(std::strstr(err.what(), path.c_str()));
        }
    }
}

// The JSON reader on what other writers produce (the fake sil's shell
// heredoc, Python's json.dump): escapes, nesting, literals; and its errors.
void json_parser(void** /*state*/) {
    const sil::JsonValue v = sil::parse_json(
        " {\"a\": [1, -2.5e-3, null, true, false], \"s\": \"q\\\"\\\\\\n\\u00b7\", \"o\": {\"k\": []}} ", "text");
    const sil::JsonValue* a = v.find("a");
    assert_non_null(a);
    assert_int_equal(static_cast<int>(a->items.size()), 5);
    assert_true(a->items[1].number == -2.5e-3 && a->items[2].kind == sil::JsonValue::Kind::kNull);
    assert_true(a->items[3].boolean && !a->items[4].boolean && a->items[4].kind == sil::JsonValue::Kind::kBool);
    assert_string_equal(v.find("s")->string.c_str(), "q\"\\\n\u00b7");
    assert_true(v.find("o")->find("k")->items.empty() && v.find("missing") == nullptr);
    assert_string_equal(sil::json_quote("q\"\\\n").c_str(), "\"q\\\"\\\\\\n\"");
    for (const char* bad : {"", "[1,", "{\"a\" 1}", "[1] 2", "[nan]", "\"open"}) {
        try {
            sil::parse_json(bad, "bad.json");
            std::fprintf(stderr, "accepted: %s\n", bad);
            fail();
        } catch (const std::runtime_error& e) {
            assert_non_null(std::strstr(e.what(), "bad.json: JSON error at byte"));
        }
    }
}

// log.csv: the header of the contract, %.9g doubles, integer tau_raw, NaN
// columns, atomic write, and an error naming the file it could not write.
void csv_written_atomically(void** /*state*/) {
    sil::RunLog log(2);
    sil::TickRecord r = tick(2, 0.001);
    r.q = {0.5, -1.0 / 3};
    r.tau_raw = {123456, -7};
    r.e_norm = 2.5;
    r.state = "idle";
    log.add(r);
    assert_int_equal(static_cast<int>(log.records().size()), 1);
    Scratch s;
    const std::string path = (s.dir / "log.csv").string();
    log.write_csv(path);
    assert_false(fs::exists(path + ".tmp"));
    const std::string want =
        "t,q1,q2,qd1,qd2,q_des1,q_des2,qd_des1,qd_des2,tau1,tau2,tau_raw1,tau_raw2,x,y,z,x_des,y_des,z_des,e_norm,state,fault\n"
        "0.001,0.5,-0.333333333,0,0,0,0,0,0,0,0,123456,-7,nan,nan,nan,nan,nan,nan,2.5,idle,0\n";
    assert_string_equal(slurp(path).c_str(), want.c_str());

    const std::string missing = (s.dir / "no_such_dir" / "log.csv").string();
    try {
        log.write_csv(missing);
        fail();
    } catch (const std::runtime_error& e) {
        std::printf("# %s\n", e.what());
        assert_non_null(std::strstr(e.what(), missing.c_str()));
    }

    sil::TickRecord short_q = tick(2, 0);
    short_q.q.pop_back();
    try {
        log.add(short_q);
        fail();
    } catch (const std::invalid_argument& e) {
        assert_non_null(std::strstr(e.what(), "2 entries"));
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(underdamped_step),     cmocka_unit_test(first_order_settling),
        cmocka_unit_test(sinusoid_tracking),    cmocka_unit_test(ee_constant_speed),
        cmocka_unit_test(nan_handling),         cmocka_unit_test(json_round_trip),
        cmocka_unit_test(json_parser),          cmocka_unit_test(csv_written_atomically),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
