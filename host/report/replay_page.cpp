// The replay page: see replay_page.hpp.
#include "host/report/replay_page.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "host/report/link_points.hpp"
#include "report/replay_template.gen.hpp"  // kReplayTemplate, generated from replay_template.html

namespace tauq::report {
namespace {

constexpr const char* kDataMarker = "/*TAUQ_REPLAY_DATA*/";

// Short numbers keep the page small: 6 significant digits is 1 µm at 1 m.
void number(std::string& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += buf;
}

void quoted(std::string& out, const std::string& s) {
    out += '"';
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '<') {
            out += "\\u003c";  // never "</script>" inside the data block
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    out += '"';
}

void key(std::string& out, const char* name) {
    out += ",\n\"";
    out += name;
    out += "\":";
}

template <typename F>
void array(std::string& out, size_t count, F item) {
    out += '[';
    for (size_t i = 0; i < count; ++i) {
        if (i != 0) out += ',';
        item(out, i);
    }
    out += ']';
}

bool finite3(const Point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

// Record indices kept: one per 1/rate_hz of run time, and the last.
std::vector<size_t> pick_frames(const std::vector<double>& t, double rate_hz) {
    std::vector<size_t> keep;
    const double step = rate_hz > 0 ? 1.0 / rate_hz : 0;
    double next = t.front();
    for (size_t k = 0; k < t.size(); ++k) {
        if (t[k] + 1e-9 >= next) {
            keep.push_back(k);
            next = t[k] + step;
        }
    }
    if (keep.back() != t.size() - 1) keep.push_back(t.size() - 1);
    return keep;
}

}  // namespace

std::string replay_page(const RunRecord& run, const plant::Chain& chain, const ReplayOptions& options) {
    if (chain.dof() != run.dof)
        throw RunReadError(run.dir + ": the log has " + std::to_string(run.dof) + " joints, robot '" + chain.name + "' has " +
                           std::to_string(chain.dof()));
    const std::vector<size_t> frames = pick_frames(run.t, options.rate_hz);
    std::vector<std::vector<double>> q, q_des;
    for (const size_t k : frames) {
        q.push_back(run.q[k]);
        q_des.push_back(run.q_des[k]);
    }
    const std::vector<std::vector<Point>> arm = link_points(chain, q);
    const std::vector<std::vector<Point>> arm_des = link_points(chain, q_des);

    std::vector<Point> ee_des;
    std::vector<double> ee_err;
    for (size_t f = 0; f < frames.size(); ++f) {
        const size_t k = frames[f];
        const Point des = finite3(run.x_des[k]) ? run.x_des[k] : arm_des[f].back();
        ee_des.push_back(des);
        const Point& x = run.x[k];
        ee_err.push_back(std::sqrt((x[0] - des[0]) * (x[0] - des[0]) + (x[1] - des[1]) * (x[1] - des[1]) +
                                   (x[2] - des[2]) * (x[2] - des[2])));
    }
    std::vector<std::string> states;
    std::map<std::string, size_t> state_index;
    std::vector<size_t> state_of;
    for (const size_t k : frames) {
        auto it = state_index.find(run.state[k]);
        if (it == state_index.end()) {
            it = state_index.emplace(run.state[k], states.size()).first;
            states.push_back(run.state[k]);
        }
        state_of.push_back(it->second);
    }

    std::string d = "{\"scenario\":";
    quoted(d, run.scenario);
    key(d, "robot");
    quoted(d, run.robot);
    key(d, "controller");
    quoted(d, run.controller);
    key(d, "scalar");
    quoted(d, run.scalar);
    key(d, "dof");
    d += std::to_string(run.dof);
    key(d, "records");
    d += std::to_string(run.t.size());
    key(d, "rate_hz");
    number(d, options.rate_hz);
    key(d, "t");
    array(d, frames.size(), [&](std::string& o, size_t f) { number(o, run.t[frames[f]]); });
    const auto flat_arm = [&](const std::vector<std::vector<Point>>& a) {
        const size_t per = static_cast<size_t>(run.dof + 2) * 3;  // flat: frame, point, axis
        array(d, a.size() * per, [&](std::string& o, size_t i) { number(o, a[i / per][(i % per) / 3][i % 3]); });
    };
    key(d, "arm");
    flat_arm(arm);
    key(d, "arm_des");
    flat_arm(arm_des);
    key(d, "ee");
    array(d, frames.size() * 3, [&](std::string& o, size_t i) { number(o, run.x[frames[i / 3]][i % 3]); });
    key(d, "ee_des");
    array(d, frames.size() * 3, [&](std::string& o, size_t i) { number(o, ee_des[i / 3][i % 3]); });
    key(d, "ee_err");
    array(d, frames.size(), [&](std::string& o, size_t f) { number(o, ee_err[f]); });
    key(d, "e_norm");
    array(d, frames.size(), [&](std::string& o, size_t f) { number(o, run.e_norm[frames[f]]); });
    key(d, "states");
    array(d, states.size(), [&](std::string& o, size_t i) { quoted(o, states[i]); });
    key(d, "state");
    array(d, frames.size(), [&](std::string& o, size_t f) { o += std::to_string(state_of[f]); });
    d += "}\n";

    std::string page = kReplayTemplate;
    const size_t at = page.find(kDataMarker);
    if (at == std::string::npos) throw std::logic_error("replay template: data marker missing");
    page.replace(at, std::string(kDataMarker).size(), d);
    return page;
}

}  // namespace tauq::report
