// `tauq report`: see report_command.hpp.
#include "host/cli/report_command.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/plot_tool.hpp"
#include "host/report/replay_page.hpp"
#include "host/report/report_page.hpp"
#include "host/report/run_record.hpp"
#include "host/sil/json.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;
using sil::JsonValue;

struct ReportOptions {
    std::string out;
    std::string comparisons;
    std::string python;
};

std::string default_comparisons() {
    return (fs::path(plot_dir()).parent_path() / "report" / "comparisons.txt").string();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// NAME | TITLE | SCENARIO ... per line; '#' comments.
std::vector<report::ReportGroup> read_comparisons(const std::string& path) {
    std::vector<report::ReportGroup> groups;
    std::istringstream in(read_text(path));
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const size_t a = t.find('|'), b = a == std::string::npos ? a : t.find('|', a + 1);
        if (b == std::string::npos) throw InputError(path + ":" + std::to_string(no) + ": expected NAME | TITLE | SCENARIO ...");
        report::ReportGroup g;
        g.name = trim(t.substr(0, a));
        g.title = trim(t.substr(a + 1, b - a - 1));
        std::istringstream names(t.substr(b + 1));
        for (std::string n; names >> n;) g.scenarios.push_back(n);
        if (g.name.empty() || g.name.find('/') != std::string::npos || g.scenarios.size() < 2)
            throw InputError(path + ":" + std::to_string(no) + ": a group needs a name (no '/') and two or more scenarios");
        groups.push_back(g);
    }
    return groups;
}

double worst(const JsonValue* v) {
    if (v == nullptr) return NAN;
    if (v->kind == JsonValue::Kind::kNumber) return v->number;
    double w = NAN;
    if (v->kind == JsonValue::Kind::kArray)
        for (const JsonValue& x : v->items)
            if (x.kind == JsonValue::Kind::kNumber && !(std::fabs(x.number) <= std::fabs(w))) w = x.number;
    return w;
}

std::string text_of(const JsonValue& o, const char* key) {
    const JsonValue* v = o.find(key);
    return v != nullptr && v->kind == JsonValue::Kind::kString ? v->string : "";
}

std::vector<std::string> relative(const std::string& prefix, const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const std::string& n : names) out.push_back(prefix + "/" + n);
    return out;
}

