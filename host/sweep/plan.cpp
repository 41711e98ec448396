// Sweep planning: see plan.hpp.
#include "host/sweep/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "host/sil/json.hpp"
#include "host/sweep/draws.hpp"
#include "host/sweep/yaml_path.hpp"

namespace tauq::sweep {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail_at(const Sweep& s, int line, const std::string& what) {
    throw scenario::ScenarioError(s.file + ":" + std::to_string(line) + ": " + what);
}

YAML::Node load_base(const Sweep& s) {
    try {
        return YAML::LoadFile(s.base);
    } catch (const YAML::Exception& e) {
        throw scenario::ScenarioError(scenario::location(s.base, e.mark) + "YAML syntax: " + e.msg);
    }
}

// A robot given as a relative URDF path is relative to the base scenario: make it absolute for the run files.
void absolute_robot(YAML::Node node, const std::string& key, const fs::path& base_dir) {
    if (!node.IsMap() || !node[key] || !node[key].IsScalar()) return;
    const std::string robot = node[key].Scalar();
    const auto& names = scenario::builtin_robot_names();
    if (std::find(names.begin(), names.end(), robot) != names.end() || fs::path(robot).is_absolute()) return;
    node[key] = fs::absolute(base_dir / robot).lexically_normal().string();
}

// The value of a parameter at a grid coordinate or for a draw.
double draw(const Parameter& p, uint64_t seed, long sample, size_t parameter, size_t entry) {
    const double u = unit_draw(seed, static_cast<uint64_t>(sample), parameter, entry);
    switch (p.kind) {
        case ParameterKind::kUniform: return p.a + (p.b - p.a) * u;
        case ParameterKind::kLogUniform: return std::exp(std::log(p.a) + (std::log(p.b) - std::log(p.a)) * u);
        case ParameterKind::kNormal: return p.a + p.b * normal_draw(seed, static_cast<uint64_t>(sample), parameter, entry);
        default: throw std::logic_error("draw() of a grid parameter");
    }
}

std::string json_of(const YAML::Node& n) {
    if (n.IsScalar()) {
        if (const std::optional<double> v = scenario::parse_number(n.Scalar())) return number_text(*v);
        return sil::json_quote(n.Scalar());
    }
    YAML::Emitter e;
    e << YAML::Flow << n;
    return sil::json_quote(e.c_str());
}

std::string short_text(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

// FNV-1a, 64 bits, as hex: tells whether a plan came from this very file.
std::string fnv1a64(const std::string& text) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

}  // namespace

std::string number_text(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

Plan make_plan(const Sweep& sweep, const scenario::LoadOptions& options, const std::string& runs_dir) {
    Plan plan;
    plan.sweep = sweep;
    const YAML::Node base = load_base(sweep);
    if (!base.IsMap()) throw scenario::ScenarioError(sweep.base + ": not a scenario (expected a map)");
    const fs::path base_dir = fs::path(sweep.base).parent_path();

    // The base with set: applied, then each parameter's concrete paths.
    YAML::Node shaped = YAML::Clone(base);
    for (const Override& o : sweep.set) {
        try {
            set(shaped, parse_path(o.path), o.value);
        } catch (const std::invalid_argument& e) {
            fail_at(sweep, o.line, "set: '" + o.path + "': " + e.what());
        }
    }
    std::vector<std::vector<std::string>> concrete(sweep.parameters.size());
    for (size_t k = 0; k < sweep.parameters.size(); ++k) {
        const Parameter& p = sweep.parameters[k];
        try {
            concrete[k] = expand(shaped, parse_path(p.path));
        } catch (const std::invalid_argument& e) {
            fail_at(sweep, p.line, "parameter '" + p.path + "': " + e.what());
        }
        if (concrete[k].empty()) fail_at(sweep, p.line, "parameter '" + p.path + "': names no field (an empty list?)");
        for (const std::string& c : concrete[k]) {
            plan.columns.push_back(c);
            plan.column_parameter.push_back(p.path);
        }
    }

    const long runs = sweep.runs();
    const long samples = sweep.samples;
    plan.runs.reserve(static_cast<size_t>(runs));
    for (long i = 0; i < runs; ++i) {
        PlannedRun run;
        run.index = i;
        YAML::Node doc = YAML::Clone(shaped);
        long grid = i / samples;
        const long sample = i % samples;
        // Mixed radix, the first grid parameter slowest.
        std::vector<int> coord(sweep.parameters.size(), 0);
        for (size_t k = sweep.parameters.size(); k-- > 0;) {
            const Parameter& p = sweep.parameters[k];
            if (is_random(p.kind)) continue;
            coord[k] = static_cast<int>(grid % p.grid_size());
            grid /= p.grid_size();
        }
        std::string said;
        for (size_t k = 0; k < sweep.parameters.size(); ++k) {
            const Parameter& p = sweep.parameters[k];
            for (size_t e = 0; e < concrete[k].size(); ++e) {
                YAML::Node value;
                if (p.kind == ParameterKind::kValues) {
                    value = YAML::Clone(p.values[static_cast<size_t>(coord[k])]);
                } else {
                    // A grid point as a person writes it (0.85, not 0.85000000000000009); draws in full.
                    const double v = p.kind == ParameterKind::kLinspace
                                         ? std::strtod(short_text(p.a + (p.b - p.a) * coord[k] / (p.count - 1)).c_str(), nullptr)
                                         : draw(p, sweep.seed, sample, k, e);
                    value = YAML::Node(number_text(v));
                }
                set(doc, parse_path(concrete[k][e]), value);
                run.values.push_back(json_of(value));
                said += (said.empty() ? "" : ", ") + concrete[k][e] + " = " + json_of(value);
            }
        }
        doc["name"] = sweep.name + "_" + std::to_string(i);
        absolute_robot(doc, "robot", base_dir);
        if (doc["plant"]) absolute_robot(doc["plant"], "robot", base_dir);
        if (sweep.expect.IsMap()) doc["expect"] = YAML::Clone(sweep.expect);
        YAML::Emitter out;
        out << doc;
        run.yaml = "# tauq sweep " + sweep.name + ", run " + std::to_string(i) + " of " + std::to_string(runs) +
                   " (from " + sweep.file + ", seed " + std::to_string(sweep.seed) + ", base " + sweep.base + ")\n# " +
                   said + "\n" + out.c_str() + "\n";
        const std::string run_file = (fs::path(runs_dir) / (std::to_string(i) + ".yaml")).string();
        try {
            scenario::load_scenario_text(run.yaml, run_file, options);
        } catch (const scenario::ScenarioError& e) {
            fail_at(sweep, sweep.parameters.front().line,
                    "run " + std::to_string(i) + " (" + said + ") is not a valid scenario: " + e.what());
        }
        plan.runs.push_back(std::move(run));
    }
    return plan;
}

std::string manifest_json(const Plan& plan) {
    const Sweep& s = plan.sweep;
    std::string j = "{\n";
    j += "  \"sweep\": " + sil::json_quote(s.name) + ",\n";
    j += "  \"description\": " + sil::json_quote(s.description) + ",\n";
    j += "  \"file\": " + sil::json_quote(fs::absolute(s.file).lexically_normal().string()) + ",\n";
    j += "  \"file_fnv1a64\": " + sil::json_quote(fnv1a64(s.text)) + ",\n";
    j += "  \"base\": " + sil::json_quote(fs::absolute(s.base).lexically_normal().string()) + ",\n";
    j += "  \"seed\": " + std::to_string(s.seed) + ",\n";
    j += "  \"samples\": " + std::to_string(s.samples) + ",\n";
    j += "  \"grid_points\": " + std::to_string(s.grid_points()) + ",\n";
    j += "  \"runs\": " + std::to_string(plan.runs.size()) + ",\n";
    j += "  \"keep_logs\": " + std::string(s.keep_logs ? "true" : "false") + ",\n";
    j += "  \"timeout_s\": " + number_text(s.timeout_s) + ",\n";
    j += "  \"own_expect\": " + std::string(s.expect.IsMap() ? "true" : "false") + ",\n";
    j += "  \"parameters\": [";
    for (size_t k = 0; k < s.parameters.size(); ++k) {
        const Parameter& p = s.parameters[k];
        j += std::string(k ? ", " : "") + "{\"path\": " + sil::json_quote(p.path) + ", \"kind\": " +
             sil::json_quote(kind_name(p.kind)) + "}";
    }
    j += "],\n  \"columns\": [";
    for (size_t c = 0; c < plan.columns.size(); ++c) j += (c ? ", " : "") + sil::json_quote(plan.columns[c]);
    j += "],\n  \"column_grid\": [";  // per column: a grid parameter's (else a random one's)
    for (size_t c = 0; c < plan.columns.size(); ++c) {
        bool grid = false;
        for (const Parameter& p : s.parameters)
            if (p.path == plan.column_parameter[c]) grid = !is_random(p.kind);
        j += std::string(c ? ", " : "") + (grid ? "true" : "false");
    }
    j += "],\n  \"values\": [\n";
    for (size_t i = 0; i < plan.runs.size(); ++i) {
        j += "    [";
        for (size_t c = 0; c < plan.runs[i].values.size(); ++c) j += (c ? ", " : "") + plan.runs[i].values[c];
        j += i + 1 < plan.runs.size() ? "],\n" : "]\n";
    }
    j += "  ]\n}\n";
    return j;
}

}  // namespace tauq::sweep
