// `tauq gains`: see gains_command.hpp.
#include "host/cli/gains_command.hpp"
#include "host/dof_dispatch.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"

#include "control/gain_design.hpp"
#include "host/cli/model_command.hpp"
#include "plant/urdf_chain.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

namespace tauq::cli {
namespace {

std::string num(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// "a,b,c" -> finite doubles (at least one, at most 7).
std::vector<double> parse_list(const std::string& option, const std::string& text) {
    std::vector<double> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::string label = option + ": value " + std::to_string(out.size() + 1);
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty()) throw InputError(label + " is empty");
        if (end == item.c_str() || *end != '\0') throw InputError(label + ": '" + item + "' is not a number");
        if (!std::isfinite(v)) throw InputError(label + ": '" + item + "' is not a finite number");
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() > static_cast<size_t>(plant::kMaxJoints))
        throw InputError(option + ": at most " + std::to_string(plant::kMaxJoints) + " joints, got " +
                         std::to_string(out.size()));
    return out;
}

template <int N>
void robot_model(const plant::Chain& chain, std::vector<double>& km, std::vector<double>& tm) {
    const model::ChainParams<double, N> p = plant::to_params<N>(chain);
    const model::VecN<double, N> b = control::mass_diagonal_at_zero(p);
    for (int i = 0; i < N; ++i) {
        control::JointMotorModel<double> m{0, 0};
        if (control::joint_motor_model(b(i), p.joints[i].viscous, m) != control::ControlStatus::kOk)
            throw InputError("--robot " + chain.name + ": joint " + std::to_string(i + 1) + " (" +
                             chain.joint_names[static_cast<size_t>(i)] + ") has B_bar = " + num("%.6g", b(i)) +
                             ", viscous damping F = " + num("%.6g", p.joints[i].viscous) +
                             ": both must be > 0 for Km = 1/F, Tm = B_bar/F");
        km.push_back(m.km);
        tm.push_back(m.tm);
    }
}

void json_array(std::ostream& out, const char* key, const std::vector<double>& v, bool last = false) {
    out << '"' << key << "\": [";
    for (size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << num("%.17g", v[i]);
    out << ']' << (last ? "" : ", ");
}

}  // namespace

GainsReport compute_gains(const GainsOptions& o) {
    GainsReport r;
    if (!(o.wn > 0) || !std::isfinite(o.wn)) throw InputError("--wn must be a finite number > 0 (rad/s)");
    if (!(o.zeta > 0) || !std::isfinite(o.zeta)) throw InputError("--zeta must be a finite number > 0");
    r.wn = o.wn;
    r.zeta = o.zeta;
    if (!o.robot.empty()) {
        if (!o.km.empty() || !o.tm.empty()) throw InputError("--robot excludes --km and --tm");
        const plant::Chain chain = plant::load_chain(resolve_robot(o.robot));
        if (!with_dof(AnyDof{}, chain.dof(), [&](auto dof) { robot_model<decltype(dof)::value>(chain, r.km, r.tm); }))
            throw InputError("--robot " + o.robot + ": unsupported number of joints");
    } else {
        if (o.km.empty() || o.tm.empty()) throw InputError("give --km and --tm (one value per joint), or --robot");
        r.km = parse_list("--km", o.km);
        r.tm = parse_list("--tm", o.tm);
        if (r.km.size() != r.tm.size())
            throw InputError("--km has " + std::to_string(r.km.size()) + " values, --tm " + std::to_string(r.tm.size()) +
                             ": one each per joint");
    }
    for (size_t i = 0; i < r.km.size(); ++i) {
        control::DecentralizedPidGains<double> g{};
        const control::ControlStatus st = control::design_decentralized_pid(r.km[i], r.tm[i], r.wn, r.zeta, g);
        if (st != control::ControlStatus::kOk)
            throw InputError("joint " + std::to_string(i + 1) + ": Km = " + num("%.10g", r.km[i]) +
                             " and Tm = " + num("%.10g", r.tm[i]) + " must both be > 0");
        r.kp.push_back(g.kp);
        r.ki.push_back(g.ki);
        r.kd.push_back(g.kd);
        r.ff_vel.push_back(g.ref_vel);
        r.ff_acc.push_back(g.ref_acc);
    }
    return r;
}

void print_gains_json(std::ostream& out, const GainsReport& r) {
    out << '{';
    json_array(out, "kp", r.kp);
    json_array(out, "ki", r.ki);
    json_array(out, "kd", r.kd);
    json_array(out, "ff_vel", r.ff_vel);
    json_array(out, "ff_acc", r.ff_acc);
    json_array(out, "km", r.km);
    json_array(out, "tm", r.tm);
    out << "\"wn\": " << num("%.17g", r.wn) << ", \"zeta\": " << num("%.17g", r.zeta) << "}\n";
}

void print_gains_table(std::ostream& out, const GainsReport& r) {
    out << "decentralized PID (seed 002 eq. 3-7), wn = " << num("%.6g", r.wn) << " rad/s, zeta = "
        << num("%.6g", r.zeta) << "\n";
    out << "  joint  Km, rad/(N·m·s)   Tm, s     kp, N·m/rad  ki, N·m/(rad·s)  kd, N·m·s/rad  ff_vel, s    ff_acc, s²\n";
    for (size_t i = 0; i < r.kp.size(); ++i) {
        char line[200];
        std::snprintf(line, sizeof line, "  %5zu  %15.6g  %8.6g  %11.6g  %15.6g  %13.6g  %9.6g  %11.6g\n", i + 1,
                      r.km[i], r.tm[i], r.kp[i], r.ki[i], r.kd[i], r.ff_vel[i], r.ff_acc[i]);
        out << line;
    }
}

void run_gains(const GainsOptions& options, std::ostream& out) {
    const GainsReport r = compute_gains(options);
    std::ostringstream text;
    if (options.json)
        print_gains_json(text, r);
    else
        print_gains_table(text, r);
    out << text.str() << std::flush;
}

void add_gains_command(CLI::App& app) {
    auto options = std::make_shared<GainsOptions>();
    CLI::App* cmd = app.add_subcommand(
        "gains", "Decentralized PID gains per joint from wn, zeta and each joint's Km, Tm (seed 002 eq. 3-7): "
                 "parallel-form kp, ki, kd and the eq. 7 reference feedforward coefficients");
    cmd->add_option("--km", options->km, "Km = 1/F per joint, comma-separated, rad/(N·m·s), > 0");
    cmd->add_option("--tm", options->tm, "Tm = B_bar/F per joint, comma-separated, s, > 0");
    cmd->add_option("--robot", options->robot,
                    "instead of --km/--tm: built-in robot name or URDF file; B_bar = diag M(0), F = viscous damping");
    cmd->add_option("--wn", options->wn, "closed-loop natural frequency, rad/s, > 0")->required();
    cmd->add_option("--zeta", options->zeta, "closed-loop damping ratio, > 0")->required();
    cmd->add_flag("--json", options->json, "print one JSON object (numbers %.17g) instead of a table");
    cmd->callback([options] { run_gains(*options, std::cout); });
}

}  // namespace tauq::cli
