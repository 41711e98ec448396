// `tauq model`: see model_command.hpp.
#include "host/cli/model_command.hpp"

#include "host/cli/number_list.hpp"
#include "host/dof_dispatch.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/json.hpp"

// Before any Eigen header: the firmware's Eigen configuration (EIGEN_NO_MALLOC,
// so only fixed-size Eigen types below; run-time sizes live in std::vector).
#include "fx/eigen.hpp"
#include "fx/fixed.hpp"
#include "fx/status.hpp"
#include "model/chain_params.hpp"
#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <system_error>

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;
using model::JointType;

// ---------------------------------------------------------------------------
// Formatting helpers

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// Short form for messages and tables.
std::string short_num(double v) { return fmt("%.10g", v == 0 ? 0.0 : v); }

std::string join(const std::vector<std::string>& items, const char* sep) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
    return out;
}

bool prismatic(const ModelReport& r, size_t i) { return r.joint_types[i] == JointType::kPrismatic; }
bool any_prismatic(const ModelReport& r) {
    return std::find(r.joint_types.begin(), r.joint_types.end(), JointType::kPrismatic) != r.joint_types.end();
}

// Units of joint i's position / rate / acceleration / force.
const char* pos_unit(bool p) { return p ? "m" : "rad"; }
const char* vel_unit(bool p) { return p ? "m/s" : "rad/s"; }
const char* acc_unit(bool p) { return p ? "m/s²" : "rad/s²"; }

// ---------------------------------------------------------------------------
// Evaluation: one template per scalar and dof.

template <typename S, int N, typename FromDouble, typename ToDouble>
void evaluate(const model::ChainParams<S, N>& p, const std::vector<double>& q, const std::vector<double>& qd,
              const std::vector<double>& qdd, FromDouble from, ToDouble to, ModelReport& r) {
    model::VecN<S, N> qs, qds, qdds;
    for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(i);
        qs(i) = from(q[k]);
        qds(i) = from(qd[k]);
        qdds(i) = from(qdd[k]);
    }
    const model::ChainPoses<S, N> poses = model::forward_kinematics(p, qs);
    const Eigen::Matrix<S, 6, N> jac = model::jacobian(p, poses);
    const Eigen::Matrix<S, N, N> mass = model::mass_matrix(p, qs);
    const model::VecN<S, N> grav = model::gravity(p, qs);
    const model::VecN<S, N> cor = model::coriolis(p, qs, qds);
    const model::VecN<S, N> torque = model::rnea(p, qs, qds, qdds);
    const Eigen::Matrix<S, 6, 1> acc = model::jdot_qdot(p, qs, qds);

    for (int a = 0; a < 3; ++a) {
        r.ee_position[static_cast<size_t>(a)] = to(poses.ee_pos(a));
        for (int b = 0; b < 3; ++b) r.ee_rotation[static_cast<size_t>(a)][static_cast<size_t>(b)] = to(poses.ee_rot(a, b));
    }
    for (int row = 0; row < 6; ++row) {
        r.jacobian[static_cast<size_t>(row)].resize(N);
        for (int c = 0; c < N; ++c) r.jacobian[static_cast<size_t>(row)][static_cast<size_t>(c)] = to(jac(row, c));
        r.jdot_qdot[static_cast<size_t>(row)] = to(acc(row));
    }
    r.mass_matrix.assign(N, std::vector<double>(N));
    r.gravity.resize(N);
    r.coriolis.resize(N);
    r.tau.resize(N);
    for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(i);
        for (int c = 0; c < N; ++c) r.mass_matrix[k][static_cast<size_t>(c)] = to(mass(i, c));
        r.gravity[k] = to(grav(i));
        r.coriolis[k] = to(cor(i));
        r.tau[k] = to(torque(i));
    }
}

