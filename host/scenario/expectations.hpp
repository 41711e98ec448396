// `expect:` bounds on a run's metrics: read from the scenario (validated
// against the metric catalog and the robot's DOF) and evaluated against
// what a run measured, one pass/fail line per bound and entry.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "host/scenario/yaml_field.hpp"

namespace tauq::scenario {

// Reads `expect:` (a map metric -> bound).
std::vector<Expectation> read_expectations(const Field& f, int dof);

// What a run measured: numbers (one per joint for per-joint metrics),
// the final supervisor state and the latched fault codes.
struct Metrics {
    std::map<std::string, std::vector<double>> values;
    std::string final_state;
    std::vector<std::string> faults;
};

struct CheckResult {
    bool pass = false;
    std::string line;  // "PASS rms_joint_error_rad[2] = 0.0012 <= 0.01" / "FAIL ..."
};

// One result per bound (and per joint for per-joint metrics); a metric the
// run did not measure fails ("not measured").
std::vector<CheckResult> evaluate(const std::vector<Expectation>& expect, const Metrics& m);

bool all_pass(const std::vector<CheckResult>& results);

}  // namespace tauq::scenario
