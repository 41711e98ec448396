// `expect:` bounds: see expectations.hpp and docs/scenario-format.md.
#include "host/scenario/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host/scenario/metrics.hpp"

namespace tauq::scenario {
namespace {

std::string metric_list() {
    std::string list;
    for (const MetricInfo& m : metric_catalog()) list += (list.empty() ? "" : ", ") + std::string(m.name);
    return list;
}

// A max / min value: one number, or (per-joint metrics) one per joint.
std::vector<double> bound_values(const Field& f, const MetricInfo& m, int dof) {
    if (f.is_scalar()) return {f.number()};
    if (m.shape != MetricShape::kPerJoint) f.fail("expected a number (" + std::string(m.name) + " is one value)");
    return f.numbers(static_cast<size_t>(dof));
}

// between: [lo, hi], or (per-joint metrics) a list of dof such pairs.
void between(const Field& f, const MetricInfo& m, int dof, Expectation& e) {
    const std::vector<Field> items = f.items();
    const bool pairs = !items.empty() && items[0].is_sequence();
    if (!pairs) {
        const std::vector<double> v = f.numbers(2);
        e.lo = {v[0]};
        e.hi = {v[1]};
        if (v[0] > v[1])
            f.fail("expected [low, high] with low <= high, got [" + format_number(v[0]) + ", " + format_number(v[1]) +
                   "]");
        return;
    }
    if (m.shape != MetricShape::kPerJoint) f.fail("expected [low, high] (" + std::string(m.name) + " is one value)");
    if (items.size() != static_cast<size_t>(dof)) {
        f.fail("expected " + std::to_string(dof) + " [low, high] pairs (one per joint), got " +
               std::to_string(items.size()));
    }
    for (const Field& item : items) {
        const std::vector<double> v = item.numbers(2);
        if (v[0] > v[1]) item.fail("expected [low, high] with low <= high");
        e.lo.push_back(v[0]);
        e.hi.push_back(v[1]);
    }
}

void numeric_bound(const Field& f, const MetricInfo& m, int dof, Expectation& e) {
    MapReader r(f);
    const std::optional<Field> mx = r.get("max");
    const std::optional<Field> mn = r.get("min");
    const std::optional<Field> bt = r.get("between");
    r.finish("a bound (max, min, between)");
    if (bt && (mx || mn)) bt->fail("give between alone, or max and/or min");
    if (!mx && !mn && !bt) f.fail("expected a bound: {max: x}, {min: x} or {between: [a, b]}");
    if (bt) {
        e.kind = BoundKind::kBetween;
        between(*bt, m, dof, e);
        return;
    }
    if (mx) e.hi = bound_values(*mx, m, dof);
    if (mn) e.lo = bound_values(*mn, m, dof);
    e.kind = mx && mn ? BoundKind::kBetween : mx ? BoundKind::kMax : BoundKind::kMin;
    if (e.kind == BoundKind::kBetween) {
        // One of them may be a single number: spread it so the entries line up.
        const size_t n = std::max(e.lo.size(), e.hi.size());
        if (e.lo.size() == 1) e.lo.assign(n, e.lo[0]);
        if (e.hi.size() == 1) e.hi.assign(n, e.hi[0]);
        for (size_t i = 0; i < n; ++i) {
            if (e.lo[i] > e.hi[i])
                mn->fail("min " + format_number(e.lo[i]) + " is above max " + format_number(e.hi[i]));
        }
    }
}

void state_bound(const Field& f, Expectation& e) {
    e.kind = BoundKind::kEquals;
    if (f.is_scalar()) {
        e.state = f.one_of(final_states());
        return;
    }
    MapReader r(f);
    e.state = r.require("equals").one_of(final_states());
    r.finish("final_state");
}

void faults_bound(const Field& f, Expectation& e) {
    MapReader r(f);
    const std::optional<Field> inc = r.get("includes");
    const std::optional<Field> none = r.get("none");
    r.finish("faults");
    if (inc && none) none->fail("give either includes or none, not both");
    if (!inc && !none) f.fail("expected {includes: [codes]} or {none: true}");
    if (none) {
        if (!none->boolean()) none->fail("only 'none: true' means something; remove it to expect nothing");
        e.kind = BoundKind::kNone;
        return;
    }
    e.kind = BoundKind::kIncludes;
    const std::vector<Field> items = inc->items();
    if (items.empty()) inc->fail("expected at least one fault code (or use none: true)");
    for (const Field& c : items) e.codes.push_back(c.string());
}

bool within(const Expectation& e, size_t i, double v) {
    const auto at = [i](const std::vector<double>& b) { return b.size() == 1 ? b[0] : b[i]; };
    if (std::isnan(v)) return false;
    if (!e.hi.empty() && v > at(e.hi)) return false;
    if (!e.lo.empty() && v < at(e.lo)) return false;
    return true;
}

std::string bound_text(const Expectation& e, size_t i) {
    const auto at = [i](const std::vector<double>& b) { return b.size() == 1 ? b[0] : b[i]; };
    switch (e.kind) {
        case BoundKind::kMax: return "max " + format_number(at(e.hi));
        case BoundKind::kMin: return "min " + format_number(at(e.lo));
        default: return "between " + format_number(at(e.lo)) + " and " + format_number(at(e.hi));
    }
}

CheckResult result(bool pass, const std::string& text) { return {pass, (pass ? "PASS " : "FAIL ") + text}; }

void check_numbers(const Expectation& e, const Metrics& m, std::vector<CheckResult>& out) {
    const auto it = m.values.find(e.metric);
    if (it == m.values.end() || it->second.empty()) {
        out.push_back(result(false, e.metric + ": not measured (" + bound_text(e, 0) + ")"));
        return;
    }
    const std::vector<double>& v = it->second;
    const size_t bound_n = std::max(e.lo.size(), e.hi.size());
    if (bound_n > 1 && bound_n != v.size()) {
        out.push_back(result(false, e.metric + ": " + std::to_string(v.size()) + " values measured, the bound has " +
                                        std::to_string(bound_n)));
        return;
    }
    const MetricInfo* info = find_metric(e.metric);
    const bool per_joint = info != nullptr && info->shape == MetricShape::kPerJoint;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string label = per_joint ? e.metric + " q" + std::to_string(i + 1) : e.metric;
        out.push_back(result(within(e, i, v[i]), label + " = " + format_number(v[i]) + " (" + bound_text(e, i) + ")"));
    }
}

}  // namespace

