// What `tauq plot` and `tauq report` share: the Python plotting script
// (host/plot/tauq_plot.py, found next to the repository the tauq binary was
// built in), the interpreter that runs it, the FK side files it reads, and
// moving finished figures into place all at once.
#pragma once

#include <string>
#include <vector>

#include "host/report/run_record.hpp"

namespace tauq::cli {

// $TAUQ_PLOT_DIR if set and not empty, else ../../../host/plot relative to
// the executable (build/host/bin/tauq -> the repository's host/plot).
std::string plot_dir();

// The interpreter: `option` if not empty, else $TAUQ_PYTHON, else
// /usr/bin/python3 (Debian's, which sees python3-matplotlib; a pyenv
// python3 on PATH does not). Throws InputError if it is not an executable file.
std::string python_interpreter(const std::string& option);

// One figure set for the script: the output directory and the runs (one:
// single-run figures; several: comparison overlays).
struct PlotJob {
    std::string out_dir;
    std::vector<std::string> run_dirs;
    std::vector<std::string> fk_files;  // per run: desired EE path from FK of q_des (write_fk_file)
};

// Writes `path`: a line "# joints R,P,..." (revolute / prismatic), then CSV
// x_fk,y_fk,z_fk, one row per log record, the end
// effector at q_des (firmware model code in double) for the plots of
// joint-space runs, which log no Cartesian reference. `robot` as in the
// scenario (built-in name or URDF path; empty: the run's). Throws.
void write_fk_file(const report::RunRecord& run, const std::string& robot, const std::string& path);

// Runs host/plot/tauq_plot.py on the jobs (one interpreter for all: the
// matplotlib import is most of the time); each job's out_dir must exist.
// Throws std::runtime_error with the script's message when it fails.
void run_plot_script(const std::string& python, const std::vector<PlotJob>& jobs, const std::string& work_dir);

// Renames every file of `from` into `to` (created if needed) and removes
// `from`; returns the moved file names in reading order: joint positions,
// velocities, EE position, velocity, speed, path, torques, error norm
// (as the seeds' reports show them), then any other name sorted.
std::vector<std::string> move_files(const std::string& from, const std::string& to);

// A scratch directory next to `near` (same file system, so renames are
// atomic), removed with everything in it when the guard goes.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& near);
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

}  // namespace tauq::cli
