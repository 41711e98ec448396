// Metrics of a SIL run from its log: see metrics.hpp and docs/metrics.md.
#include "host/sil/metrics.hpp"

#include "app/fault_codes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tauq::sil {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettlingBandFraction = 0.02;  // of the step
constexpr double kSettlingBandMin = 1e-3;       // rad (m): below this a band is noise
constexpr double kNoMove = 1e-12;               // |step| below this: the joint does not move

bool finite3(const double* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

double distance(const double* a, const double* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The time from which a signal stays inside its band for good: `excess(k)`
// is (value - band) at record k, > 0 outside. Linear interpolation between
// the last record outside and the next; the first record's time if never
// outside; NaN if the log ends outside (or `excess` is NaN there).
template <typename Excess>
double entry_time(const std::vector<TickRecord>& r, Excess excess) {
    if (r.empty()) return kNaN;
    size_t k = r.size();
    while (k > 0 && excess(k - 1) <= 0) --k;  // NaN compares false: counts as outside
    if (k == 0) return r.front().t;
    if (k == r.size()) return kNaN;
    const double a = excess(k - 1), b = excess(k);  // a > 0 >= b
    return r[k - 1].t + (r[k].t - r[k - 1].t) * (std::isfinite(a) ? a / (a - b) : 1.0);
}

void joint_errors(const RunLog& log, RunMetrics& m) {
    const size_t n = static_cast<size_t>(log.dof());
    const std::vector<TickRecord>& r = log.records();
    m.rms_joint_error_rad.assign(n, r.empty() ? kNaN : 0.0);
    m.max_joint_error_rad.assign(n, r.empty() ? kNaN : 0.0);
    m.peak_torque_nm.assign(n, r.empty() ? kNaN : 0.0);
    for (const TickRecord& t : r) {
        for (size_t i = 0; i < n; ++i) {
            const double e = t.q_des[i] - t.q[i];
            m.rms_joint_error_rad[i] += e * e;
            m.max_joint_error_rad[i] = std::max(m.max_joint_error_rad[i], std::fabs(e));
            m.peak_torque_nm[i] = std::max(m.peak_torque_nm[i], std::fabs(t.tau[i]));
        }
    }
    for (double& s : m.rms_joint_error_rad) s = std::sqrt(s / static_cast<double>(r.size()));
}

void step_response(const RunLog& log, const RunInfo& info, RunMetrics& m) {
    const size_t n = static_cast<size_t>(log.dof());
    const std::vector<TickRecord>& r = log.records();
    const bool step = info.step_reference && info.q_start.size() == n && info.q_target.size() == n && !r.empty();
    m.overshoot_pct.clear();
    m.settling_time_s = kNaN;
    if (!step) return;
    m.overshoot_pct.assign(n, 0.0);
    m.settling_time_s = r.front().t;
    for (size_t i = 0; i < n; ++i) {
        const double s = info.q_target[i] - info.q_start[i];
        const double target = info.q_target[i];
        if (std::fabs(s) > kNoMove) {
            double beyond = 0;  // furthest past the target, in the direction of the step
            for (const TickRecord& t : r) beyond = std::max(beyond, (t.q[i] - target) * (s > 0 ? 1 : -1));
            m.overshoot_pct[i] = 100 * beyond / std::fabs(s);
        }
        const double band = std::max(kSettlingBandFraction * std::fabs(s), kSettlingBandMin);
        const double ts = entry_time(r, [&](size_t k) { return std::fabs(target - r[k].q[i]) - band; });
        m.settling_time_s = std::isnan(ts) ? kNaN : std::max(m.settling_time_s, ts);
        if (std::isnan(ts)) break;
    }
}

void ee_errors(const RunLog& log, RunMetrics& m) {
    const std::vector<TickRecord>& r = log.records();
    m.rms_ee_error_m = m.max_ee_error_m = m.final_ee_error_m = kNaN;
    m.time_to_within_1mm_s = m.time_to_within_3mm_s = kNaN;
    double sum = 0;
    size_t count = 0;
    const TickRecord* last = nullptr;  // the last tick with a Cartesian reference and position
    for (const TickRecord& t : r) {
        if (!finite3(t.x_des) || !finite3(t.x)) continue;
        const double e = distance(t.x, t.x_des);
        sum += e * e;
        m.max_ee_error_m = count == 0 ? e : std::max(m.max_ee_error_m, e);
        ++count;
        last = &t;
    }
    if (count == 0) return;
    m.rms_ee_error_m = std::sqrt(sum / static_cast<double>(count));
    m.final_ee_error_m = distance(last->x, last->x_des);
    const double* goal = last->x_des;
    const auto within = [&](double tol) {
        return entry_time(r, [&](size_t k) { return finite3(r[k].x) ? distance(r[k].x, goal) - tol : kNaN; });
    };
    m.time_to_within_1mm_s = within(1e-3);
    m.time_to_within_3mm_s = within(3e-3);
}

double peak_ee_speed(const std::vector<TickRecord>& r) {
    double peak = kNaN;
    for (size_t k = 1; k < r.size(); ++k) {
        const double dt = r[k].t - r[k - 1].t;
        if (!finite3(r[k].x) || !finite3(r[k - 1].x) || !(dt > 0)) continue;
        const double v = distance(r[k].x, r[k - 1].x) / dt;
        peak = std::isnan(peak) ? v : std::max(peak, v);
    }
    return peak;
}

// The reference's jerk from the logged reference velocity: second
// differences over kJerkSpan (the telemetry carries q̇_des in Q16.16, whose
// 2 LSB over one 1 ms tick squared would be 30.5 rad/s³ of noise; over 5 ms,
// 1.2 rad/s³). Constant jerk j reads as j; a step Δq̈ as Δq̈ / span.
constexpr double kJerkSpan = 0.005;  // s

std::vector<double> peak_ref_jerk(const RunLog& log) {
    const std::vector<TickRecord>& r = log.records();
    if (r.size() < 3) return {};
    const double h = r[1].t - r[0].t;
    if (!(h > 0)) return {};
    const size_t w = std::max<size_t>(1, static_cast<size_t>(std::llround(kJerkSpan / h)));
    std::vector<double> out(static_cast<size_t>(log.dof()), 0.0);
    for (size_t k = w; k + w < r.size(); ++k) {
        const double span = r[k + w].t - r[k].t;
        if (!(span > 0)) continue;
        for (size_t i = 0; i < out.size(); ++i)
            out[i] = std::max(out[i], std::fabs(r[k + w].qd_des[i] - 2 * r[k].qd_des[i] + r[k - w].qd_des[i]) / (span * span));
    }
    return out;
}

// The first tick with a latched fault: detection latency after the injected
// fault, and each joint's excursion from there to the end of the run.
void fault_response(const RunLog& log, const RunInfo& info, RunMetrics& m) {
    const std::vector<TickRecord>& r = log.records();
    size_t k0 = 0;
    while (k0 < r.size() && r[k0].fault == 0) ++k0;
    if (k0 == r.size()) return;
    if (info.fault_tick >= 0) m.fault_detection_ticks = static_cast<double>(static_cast<int64_t>(k0) - info.fault_tick);
    m.stopping_distance.assign(r[k0].q.size(), 0.0);
    for (size_t k = k0; k < r.size(); ++k)
        for (size_t i = 0; i < r[k].q.size(); ++i)
            m.stopping_distance[i] = std::max(m.stopping_distance[i], std::fabs(r[k].q[i] - r[k0].q[i]));
}

}  // namespace

RunMetrics compute_metrics(const RunLog& log, const RunInfo& info) {
    RunMetrics m;
    m.scenario = info.scenario;
    m.robot = info.robot;
    m.controller = info.controller;
    m.scalar = info.scalar;
    m.duration_s = info.duration_s;
    m.ticks = info.ticks;
    m.plant_substeps = info.plant_substeps;
    joint_errors(log, m);
    step_response(log, info, m);
    ee_errors(log, m);
    m.peak_ee_speed_mps = peak_ee_speed(log.records());
    m.peak_ref_jerk = peak_ref_jerk(log);
    m.torque_saturation_ticks = info.torque_saturation_ticks;
    m.final_state = info.final_state;
    if (m.final_state.empty() && !log.records().empty()) m.final_state = log.records().back().state;
    m.faults = info.faults;
    if (m.faults.empty() && !log.records().empty()) {  // the latched bits of the last tick
        const uint16_t bits = log.records().back().fault;
        for (int b = 0; b < app::kFaultBits; ++b)
            if ((bits & (1u << b)) != 0) m.faults.emplace_back(app::fault_name(static_cast<uint16_t>(1u << b)));
    }
    fault_response(log, info, m);
    m.wall_time_s = info.wall_time_s;
    m.real_time_factor = info.wall_time_s > 0 ? info.duration_s / info.wall_time_s : kNaN;
    return m;
}

}  // namespace tauq::sil