template <int N>
void compute_n(const plant::Chain& chain, const std::vector<double>& q, const std::vector<double>& qd,
               const std::vector<double>& qdd, Scalar scalar, ModelReport& r) {
    const model::ChainParams<double, N> pd = plant::to_params<N>(chain);
    switch (scalar) {
        case Scalar::kDouble: {
            const auto same = [](double v) { return v; };
            evaluate(pd, q, qd, qdd, same, same, r);
            break;
        }
        case Scalar::kFloat: {
            const auto to_float = [](double v) { return static_cast<float>(v); };
            const model::ChainParams<float, N> pf = model::convert_params<float>(pd, to_float);
            evaluate(pf, q, qd, qdd, to_float, [](float v) { return static_cast<double>(v); }, r);
            break;
        }
        case Scalar::kFixed: {
            using fx::q16;
            fx::clear_status();
            const auto to_fixed = [](double v) { return q16::from_double(v); };
            const model::ChainParams<q16, N> pq = model::convert_params<q16>(pd, to_fixed);
            evaluate(pq, q, qd, qdd, to_fixed, [](q16 v) { return v.to_double(); }, r);
            r.fx_status = fx::status();
            r.saturated = (r.fx_status & fx::kSaturated) != 0;
            break;
        }
    }
}

// ---------------------------------------------------------------------------
// Tables: cells padded by display width (UTF-8 aware: "N·m", "q̇").

size_t display_width(const std::string& s) {
    size_t w = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if ((c & 0xC0) == 0x80) continue;  // continuation byte
        // Combining diacritics U+0300..U+036F (UTF-8 CC 80..CD AF) take no column.
        if (i + 1 < s.size()) {
            const unsigned char n = static_cast<unsigned char>(s[i + 1]);
            if (c == 0xCC || (c == 0xCD && n <= 0xAF)) continue;
        }
        ++w;
    }
    return w;
}

std::string pad_left(const std::string& s, size_t width) {
    const size_t w = display_width(s);
    return w >= width ? s : std::string(width - w, ' ') + s;
}
std::string pad_right(const std::string& s, size_t width) {
    const size_t w = display_width(s);
    return w >= width ? s : s + std::string(width - w, ' ');
}

// A table: a header row and body rows of cells; the first `left` columns
// are left-aligned (labels), the others right-aligned (numbers).
struct Table {
    std::vector<std::vector<std::string>> rows;
    size_t left = 1;

    void print(std::ostream& out) const {
        std::vector<size_t> width;
        for (const auto& row : rows) {
            if (width.size() < row.size()) width.resize(row.size(), 0);
            for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
        }
        for (const auto& row : rows) {
            std::string line = "  ";
            for (size_t c = 0; c < row.size(); ++c) {
                line += (c == 0 ? "" : "  ") + (c < left ? pad_right(row[c], width[c]) : pad_left(row[c], width[c]));
            }
            while (!line.empty() && line.back() == ' ') line.pop_back();
            out << line << '\n';
        }
    }
};

std::string cell(double v) { return fmt("%.6g", v == 0 ? 0.0 : v); }

std::vector<std::string> joint_columns(const ModelReport& r, const char* first) {
    std::vector<std::string> h{first};
    for (int i = 1; i <= r.dof; ++i) h.push_back("q" + std::to_string(i));
    return h;
}

// ---------------------------------------------------------------------------
// JSON

// The JSON writers metrics.json uses (host/sil/json.hpp).
std::string json_num(double v) { return sil::json_number(v); }
std::string json_string(const std::string& s) { return sil::json_quote(s); }

template <typename Range>
std::string json_array(const Range& values) {
    std::string out = "[";
    bool first = true;
    for (const double v : values) {
        out += (first ? "" : ", ") + json_num(v);
        first = false;
    }
    return out + "]";
}

template <typename Rows>
std::string json_matrix(const Rows& rows) {
    std::string out = "[\n";
    for (size_t i = 0; i < rows.size(); ++i) out += "    " + json_array(rows[i]) + (i + 1 < rows.size() ? ",\n" : "\n");
    return out + "  ]";
}

// ---------------------------------------------------------------------------
// Robot lookup

std::string builtin_list() { return join(builtin_robots(), ", "); }

