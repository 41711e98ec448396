// Scenario loading and validation: see scenario_loader.hpp. The sections
// with many kinds live beside it (controller_schema, reference_schema,
// expectations); this file reads the top level and the small sections.
#include "host/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "host/scenario/controller_schema.hpp"
#include "host/scenario/expectations.hpp"
#include "host/scenario/joint_fields.hpp"
#include "host/scenario/plant_mismatch.hpp"
#include "host/scenario/reference_schema.hpp"

namespace tauq::scenario {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kMaxTicks = 2147483647;

// A scenario name becomes a directory name in `tauq suite` output.
void check_name(const Field& f, const std::string& name) {
    const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
               c == '.';
    }) && name[0] != '.';
    if (!ok) {
        f.fail("'" + name + "' is not a valid name (letters, digits, '_', '-', '.'; not starting with '.')" +
               (f.node().IsMap() ? "; it comes from the file name, give name:" : ""));
    }
}

Initial read_initial(const Field& f, const plant::Chain& chain) {
    MapReader r(f);
    Initial in;
    const std::optional<Field> q = r.get("q");
    const std::optional<Field> ee = r.get("ee");
    if (q && ee) ee->fail("give either q or ee, not both");
    if (!q && !ee) Field(f.node(), f.path() + ".q", &f.file()).fail("missing required field (give q or ee)");
    if (q) in.q = joint_positions(*q, chain);
    if (ee) {
        in.ee = vec3(*ee);
        if (const auto g = r.get("ik_guess")) in.ik_guess = joint_positions(*g, chain);
    }
    in.qd = std::vector<double>(static_cast<size_t>(chain.dof()), 0.0);
    if (const auto qd = r.get("qd")) in.qd = joint_values(*qd, chain, true);
    r.finish("initial");
    return in;
}

PlantOptions read_plant(const Field& f, const plant::Chain& chain, const std::string& display_name,
                        const LoadOptions& options) {
    MapReader r(f);
    PlantOptions p;
    const size_t n = static_cast<size_t>(chain.dof());
    p.viscous.assign(n, 0.0);
    p.coulomb.assign(n, 0.0);
    if (const auto s = r.get("substeps")) p.substeps = static_cast<int>(s->integer(1, 1000));
    if (const auto e = r.get("engine")) parse_engine(e->one_of({"ode", "reference"}), &p.engine);
    if (const auto fr = r.get("friction")) {
        MapReader fm(*fr);
        if (const auto v = fm.get("viscous")) p.viscous = joint_values_at_least(*v, chain, true, 0);
        if (const auto c = fm.get("coulomb")) p.coulomb = joint_values_at_least(*c, chain, true, 0);
        fm.finish("plant.friction");
    }
    if (const auto m = r.get("payload_kg")) p.payload_kg = m->number_at_least(0);
    if (const auto e = r.get("encoder")) {
        MapReader em(*e);
        // Counts must stay far from the 32-bit range over a few turns.
        if (const auto c = em.get("counts_per_rev")) p.counts_per_rev = c->integer(1, int64_t{1} << 24);
        if (const auto c = em.get("counts_per_m")) p.counts_per_m = c->integer(1, int64_t{1} << 24);
        if (const auto c = em.get("noise_counts")) p.noise_counts = c->number_at_least(0);
        em.finish("plant.encoder");
    }
    if (const auto s = r.get("seed")) p.seed = static_cast<uint64_t>(s->integer(0, int64_t{1} << 53));
    if (const auto b = r.get("brake")) p.brake = b->boolean();
    read_plant_mismatch(r, chain, display_name, options, p);
    r.finish("plant");
    return p;
}

Sensors read_sensors(const Field& f, uint32_t rate_hz) {
    MapReader r(f);
    Sensors s;
    const std::string kind = r.require("kind").one_of({"encoders", "ideal"});
    s.kind = kind == "ideal" ? SensorKind::kIdeal : SensorKind::kEncoders;
    if (s.kind == SensorKind::kEncoders) {
        if (const auto c = r.get("cutoff_hz")) s.cutoff_hz = c->positive();
        const double nyquist = rate_hz / 2.0;
        if (s.cutoff_hz >= nyquist) {
            const Field at = r.has("cutoff_hz") ? *r.get("cutoff_hz") : f;
            at.fail("cutoff_hz " + format_number(s.cutoff_hz) + " Hz must be below half the control rate (" +
                    format_number(nyquist) + " Hz)");
        }
    }
    // Ideal sensors use no filter, but the firmware checks the cutoff it is sent: below Nyquist at any rate.
    if (s.kind == SensorKind::kIdeal && s.cutoff_hz >= rate_hz / 2.0) s.cutoff_hz = rate_hz / 4.0;
    r.finish("sensors kind '" + kind + "'");
    return s;
}

