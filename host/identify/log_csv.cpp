// Identification logs: see log_csv.hpp.
#include "host/identify/log_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

namespace tauq::identify {
namespace {

// Splits one CSV line at commas (no quoting: the logs hold numbers and words).
void split(const std::string& line, std::vector<std::string>& out) {
    out.clear();
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
        while (!f.empty() && f.front() == ' ') f.erase(f.begin());
        out.push_back(f);
        if (comma == std::string::npos) return;
        start = comma + 1;
    }
}

}  // namespace

Log read_log(const std::string& path, int dof) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty file (expected a header row)");
    std::vector<std::string> header, fields;
    split(line, header);
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < header.size(); ++i) index.emplace(header[i], i);
    const auto column = [&](const std::string& name) {
        const auto it = index.find(name);
        if (it == index.end())
            throw std::runtime_error(path + ":1: no column '" + name + "' (a log needs t, q1..q" + std::to_string(dof) +
                                     ", tau1..tau" + std::to_string(dof) + ")");
        return it->second;
    };
    const std::size_t ct = column("t");
    std::vector<std::size_t> cq, ctau;
    for (int j = 1; j <= dof; ++j) {
        cq.push_back(column("q" + std::to_string(j)));
        ctau.push_back(column("tau" + std::to_string(j)));
    }
    if (index.count("q" + std::to_string(dof + 1)) != 0)
        throw std::runtime_error(path + ":1: column 'q" + std::to_string(dof + 1) + "': the log has more joints than the robot's " +
                                 std::to_string(dof));
    const auto st = index.find("state");
    Log log;
    log.file = path;
    log.dof = dof;
    bool started = false, ended = false;
    std::size_t line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line == "\r") continue;
        split(line, fields);
        if (fields.size() != header.size())
            throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                                     " fields, the header has " + std::to_string(header.size()));
        if (st != index.end()) {
            const bool run = fields[st->second] == "run";
            if (!run) {
                if (started) ended = true;
                continue;
            }
            if (ended) break;  // a second block of run rows: the first one is the log
            started = true;
        }
        const auto number = [&](std::size_t c) {
            const std::string& f = fields[c];
            char* end = nullptr;
            const double v = std::strtod(f.c_str(), &end);
            if (f.empty() || end != f.c_str() + f.size() || !std::isfinite(v))
                throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column '" + header[c] + "': '" + f +
                                         "' is not a finite number");
            return v;
        };
        log.t.push_back(number(ct));
        for (int j = 0; j < dof; ++j) log.q.push_back(number(cq[static_cast<size_t>(j)]));
        for (int j = 0; j < dof; ++j) log.tau.push_back(number(ctau[static_cast<size_t>(j)]));
    }
    if (log.t.empty())
        throw std::runtime_error(path + ": no data rows" + std::string(st != index.end() ? " in state 'run'" : ""));
    return log;
}

}  // namespace tauq::identify