std::vector<Expectation> read_expectations(const Field& f, int dof) {
    MapReader r(f);
    std::vector<Expectation> out;
    for (auto it = f.node().begin(); it != f.node().end(); ++it) {
        const std::string name = it->first.Scalar();
        const MetricInfo* m = find_metric(name);
        if (m == nullptr) {
            Field(it->first, "expect." + name, &f.file()).fail("unknown metric (metrics: " + metric_list() + ")");
        }
        const Field value = *r.get(name);
        Expectation e;
        e.metric = name;
        e.line = it->first.Mark().line + 1;
        e.column = it->first.Mark().column + 1;
        switch (m->shape) {
            case MetricShape::kState: state_bound(value, e); break;
            case MetricShape::kFaultList: faults_bound(value, e); break;
            default: numeric_bound(value, *m, dof, e); break;
        }
        out.push_back(e);
    }
    r.finish("expect");
    return out;
}

std::vector<CheckResult> evaluate(const std::vector<Expectation>& expect, const Metrics& m) {
    std::vector<CheckResult> out;
    for (const Expectation& e : expect) {
        switch (e.kind) {
            case BoundKind::kEquals:
                out.push_back(result(m.final_state == e.state,
                                     "final_state = " + (m.final_state.empty() ? "(none)" : m.final_state) +
                                         " (expected " + e.state + ")"));
                break;
            case BoundKind::kNone: {
                std::string latched;
                for (const std::string& c : m.faults) latched += (latched.empty() ? "" : ", ") + c;
                out.push_back(
                    result(m.faults.empty(), "faults: " + (latched.empty() ? "none" : latched) + " (expected none)"));
                break;
            }
            case BoundKind::kIncludes:
                for (const std::string& c : e.codes) {
                    const bool found = std::find(m.faults.begin(), m.faults.end(), c) != m.faults.end();
                    out.push_back(result(found, "faults " + std::string(found ? "include " : "lack ") + c));
                }
                break;
            default: check_numbers(e, m, out); break;
        }
    }
    return out;
}

bool all_pass(const std::vector<CheckResult>& results) {
    return std::all_of(results.begin(), results.end(), [](const CheckResult& r) { return r.pass; });
}

}  // namespace tauq::scenario
