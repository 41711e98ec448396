// `tauq sweep report`: see sweep_report.hpp.
#include "host/cli/sweep_report.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "host/cli/child_runs.hpp"
#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/plot_tool.hpp"
#include "host/report/report_page.hpp"
#include "host/scenario/expectations.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/json.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"
#include "host/sweep/sweep_dir.hpp"
#include "host/sweep/wilson.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;
using report::html_escape;
using sil::json_number;
using sil::json_quote;

constexpr double kPlotTimeoutS = 600;

struct ReportOptions {
    std::string dir, out, python, metric;
    int worst = 10;
};

// A metric as the report shows it, one number per run: the worst entry of a
// per-joint metric (the largest, or the smallest for a `min:` bound).
struct MetricColumn {
    std::string name;
    bool lower_is_worse = false;  // a min: bound
    bool bounded = false;         // named in the runs' expect:
    std::vector<double> bound;    // the bound's value(s) (max: hi, min: lo), for the figures
};

struct Row {
    long index = 0;
    std::string verdict, error, run_file, group;
    std::vector<std::string> failures;
    std::vector<double> metrics;  // per MetricColumn, NaN: not measured
    double run_wall_s = NAN, max_rss_kb = NAN;
};

struct Group {
    std::string label;
    std::vector<size_t> rows;
    long pass = 0;
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

double worst_entry(const std::vector<double>& v, bool lower_is_worse) {
    double w = NAN;
    for (double x : v) {
        if (!std::isfinite(x)) continue;
        if (!std::isfinite(w) || (lower_is_worse ? x < w : x > w)) w = x;
    }
    return w;
}

std::string unquote(const std::string& json) {
    if (json.size() >= 2 && json.front() == '"') {
        try {
            return sil::parse_json(json, "value").string;
        } catch (const std::exception&) {
        }
    }
    return json;
}

std::string percent(double p) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * p);
    return buf;
}

