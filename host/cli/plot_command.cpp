// `tauq plot`: see plot_command.hpp.
#include "host/cli/plot_command.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "host/cli/input_error.hpp"
#include "host/cli/plot_tool.hpp"
#include "host/report/run_record.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
    std::vector<std::string> dirs;
    std::string out;
    std::string robot;
    std::string python;
};

void run(const PlotOptions& o) {
    // Everything is checked before anything is written.
    std::vector<report::RunRecord> runs;
    for (const std::string& d : o.dirs) runs.push_back(report::read_run(d, 2));
    for (const report::RunRecord& r : runs)
        if (r.dof != runs.front().dof)
            throw InputError("cannot overlay runs of different robots: " + runs.front().dir + " has " +
                             std::to_string(runs.front().dof) + " joints, " + r.dir + " has " + std::to_string(r.dof));
    if (runs.size() > 1 && o.out.empty()) throw InputError("-o FIGDIR is required with several run directories");
    const std::string out = o.out.empty() ? (fs::path(o.dirs.front()) / "figures").string() : o.out;
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw InputError("-o " + out + ": exists and is not a directory");
    const std::string python = python_interpreter(o.python);

    ScratchDir scratch(out);
    PlotJob job;
    job.out_dir = (fs::path(scratch.path()) / "figures").string();
    fs::create_directories(job.out_dir);
    for (size_t i = 0; i < runs.size(); ++i) {
        const std::string fk = (fs::path(scratch.path()) / ("run" + std::to_string(i) + "_fk.csv")).string();
        write_fk_file(runs[i], o.robot, fk);
        job.run_dirs.push_back(runs[i].dir);
        job.fk_files.push_back(fk);
    }
    run_plot_script(python, {job}, scratch.path());
    const std::vector<std::string> names = move_files(job.out_dir, out);
    for (const std::string& n : names) std::cout << (fs::path(out) / n).string() << '\n';
}

}  // namespace

void add_plot_command(CLI::App& app) {
    auto o = std::make_shared<PlotOptions>();
    CLI::App* cmd = app.add_subcommand(
        "plot", "PNG figures of SIL runs (tauq sil -o DIR): one DIR, its figures; several, overlays comparing them");
    cmd->add_option("DIR", o->dirs, "run directories holding log.csv and metrics.json")->required();
    cmd->add_option("-o,--out", o->out, "figure directory (default DIR/figures; required with several DIRs)");
    cmd->add_option("--robot", o->robot,
                    "robot for the FK of q_des (built-in name or URDF path; default: metrics.json's robot)");
    cmd->add_option("--python", o->python, "Python 3 with matplotlib (default $TAUQ_PYTHON, else /usr/bin/python3)");
    cmd->footer(
        "Figures (one DIR): joint_positions, joint_velocities, ee_position, ee_velocity, ee_speed, ee_path_3d,\n"
        "joint_torques, error_norm (.png). Several DIRs: compare_*.png of the same quantities, one colour per run.\n"
        "Desired signals dashed; for joint-space runs the desired EE path is FK(q_des). Units: SI, angles in rad.\n"
        "Prints the figure paths. Bad input (missing directory or file, missing column, empty log, bad number):\n"
        "message naming the file, line and column on stderr, exit 2, nothing written. docs/plots.md");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