void run(const ReportOptions& o) {
    const std::string summary_path = (fs::path(o.out) / "summary.json").string();
    std::error_code ec;
    if (!fs::is_directory(o.out, ec)) throw InputError(o.out + ": no such directory (run tauq suite DIR -o " + o.out + " first)");
    if (!fs::is_regular_file(summary_path, ec))
        throw InputError(summary_path + ": missing (run tauq suite DIR -o " + o.out + " first)");
    const JsonValue summary = sil::parse_json(read_text(summary_path), summary_path);
    const JsonValue* list = summary.find("scenarios");
    if (list == nullptr || list->kind != JsonValue::Kind::kArray) throw InputError(summary_path + ": field 'scenarios': missing");
    std::vector<report::ReportGroup> groups = read_comparisons(o.comparisons.empty() ? default_comparisons() : o.comparisons);
    const std::string python = python_interpreter(o.python);

    report::Report rep;
    rep.suite_dir = text_of(summary, "dir");
    const auto count = [&](const char* key) {
        const JsonValue* v = summary.find(key);
        return v != nullptr && v->kind == JsonValue::Kind::kNumber ? static_cast<int>(v->number) : 0;
    };
    rep.passed = count("passed");
    rep.failed = count("failed");
    rep.errors = count("errors");

    ScratchDir scratch((fs::path(o.out) / "report").string());
    std::vector<PlotJob> jobs;
    std::map<std::string, std::string> fk_of;  // scenario -> FK file, runs that can be plotted
    std::map<std::string, int> dof_of;
    for (const JsonValue& e : list->items) {
        report::ReportScenario s;
        s.name = text_of(e, "name");
        s.robot = text_of(e, "robot");
        s.controller = text_of(e, "controller");
        s.scalar = text_of(e, "scalar");
        s.outcome = text_of(e, "outcome");
        s.error = text_of(e, "error");
        s.rms_joint_error_rad = worst(e.find("rms_joint_error_rad"));
        s.max_ee_error_m = worst(e.find("max_ee_error_m"));
        s.settling_time_s = worst(e.find("settling_time_s"));
        s.peak_torque_nm = worst(e.find("peak_torque_nm"));
        if (const JsonValue* f = e.find("failures"); f != nullptr && f->kind == JsonValue::Kind::kArray)
            for (const JsonValue& x : f->items) s.failures.push_back(x.string);
        if (s.name.empty() || s.name.find('/') != std::string::npos) throw InputError(summary_path + ": a scenario without a valid name");
        const std::string dir = (fs::path(o.out) / s.name).string();
        try {
            const report::RunRecord rec = report::read_run(dir, 2);
            const std::string fk = (fs::path(scratch.path()) / (s.name + "_fk.csv")).string();
            write_fk_file(rec, "", fk);
            const plant::Chain chain = plant::load_chain(resolve_robot(rec.robot));
            sil::write_file_atomic((fs::path(scratch.path()) / (s.name + ".html")).string(),
                                   report::replay_page(rec, chain, report::ReplayOptions{}));
            jobs.push_back(PlotJob{(fs::path(scratch.path()) / "figures" / s.name).string(), {dir}, {fk}});
            fk_of[s.name] = fk;
            dof_of[s.name] = rec.dof;
        } catch (const std::exception& err) {  // an errored run: listed, not plotted
            s.error += std::string(s.error.empty() ? "" : "; ") + "no figures: " + err.what();
        }
        rep.scenarios.push_back(s);
    }
    std::vector<report::ReportGroup> drawn;
    for (report::ReportGroup& g : groups) {
        PlotJob job{(fs::path(scratch.path()) / "compare" / g.name).string(), {}, {}};
        std::vector<std::string> present;
        for (const std::string& n : g.scenarios) {
            if (fk_of.count(n) == 0 || dof_of[n] != dof_of[g.scenarios.front()]) continue;
            present.push_back(n);
            job.run_dirs.push_back((fs::path(o.out) / n).string());
            job.fk_files.push_back(fk_of[n]);
        }
        if (present.size() < 2) continue;
        g.scenarios = present;
        jobs.push_back(job);
        drawn.push_back(g);
    }
    for (const PlotJob& j : jobs) fs::create_directories(j.out_dir);
    if (!jobs.empty()) run_plot_script(python, jobs, scratch.path());

    // Everything made: move it into place.
    for (report::ReportScenario& s : rep.scenarios) {
        if (fk_of.count(s.name) == 0) continue;
        const fs::path dir = fs::path(o.out) / s.name;
        s.figures = relative(s.name + "/figures",
                             move_files((fs::path(scratch.path()) / "figures" / s.name).string(), (dir / "figures").string()));
        fs::rename(fs::path(scratch.path()) / (s.name + ".html"), dir / "replay.html");
        s.replay = s.name + "/replay.html";
    }
    for (report::ReportGroup& g : drawn) {
        g.figures = relative("compare/" + g.name, move_files((fs::path(scratch.path()) / "compare" / g.name).string(),
                                                             (fs::path(o.out) / "compare" / g.name).string()));
    }
    rep.groups = drawn;
    const std::string page = (fs::path(o.out) / "report.html").string();
    sil::write_file_atomic(page, report::report_html(rep));
    std::cout << page << ": " << rep.scenarios.size() << " scenarios, " << fk_of.size() << " with figures and replay, "
              << drawn.size() << " comparisons\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
    auto o = std::make_shared<ReportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "report", "OUT/report.html after tauq suite DIR -o OUT: the table, every run's figures and replay, comparisons");
    cmd->add_option("OUT", o->out, "the suite's output directory (holds summary.json and one directory per scenario)")
        ->required();
    cmd->add_option("--comparisons", o->comparisons,
                    "groups of scenarios to overlay (default: host/report/comparisons.txt of the repository)");
    cmd->add_option("--python", o->python, "Python 3 with matplotlib (default $TAUQ_PYTHON, else /usr/bin/python3)");
    cmd->footer(
        "Writes OUT/<scenario>/figures/*.png and OUT/<scenario>/replay.html for every run that logged,\n"
        "OUT/compare/<group>/compare_*.png and OUT/report.html. A run without a usable log is listed with the\n"
        "reason. Bad input (no OUT/summary.json, a bad comparisons file): message, exit 2, nothing written.");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
