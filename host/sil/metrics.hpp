// The metrics of a SIL run (metrics.json, issue 6 item 7), computed from its
// log; every definition (units, formulas, edge cases) is in docs/metrics.md.
// Names are those of host/scenario/metrics.hpp, so `expect:` bounds apply
// through to_expectation_metrics(). NaN means "not measured" (JSON null).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "host/scenario/expectations.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::sil {

// What the runner knows about a run besides its log.
struct RunInfo {
    std::string scenario, robot, controller, scalar;
    double duration_s = 0;
    uint64_t ticks = 0;
    int plant_substeps = 0;  // ODE steps per control tick (0: not known)
    double wall_time_s = 0;
    bool step_reference = false;
    std::vector<double> q_start, q_target;  // step references: the step, per joint
    std::vector<std::string> faults;        // latched fault codes
    std::string final_state;                // empty: the state of the last tick
    uint64_t torque_saturation_ticks = 0;
    int64_t fault_tick = -1;  // the tick of the first injected fault (-1: none)
};

struct RunMetrics {
    std::string scenario, robot, controller, scalar;
    double duration_s = 0;
    uint64_t ticks = 0;
    int plant_substeps = 0;  // ODE steps per control tick (0: not known)
    std::vector<double> rms_joint_error_rad, max_joint_error_rad;  // [dof]
    std::vector<double> overshoot_pct;                             // [dof], step references only (else empty)
    double settling_time_s = 0;
    double rms_ee_error_m = 0, max_ee_error_m = 0, final_ee_error_m = 0;
    double peak_ee_speed_mps = 0;
    double time_to_within_1mm_s = 0, time_to_within_3mm_s = 0;
    std::vector<double> peak_torque_nm;  // [dof]
    // [dof] the reference's jerk: max |qd_des(t+d) - 2 qd_des(t) + qd_des(t-d)| / d^2,
    // d = 5 ms (metrics.cpp kJerkSpan); a step of its acceleration shows as
    // step / d; empty with fewer than three records.
    std::vector<double> peak_ref_jerk;
    // After an injected fault: ticks until the firmware latched a fault, and
    // how far each joint moved from there (max |q - q at detection|).
    double fault_detection_ticks = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> stopping_distance;  // [dof]; empty: no fault latched
    uint64_t torque_saturation_ticks = 0;
    std::string final_state;
    std::vector<std::string> faults;
    double wall_time_s = 0, real_time_factor = 0;

    // metrics.json (keys in the order above, NaN -> null), written to
    // path + ".tmp" and renamed; throws std::runtime_error naming the file.
    void write_metrics_json(const std::string& path) const;
};

RunMetrics compute_metrics(const RunLog& log, const RunInfo& info);

// The JSON text write_metrics_json writes.
std::string metrics_json(const RunMetrics& m);

// Reads metrics.json back (null -> NaN); throws std::runtime_error naming
// the file when it cannot be read, is not JSON or lacks a key.
RunMetrics read_metrics_json(const std::string& path);

// The form `expect:` bounds are evaluated on (scenario::evaluate): every
// measured number under its catalog name; NaN scalars and empty per-joint
// vectors are left out, so a bound on them fails as "not measured".
scenario::Metrics to_expectation_metrics(const RunMetrics& m);

}  // namespace tauq::sil
