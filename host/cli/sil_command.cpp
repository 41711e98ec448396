// `tauq sil`: see sil_command.hpp.
#include "host/cli/sil_command.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>

#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/runner/sil_runner.hpp"
#include "host/scenario/expectations.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/metrics.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct SilOptions {
    std::string file;
    std::string out;
    std::string scalar;  // empty: the scenario's
};

scenario::Scalar parse_scalar(const std::string& s) {
    if (s == "fixed") return scenario::Scalar::kFixed;
    if (s == "double") return scenario::Scalar::kDouble;
    if (s == "float") return scenario::Scalar::kFloat;
    throw InputError("--scalar: '" + s + "' is not one of fixed, double, float");
}

void show_progress(double fraction) {
    std::fprintf(stderr, "\r  %3.0f %%", fraction * 100);
    std::fflush(stderr);
}

void run(const SilOptions& o) {
    const bool given = !o.scalar.empty();
    const scenario::Scalar chosen = given ? parse_scalar(o.scalar) : scenario::Scalar::kFixed;
    scenario::LoadOptions options;
    options.robots_dir = robots_dir();
    const scenario::Scenario sc = scenario::load_scenario(o.file, options);
    const scenario::Scalar scalar = given ? chosen : sc.scalar;
    const fs::path dir = o.out.empty() ? fs::path("out") / sc.name : fs::path(o.out);
    const bool tty = isatty(STDERR_FILENO) != 0 && sc.ticks >= 20000;
    const runner::SilResult r = runner::run_sil(sc, scalar, tty ? show_progress : nullptr);
    if (tty) std::fprintf(stderr, "\r        \r");
    const sil::RunMetrics m = sil::compute_metrics(r.log, r.info);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("cannot create " + dir.string() + ": " + ec.message());
    r.log.write_csv((dir / "log.csv").string());
    m.write_metrics_json((dir / "metrics.json").string());

    const std::vector<scenario::CheckResult> checks = scenario::evaluate(sc.expect, sil::to_expectation_metrics(m));
    int failed = 0;
    for (const scenario::CheckResult& c : checks) failed += c.pass ? 0 : 1;
    double rms = 0;
    for (double v : m.rms_joint_error_rad) rms = std::fmax(rms, v);
    for (const std::string& note : r.notes) std::cout << "  " << note << '\n';
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %s %s %s, %.3f s (%llu ticks) in %.2f s (%.0fx real time); max rms joint error %.3g rad, "
                  "final EE error %.3g m, state %s; expect: %zu passed, %d failed -> %s\n",
                  sc.name.c_str(), sc.robot.c_str(), r.info.controller.c_str(), r.info.scalar.c_str(), m.duration_s,
                  static_cast<unsigned long long>(m.ticks), r.info.wall_time_s,
                  r.info.wall_time_s > 0 ? m.duration_s / r.info.wall_time_s : 0.0, rms, m.final_ee_error_m,
                  m.final_state.c_str(), checks.size() - static_cast<size_t>(failed), failed, dir.string().c_str());
    std::cout << line;
    for (const scenario::CheckResult& c : checks)
        if (!c.pass) std::cout << "  " << c.line << '\n';
    std::cout.flush();
    if (failed > 0) throw CLI::RuntimeError(1);
}

}  // namespace

void add_sil_command(CLI::App& app) {
    auto o = std::make_shared<SilOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sil", "run one scenario: the firmware against the ODE plant in lockstep; DIR/log.csv, DIR/metrics.json");
    cmd->add_option("scenario", o->file, "scenario file (YAML, docs/scenario-format.md)")->required();
    cmd->add_option("-o,--out", o->out, "output directory (default: out/<scenario name>)");
    cmd->add_option("--scalar", o->scalar, "fixed, double or float (default: the scenario's, else fixed)");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
