// tauq: the host command-line tool. Each subcommand lives in
// host/cli/<name>_command.{hpp,cpp} and registers itself with
// `void tauq::cli::add_<name>_command(CLI::App&)` (options + callback); add
// one line to add_commands() below and its object to the link.
//
// Conventions for subcommand callbacks:
//  - report bad input or a failure by throwing (any std::exception; CLI11
//    errors too): main prints "tauq <command>: error: <what>" on stderr and
//    exits with status 2;
//  - write to stdout only once everything succeeded (so a failing run prints
//    nothing there);
//  - to end with another status without a message (e.g. 1 for "ran, but a
//    check failed"), throw CLI::RuntimeError(status) after printing.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "host/cli/gains_command.hpp"
#include "host/cli/identify_command.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/plot_command.hpp"
#include "host/cli/replay_command.hpp"
#include "host/cli/report_command.hpp"
#include "host/cli/pil_command.hpp"
#include "host/cli/scenario_command.hpp"
#include "host/cli/sil_command.hpp"
#include "host/cli/suite_command.hpp"
#include "host/cli/sweep_command.hpp"
#include "host/cli/traj_command.hpp"

namespace {

constexpr const char* kVersion = "tauq 0.1.0";
constexpr int kErrorStatus = 2;

void add_commands(CLI::App& app) {
    tauq::cli::add_model_command(app);
    tauq::cli::add_traj_command(app);
    tauq::cli::add_gains_command(app);
    tauq::cli::add_scenario_command(app);
    tauq::cli::add_sil_command(app);
    tauq::cli::add_pil_command(app);
    tauq::cli::add_suite_command(app);
    tauq::cli::add_sweep_command(app);
    tauq::cli::add_plot_command(app);
    tauq::cli::add_replay_command(app);
    tauq::cli::add_report_command(app);
    tauq::cli::add_identify_command(app);
    tauq::cli::add_excite_command(app);
}

// "tauq" or "tauq model": the command the message is about.
std::string command_name(const CLI::App& app) {
    std::string name = "tauq";
    for (const CLI::App* sub = &app; sub != nullptr;) {
        const std::vector<CLI::App*> chosen = sub->get_subcommands();
        sub = chosen.empty() ? nullptr : chosen.front();
        if (sub != nullptr) name += " " + sub->get_name();
    }
    return name;
}

// "model, sil, ...": the registered subcommands.
std::string commands(const CLI::App& app) {
    std::string list;
    for (const CLI::App* sub : app.get_subcommands({})) list += (list.empty() ? "" : ", ") + sub->get_name();
    return list;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"tauq: host tools of the tauq motion-control firmware (model evaluation; later SIL runs, "
                 "trajectories, gains). Units: SI.",
                 "tauq"};
    app.set_version_flag("--version", kVersion, "print the version (\"" + std::string(kVersion) + "\") and exit");
    add_commands(app);
    const auto usage = [&] { return "Run '" + command_name(app) + " --help' for usage.\n"; };
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version: on stdout, status 0
        return app.exit(e);
    } catch (const CLI::RuntimeError& e) {  // a command chose its status and has reported already
        return e.get_exit_code();
    } catch (const CLI::Error& e) {  // command-line syntax
        const std::vector<std::string> rest = app.remaining();
        if (app.get_subcommands().empty() && !rest.empty() && rest.front().rfind('-', 0) != 0) {
            std::cerr << "tauq: error: unknown command '" << rest.front() << "' (commands: " << commands(app)
                      << ")\n" << usage();
        } else {
            std::cerr << command_name(app) << ": error: " << e.what() << '\n' << usage();
        }
        return kErrorStatus;
    } catch (const std::exception& e) {  // thrown by a command
        std::cerr << command_name(app) << ": error: " << e.what() << '\n';
        return kErrorStatus;
    }
    if (app.get_subcommands().empty()) {
        std::cerr << "tauq: error: a command is required (commands: " << commands(app) << ")\n" << usage();
        return kErrorStatus;
    }
    std::cout.flush();
    if (!std::cout) {
        std::cerr << command_name(app) << ": error: cannot write to stdout\n";
        return kErrorStatus;
    }
    return 0;
}
