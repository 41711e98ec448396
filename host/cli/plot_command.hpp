// `tauq plot DIR [DIR2 ...] [-o FIGDIR] [--robot R] [--python PY]`: PNG
// figures of SIL runs (the directories `tauq sil -o DIR` wrote). One DIR:
// joint positions and velocities (desired dashed), EE position and velocity
// per axis, EE speed, 3-D EE path, joint torques, error norm. Several DIRs
// (same number of joints): the same quantities overlaid, one colour per run,
// to compare controllers. tauq validates the runs (host/report/run_record),
// computes the desired EE path of joint-space runs by FK, then runs
// host/plot/tauq_plot.py (Debian python3-matplotlib); the figures appear in
// FIGDIR only when all of them were made. docs/plots.md.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_plot_command(CLI::App& app);

}  // namespace tauq::cli