bool is_builtin(const std::string& name) {
    const auto& names = builtin_robots();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::string help_footer() {
    return "ROBOT is a built-in robot (" + builtin_list() +
           ") or the path of a URDF file.\n"
           "Built-in robots are read from DIR/NAME.urdf, where DIR is $TAUQ_ROBOTS_DIR if set,\n"
           "else ../../../plant/robots relative to the tauq executable (the repository's\n"
           "plant/robots for build/host/bin/tauq); here: " +
           robots_dir() +
           "\n"
           "Units: SI. Revolute joints in rad, rad/s, rad/s², N·m; prismatic joints in m, m/s,\n"
           "m/s², N. Gravity (0, 0, -9.81) m/s² in the base frame; no external wrench.\n"
           "Errors (bad values, positions outside the joint limits, unknown robot, bad URDF):\n"
           "message on stderr, nothing on stdout, exit status 2.";
}

}  // namespace

// ---------------------------------------------------------------------------

Scalar parse_scalar(const std::string& name) {
    for (Scalar s : {Scalar::kDouble, Scalar::kFloat, Scalar::kFixed}) {
        if (name == scalar_name(s)) return s;
    }
    throw InputError("--scalar: '" + name + "' is not one of double, float, fixed");
}

const std::vector<std::string>& builtin_robots() { return scenario::builtin_robot_names(); }

std::string robots_dir() {
    if (const char* env = std::getenv("TAUQ_ROBOTS_DIR"); env != nullptr && *env != '\0') return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "plant/robots";  // no /proc: relative to the working directory
    return fs::weakly_canonical(exe.parent_path() / ".." / ".." / ".." / "plant" / "robots", ec).string();
}

std::string resolve_robot(const std::string& robot) {
    std::error_code ec;
    if (is_builtin(robot)) {
        const std::string dir = robots_dir();
        const std::string path = (fs::path(dir) / (robot + ".urdf")).string();
        if (!fs::is_regular_file(path, ec)) {
            const char* env = std::getenv("TAUQ_ROBOTS_DIR");
            const bool from_env = env != nullptr && *env != '\0';
            throw InputError("built-in robot '" + robot + "': " + path + " not found (robots directory " + dir +
                             (from_env ? " from $TAUQ_ROBOTS_DIR)"
                                       : ": ../../../plant/robots relative to the tauq executable; set "
                                         "TAUQ_ROBOTS_DIR to use another)"));
        }
        return path;
    }
    if (fs::exists(robot, ec)) return robot;  // load_chain says what is wrong with it, if anything
    throw InputError("unknown robot '" + robot + "': not a built-in robot (" + builtin_list() +
                     ") and no such file");
}

std::vector<double> parse_joint_values(const std::string& option, const std::string& text, const plant::Chain& chain,
                                       bool allow_empty) {
    const size_t n = static_cast<size_t>(chain.dof());
    const std::vector<std::string> items = split_list(text);
    if (items.empty() && allow_empty) return std::vector<double>(n, 0.0);
    if (items.size() != n) {
        throw InputError(option + " expects " + std::to_string(n) + " values for " + chain.name + ", got " +
                         std::to_string(items.size()) + " (one per joint, comma-separated: " +
                         join(chain.joint_names, ", ") + ")");
    }
    std::vector<double> values;
    for (size_t i = 0; i < n; ++i)
        values.push_back(parse_number(option + ": value " + std::to_string(i + 1) + " (joint " + chain.joint_names[i] + ")",
                                      items[i]));
    return values;
}

void check_positions(const plant::Chain& chain, const std::vector<double>& q) {
    for (size_t i = 0; i < q.size() && i < chain.joints.size(); ++i) {
        const auto& j = chain.joints[i];
        if (q[i] < j.q_min || q[i] > j.q_max) {
            const char* unit = pos_unit(j.type == JointType::kPrismatic);
            throw InputError("--q: joint " + std::to_string(i + 1) + " (" + chain.joint_names[i] + ") = " +
                             short_num(q[i]) + " " + unit + " is outside its position limits [" + short_num(j.q_min) +
                             ", " + short_num(j.q_max) + "] " + unit);
        }
    }
}

