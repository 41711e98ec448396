// A finished SIL run as `tauq plot` and `tauq replay` read it back: the
// directory `tauq sil -o DIR` wrote, DIR/log.csv (per tick, docs/metrics.md)
// and DIR/metrics.json (scenario, robot, controller). Reading validates
// everything the plots and the replay rely on, so the Python side and the
// page never meet a malformed file.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace tauq::report {

// Bad or missing run files; the message names the file, line and column.
class RunReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RunRecord {
    std::string dir;
    std::string scenario, robot, controller, scalar;  // from metrics.json
    int dof = 0;
    // Per record k (one control tick), SI units: s, rad (m), rad/s, N·m.
    std::vector<double> t;
    std::vector<std::vector<double>> q, qd, q_des, qd_des, tau;  // [k][joint]
    std::vector<std::array<double, 3>> x, x_des;                 // m, base frame; NaN when absent
    std::vector<double> e_norm;
    std::vector<std::string> state;
};

// The columns a log must have for `dof` joints (tau_raw is optional here).
std::vector<std::string> required_columns(int dof);

// Reads and checks DIR: DIR a directory holding log.csv and metrics.json;
// metrics.json an object with string scenario, robot and controller; the
// log's header with t, q1..qN (N = 1..7) and every other required column;
// every row with one field per column, numbers where numbers belong (nan
// allowed except in t), t finite and non-decreasing; at least
// `min_records` rows. Throws RunReadError.
RunRecord read_run(const std::string& dir, size_t min_records);

}  // namespace tauq::report