std::string num(double v) {
    if (!std::isfinite(v)) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string median_and_worst(const std::vector<double>& v, bool lower_is_worse, double* median, double* worst) {
    std::vector<double> f;
    for (double x : v)
        if (std::isfinite(x)) f.push_back(x);
    *median = *worst = NAN;
    if (f.empty()) return "";
    std::sort(f.begin(), f.end());
    *median = f.size() % 2 ? f[f.size() / 2] : 0.5 * (f[f.size() / 2 - 1] + f[f.size() / 2]);
    *worst = lower_is_worse ? f.front() : f.back();
    return "";
}

void report(const ReportOptions& o) {
    sweep::SweepDir d;
    try {
        d = sweep::open_sweep_dir(o.dir);
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
    if (o.worst < 1) throw InputError("--worst: expected at least 1");
    const std::string out = o.out.empty() ? (fs::path(d.dir) / "report").string() : o.out;
    const std::string python = python_interpreter(o.python);

    // The metrics: every bound of the runs' expect: (the same in every run), then the joint errors.
    scenario::LoadOptions lo;
    lo.robots_dir = robots_dir();
    scenario::Scenario first;
    try {
        first = scenario::load_scenario(d.run_file(0), lo);
    } catch (const scenario::ScenarioError& e) {
        throw InputError(e.what());
    }
    std::vector<MetricColumn> metrics;
    const auto add_metric = [&](const std::string& name) -> MetricColumn& {
        for (MetricColumn& m : metrics)
            if (m.name == name) return m;
        MetricColumn m;
        m.name = name;
        metrics.push_back(m);
        return metrics.back();
    };
    for (const scenario::Expectation& e : first.expect) {
        if (e.kind != scenario::BoundKind::kMax && e.kind != scenario::BoundKind::kMin && e.kind != scenario::BoundKind::kBetween)
            continue;
        MetricColumn& m = add_metric(e.metric);
        m.bounded = true;
        m.lower_is_worse = e.kind == scenario::BoundKind::kMin;
        m.bound = e.kind == scenario::BoundKind::kMin ? e.lo : e.hi;
    }
    add_metric("rms_joint_error_rad");
    add_metric("max_joint_error_rad");
    if (!o.metric.empty() && std::none_of(metrics.begin(), metrics.end(), [&](const MetricColumn& m) { return m.name == o.metric; }))
        add_metric(o.metric);

    // The finished runs.
    std::vector<Row> rows;
    std::map<std::string, Group> groups;
    std::vector<std::string> group_order;
    long unfinished = 0;
    for (long i = 0; i < d.runs; ++i) {
        if (!d.finished(i)) {
            ++unfinished;
            continue;
        }
        const fs::path rd = d.result_dir(i);
        Row row;
        row.index = i;
        try {
            const sil::JsonValue r = sil::parse_json(read_text(rd / "result.json"), (rd / "result.json").string());
            const auto str = [&](const char* k) { const sil::JsonValue* v = r.find(k); return v ? v->string : std::string(); };
            row.verdict = str("verdict");
            row.error = str("error");
            row.run_file = str("run_file");
            if (const sil::JsonValue* f = r.find("failures"))
                for (const sil::JsonValue& x : f->items) row.failures.push_back(x.string);
            if (const sil::JsonValue* w = r.find("run_wall_s")) row.run_wall_s = w->number;
            if (const sil::JsonValue* m = r.find("max_rss_kb")) row.max_rss_kb = m->number;
        } catch (const std::exception& e) {
            throw InputError(std::string(e.what()));
        }
        row.metrics.assign(metrics.size(), NAN);
        std::error_code ec;
        if (fs::is_regular_file(rd / "metrics.json", ec)) {
            const scenario::Metrics m = sil::to_expectation_metrics(sil::read_metrics_json((rd / "metrics.json").string()));
            for (size_t k = 0; k < metrics.size(); ++k) {
                const auto it = m.values.find(metrics[k].name);
                if (it != m.values.end()) row.metrics[k] = worst_entry(it->second, metrics[k].lower_is_worse);
            }
        }
        for (size_t c = 0; c < d.columns.size(); ++c)
            if (d.column_grid[c]) row.group += (row.group.empty() ? "" : ", ") + d.columns[c] + " = " + unquote(d.values[static_cast<size_t>(i)][c]);
        if (row.group.empty()) row.group = "all runs";
        if (!groups.count(row.group)) group_order.push_back(row.group);
        Group& g = groups[row.group];
        g.label = row.group;
        g.rows.push_back(rows.size());
        g.pass += row.verdict == "pass" ? 1 : 0;
        rows.push_back(row);
    }
    if (rows.empty()) throw InputError(d.dir + ": no finished runs yet (tauq sweep run ...)");
    long pass = 0, fail = 0, error = 0;
    for (const Row& r : rows) (r.verdict == "pass" ? pass : r.verdict == "fail" ? fail : error)++;
    const long n = static_cast<long>(rows.size());
    const auto ci = sweep::wilson_interval(pass, n);

    // Worst runs: errors first, then by the chosen metric (default: the first bounded one).
    size_t key = 0;
    for (size_t k = 0; k < metrics.size(); ++k)
        if (o.metric.empty() ? metrics[k].bounded : metrics[k].name == o.metric) {
            key = k;
            break;
        }
    std::vector<size_t> order(rows.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    const MetricColumn& km = metrics[key];
    const auto badness = [&](const Row& r) {
        const double v = r.metrics[key];
        if (r.verdict == "error" || !std::isfinite(v)) return HUGE_VAL;
        return km.lower_is_worse ? -v : v;
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return badness(rows[a]) > badness(rows[b]); });
    order.resize(std::min(order.size(), static_cast<size_t>(o.worst)));

    ScratchDir scratch(out);
    const fs::path tmp(scratch.path());
    fs::create_directories(tmp / "figures");

    // table.csv
    std::string csv = "index,verdict,group";
    for (const std::string& c : d.columns) csv += "," + csv_field(c);
    for (const MetricColumn& m : metrics) csv += "," + m.name;
    csv += "\n";
    for (const Row& r : rows) {
        csv += std::to_string(r.index) + "," + r.verdict + "," + csv_field(r.group);
        for (size_t c = 0; c < d.columns.size(); ++c) csv += "," + csv_field(unquote(d.values[static_cast<size_t>(r.index)][c]));
        for (double v : r.metrics) csv += "," + (std::isfinite(v) ? sil::json_number(v) : std::string());
        csv += "\n";
    }
    sil::write_file_atomic((tmp / "table.csv").string(), csv);

    // The figures: each metric against each parameter that varies as a number.
    std::string spec;
    for (const MetricColumn& m : metrics) {
        spec += m.name + "\t" + (m.lower_is_worse ? "min" : "max");
        for (double b : m.bound) spec += "\t" + sil::json_number(b);
        spec += "\n";
    }
    sil::write_file_atomic((tmp / "metrics.tsv").string(), spec);
    const std::string script = (fs::path(plot_dir()) / "sweep_plot.py").string();
    ChildResult plotted;
    run_children({ChildJob{{python, script, (tmp / "table.csv").string(), (tmp / "metrics.tsv").string(),
                            (tmp / "figures").string(), d.name},
                           (tmp / "python.log").string()}},
                 1, kPlotTimeoutS, [&](size_t, const ChildResult& r) { plotted = r; });
    if (!plotted.started || plotted.exit_status != 0)
        throw std::runtime_error(script + " failed: " + (plotted.started ? read_text(tmp / "python.log") : plotted.error));
    fs::remove(tmp / "python.log");
    fs::remove(tmp / "metrics.tsv");
    std::vector<std::string> figures;
    for (const fs::directory_entry& e : fs::directory_iterator(tmp / "figures")) figures.push_back("figures/" + e.path().filename().string());
    std::sort(figures.begin(), figures.end());

    // summary.json
    std::string j = "{\n  \"sweep\": " + json_quote(d.name) + ",\n  \"dir\": " +
                    json_quote(fs::absolute(d.dir).lexically_normal().string()) + ",\n  \"runs\": " + std::to_string(d.runs) +
                    ",\n  \"finished\": " + std::to_string(n) + ",\n  \"unfinished\": " + std::to_string(unfinished) +
                    ",\n  \"pass\": " + std::to_string(pass) + ",\n  \"fail\": " + std::to_string(fail) + ",\n  \"error\": " +
                    std::to_string(error) + ",\n  \"pass_rate\": " + json_number(static_cast<double>(pass) / n) +
                    ",\n  \"pass_rate_wilson95\": [" + json_number(ci.first) + ", " + json_number(ci.second) + "],\n";
    double rss = 0, wall = 0;
    for (const Row& r : rows) {
        if (std::isfinite(r.max_rss_kb)) rss = std::max(rss, r.max_rss_kb);
        if (std::isfinite(r.run_wall_s)) wall += r.run_wall_s;
    }
    j += "  \"max_rss_kb\": " + json_number(rss) + ",\n  \"sum_run_wall_s\": " + json_number(wall) + ",\n";
    j += "  \"groups\": [\n";
    for (size_t gi = 0; gi < group_order.size(); ++gi) {
        const Group& g = groups[group_order[gi]];
        const long gn = static_cast<long>(g.rows.size());
        const auto gci = sweep::wilson_interval(g.pass, gn);
        j += "    {\"label\": " + json_quote(g.label) + ", \"runs\": " + std::to_string(gn) + ", \"pass\": " +
             std::to_string(g.pass) + ", \"pass_rate\": " + json_number(static_cast<double>(g.pass) / gn) +
             ", \"pass_rate_wilson95\": [" + json_number(gci.first) + ", " + json_number(gci.second) + "], \"metrics\": {";
        for (size_t k = 0; k < metrics.size(); ++k) {
            std::vector<double> v;
            for (size_t r : g.rows) v.push_back(rows[r].metrics[k]);
            double med = 0, worst = 0;
            median_and_worst(v, metrics[k].lower_is_worse, &med, &worst);
            j += std::string(k ? ", " : "") + json_quote(metrics[k].name) + ": {\"median\": " + json_number(med) +
                 ", \"worst\": " + json_number(worst) + "}";
        }
        j += gi + 1 < group_order.size() ? "}},\n" : "}}\n";
    }
    j += "  ],\n  \"worst_by\": " + json_quote(km.name) + ",\n  \"worst\": [\n";
    for (size_t k = 0; k < order.size(); ++k) {
        const Row& r = rows[order[k]];
        j += "    {\"index\": " + std::to_string(r.index) + ", \"run_file\": " + json_quote(r.run_file) + ", \"verdict\": " +
             json_quote(r.verdict) + ", \"group\": " + json_quote(r.group) + ", " + json_quote(km.name) + ": " +
             json_number(r.metrics[key]) + ", \"error\": " + json_quote(r.error) + ", \"failures\": [";
        for (size_t f = 0; f < r.failures.size(); ++f) j += (f ? ", " : "") + json_quote(r.failures[f]);
        j += k + 1 < order.size() ? "]},\n" : "]}\n";
    }
    j += "  ]\n}\n";
    sil::write_file_atomic((tmp / "summary.json").string(), j);

    // index.html
    std::string h = report::html_head("tauq sweep " + d.name, 640);
    h += "<h1>tauq sweep " + html_escape(d.name) + "</h1>\n<p><code>" + html_escape(fs::absolute(d.dir).lexically_normal().string()) +
         "</code>: " + std::to_string(n) + " of " + std::to_string(d.runs) + " runs finished; " + std::to_string(pass) +
         " pass, " + std::to_string(fail) + " fail, " + std::to_string(error) + " error. Pass rate " +
         percent(static_cast<double>(pass) / n) + " (95 % Wilson interval " + percent(ci.first) + " – " + percent(ci.second) +
         "). Per-joint metrics show the worst joint. Units: SI. <a href=\"summary.json\">summary.json</a>, "
         "<a href=\"table.csv\">table.csv</a>.</p>\n";
    h += "<h2>Pass rate per grid point</h2>\n<table>\n<tr><th>grid point</th><th>runs</th><th>pass</th><th>pass rate</th><th>95 % interval</th>";
    for (const MetricColumn& m : metrics) h += "<th>" + html_escape(m.name) + "<br>median / worst</th>";
    h += "</tr>\n";
    for (const std::string& label : group_order) {
        const Group& g = groups[label];
        const long gn = static_cast<long>(g.rows.size());
        const auto gci = sweep::wilson_interval(g.pass, gn);
        h += "<tr><td>" + html_escape(label) + "</td><td class=\"n\">" + std::to_string(gn) + "</td><td class=\"n\">" +
             std::to_string(g.pass) + "</td><td class=\"n\">" + percent(static_cast<double>(g.pass) / gn) + "</td><td class=\"n\">" +
             percent(gci.first) + " – " + percent(gci.second) + "</td>";
        for (size_t k = 0; k < metrics.size(); ++k) {
            std::vector<double> v;
            for (size_t r : g.rows) v.push_back(rows[r].metrics[k]);
            double med = 0, worst = 0;
            median_and_worst(v, metrics[k].lower_is_worse, &med, &worst);
            h += "<td class=\"n\">" + num(med) + " / " + num(worst) + "</td>";
        }
        h += "</tr>\n";
    }
    h += "</table>\n<h2>Worst runs by " + html_escape(km.name) + "</h2>\n<p>Rerun one with <code>tauq sil RUN_FILE</code>.</p>\n"
         "<table>\n<tr><th>run</th><th>grid point</th><th>verdict</th><th>" + html_escape(km.name) + "</th><th>why</th><th>run file</th></tr>\n";
    for (size_t k : order) {
        const Row& r = rows[k];
        std::string why = r.error;
        for (const std::string& f : r.failures) why += (why.empty() ? "" : "; ") + f;
        h += "<tr><td class=\"n\">" + std::to_string(r.index) + "</td><td>" + html_escape(r.group) + "</td><td class=\"" +
             html_escape(r.verdict) + "\">" + html_escape(r.verdict) + "</td><td class=\"n\">" + num(r.metrics[key]) + "</td><td>" +
             html_escape(why) + "</td><td><a href=\"" + html_escape(r.run_file) + "\">" + html_escape(fs::path(r.run_file).filename().string()) +
             "</a></td></tr>\n";
    }
    h += "</table>\n<h2>Each metric against each parameter</h2>\n" + report::figure_grid(figures) + "</body>\n</html>\n";
    sil::write_file_atomic((tmp / "index.html").string(), h);

    // Into place: the old report goes, the new one comes in whole.
    std::error_code ec;
    fs::remove_all(out, ec);
    fs::rename(tmp, out, ec);
    if (ec) throw std::runtime_error("cannot move the report into " + out + ": " + ec.message());
    fs::create_directories(tmp, ec);  // for the ScratchDir guard to remove
    std::cout << d.name << ": " << n << " of " << d.runs << " runs finished, pass rate " << percent(static_cast<double>(pass) / n)
              << " (95 % Wilson " << percent(ci.first) << " – " << percent(ci.second) << "); " << out << "/index.html\n";
}

}  // namespace

void add_sweep_report_command(CLI::App& sweep) {
    auto o = std::make_shared<ReportOptions>();
    CLI::App* r = sweep.add_subcommand("report", "pass rate with its 95 % Wilson interval, the worst runs, each metric against "
                                                 "each parameter: OUT/summary.json, table.csv, figures/, index.html");
    r->add_option("dir", o->dir, "planned sweep directory")->required();
    r->add_option("-o,--out", o->out, "report directory (default: DIR/report; replaced whole)");
    r->add_option("--worst", o->worst, "how many worst runs to list")->default_val(10);
    r->add_option("--metric", o->metric, "rank the worst runs by this metric (default: the first bound of expect:)");
    r->add_option("--python", o->python, "Python interpreter with matplotlib (default: $TAUQ_PYTHON, else /usr/bin/python3)");
    r->callback([o] { report(*o); });
}

}  // namespace tauq::cli
