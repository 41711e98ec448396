// Reading a SIL run directory back: see run_record.hpp.
#include "host/report/run_record.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "host/sil/json.hpp"

namespace tauq::report {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RunReadError(path.string() + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string metrics_string(const sil::JsonValue& root, const std::string& key, const std::string& file) {
    const sil::JsonValue* v = root.find(key);
    if (v == nullptr) throw RunReadError(file + ": field '" + key + "': missing");
    if (v->kind != sil::JsonValue::Kind::kString) throw RunReadError(file + ": field '" + key + "': not a string");
    return v->string;
}

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

// strtod on the whole field; "nan" (any case) is NaN.
bool parse_double(const std::string& s, double& v) {
    if (s.empty()) return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && errno != ERANGE;
}

int count_joints(const std::map<std::string, size_t>& columns) {
    int n = 0;
    while (columns.count("q" + std::to_string(n + 1)) != 0) ++n;
    return n;
}

}  // namespace

std::vector<std::string> required_columns(int dof) {
    std::vector<std::string> cols{"t"};
    for (const char* name : {"q", "qd", "q_des", "qd_des", "tau"})
        for (int i = 1; i <= dof; ++i) cols.push_back(name + std::to_string(i));
    for (const char* name : {"x", "y", "z", "x_des", "y_des", "z_des", "e_norm", "state"}) cols.emplace_back(name);
    return cols;
}

RunRecord read_run(const std::string& dir, size_t min_records) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw RunReadError(dir + ": no such directory");
    if (!fs::is_directory(dir, ec)) throw RunReadError(dir + ": not a directory (expected the output of tauq sil -o DIR)");
    const fs::path log_path = fs::path(dir) / "log.csv";
    const fs::path metrics_path = fs::path(dir) / "metrics.json";
    for (const fs::path& p : {log_path, metrics_path})
        if (!fs::is_regular_file(p, ec)) throw RunReadError(p.string() + ": missing (run tauq sil -o " + dir + " first)");

    RunRecord r;
    r.dir = dir;
    {
        const std::string file = metrics_path.string();
        sil::JsonValue root;
        try {
            root = sil::parse_json(read_text(metrics_path), file);
        } catch (const std::runtime_error& e) {
            throw RunReadError(e.what());
        }
        if (root.kind != sil::JsonValue::Kind::kObject) throw RunReadError(file + ": not a JSON object");
        r.scenario = metrics_string(root, "scenario", file);
        r.robot = metrics_string(root, "robot", file);
        r.controller = metrics_string(root, "controller", file);
        const sil::JsonValue* s = root.find("scalar");
        r.scalar = s != nullptr && s->kind == sil::JsonValue::Kind::kString ? s->string : "";
    }

    const std::string file = log_path.string();
    std::ifstream in(log_path);
    if (!in) throw RunReadError(file + ": cannot open");
    std::string line;
    if (!std::getline(in, line) || line.empty()) throw RunReadError(file + ": empty (no header, no records)");
    const std::vector<std::string> header = split_fields(line);
    std::map<std::string, size_t> col;
    for (size_t c = 0; c < header.size(); ++c) {
        if (!col.emplace(header[c], c).second) throw RunReadError(file + ":1: column '" + header[c] + "' appears twice");
    }
    r.dof = count_joints(col);
    if (r.dof < 1 || r.dof > 7)
        throw RunReadError(file + ":1: column 'q1': missing (the header must have q1..qN for 1..7 joints)");
    if (col.count("q8") != 0) throw RunReadError(file + ":1: more than 7 joints (q8)");
    for (const std::string& c : required_columns(r.dof))
        if (col.count(c) == 0) throw RunReadError(file + ":1: column '" + c + "': missing (see docs/metrics.md)");

    const size_t n = static_cast<size_t>(r.dof);
    const size_t state_col = col.at("state");
    std::vector<double> v(header.size());
    size_t line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) throw RunReadError(file + ":" + std::to_string(line_no) + ": empty line");
        const std::vector<std::string> f = split_fields(line);
        if (f.size() != header.size())
            throw RunReadError(file + ":" + std::to_string(line_no) + ": " + std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(header.size()));
        for (size_t c = 0; c < f.size(); ++c) {
            if (c == state_col) continue;
            if (!parse_double(f[c], v[c]))
                throw RunReadError(file + ":" + std::to_string(line_no) + ": column '" + header[c] + "': '" + f[c] +
                                   "' is not a number");
        }
        const double t = v[col.at("t")];
        if (!std::isfinite(t)) throw RunReadError(file + ":" + std::to_string(line_no) + ": column 't': not finite");
        if (!r.t.empty() && t < r.t.back())
            throw RunReadError(file + ":" + std::to_string(line_no) + ": column 't': decreases (" + f[col.at("t")] + ")");
        r.t.push_back(t);
        const auto joints = [&](const char* name) {
            std::vector<double> out(n);
            for (size_t i = 0; i < n; ++i) out[i] = v[col.at(name + std::to_string(i + 1))];
            return out;
        };
        r.q.push_back(joints("q"));
        r.qd.push_back(joints("qd"));
        r.q_des.push_back(joints("q_des"));
        r.qd_des.push_back(joints("qd_des"));
        r.tau.push_back(joints("tau"));
        r.x.push_back({v[col.at("x")], v[col.at("y")], v[col.at("z")]});
        r.x_des.push_back({v[col.at("x_des")], v[col.at("y_des")], v[col.at("z_des")]});
        r.e_norm.push_back(v[col.at("e_norm")]);
        r.state.push_back(f[state_col]);
    }
    if (r.t.size() < min_records)
        throw RunReadError(file + ": " + std::to_string(r.t.size()) + " records, at least " + std::to_string(min_records) +
                           " needed" + (r.t.empty() ? " (the log is empty: only a header)" : ""));
    return r;
}

}  // namespace tauq::report
