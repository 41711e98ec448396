// The metric catalog: see metrics.hpp.
#include "host/scenario/metrics.hpp"

namespace tauq::scenario {

const std::vector<MetricInfo>& metric_catalog() {
    static const std::vector<MetricInfo> catalog{
        {"rms_joint_error_rad", MetricShape::kPerJoint, "rad (m for prismatic joints)"},
        {"max_joint_error_rad", MetricShape::kPerJoint, "rad (m for prismatic joints)"},
        {"overshoot_pct", MetricShape::kPerJoint, "% of the step"},
        {"peak_torque_nm", MetricShape::kPerJoint, "N·m (N for prismatic joints)"},
        {"peak_ref_jerk", MetricShape::kPerJoint, "rad/s³ (m/s³), of the reference"},
        {"stopping_distance", MetricShape::kPerJoint, "rad or m, from fault detection to rest"},
        {"settling_time_s", MetricShape::kScalar, "s"},
        {"rms_ee_error_m", MetricShape::kScalar, "m"},
        {"max_ee_error_m", MetricShape::kScalar, "m"},
        {"final_ee_error_m", MetricShape::kScalar, "m"},
        {"peak_ee_speed_mps", MetricShape::kScalar, "m/s"},
        {"time_to_within_1mm_s", MetricShape::kScalar, "s"},
        {"time_to_within_3mm_s", MetricShape::kScalar, "s"},
        {"torque_saturation_ticks", MetricShape::kScalar, "ticks"},
        {"fault_detection_ticks", MetricShape::kScalar, "ticks from injection to the latched fault"},
        {"real_time_factor", MetricShape::kScalar, "simulated s per wall s"},
        {"wall_time_s", MetricShape::kScalar, "s"},
        {"final_state", MetricShape::kState, "supervisor state"},
        {"faults", MetricShape::kFaultList, "latched fault codes"},
    };
    return catalog;
}

const MetricInfo* find_metric(const std::string& name) {
    for (const MetricInfo& m : metric_catalog()) {
        if (name == m.name) return &m;
    }
    return nullptr;
}

const std::vector<std::string>& final_states() {
    static const std::vector<std::string> states{"boot", "idle", "run", "stopping", "stopped", "fault"};
    return states;
}

}  // namespace tauq::scenario
