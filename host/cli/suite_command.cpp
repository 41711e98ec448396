// `tauq suite`: see suite_command.hpp.
#include "host/cli/suite_command.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "host/cli/child_runs.hpp"
#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/suite_summary.hpp"
#include "host/scenario/expectations.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kFailStatus = 1;

struct SuiteOptions {
    std::string dir, out, scalar;
    int jobs = -1;  // -1: not given (the number of cores)
    double timeout_s = 600;
};

std::vector<std::string> scenario_files(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError("DIR: '" + dir + "' is not a directory");
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".yaml" && e.is_regular_file()) files.push_back(e.path().string());
    }
    if (ec) throw InputError("cannot list " + dir + ": " + ec.message());
    if (files.empty()) throw InputError("no *.yaml scenario files in " + dir);
    std::sort(files.begin(), files.end());
    return files;
}

// Every file loads, or nothing runs: all the errors on stderr, then one line.
std::vector<scenario::Scenario> load_all(const std::vector<std::string>& files) {
    scenario::LoadOptions options;
    options.robots_dir = robots_dir();
    std::vector<scenario::Scenario> out;
    std::vector<std::string> bad;
    for (const std::string& f : files) {
        try {
            out.push_back(scenario::load_scenario(f, options));
        } catch (const scenario::ScenarioError& e) {
            std::cerr << e.what() << '\n';
            bad.push_back(fs::path(f).filename().string());
        }
    }
    if (!bad.empty()) {
        std::string names;
        for (const std::string& b : bad) names += (names.empty() ? "" : ", ") + b;
        throw InputError(std::to_string(bad.size()) + " of " + std::to_string(files.size()) +
                         " scenario files invalid (" + names + "); nothing run");
    }
    return out;
}

// The program that runs one scenario: $TAUQ_SIL_COMMAND (test hook), else this binary's `sil`.
std::vector<std::string> sil_command() {
    if (const char* env = std::getenv("TAUQ_SIL_COMMAND"); env != nullptr && *env != '\0') return {env};
    return {self_executable(), "sil"};
}

std::string controller_label(const scenario::Controller& c) {
    return c.kind + (c.variant.empty() ? "" : "/" + c.variant) + (c.loop.empty() ? "" : " (" + c.loop + " loop)");
}

// The last non-empty line of the child's output, for error reports.
std::string last_line(const std::string& path) {
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty()) last = line;
    }
    return last;
}

// Outcome of one finished child: its exit status, its metrics.json and the
// scenario's expect: bounds evaluated on them.
void judge(const scenario::Scenario& s, const fs::path& dir, const ChildResult& c, SuiteRow& row) {
    row.wall_s = c.wall_s;
    row.exit_status = c.exit_status;
    const std::string out_file = (dir / "sil.out").string();
    if (!c.started) {
        row.error = c.error;
        return;
    }
    const std::string said = last_line(out_file);
    const std::string detail = said.empty() ? "" : ": " + said;
    if (c.timed_out) {
        row.error = "killed after the timeout (" + std::to_string(static_cast<int>(c.wall_s)) + " s)";
        return;
    }
    if (c.signal != 0) {
        row.error = "ended by signal " + std::to_string(c.signal) + detail;
        return;
    }
    if (c.exit_status != 0 && c.exit_status != kFailStatus) {
        row.error = "exit status " + std::to_string(c.exit_status) + detail;
        return;
    }
    const std::string metrics_path = (dir / "metrics.json").string();
    std::error_code ec;
    if (!fs::exists(metrics_path, ec)) {
        row.error = "exit status " + std::to_string(c.exit_status) + " but no " + metrics_path + detail;
        return;
    }
    try {
        row.metrics = sil::read_metrics_json(metrics_path);
    } catch (const std::exception& e) {
        row.error = std::string(e.what()) + " (exit status " + std::to_string(c.exit_status) + ")";
        return;
    }
    // Robot and controller as the scenario names them (like `tauq scenario check`); the scalar the run used.
    if (!row.metrics->scalar.empty()) row.scalar = row.metrics->scalar;
    for (const scenario::CheckResult& r : scenario::evaluate(s.expect, sil::to_expectation_metrics(*row.metrics))) {
        if (!r.pass) row.failures.push_back(r.line);
    }
    // The child's status decides; the lines above say why.
    row.outcome = c.exit_status == 0 ? RunOutcome::kPass : RunOutcome::kFail;
    if (row.outcome == RunOutcome::kFail && row.failures.empty()) {
        row.failures.push_back("sil exit status 1 (an expectation failed" + detail + ")");
    }
}

