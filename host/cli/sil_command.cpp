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
    std::string plant;   // empty: the scenario's plant.engine
    SubstepsOption substeps;
};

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
    if (!o.plant.empty() && !scenario::parse_engine(o.plant, &sc.plant.engine))
        throw InputError("--plant: '" + o.plant + "' is not one of ode, reference");
    const scenario::Scalar scalar = given ? chosen : sc.scalar;
    const fs::path dir = o.out.empty() ? fs::path("out") / sc.name : fs::path(o.out);
    const bool tty = isatty(STDERR_FILENO) != 0 && sc.ticks >= 20000;
    runner::RunResult r = runner::run_sil(sc, scalar, tty ? show_progress : nullptr);
    if (!substeps_note.empty()) r.notes.push_back(substeps_note);
    if (sc.plant.engine != scenario::PlantEngine::kOde)
        r.notes.push_back(std::string("plant: ") + scenario::engine_name(sc.plant.engine) + " (RK4 of the model, plant/reference_plant.hpp)");
    if (tty) std::fprintf(stderr, "\r        \r");
    report_run(sc, r, dir.string());
}

}  // namespace

void add_sil_command(CLI::App& app) {
    auto o = std::make_shared<SilOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sil",
        "run one scenario: the firmware's control loop against the plant in lockstep, over the same frames as on the "
        "board (link faults included); DIR/log.csv, DIR/metrics.json, DIR/link.json");
    cmd->add_option("scenario", o->file, "scenario file (YAML, docs/scenario-format.md)")->required();
    cmd->add_option("-o,--out", o->out, "output directory (default: out/<scenario name>)");
    cmd->add_option("--scalar", o->scalar, "fixed, double or float (default: the scenario's, else fixed)");
    cmd->add_option("--plant", o->plant,
                    "ode or reference: the plant's dynamics (default: the scenario's plant.engine, else ode); "
                    "reference is the RK4 plant of the model, faster, without Coulomb friction or payload changes");
    add_substeps_option(cmd, &o->substeps);
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
