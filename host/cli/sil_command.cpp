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
#include "host/cli/run_report.hpp"
#include "host/cli/substeps_option.hpp"
#include "host/runner/sil_runner.hpp"
#include "host/scenario/scenario_loader.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct SilOptions {
    std::string file;
    std::string out;
    std::string scalar;  // empty: the scenario's
    SubstepsOption substeps;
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
    scenario::Scenario sc = scenario::load_scenario(o.file, options);
    const std::string substeps_note = apply_substeps(o.substeps, &sc);
    const scenario::Scalar scalar = given ? chosen : sc.scalar;
    const fs::path dir = o.out.empty() ? fs::path("out") / sc.name : fs::path(o.out);
    const bool tty = isatty(STDERR_FILENO) != 0 && sc.ticks >= 20000;
    runner::SilResult r = runner::run_sil(sc, scalar, tty ? show_progress : nullptr);
    if (!substeps_note.empty()) r.notes.push_back(substeps_note);
    if (tty) std::fprintf(stderr, "\r        \r");
    report_run(sc, r, dir.string());
}

}  // namespace

void add_sil_command(CLI::App& app) {
    auto o = std::make_shared<SilOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sil", "run one scenario: the firmware against the ODE plant in lockstep; DIR/log.csv, DIR/metrics.json");
    cmd->add_option("scenario", o->file, "scenario file (YAML, docs/scenario-format.md)")->required();
    cmd->add_option("-o,--out", o->out, "output directory (default: out/<scenario name>)");
    cmd->add_option("--scalar", o->scalar, "fixed, double or float (default: the scenario's, else fixed)");
    add_substeps_option(cmd, &o->substeps);
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
