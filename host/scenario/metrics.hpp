// The metrics a SIL run reports (metrics.json, issue 6 item 7) that a
// scenario's `expect:` may bound, and their shape: one value per joint or
// one value. final_state and faults are not numbers; they have their own
// bounds (see expectations.hpp).
#pragma once

#include <string>
#include <vector>

namespace tauq::scenario {

enum class MetricShape { kPerJoint, kScalar, kState, kFaultList };

struct MetricInfo {
    const char* name;
    MetricShape shape;
    const char* unit;  // for docs and messages
};

// Every metric `expect:` accepts, in the order of docs/scenario-format.md.
const std::vector<MetricInfo>& metric_catalog();

// nullptr for an unknown name.
const MetricInfo* find_metric(const std::string& name);

// The supervisor states a run may end in (lower case, issue 10).
const std::vector<std::string>& final_states();

}  // namespace tauq::scenario
