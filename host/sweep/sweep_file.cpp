// Sweep files: see sweep_file.hpp.
#include "host/sweep/sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "host/scenario/yaml_field.hpp"
#include "host/sweep/yaml_path.hpp"

namespace tauq::sweep {
namespace {

namespace fs = std::filesystem;
using scenario::Field;
using scenario::format_number;
using scenario::MapReader;

constexpr long kMaxRuns = 1000000;  // run indices, file names, Slurm arrays stay sane

void check_path(const Field& f, const std::string& path) {
    try {
        parse_path(path);
    } catch (const std::invalid_argument& e) {
        f.fail("'" + path + "' is not a scenario field path: " + e.what());
    }
}

// [a, b] with a < b (and a > 0 when positive).
std::pair<double, double> range(const Field& f, bool positive) {
    const std::vector<double> v = f.numbers(2);
    if (!(v[0] < v[1])) f.fail("expected [low, high] with low < high, got [" + format_number(v[0]) + ", " + format_number(v[1]) + "]");
    if (positive && !(v[0] > 0)) f.fail("a log-uniform range must be above 0, got low " + format_number(v[0]));
    return {v[0], v[1]};
}

Parameter read_parameter(const Field& item) {
    MapReader r(item);
    Parameter p;
    p.line = static_cast<int>(item.mark().line) + 1;
    const Field path = r.require("path");
    p.path = path.string();
    check_path(path, p.path);
    const char* kinds[] = {"values", "linspace", "uniform", "normal", "log_uniform"};
    int given = 0;
    for (const char* k : kinds) given += r.has(k) ? 1 : 0;
    if (given == 0) r.finish("a sweep parameter (one of values, linspace, uniform, normal, log_uniform)");
    if (given != 1) item.fail("give exactly one of values, linspace, uniform, normal, log_uniform (got " + std::to_string(given) + ")");
    if (const auto v = r.get("values")) {
        p.kind = ParameterKind::kValues;
        if (!v->is_sequence() || v->node().size() == 0) v->fail("expected a non-empty list of values, got " + v->describe());
        for (const Field& e : v->items()) p.values.push_back(e.node());
    } else if (const auto l = r.get("linspace")) {
        p.kind = ParameterKind::kLinspace;
        if (!l->is_sequence() || l->node().size() != 3) l->fail("expected [from, to, count], got " + l->describe());
        const std::vector<Field> e = l->items();
        p.a = e[0].number();
        p.b = e[1].number();
        p.count = static_cast<int>(e[2].integer(2, 100000));
    } else if (const auto u = r.get("uniform")) {
        p.kind = ParameterKind::kUniform;
        std::tie(p.a, p.b) = range(*u, false);
    } else if (const auto n = r.get("normal")) {
        p.kind = ParameterKind::kNormal;
        const std::vector<double> ms = n->numbers(2);
        if (!(ms[1] > 0)) n->fail("expected [mean, standard deviation > 0], got standard deviation " + format_number(ms[1]));
        p.a = ms[0];
        p.b = ms[1];
    } else if (const auto g = r.get("log_uniform")) {
        p.kind = ParameterKind::kLogUniform;
        std::tie(p.a, p.b) = range(*g, true);
    }
    r.finish("a sweep parameter");
    return p;
}

bool check_name(const std::string& name) {
    return !name.empty() && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
    });
}

}  // namespace

const char* kind_name(ParameterKind k) {
    switch (k) {
        case ParameterKind::kValues: return "values";
        case ParameterKind::kLinspace: return "linspace";
        case ParameterKind::kUniform: return "uniform";
        case ParameterKind::kNormal: return "normal";
        case ParameterKind::kLogUniform: return "log_uniform";
    }
    return "?";
}

bool Sweep::has_random() const {
    return std::any_of(parameters.begin(), parameters.end(), [](const Parameter& p) { return is_random(p.kind); });
}

int Sweep::grid_points() const {
    long n = 1;
    for (const Parameter& p : parameters)
        if (!is_random(p.kind)) n *= p.grid_size();
    return static_cast<int>(n);
}