std::vector<Disturbance> read_disturbances(const Field& f, const plant::Chain& chain) {
    std::vector<Disturbance> out;
    for (const Field& item : f.items()) {
        MapReader r(item);
        Disturbance d;
        d.kind = r.require("kind").one_of({"ee_force", "joint_torque"});
        const Field v = r.require("value");
        d.value = d.kind == "ee_force" ? v.numbers(3) : joint_values(v, chain, false);
        if (const auto s = r.get("start_s")) d.start_s = s->number_at_least(0);
        if (const auto e = r.get("end_s")) {
            d.end_s = e->number();
            if (!(d.end_s > d.start_s))
                e->fail("must be after start_s (" + format_number(d.start_s) + " s), got " + format_number(d.end_s));
        }
        r.finish("disturbance kind '" + d.kind + "'");
        out.push_back(d);
    }
    return out;
}

// A limit: a number >= 0, or `off` (= 0).
bool is_off(const Field& f) { return f.is_scalar() && f.node().Scalar() == "off"; }
double limit_value(const Field& f) { return is_off(f) ? 0.0 : f.number_at_least(0); }
std::vector<double> joint_limits(const Field& f, const plant::Chain& chain) {
    return is_off(f) ? std::vector<double>(static_cast<size_t>(chain.dof()), 0.0) : joint_values_at_least(f, chain, true, 0);
}

SupervisorOptions read_supervisor(const Field& f, const plant::Chain& chain) {
    MapReader r(f);
    SupervisorOptions o;
    if (const auto v = r.get("velocity_limit")) o.velocity_limit = joint_limits(*v, chain);
    if (const auto v = r.get("position_margin")) o.position_margin = is_off(*v) ? -1.0 : v->number_at_least(0);
    if (const auto v = r.get("following_error")) o.following_error = joint_limits(*v, chain);
    if (const auto v = r.get("task_following_error")) o.task_following_error = limit_value(*v);
    if (const auto v = r.get("saturation_s")) o.saturation_s = limit_value(*v);
    if (const auto v = r.get("encoder_jump")) o.encoder_jump = joint_limits(*v, chain);
    if (const auto v = r.get("encoder_stuck_s")) o.encoder_stuck_s = limit_value(*v);
    if (const auto v = r.get("stop_decel")) o.stop_decel = joint_values_at_least(*v, chain, true, 1e-3);
    if (const auto v = r.get("stop_timeout_s")) o.stop_timeout_s = v->positive();
    if (const auto v = r.get("arithmetic")) o.arithmetic = v->one_of({"on", "off"}) == "on";
    if (const auto v = r.get("comm_timeout_s")) o.comm_timeout_s = limit_value(*v);
    if (const auto v = r.get("stop_jerk")) o.stop_jerk = joint_values_at_least(*v, chain, true, 1e-3);
    r.finish("supervisor");
    return o;
}

std::vector<Fault> read_faults(const Field& f, const plant::Chain& chain, double duration_s) {
    std::vector<Fault> out;
    for (const Field& item : f.items()) {
        MapReader r(item);
        Fault fault;
        fault.kind = r.require("kind").one_of(fault_kinds());
        const Field t = r.require("t_s");
        fault.t_s = t.number_at_least(0);
        if (fault.t_s > duration_s) t.fail("must be within the run (duration_s " + format_number(duration_s) + " s)");
        const std::optional<Field> joint = fault_needs_joint(fault.kind) ? r.require("joint") : r.get("joint");
        if (joint) fault.joint = static_cast<int>(joint->integer(1, chain.dof()));
        if (const auto p = r.get("params")) {
            MapReader pm(*p);
            for (auto it = p->node().begin(); it != p->node().end(); ++it) {
                const std::string key = it->first.Scalar();
                fault.params[key] = pm.get(key)->number();
            }
        }
        r.finish("fault kind '" + fault.kind + "'");
        out.push_back(fault);
    }
    return out;
}

