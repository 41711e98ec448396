// `tauq scenario check`: see scenario_command.hpp.
#include "host/cli/scenario_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "host/cli/model_command.hpp"
#include "host/scenario/scenario_loader.hpp"

namespace tauq::cli {
namespace {

constexpr int kInvalidStatus = 2;

std::string reference_detail(const scenario::Reference& r) {
    std::string d = scenario::reference_name(r.kind);
    switch (r.kind) {
        case scenario::ReferenceKind::kStep: return d + (r.ee ? " (ee)" : " (q)");
        case scenario::ReferenceKind::kWaypoints:
            return d + " (" + std::to_string(r.points.size()) + " points, " + r.profile + ")";
        case scenario::ReferenceKind::kSinusoid: return d;
        default: return d + " (" + r.profile + ")";
    }
}

void check_files(const std::vector<std::string>& files) {
    scenario::LoadOptions options;
    options.robots_dir = robots_dir();
    std::ostringstream out;
    int bad = 0;
    for (const std::string& f : files) {
        try {
            out << scenario_summary(scenario::load_scenario(f, options)) << '\n';
        } catch (const scenario::ScenarioError& e) {
            std::cerr << e.what() << '\n';
            ++bad;
        }
    }
    if (bad != 0) {
        std::cerr << "tauq scenario check: " << bad << " of " << files.size() << " file"
                  << (files.size() == 1 ? "" : "s") << " invalid\n";
        throw CLI::RuntimeError(kInvalidStatus);
    }
    std::cout << out.str();
}

}  // namespace

std::string scenario_summary(const scenario::Scenario& s) {
    const scenario::Controller& c = s.controller;
    std::string controller = c.kind;
    if (!c.variant.empty()) controller += "/" + c.variant;
    if (!c.loop.empty()) controller += " (" + c.loop + " loop)";
    char dur[32];
    std::snprintf(dur, sizeof dur, "%g s", s.duration_s);
    return s.file + ": " + s.name + ": robot " + s.robot + " (" + std::to_string(s.dof) + " DOF), controller " +
           controller + ", reference " + reference_detail(s.reference) + ", " + dur + " at " +
           std::to_string(s.rate_hz) + " Hz = " + std::to_string(s.ticks) + " ticks, " +
           scenario::scalar_name(s.scalar);
}

void add_scenario_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("scenario", "scenario files (docs/scenario-format.md)");
    cmd->require_subcommand(1);
    CLI::App* check =
        cmd->add_subcommand("check",
                            "validate scenario files and print one summary line per file; errors as FILE:LINE:COL: "
                            "field '...': ..., exit status 2");
    auto files = std::make_shared<std::vector<std::string>>();
    check->add_option("FILE", *files, "scenario YAML files")->required();
    check->callback([files] { check_files(*files); });
}

}  // namespace tauq::cli