ModelReport compute_model(const plant::Chain& chain, const std::vector<double>& q, const std::vector<double>& qd,
                          const std::vector<double>& qdd, Scalar scalar) {
    const size_t n = static_cast<size_t>(chain.dof());
    if (q.size() != n || qd.size() != n || qdd.size() != n) {
        throw std::invalid_argument("compute_model: q, qd and qdd need " + std::to_string(n) + " entries each");
    }
    ModelReport r;
    r.robot = chain.name;
    r.scalar = scalar;
    r.dof = chain.dof();
    r.joint_names = chain.joint_names;
    for (const auto& j : chain.joints) r.joint_types.push_back(j.type);
    r.q = q;
    r.qd = qd;
    r.qdd = qdd;
    for (int a = 0; a < 3; ++a) r.gravity_vector[a] = chain.gravity[a];
    if (!with_dof(AnyDof{}, chain.dof(), [&](auto dof) { compute_n<decltype(dof)::value>(chain, q, qd, qdd, scalar, r); }))
        throw plant::ModelError("robot '" + chain.name + "' has " + std::to_string(chain.dof()) +
                                " movable joints; the model supports " + dof_list(AnyDof{}));
    return r;
}

void print_json(std::ostream& out, const ModelReport& r) {
    out << "{\n";
    out << "  \"dof\": " << r.dof << ",\n";
    out << "  \"robot\": " << json_string(r.robot) << ",\n";
    out << "  \"scalar\": " << json_string(scalar_name(r.scalar)) << ",\n";
    if (r.scalar == Scalar::kFixed) out << "  \"saturated\": " << (r.saturated ? "true" : "false") << ",\n";
    out << "  \"ee_position\": " << json_array(r.ee_position) << ",\n";
    out << "  \"ee_rotation\": " << json_matrix(r.ee_rotation) << ",\n";
    out << "  \"jacobian\": " << json_matrix(r.jacobian) << ",\n";
    out << "  \"mass_matrix\": " << json_matrix(r.mass_matrix) << ",\n";
    out << "  \"gravity\": " << json_array(r.gravity) << ",\n";
    out << "  \"coriolis\": " << json_array(r.coriolis) << ",\n";
    out << "  \"tau\": " << json_array(r.tau) << ",\n";
    out << "  \"jdot_qdot\": " << json_array(r.jdot_qdot) << "\n";
    out << "}\n";
}

void print_table(std::ostream& out, const ModelReport& r) {
    const size_t n = static_cast<size_t>(r.dof);
    const bool mixed = any_prismatic(r);
    const char* scalar_label = r.scalar == Scalar::kFixed   ? "fixed (Q16.16)"
                               : r.scalar == Scalar::kFloat ? "float"
                                                            : "double";
    out << "robot " << r.robot << ": " << r.dof << " joints, scalar " << scalar_label << ", gravity ("
        << short_num(r.gravity_vector[0]) << ", " << short_num(r.gravity_vector[1]) << ", "
        << short_num(r.gravity_vector[2]) << ") m/s²\n";
    if (r.scalar == Scalar::kFixed) {
        std::string flags;
        if (r.fx_status & fx::kSaturated) flags += " saturated";
        if (r.fx_status & fx::kDivByZero) flags += " div-by-zero";
        if (r.fx_status & fx::kDomain) flags += " domain";
        out << "fixed-point saturation: " << (r.saturated ? "YES (results clamped, not trustworthy)" : "no")
            << (flags.empty() ? "" : " (fx status:" + flags + ")") << '\n';
    }

    out << "\njoint state (q in rad, q̇ in rad/s, q̈ in rad/s²" << (mixed ? "; prismatic joints in m, m/s, m/s²" : "")
        << ")\n";
    Table state{{{"joint", "type", "q", "q̇", "q̈"}}, 2};
    for (size_t i = 0; i < n; ++i) {
        const bool p = prismatic(r, i);
        state.rows.push_back({"q" + std::to_string(i + 1) + " " + r.joint_names[i], p ? "prismatic" : "revolute",
                              cell(r.q[i]) + " " + pos_unit(p), cell(r.qd[i]) + " " + vel_unit(p),
                              cell(r.qdd[i]) + " " + acc_unit(p)});
    }
    state.print(out);

    out << "\nend-effector position, m (base frame)\n";
    Table pos{{{"", "x", "y", "z"}, {"p"}}};
    for (double v : r.ee_position) pos.rows[1].push_back(cell(v));
    pos.print(out);

    out << "\nend-effector rotation (base <- ee)\n";
    Table rot{{{"", "col 1", "col 2", "col 3"}}};
    for (size_t a = 0; a < 3; ++a) {
        rot.rows.push_back({"row " + std::to_string(a + 1)});
        for (double v : r.ee_rotation[a]) rot.rows.back().push_back(cell(v));
    }
    rot.print(out);

    out << "\njacobian J(q), base frame, at the end-effector origin: [v; w] = J q̇, v in m/s, w in rad/s\n";
    Table jac{{joint_columns(r, "")}};
    const char* row_names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    for (size_t a = 0; a < 6; ++a) {
        jac.rows.push_back({row_names[a]});
        for (double v : r.jacobian[a]) jac.rows.back().push_back(cell(v));
    }
    jac.print(out);

    out << "\nmass matrix M(q), kg·m²"
        << (mixed ? " between revolute joints, kg·m between a revolute and a prismatic joint, kg between prismatic "
                    "joints"
                  : "")
        << '\n';
    Table mass{{joint_columns(r, "")}};
    for (size_t i = 0; i < n; ++i) {
        mass.rows.push_back({"q" + std::to_string(i + 1)});
        for (double v : r.mass_matrix[i]) mass.rows.back().push_back(cell(v));
    }
    mass.print(out);

    out << "\njoint forces, N·m" << (mixed ? " (N for prismatic joints)" : "")
        << ": gravity g(q), coriolis C(q,q̇)q̇, tau = M q̈ + C q̇ + g (rnea, no external wrench)\n";
    Table forces{{{"joint", "unit", "gravity", "coriolis", "tau"}}, 2};
    for (size_t i = 0; i < n; ++i) {
        forces.rows.push_back({"q" + std::to_string(i + 1), prismatic(r, i) ? "N" : "N·m", cell(r.gravity[i]),
                               cell(r.coriolis[i]), cell(r.tau[i])});
    }
    forces.print(out);

    out << "\nJ̇q̇: end-effector acceleration at q̈ = 0, linear in m/s², angular in rad/s²\n";
    Table acc{{{"", "x", "y", "z"}, {"linear"}, {"angular"}}};
    for (size_t a = 0; a < 6; ++a) acc.rows[1 + a / 3].push_back(cell(r.jdot_qdot[a]));
    acc.print(out);
}

