// A planned sweep's directory: see sweep_dir.hpp.
#include "host/sweep/sweep_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "host/sil/json.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::sweep {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A run that died by SIGKILL stays a zombie until someone reaps it (in a
// container, PID 1 may never do so): kill(pid, 0) still succeeds on it.
bool process_alive(pid_t pid) {
    if (kill(pid, 0) != 0 && errno != EPERM) return false;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
    const size_t close = line.rfind(')');       // "pid (comm) state ..."
    return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

// The value as the manifest wrote it (number or quoted string).
std::string json_text(const sil::JsonValue& v) {
    if (v.kind == sil::JsonValue::Kind::kNumber) return number_text(v.number);
    if (v.kind == sil::JsonValue::Kind::kString) return sil::json_quote(v.string);
    return "null";
}

std::string host_name() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "host";
    return buf;
}

}  // namespace

std::string SweepDir::run_file(long i) const { return (fs::path(dir) / "runs" / (std::to_string(i) + ".yaml")).string(); }
std::string SweepDir::results_dir() const { return (fs::path(dir) / "results").string(); }
std::string SweepDir::result_dir(long i) const { return (fs::path(dir) / "results" / std::to_string(i)).string(); }
std::string SweepDir::log_file(long i) const { return (fs::path(dir) / "logs" / (std::to_string(i) + ".out")).string(); }

bool SweepDir::finished(long i) const {
    std::error_code ec;
    return fs::is_regular_file(fs::path(result_dir(i)) / "result.json", ec);
}

std::vector<long> SweepDir::unfinished() const {
    std::vector<long> out;
    for (long i = 0; i < runs; ++i)
        if (!finished(i)) out.push_back(i);
    return out;
}

SweepDir open_sweep_dir(const std::string& dir) {
    const std::string path = (fs::path(dir) / "manifest.json").string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw std::runtime_error(dir + " is not a planned sweep (no manifest.json; run `tauq sweep plan SWEEP.yaml -o " +
                                 dir + "` first)");
    const sil::JsonValue m = sil::parse_json(read_text(path), path);
    SweepDir d;
    d.dir = dir;
    const auto need = [&](const char* key) {
        const sil::JsonValue* v = m.find(key);
        if (v == nullptr) throw std::runtime_error(path + ": no \"" + key + "\"");
        return v;
    };
    d.name = need("sweep")->string;
    d.runs = static_cast<long>(need("runs")->number);
    d.keep_logs = need("keep_logs")->boolean;
    d.timeout_s = need("timeout_s")->number;
    for (const sil::JsonValue& c : need("columns")->items) d.columns.push_back(c.string);
    for (const sil::JsonValue& c : need("column_grid")->items) d.column_grid.push_back(c.boolean);
    for (const sil::JsonValue& row : need("values")->items) {
        std::vector<std::string> r;
        for (const sil::JsonValue& v : row.items) r.push_back(json_text(v));
        d.values.push_back(r);
    }
    if (static_cast<long>(d.values.size()) != d.runs) throw std::runtime_error(path + ": \"values\" does not have one row per run");
    return d;
}

bool write_plan(const Plan& plan, const std::string& dir) {
    const std::string manifest = manifest_json(plan);
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        const fs::path existing = fs::path(dir) / "manifest.json";
        if (fs::is_regular_file(existing, ec) && read_text(existing.string()) == manifest) return false;
        throw std::runtime_error(dir + " exists and holds " +
                                 (fs::is_regular_file(existing, ec) ? "another plan (a different sweep file or seed)"
                                                                    : "something else than a plan") +
                                 "; give a new directory or remove it");
    }
    const fs::path target = fs::absolute(dir).lexically_normal();
    fs::create_directories(target.parent_path(), ec);
    const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".plan-" + std::to_string(getpid()));
    fs::remove_all(tmp, ec);
    try {
        fs::create_directories(tmp / "runs");
        fs::create_directories(tmp / "results");
        fs::create_directories(tmp / "logs");
        std::string indices;
        for (const PlannedRun& r : plan.runs) {
            sil::write_file_atomic((tmp / "runs" / (std::to_string(r.index) + ".yaml")).string(), r.yaml);
            indices += std::to_string(r.index) + "\n";
        }
        sil::write_file_atomic((tmp / "indices.txt").string(), indices);
        sil::write_file_atomic((tmp / "manifest.json").string(), manifest);
        fs::rename(tmp, target);
    } catch (const std::exception& e) {
        fs::remove_all(tmp, ec);
        throw std::runtime_error(std::string("cannot write the plan: ") + e.what());
    }
    return true;
}

std::string temporary_result_dir(const SweepDir& d, long i) {
    return (fs::path(d.results_dir()) / (".tmp-" + std::to_string(i) + "-" + host_name() + "-" + std::to_string(getpid())))
        .string();
}

int remove_stale_temporaries(const SweepDir& d) {
    int n = 0;
    std::error_code ec;
    const std::string mine = "-" + host_name() + "-";
    for (const fs::directory_entry& e : fs::directory_iterator(d.results_dir(), ec)) {
        const std::string name = e.path().filename().string();
        const size_t at = name.rfind(mine);
        if (name.rfind(".tmp-", 0) != 0 || at == std::string::npos) continue;  // another host's: not ours to judge
        const pid_t pid = static_cast<pid_t>(std::atol(name.c_str() + at + mine.size()));
        if (pid > 0 && process_alive(pid)) continue;  // still running
        fs::remove_all(e.path(), ec);
        ++n;
    }
    return n;
}

}  // namespace tauq::sweep