// commands: [{at: s, trajectory: {kind: joint_move, to, vmax, amax, jmax}}, {at: s, trajectory: {kind:
// joint_velocity, v, vmax, amax, jmax}}, {at: s, stop: 0 | 1}], in time order, within the run.
std::vector<TimedCommand> read_commands(const Field& f, const plant::Chain& chain, double duration_s) {
    std::vector<TimedCommand> out;
    const size_t n = static_cast<size_t>(chain.dof());
    for (const Field& item : f.items()) {
        MapReader r(item);
        TimedCommand c;
        const Field at = r.require("at");
        c.at_s = at.number_at_least(0);
        if (c.at_s >= duration_s) at.fail("must be before the end of the run (duration_s " + format_number(duration_s) + " s)");
        if (!out.empty() && c.at_s < out.back().at_s)
            at.fail("commands must be in time order (the one before is at " + format_number(out.back().at_s) + " s)");
        const std::optional<Field> trajectory = r.get("trajectory");
        const std::optional<Field> stop = r.get("stop");
        if (trajectory && stop) stop->fail("give either trajectory or stop, not both");
        if (stop) {
            c.kind = TimedCommand::Kind::kStop;
            c.stop_category = static_cast<int>(stop->integer(0, 1));
        } else if (trajectory) {
            MapReader t(*trajectory);
            const std::string kind = t.require("kind").one_of({"joint_move", "joint_velocity"});
            if (kind == "joint_move") {
                c.kind = TimedCommand::Kind::kJointMove;
                c.values = joint_positions(t.require("to"), chain);
            } else {
                c.kind = TimedCommand::Kind::kJointVelocity;
                c.values = joint_values(t.require("v"), chain, true);
            }
            c.limits.vmax = gain(t.require("vmax"), n, 0, true);
            c.limits.amax = gain(t.require("amax"), n, 0, true);
            c.limits.jmax = gain(t.require("jmax"), n, 0, true);
            if (c.kind == TimedCommand::Kind::kJointVelocity)
                for (size_t i = 0; i < n; ++i)
                    if (std::fabs(c.values[i]) > c.limits.vmax->at(i))
                        t.require("v").fail("joint " + std::to_string(i + 1) + ": |v| " + format_number(std::fabs(c.values[i])) +
                                            " exceeds vmax " + format_number(c.limits.vmax->at(i)));
            t.finish("trajectory kind '" + kind + "'");
        } else {
            Field(item.node(), item.path() + ".trajectory", &item.file()).fail("missing required field (give trajectory or stop)");
        }
        r.finish("a command");
        out.push_back(c);
    }
    return out;
}

Scenario read_scenario(const YAML::Node& root, const std::string& display_name, const LoadOptions& options) {
    Scenario s;
    s.file = display_name;
    const Field top(root, "", &s.file);
    if (!root.IsMap()) {
        throw ScenarioError(location(s.file, root.Mark()) + "expected a map of scenario fields, got " + top.describe());
    }
    MapReader r(top);

    s.name = fs::path(display_name).stem().string();
    if (const auto n = r.get("name")) {
        s.name = n->string();
        check_name(*n, s.name);
    } else {
        check_name(Field(root, "name", &s.file), s.name);  // the file's stem: say so
    }
    if (const auto d = r.get("description")) d->string();

    const Field robot = r.require("robot");
    s.robot = robot.string();
    s.chain = load_robot(robot, s.robot, display_name, options, s.urdf_path);
    s.dof = s.chain.dof();

    // The trajectory generators count ticks in 16-bit rates.
    if (const auto f = r.get("rate_hz")) s.rate_hz = static_cast<uint32_t>(f->integer(1, 65535));
    const Field dur = r.require("duration_s");
    s.duration_s = dur.positive();
    const double ticks = s.duration_s * s.rate_hz;
    s.ticks = std::llround(ticks);
    if (std::fabs(ticks - static_cast<double>(s.ticks)) > 1e-6 * std::max(1.0, ticks)) {
        dur.fail("is not a whole number of control periods at " + std::to_string(s.rate_hz) + " Hz");
    }
    // Tick counters are 32-bit signed in the firmware and the logs.
    if (s.ticks > kMaxTicks) {
        dur.fail("is too long: " + std::to_string(s.ticks) + " ticks at " + std::to_string(s.rate_hz) +
                 " Hz (at most " + std::to_string(kMaxTicks) + ")");
    }
    if (const auto f = r.get("scalar")) {
        const std::string sc = f->one_of({"fixed", "double", "float"});
        s.scalar = sc == "fixed" ? Scalar::kFixed : sc == "double" ? Scalar::kDouble : Scalar::kFloat;
    }

    s.initial = read_initial(r.require("initial"), s.chain);
    s.controller = read_controller(r.require("controller"), s.chain);
    s.reference = read_reference(r.require("reference"), s.chain, s.initial.q, s.duration_s);
    s.plant.viscous.assign(static_cast<size_t>(s.dof), 0.0);
    s.plant.coulomb.assign(static_cast<size_t>(s.dof), 0.0);
    if (const auto f = r.get("plant")) s.plant = read_plant(*f, s.chain, display_name, options);
    if (const auto f = r.get("sensors")) s.sensors = read_sensors(*f, s.rate_hz);
    if (const auto f = r.get("disturbances")) s.disturbances = read_disturbances(*f, s.chain);
    if (const auto f = r.get("supervisor")) s.supervisor = read_supervisor(*f, s.chain);
    if (const auto f = r.get("faults")) s.faults = read_faults(*f, s.chain, s.duration_s);
    if (const auto f = r.get("commands")) s.commands = read_commands(*f, s.chain, s.duration_s);
    if (const auto f = r.get("expect")) s.expect = read_expectations(*f, s.dof);
    r.finish("a scenario");
    return s;
}

