// The directory of a planned sweep (docs/sweeps.md "Layout"):
//   DIR/manifest.json     the sweep, its parameters, every run's values
//   DIR/indices.txt       0 .. N-1, one per line (GNU Parallel's input)
//   DIR/runs/<i>.yaml     run i's scenario (rerun it with `tauq sil`)
//   DIR/results/<i>/      run i's result.json, metrics.json (log.csv with
//                         keep_logs), present only once complete: written
//                         in DIR/results/.tmp-<i>-<host>-<pid>/, renamed
//   DIR/logs/<i>.out      what run i printed, when an engine ran it
#pragma once

#include <string>
#include <vector>

#include "host/sweep/plan.hpp"

namespace tauq::sweep {

struct SweepDir {
    std::string dir;
    std::string name;
    long runs = 0;
    bool keep_logs = false;
    double timeout_s = 3600;
    std::vector<std::string> columns;               // parameter paths
    std::vector<bool> column_grid;                  // per column: from a grid parameter (values, linspace)
    std::vector<std::vector<std::string>> values;   // per run, per column: JSON text of the value

    std::string run_file(long i) const;
    std::string result_dir(long i) const;
    std::string results_dir() const;
    std::string log_file(long i) const;
    bool finished(long i) const;  // result_dir(i)/result.json exists
    std::vector<long> unfinished() const;
};

// Throws std::runtime_error (bad input: not a planned sweep directory).
SweepDir open_sweep_dir(const std::string& dir);

// Writes the plan into `dir` atomically (a sibling temporary directory,
// renamed). An existing `dir` holding the same manifest is left as it is
// (returns false); any other existing `dir` is an error. True: written.
bool write_plan(const Plan& plan, const std::string& dir);

// Where run i of this process writes before the rename:
// results/.tmp-<i>-<host>-<pid>.
std::string temporary_result_dir(const SweepDir& d, long i);

// Removes this host's results/.tmp-* directories whose process is gone
// (runs that were killed); returns how many.
int remove_stale_temporaries(const SweepDir& d);

}  // namespace tauq::sweep
