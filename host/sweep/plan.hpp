// A sweep expanded into its runs, deterministically: run i's values depend
// only on the sweep file, its seed and i. Grid parameters (values,
// linspace) form a Cartesian product, the first one varying slowest; at
// each grid point `samples` random draws. Run i = grid point i / samples,
// sample i % samples; sample s draws the same random values at every grid
// point (common random numbers: controllers compared on the same bodies).
// Every run is loaded with the scenario loader before anything is written.
#pragma once

#include <string>
#include <vector>

#include "host/scenario/scenario_loader.hpp"
#include "host/sweep/sweep_file.hpp"

namespace tauq::sweep {

struct PlannedRun {
    long index = 0;
    std::string yaml;                 // the run's scenario file
    std::vector<std::string> values;  // per Plan::columns: the value as JSON (number or string)
};

struct Plan {
    Sweep sweep;
    std::vector<std::string> columns;  // concrete parameter paths ([*] expanded), in file order
    std::vector<std::string> column_parameter;  // per column: the parameter path as written
    std::vector<PlannedRun> runs;
};

// `runs_dir` is where the run files will be (for the loader's messages and
// relative paths). Throws scenario::ScenarioError "SWEEP:LINE: ..." naming
// the parameter and the run when a run is not a valid scenario.
Plan make_plan(const Sweep& sweep, const scenario::LoadOptions& options, const std::string& runs_dir);

// A number as the run files and the manifest write it: the shortest of
// %.15g / %.17g that reads back exactly.
std::string number_text(double v);

// manifest.json: the sweep, its parameters and every run's values.
std::string manifest_json(const Plan& plan);

}  // namespace tauq::sweep
