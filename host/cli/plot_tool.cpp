// Shared by `tauq plot` and `tauq report`: see plot_tool.hpp.
#include "host/cli/plot_tool.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/cli/child_runs.hpp"
#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/report/link_points.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kPlotTimeoutS = 900;  // a report of the whole suite plots ~50 figure sets

std::string read_tail(const std::string& path, size_t max_chars) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text.size() > max_chars ? "..." + text.substr(text.size() - max_chars) : text;
}

}  // namespace

std::string plot_dir() {
    if (const char* env = std::getenv("TAUQ_PLOT_DIR"); env != nullptr && *env != '\0') return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "host/plot";
    return fs::weakly_canonical(exe.parent_path() / ".." / ".." / ".." / "host" / "plot", ec).string();
}

std::string python_interpreter(const std::string& option) {
    std::string py = option;
    if (py.empty()) {
        const char* env = std::getenv("TAUQ_PYTHON");
        py = env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
    }
    if (access(py.c_str(), X_OK) != 0)
        throw InputError("Python interpreter " + py +
                         " not found or not executable (install Debian's python3 and python3-matplotlib: make deps; "
                         "or name another with --python / $TAUQ_PYTHON)");
    return py;
}

void write_fk_file(const report::RunRecord& run, const std::string& robot, const std::string& path) {
    std::string urdf;
    try {
        urdf = resolve_robot(robot.empty() ? run.robot : robot);
    } catch (const InputError& e) {  // e.g. a URDF path relative to the scenario file
        throw InputError(run.dir + "/metrics.json: robot: " + e.what() + " (tauq plot and tauq replay take --robot)");
    }
    const plant::Chain chain = plant::load_chain(urdf);
    if (chain.dof() != run.dof)
        throw InputError(run.dir + ": the log has " + std::to_string(run.dof) + " joints, robot '" + chain.name + "' has " +
                         std::to_string(chain.dof()) + " (give the right one with --robot)");
    const std::vector<std::vector<report::Point>> pts = report::link_points(chain, run.q_des);
    // First line: the joint kinds (R revolute, P prismatic), for the units on the axes.
    std::string text = "# joints ";
    for (size_t i = 0; i < chain.joints.size(); ++i)
        text += std::string(i == 0 ? "" : ",") + (chain.joints[i].type == model::JointType::kPrismatic ? "P" : "R");
    text += "\nx_fk,y_fk,z_fk\n";
    char buf[96];
    for (const auto& p : pts) {
        std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", p.back()[0], p.back()[1], p.back()[2]);
        text += buf;
    }
    sil::write_file_atomic(path, text);
}

void run_plot_script(const std::string& python, const std::vector<PlotJob>& jobs, const std::string& work_dir) {
    const std::string script = (fs::path(plot_dir()) / "tauq_plot.py").string();
    std::error_code ec;
    if (!fs::is_regular_file(script, ec))
        throw InputError("plot script " + script +
                         " not found (it is host/plot/tauq_plot.py of the repository; set TAUQ_PLOT_DIR to its directory)");
    // One job per line: OUT_DIR, then RUN_DIR FK_FILE pairs, tab-separated.
    std::string text;
    for (const PlotJob& j : jobs) {
        text += j.out_dir;
        for (size_t i = 0; i < j.run_dirs.size(); ++i) text += "\t" + j.run_dirs[i] + "\t" + j.fk_files[i];
        text += "\n";
    }
    const std::string jobs_file = (fs::path(work_dir) / "jobs.tsv").string();
    const std::string log_file = (fs::path(work_dir) / "python.log").string();
    sil::write_file_atomic(jobs_file, text);
    ChildResult result;
    run_children({ChildJob{{python, script, "--jobs", jobs_file}, log_file}}, 1, kPlotTimeoutS,
                 [&](size_t, const ChildResult& r) { result = r; });
    if (!result.started) throw std::runtime_error("cannot start " + python + ": " + result.error);
    if (result.timed_out) throw std::runtime_error(script + ": killed after " + std::to_string(int(kPlotTimeoutS)) + " s");
    if (result.exit_status != 0)
        throw std::runtime_error(script + " failed (" +
                                 (result.signal != 0 ? "signal " + std::to_string(result.signal)
                                                     : "exit status " + std::to_string(result.exit_status)) +
                                 "):\n" + read_tail(log_file, 2000));
}

std::vector<std::string> move_files(const std::string& from, const std::string& to) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(from))
        if (e.is_regular_file()) names.push_back(e.path().filename().string());
    static const std::vector<std::string> order{"joint_positions", "joint_velocities", "ee_position", "ee_velocity",
                                                "ee_speed", "ee_path_3d", "joint_torques", "error_norm"};
    const auto rank = [](const std::string& name) {
        std::string stem = fs::path(name).stem().string();
        if (stem.rfind("compare_", 0) == 0) stem = stem.substr(8);
        const auto it = std::find(order.begin(), order.end(), stem);
        return static_cast<size_t>(it - order.begin());
    };
    std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
        return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
    });
    fs::create_directories(to);
    for (const std::string& n : names) fs::rename(fs::path(from) / n, fs::path(to) / n);
    fs::remove_all(from);
    return names;
}

ScratchDir::ScratchDir(const std::string& near) {
    std::string trimmed = near;
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    const fs::path base = fs::absolute(fs::path(trimmed)).lexically_normal();
    const fs::path parent = base.has_parent_path() ? base.parent_path() : fs::path(".");
    fs::create_directories(parent);
    path_ = (parent / ("." + base.filename().string() + ".tmp-" + std::to_string(getpid()))).string();
    fs::remove_all(path_);
    fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

}  // namespace tauq::cli
