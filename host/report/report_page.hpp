// OUT/report.html of `tauq report`: the suite's table (from OUT/summary.json),
// then the comparison figures of each group and every scenario's figures and
// replay link. Plain HTML with relative links into OUT; no script.
#pragma once

#include <string>
#include <vector>

namespace tauq::report {

struct ReportScenario {
    std::string name, robot, controller, scalar, outcome;  // outcome: pass, fail, error
    double rms_joint_error_rad = 0, max_ee_error_m = 0, settling_time_s = 0, peak_torque_nm = 0;  // NaN: not measured
    std::vector<std::string> failures;  // failing expectations
    std::string error;                  // why the run or its figures are missing
    std::vector<std::string> figures;   // paths relative to OUT
    std::string replay;                 // relative to OUT; empty: none
};

struct ReportGroup {
    std::string name, title;
    std::vector<std::string> scenarios;
    std::vector<std::string> figures;  // relative to OUT
};

struct Report {
    std::string suite_dir;  // the scenario directory the suite ran
    int passed = 0, failed = 0, errors = 0;
    std::vector<ReportScenario> scenarios;
    std::vector<ReportGroup> groups;
};

std::string report_html(const Report& r);

// Text for HTML element content and attribute values (& < > " escaped).
std::string html_escape(const std::string& s);

// The pages' shared head (doctype to <body>, the report style: tables,
// pass / fail / error colours, figure grids of figure_width_px images).
std::string html_head(const std::string& title, int figure_width_px);

// A grid of linked figures (paths relative to the page).
std::string figure_grid(const std::vector<std::string>& figures);

}  // namespace tauq::report
