// `tauq suite` summaries: see suite_summary.hpp.
#include "host/cli/suite_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "host/sil/json.hpp"

namespace tauq::cli {
namespace {

using sil::json_number;
using sil::json_numbers;
using sil::json_quote;

// The largest entry (NaN if none, or any is NaN): one cell for a per-joint metric.
double worst(const std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    double w = v[0];
    for (double x : v) w = std::isnan(x) || std::isnan(w) ? std::numeric_limits<double>::quiet_NaN() : std::max(w, x);
    return w;
}

std::string cell(double v, const char* format = "%.3g") {
    if (std::isnan(v)) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

struct Counts {
    int pass = 0, fail = 0, error = 0;
};
Counts count(const std::vector<SuiteRow>& rows) {
    Counts c;
    for (const SuiteRow& r : rows) {
        (r.outcome == RunOutcome::kPass ? c.pass : r.outcome == RunOutcome::kFail ? c.fail : c.error)++;
    }
    return c;
}

}  // namespace

const char* outcome_name(RunOutcome o) {
    switch (o) {
        case RunOutcome::kPass: return "pass";
        case RunOutcome::kFail: return "FAIL";
        default: return "error";
    }
}

std::string summary_markdown(const std::vector<SuiteRow>& rows, const std::string& dir) {
    const Counts c = count(rows);
    std::string md = "# tauq suite " + dir + "\n\n" + std::to_string(rows.size()) + " scenarios: " +
                     std::to_string(c.pass) + " passed, " + std::to_string(c.fail) + " failed, " +
                     std::to_string(c.error) + " errors. Per-joint metrics show the largest joint; – = not measured.\n\n";
    md += "| scenario | robot | controller | scalar | RMS joint error (rad) | max EE error (m) | settling time (s) | "
          "peak torque (N·m) | real-time factor | expectations |\n";
    md += "|---|---|---|---|---:|---:|---:|---:|---:|---|\n";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const SuiteRow& r : rows) {
        const sil::RunMetrics* m = r.metrics ? &*r.metrics : nullptr;
        md += "| " + r.name + " | " + r.robot + " | " + r.controller + " | " + r.scalar + " | " +
              cell(m ? worst(m->rms_joint_error_rad) : nan) + " | " + cell(m ? m->max_ee_error_m : nan) + " | " +
              cell(m ? m->settling_time_s : nan) + " | " + cell(m ? worst(m->peak_torque_nm) : nan, "%.4g") + " | " +
              cell(m ? m->real_time_factor : nan, "%.0f") + " | " + outcome_name(r.outcome) + " |\n";
    }
    bool header = false;
    for (const SuiteRow& r : rows) {
        if (r.outcome == RunOutcome::kPass) continue;
        if (!header) md += "\n## Failures and errors\n";
        header = true;
        md += "\n### " + r.name + " (" + r.file + ")\n\n";
        if (r.outcome == RunOutcome::kError) md += "- error: " + r.error + "\n";
        for (const std::string& f : r.failures) md += "- " + f + "\n";
    }
    return md;
}

std::string summary_json(const std::vector<SuiteRow>& rows, const std::string& dir) {
    const Counts c = count(rows);
    std::string j = "{\n  \"dir\": " + json_quote(dir) + ",\n  \"passed\": " + std::to_string(c.pass) +
                    ",\n  \"failed\": " + std::to_string(c.fail) + ",\n  \"errors\": " + std::to_string(c.error) +
                    ",\n  \"scenarios\": [";
    for (size_t i = 0; i < rows.size(); ++i) {
        const SuiteRow& r = rows[i];
        j += std::string(i == 0 ? "" : ",") + "\n    {\"name\": " + json_quote(r.name) + ", \"file\": " + json_quote(r.file) +
             ", \"robot\": " + json_quote(r.robot) + ", \"controller\": " + json_quote(r.controller) +
             ", \"scalar\": " + json_quote(r.scalar) + ", \"outcome\": " +
             json_quote(r.outcome == RunOutcome::kFail ? "fail" : outcome_name(r.outcome)) +
             ", \"exit_status\": " + (r.exit_status < 0 ? "null" : std::to_string(r.exit_status)) +
             ", \"wall_s\": " + json_number(r.wall_s) + ", \"error\": " + (r.error.empty() ? "null" : json_quote(r.error));
        if (r.metrics) {
            const sil::RunMetrics& m = *r.metrics;
            j += ", \"rms_joint_error_rad\": " + json_numbers(m.rms_joint_error_rad) +
                 ", \"max_ee_error_m\": " + json_number(m.max_ee_error_m) +
                 ", \"settling_time_s\": " + json_number(m.settling_time_s) +
                 ", \"peak_torque_nm\": " + json_numbers(m.peak_torque_nm) +
                 ", \"real_time_factor\": " + json_number(m.real_time_factor);
        } else {
            j += ", \"rms_joint_error_rad\": null, \"max_ee_error_m\": null, \"settling_time_s\": null, "
                 "\"peak_torque_nm\": null, \"real_time_factor\": null";
        }
        j += ", \"failures\": [";
        for (size_t k = 0; k < r.failures.size(); ++k) j += (k == 0 ? "" : ", ") + json_quote(r.failures[k]);
        j += "]}";
    }
    return j + "\n  ]\n}\n";
}

}  // namespace tauq::cli