std::string progress_line(size_t done, size_t total, const SuiteRow& row) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "[%zu/%zu] %s %s %.1f s", done, total, row.name.c_str(),
                  row.outcome == RunOutcome::kPass ? "ok" : outcome_name(row.outcome), row.wall_s);
    return buf;
}

void run_suite(const SuiteOptions& o) {
    if (!o.scalar.empty()) parse_scalar(o.scalar);
    if (o.jobs != -1 && o.jobs < 1) throw InputError("-j: expected at least 1 parallel run, got " + std::to_string(o.jobs));
    if (!(o.timeout_s > 0)) throw InputError("--timeout: expected a positive number of seconds");
    const std::vector<std::string> files = scenario_files(o.dir);
    const std::vector<scenario::Scenario> scenarios = load_all(files);
    const std::vector<std::string> command = sil_command();

    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw std::runtime_error("cannot create " + o.out + ": " + ec.message());
    std::vector<ChildJob> jobs;
    std::vector<SuiteRow> rows;
    for (size_t i = 0; i < files.size(); ++i) {
        const scenario::Scenario& s = scenarios[i];
        SuiteRow row;
        row.name = fs::path(files[i]).stem().string();
        row.file = files[i];
        row.robot = s.robot;
        row.controller = controller_label(s.controller);
        row.scalar = o.scalar.empty() ? scenario::scalar_name(s.scalar) : o.scalar;
        const fs::path dir = fs::path(o.out) / row.name;
        fs::create_directories(dir, ec);
        if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
        fs::remove(dir / "metrics.json", ec);  // a stale one must not pass for this run's
        ChildJob job;
        job.argv = command;
        for (const std::string& a : {files[i], std::string("-o"), dir.string()}) job.argv.push_back(a);
        if (!o.scalar.empty()) job.argv.insert(job.argv.end(), {"--scalar", o.scalar});
        job.output_path = (dir / "sil.out").string();
        jobs.push_back(job);
        rows.push_back(row);
    }

    const bool terminal = isatty(STDERR_FILENO) != 0;
    const unsigned cores = std::thread::hardware_concurrency();
    const int parallel = o.jobs != -1 ? o.jobs : static_cast<int>(cores > 0 ? cores : 1);
    size_t done = 0;
    run_children(jobs, parallel, o.timeout_s, [&](size_t i, const ChildResult& c) {
        judge(scenarios[i], fs::path(o.out) / rows[i].name, c, rows[i]);
        const std::string line = progress_line(++done, jobs.size(), rows[i]);
        if (terminal) {
            std::cerr << "\r\033[K" << line << (done == jobs.size() ? "\n" : "") << std::flush;
        } else {
            std::cerr << line << '\n';
        }
    });

    sil::write_file_atomic((fs::path(o.out) / "summary.md").string(), summary_markdown(rows, o.dir));
    sil::write_file_atomic((fs::path(o.out) / "summary.json").string(), summary_json(rows, o.dir));
    const auto failed = std::count_if(rows.begin(), rows.end(), [](const SuiteRow& r) { return r.outcome == RunOutcome::kFail; });
    const auto errors = std::count_if(rows.begin(), rows.end(), [](const SuiteRow& r) { return r.outcome == RunOutcome::kError; });
    std::cout << rows.size() << " scenarios: " << rows.size() - static_cast<size_t>(failed + errors) << " passed, "
              << failed << " failed, " << errors << " errors; " << (fs::path(o.out) / "summary.md").string() << '\n';
    if (failed + errors != 0) {
        std::cout.flush();
        throw CLI::RuntimeError(kFailStatus);
    }
}

}  // namespace

void add_suite_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "suite", "run every DIR/*.yaml scenario with `tauq sil` in parallel; OUT/<name>/, OUT/summary.md and "
                 "OUT/summary.json; exit 1 if an expectation failed or a run errored");
    auto o = std::make_shared<SuiteOptions>();
    cmd->add_option("DIR", o->dir, "directory of scenario files (*.yaml)")->required();
    cmd->add_option("-o,--out", o->out, "output directory")->required();
    cmd->add_option("-j,--jobs", o->jobs, "runs in parallel (default: the number of cores)");
    cmd->add_option("--scalar", o->scalar, "fixed, double or float for every run (default: each scenario's)");
    cmd->add_option("--timeout", o->timeout_s, "seconds a run may take before it is killed (an error)")
        ->default_val(600);
    cmd->footer("Test hook: $TAUQ_SIL_COMMAND, if set, is run instead of `tauq sil` (docs/suite.md).");
    cmd->callback([o] { run_suite(*o); });
}

}  // namespace tauq::cli
