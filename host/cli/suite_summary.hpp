// OUT/summary.md and OUT/summary.json of `tauq suite`: one row per scenario
// with its robot, controller, scalar, key metrics and expectation result;
// the failing expectations and the errors listed under the table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "host/sil/metrics.hpp"

namespace tauq::cli {

enum class RunOutcome { kPass, kFail, kError };
const char* outcome_name(RunOutcome o);  // "pass", "FAIL", "error"

struct SuiteRow {
    std::string name;  // the file's stem = the output directory OUT/<name>
    std::string file;
    std::string robot, controller, scalar;  // from the scenario; scalar from metrics.json when read
    RunOutcome outcome = RunOutcome::kError;
    int exit_status = -1;              // of `tauq sil`, -1 when it did not exit
    double wall_s = 0;                 // of the child process
    std::optional<sil::RunMetrics> metrics;  // when metrics.json was read
    std::vector<std::string> failures;       // FAIL lines of the expectations
    std::string error;                       // kError: what went wrong
};

std::string summary_markdown(const std::vector<SuiteRow>& rows, const std::string& dir);
std::string summary_json(const std::vector<SuiteRow>& rows, const std::string& dir);

}  // namespace tauq::cli