Sweep load_sweep_text(const std::string& text, const std::string& display_name) {
    Sweep s;
    s.file = display_name;
    s.text = text;
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw scenario::ScenarioError(scenario::location(display_name, e.mark) + "YAML syntax: " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) throw scenario::ScenarioError(display_name + ": empty sweep file");
    const Field top(root, "", &s.file);
    if (!root.IsMap())
        throw scenario::ScenarioError(scenario::location(display_name, root.Mark()) + "expected a map of sweep fields, got " +
                                      top.describe());
    MapReader r(top);
    s.name = fs::path(display_name).stem().string();
    if (const auto n = r.get("name")) s.name = n->string();
    if (!check_name(s.name)) {
        const Field at = r.has("name") ? *r.get("name") : top;
        at.fail("'" + s.name + "' is not a valid sweep name (letters, digits, '_', '-', '.')");
    }
    if (const auto d = r.get("description")) s.description = d->string();
    const Field base = r.require("base");
    fs::path bp(base.string());
    if (bp.is_relative()) bp = fs::path(display_name).parent_path() / bp;
    std::error_code ec;
    if (!fs::is_regular_file(bp, ec)) base.fail("no scenario file " + bp.string() + " (a path relative to the sweep file)");
    s.base = bp.lexically_normal().string();
    if (const auto f = r.get("seed")) s.seed = static_cast<uint64_t>(f->integer(0, int64_t{1} << 53));
    if (const auto f = r.get("samples")) s.samples = static_cast<int>(f->integer(1, kMaxRuns));
    if (const auto f = r.get("set")) {
        MapReader m(*f);
        for (auto it = f->node().begin(); it != f->node().end(); ++it) {
            const std::string key = it->first.Scalar();
            const Field v = *m.get(key);
            check_path(Field(it->first, f->path() + "." + key, &s.file), key);
            if (parse_path(key).back().every() || key.find("[*]") != std::string::npos)
                Field(it->first, f->path() + "." + key, &s.file).fail("set: takes concrete paths, not [*]");
            s.set.push_back({key, v.node(), static_cast<int>(it->first.Mark().line) + 1});
        }
    }
    const Field params = r.require("parameters");
    if (!params.is_sequence() || params.node().size() == 0) params.fail("expected a non-empty list of parameters, got " + params.describe());
    for (const Field& item : params.items()) s.parameters.push_back(read_parameter(item));
    for (size_t i = 0; i < s.parameters.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (s.parameters[i].path == s.parameters[j].path)
                params.items()[i].fail("'" + s.parameters[i].path + "' is varied twice (also at line " +
                                       std::to_string(s.parameters[j].line) + ")");
    if (r.has("samples") && s.samples > 1 && !s.has_random())
        r.get("samples")->fail("samples > 1 needs a random parameter (uniform, normal, log_uniform); grids are run once per point");
    if (const auto e = r.get("expect")) {
        if (!e->is_map()) e->fail("expected a map metric -> bound (as a scenario's expect:), got " + e->describe());
        s.expect = e->node();
        s.expect_line = static_cast<int>(e->mark().line) + 1;
    }
    if (const auto k = r.get("keep_logs")) s.keep_logs = k->boolean();
    if (const auto t = r.get("timeout_s")) s.timeout_s = t->positive();
    r.finish("a sweep");
    long grid = 1;
    for (const Parameter& p : s.parameters) {
        if (is_random(p.kind)) continue;
        grid *= p.grid_size();
        if (grid > kMaxRuns) break;
    }
    if (grid * s.samples > kMaxRuns)
        params.fail("the sweep has more than " + std::to_string(kMaxRuns) + " runs (" + std::to_string(grid) +
                    " grid points x " + std::to_string(s.samples) + " samples)");
    return s;
}

Sweep load_sweep(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw scenario::ScenarioError(path + ": cannot open the sweep file");
    std::ostringstream text;
    text << in.rdbuf();
    return load_sweep_text(text.str(), path);
}

}  // namespace tauq::sweep
