// `tauq replay`: see replay_command.hpp.
#include "host/cli/replay_command.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/report/replay_page.hpp"
#include "host/report/run_record.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayCommandOptions {
    std::string dir;
    std::string out;
    std::string robot;
    double rate_hz = 100;
};

void run(const ReplayCommandOptions& o) {
    if (!(o.rate_hz > 0)) throw InputError("--rate: must be positive");
    const report::RunRecord rec = report::read_run(o.dir, 1);
    const std::string robot = o.robot.empty() ? rec.robot : o.robot;
    const plant::Chain chain = plant::load_chain(resolve_robot(robot));
    report::ReplayOptions options;
    options.rate_hz = o.rate_hz;
    const std::string page = report::replay_page(rec, chain, options);
    const std::string out = o.out.empty() ? (fs::path(o.dir) / "replay.html").string() : o.out;
    std::error_code ec;
    const fs::path parent = fs::path(out).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec)) throw InputError("-o " + out + ": no directory " + parent.string());
    sil::write_file_atomic(out, page);
    std::cout << out << '\n';
}

}  // namespace

void add_replay_command(CLI::App& app) {
    auto o = std::make_shared<ReplayCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("replay", "a self-contained HTML page animating the arm of a SIL run (tauq sil -o DIR)");
    cmd->add_option("DIR", o->dir, "run directory holding log.csv and metrics.json")->required();
    cmd->add_option("-o,--out", o->out, "the page (default DIR/replay.html)");
    cmd->add_option("--rate", o->rate_hz, "frames kept per second of run time (default 100; the log has 1 per tick)");
    cmd->add_option("--robot", o->robot, "robot (built-in name or URDF path; default: metrics.json's robot)");
    cmd->footer(
        "The page needs no network and no other file: open it in a browser. Arm from FK of the logged q (firmware\n"
        "model code, double), desired arm from q_des; EE paths measured (log x) and desired (x_des, or FK of q_des\n"
        "for joint-space runs). Drag to rotate, wheel to zoom; FILE.html#t=1.5 opens paused at t = 1.5 s.\n"
        "Units: m, s; joint angles rad. Bad input: message on stderr, exit 2, nothing written. docs/plots.md");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