void run_model(const ModelOptions& options, std::ostream& out) {
    const Scalar scalar = parse_scalar(options.scalar);
    const std::string path = resolve_robot(options.robot);
    const plant::Chain chain = plant::load_chain(path);
    const std::vector<double> q = parse_joint_values("--q", options.q, chain, false);
    const std::vector<double> qd = parse_joint_values("--qd", options.qd, chain, true);
    const std::vector<double> qdd = parse_joint_values("--qdd", options.qdd, chain, true);
    check_positions(chain, q);
    const ModelReport report = compute_model(chain, q, qd, qdd, scalar);
    std::ostringstream text;  // nothing reaches `out` unless everything succeeded
    if (options.json)
        print_json(text, report);
    else
        print_table(text, report);
    out << text.str() << std::flush;
}

void add_model_command(CLI::App& app) {
    auto options = std::make_shared<ModelOptions>();
    CLI::App* cmd = app.add_subcommand(
        "model", "Evaluate the robot model at one state: end-effector pose, Jacobian, mass matrix, gravity, "
                 "Coriolis, inverse dynamics, J'q'");
    cmd->add_option("ROBOT", options->robot, "built-in robot name (" + builtin_list() + ") or URDF file")
        ->required();
    cmd->add_option("--q", options->q, "joint positions q1,...,qN (rad; m for prismatic joints), inside the limits")
        ->required();
    cmd->add_option("--qd", options->qd, "joint velocities (rad/s; m/s), default zeros");
    cmd->add_option("--qdd", options->qdd, "joint accelerations (rad/s²; m/s²), default zeros");
    cmd->add_option("--scalar", options->scalar, "scalar of the computation: double (default), float, fixed (Q16.16)")
        ->check(CLI::IsMember({"double", "float", "fixed"}));
    cmd->add_flag("--json", options->json, "print one JSON object (numbers %.17g) instead of tables");
    cmd->footer([] { return help_footer(); });
    cmd->callback([options] { run_model(*options, std::cout); });
}

}  // namespace tauq::cli