// Where content and document markers stand, line by line (1-based; 0: none).
struct TextShape {
    int first_content_line = 0;
    int second_document_line = 0;
};

TextShape text_shape(const std::string& text) {
    TextShape shape;
    std::istringstream lines(text);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
        // A "---" at column 1 always starts a document, even after a block scalar.
        const bool marker =
            line.rfind("---", 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
        if (marker && shape.first_content_line != 0) {
            shape.second_document_line = n;
            return shape;
        }
        const size_t b = line.find_first_not_of(" \t\r");
        const bool content = b != std::string::npos && line[b] != '#' && !(b == 0 && line[0] == '%') && !marker;
        if (content && shape.first_content_line == 0) shape.first_content_line = n;
    }
    return shape;
}

}  // namespace

plant::Chain load_robot(const Field& f, const std::string& robot, const std::string& display_name,
                        const LoadOptions& options, std::string& urdf_path) {
    const auto& names = builtin_robot_names();
    std::error_code ec;
    if (std::find(names.begin(), names.end(), robot) != names.end()) {
        urdf_path = (fs::path(options.robots_dir) / (robot + ".urdf")).string();
        if (!fs::is_regular_file(urdf_path, ec)) {
            f.fail("built-in robot '" + robot + "': " + urdf_path + " not found (robots directory " +
                   options.robots_dir + ")");
        }
    } else {
        fs::path p(robot);
        if (p.is_relative()) p = fs::path(display_name).parent_path() / p;
        urdf_path = p.string();
        if (!fs::is_regular_file(urdf_path, ec)) {
            std::string list;
            for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
            f.fail("unknown robot '" + robot + "': not a built-in robot (" + list + ") and no file " + urdf_path);
        }
    }
    try {
        return plant::load_chain(urdf_path);
    } catch (const plant::ModelError& e) {
        f.fail(std::string("cannot load the robot: ") + e.what());
    }
}

const std::vector<std::string>& builtin_robot_names() {
    static const std::vector<std::string> names{"rrr3", "planar2", "rprp4", "omni3", "iiwa14"};
    return names;
}

Scenario load_scenario_text(const std::string& text, const std::string& display_name, const LoadOptions& options) {
    // YAML::Load, not LoadAll: yaml-cpp 0.7's LoadAll never returns (and
    // allocates without end) on a stray ',' at block level (yaml-cpp #1040).
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw ScenarioError(location(display_name, e.mark) + "YAML syntax: " + e.msg);
    }
    const TextShape shape = text_shape(text);
    // YAML::Load reads the first document only: refuse a second one.
    if (shape.second_document_line != 0) {
        throw ScenarioError(display_name + ":" + std::to_string(shape.second_document_line) +
                            ":1: a second YAML document ('---'); a scenario file holds one");
    }
    // On some malformed input (a ',' outside brackets) yaml-cpp gives nothing, no error.
    if ((!root.IsDefined() || root.IsNull()) && shape.first_content_line != 0) {
        throw ScenarioError(display_name + ":" + std::to_string(shape.first_content_line) +
                            ":1: YAML syntax: no document could be read from here (a ',' outside brackets?)");
    }
    if (!root.IsDefined() || root.IsNull()) throw ScenarioError(display_name + ": empty scenario file");
    try {
        return read_scenario(root, display_name, options);
    } catch (const YAML::Exception& e) {  // e.g. an alias yaml-cpp cannot resolve
        throw ScenarioError(location(display_name, e.mark) + "YAML: " + e.msg);
    }
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ScenarioError(path + ": cannot open the scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw ScenarioError(path + ": cannot read the scenario file");
    return load_scenario_text(text.str(), path, options);
}

}  // namespace tauq::scenario
