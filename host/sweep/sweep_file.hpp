// A sweep file (docs/sweeps.md): a base scenario, fixed overrides, the
// parameters to vary (grids, or seeded random distributions), the number of
// random samples and the pass criteria. Loading validates everything it can
// without the base scenario's contents; host/sweep/plan.hpp does the rest
// (each run must be a valid scenario). Every problem is a
// scenario::ScenarioError "FILE:LINE:COL: field 'PATH': WHAT".
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tauq::sweep {

enum class ParameterKind { kValues, kLinspace, kUniform, kNormal, kLogUniform };
const char* kind_name(ParameterKind k);  // "values", "linspace", ...
inline bool is_random(ParameterKind k) { return k >= ParameterKind::kUniform; }

struct Parameter {
    std::string path;             // as written: "plant.perturb.mass_scale[*]"
    ParameterKind kind = ParameterKind::kValues;
    std::vector<YAML::Node> values;  // kValues: the grid's values as written
    double a = 0, b = 0;          // linspace from..to, uniform / log-uniform lo..hi, normal mean, std
    int count = 0;                // linspace: number of points (>= 2)
    int line = 0;                 // of the entry in the sweep file, for messages
    int grid_size() const { return kind == ParameterKind::kValues ? static_cast<int>(values.size()) : count; }
};

struct Override {
    std::string path;
    YAML::Node value;
    int line = 0;
};

struct Sweep {
    std::string file;       // as given
    std::string text;       // the file's bytes (its hash goes into the manifest)
    std::string name;       // default: the file's stem
    std::string description;
    std::string base;       // resolved path of the base scenario
    uint64_t seed = 0;
    int samples = 1;        // random draws per grid point
    std::vector<Override> set;
    std::vector<Parameter> parameters;
    YAML::Node expect;      // the sweep's own pass criteria (replace the scenario's expect:); null: none
    int expect_line = 0;
    bool keep_logs = false; // keep each run's log.csv in its results directory
    double timeout_s = 3600;  // per run, for the local engine

    bool has_random() const;
    int grid_points() const;  // product of the grid parameters' sizes (1 without any)
    long runs() const { return static_cast<long>(grid_points()) * samples; }
};

Sweep load_sweep(const std::string& path);
Sweep load_sweep_text(const std::string& text, const std::string& display_name);

}  // namespace tauq::sweep
