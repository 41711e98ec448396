// The run report page: see report_page.hpp.
#include "host/report/report_page.hpp"

#include <cmath>
#include <cstdio>

namespace tauq::report {

std::string html_escape(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

namespace {

std::string esc(const std::string& s) { return html_escape(s); }

std::string num(double v) {
    if (!std::isfinite(v)) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

}  // namespace

std::string figure_grid(const std::vector<std::string>& figures) {
    std::string out = "<div class=\"grid\">\n";
    for (const std::string& f : figures)
        out += "<a href=\"" + esc(f) + "\"><img src=\"" + esc(f) + "\" alt=\"" + esc(f) + "\" loading=\"lazy\"></a>\n";
    return out + "</div>\n";
}

std::string html_head(const std::string& title, int figure_width_px) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + esc(title) +
           "</title>\n<style>\n"
           "body { font-family: sans-serif; margin: 16px; color: #222; }\n"
           "table { border-collapse: collapse; font-size: 13px; }\n"
           "th, td { border: 1px solid #ccc; padding: 3px 6px; } td.n { text-align: right; }\n"
           ".pass { color: #1a7f37; } .fail { color: #c62828; font-weight: bold; } .error { color: #b26a00; font-weight: bold; }\n"
           ".grid { display: flex; flex-wrap: wrap; gap: 6px; } .grid img { width: " +
           std::to_string(figure_width_px) +
           "px; border: 1px solid #ddd; }\n"
           "h2 { margin-top: 28px; } h3 { margin-bottom: 4px; }\n</style>\n</head>\n<body>\n";
}

std::string report_html(const Report& r) {
    std::string h = html_head("tauq run report", 440);
    h += "<h1>tauq run report</h1>\n<p>SIL suite of <code>" + esc(r.suite_dir) + "</code>: " +
         std::to_string(r.scenarios.size()) + " scenarios, " + std::to_string(r.passed) + " passed, " +
         std::to_string(r.failed) + " failed, " + std::to_string(r.errors) +
         " errors. Per-joint metrics show the largest joint; – = not measured. Units: SI (rad, m, s, N·m). "
         "Figures: <code>tauq plot</code>; replays: <code>tauq replay</code> (docs/plots.md).</p>\n";

    h += "<table>\n<tr><th>scenario</th><th>robot</th><th>controller</th><th>scalar</th><th>outcome</th>"
         "<th>RMS joint error (rad)</th><th>max EE error (m)</th><th>settling time (s)</th><th>peak torque (N·m)</th>"
         "<th>replay</th></tr>\n";
    for (const ReportScenario& s : r.scenarios) {
        h += "<tr><td><a href=\"#" + esc(s.name) + "\">" + esc(s.name) + "</a></td><td>" + esc(s.robot) + "</td><td>" +
             esc(s.controller) + "</td><td>" + esc(s.scalar) + "</td><td class=\"" + esc(s.outcome) + "\">" +
             esc(s.outcome) + "</td><td class=\"n\">" + num(s.rms_joint_error_rad) + "</td><td class=\"n\">" +
             num(s.max_ee_error_m) + "</td><td class=\"n\">" + num(s.settling_time_s) + "</td><td class=\"n\">" +
             num(s.peak_torque_nm) + "</td><td>" +
             (s.replay.empty() ? "–" : "<a href=\"" + esc(s.replay) + "\">replay</a>") + "</td></tr>\n";
    }
    h += "</table>\n";

    if (!r.groups.empty()) {
        h += "<h2>Comparisons</h2>\n";
        for (const ReportGroup& g : r.groups) {
            h += "<h3 id=\"compare-" + esc(g.name) + "\">" + esc(g.title) + "</h3>\n<p>";
            for (size_t i = 0; i < g.scenarios.size(); ++i)
                h += std::string(i == 0 ? "" : ", ") + "<a href=\"#" + esc(g.scenarios[i]) + "\">" + esc(g.scenarios[i]) + "</a>";
            h += "</p>\n" + figure_grid(g.figures);
        }
    }

    h += "<h2>Scenarios</h2>\n";
    for (const ReportScenario& s : r.scenarios) {
        h += "<h3 id=\"" + esc(s.name) + "\">" + esc(s.name) + " — " + esc(s.robot) + ", controller " + esc(s.controller) +
             " <span class=\"" + esc(s.outcome) + "\">" + esc(s.outcome) + "</span></h3>\n";
        if (!s.replay.empty()) h += "<p><a href=\"" + esc(s.replay) + "\">animated replay</a></p>\n";
        if (!s.failures.empty()) {
            h += "<ul>\n";
            for (const std::string& f : s.failures) h += "<li><code>" + esc(f) + "</code></li>\n";
            h += "</ul>\n";
        }
        if (!s.error.empty()) h += "<p class=\"error\">" + esc(s.error) + "</p>\n";
        if (!s.figures.empty()) h += figure_grid(s.figures);
    }
    return h + "</body>\n</html>\n";
}

}  // namespace tauq::report
