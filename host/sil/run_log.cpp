// The SIL run log and its CSV: see run_log.hpp.
#include "host/sil/run_log.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace tauq::sil {
namespace {

// printf's %.9g, by std::to_chars (the same text: general format, 9
// significant digits), several times faster than snprintf: writing log.csv
// had taken longer than the run it records.
void append_double(std::string& out, double v) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
    out.append(buf, r.ptr);
}

void append_int(std::string& out, long long v) {
    char buf[24];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

void append_header(std::string& out, int dof) {
    out += "t";
    for (const char* name : {"q", "qd", "q_des", "qd_des", "tau", "tau_raw"}) {
        for (int i = 1; i <= dof; ++i) out += "," + std::string(name) + std::to_string(i);
    }
    out += ",x,y,z,x_des,y_des,z_des,e_norm,state,fault\n";
}

void append_row(std::string& out, const TickRecord& r) {
    append_double(out, r.t);
    for (const std::vector<double>* v : {&r.q, &r.qd, &r.q_des, &r.qd_des, &r.tau}) {
        for (double x : *v) {
            out += ',';
            append_double(out, x);
        }
    }
    for (int32_t raw : r.tau_raw) {
        out += ',';
        append_int(out, raw);
    }
    for (const double* v : {r.x, r.x_des}) {
        for (int a = 0; a < 3; ++a) {
            out += ',';
            append_double(out, v[a]);
        }
    }
    out += ',';
    append_double(out, r.e_norm);
    out += ',';
    out += r.state;
    out += ',';
    append_int(out, r.fault);
    out += '\n';
}

}  // namespace

RunLog::RunLog(int dof) : dof_(dof) {
    if (dof < 1) throw std::invalid_argument("RunLog: dof must be at least 1, got " + std::to_string(dof));
}

void RunLog::check(const TickRecord& r) const {
    const size_t n = static_cast<size_t>(dof_);
    const bool sizes_ok = r.q.size() == n && r.qd.size() == n && r.q_des.size() == n && r.qd_des.size() == n &&
                          r.tau.size() == n && r.tau_raw.size() == n;
    if (!sizes_ok) {
        throw std::invalid_argument("RunLog::add: tick at t = " + std::to_string(r.t) +
                                    " s: every joint vector needs " + std::to_string(n) + " entries");
    }
}

void RunLog::add(const TickRecord& r) {
    check(r);
    records_.push_back(r);
}

void RunLog::add(TickRecord&& r) {
    check(r);
    records_.push_back(std::move(r));
}

void RunLog::write_csv(const std::string& path) const {
    std::string text;
    append_header(text, dof_);
    for (const TickRecord& r : records_) append_row(text, r);
    write_file_atomic(path, text);
}

void write_file_atomic(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    const auto failure = [&](const std::string& what) {
        const std::string reason = std::strerror(errno);
        std::remove(tmp.c_str());
        return std::runtime_error("cannot write " + path + ": " + what + ": " + reason);
    };
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) throw std::runtime_error("cannot write " + path + ": " + tmp + ": " + std::strerror(errno));
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) throw failure(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw failure("rename from " + tmp);
}

}  // namespace tauq::sil
