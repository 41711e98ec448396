// Scenario loader (host/scenario/): every example in host/scenarios/ loads,
// defaults are applied, each class of error gives its exact
// "FILE:LINE:COL: field '...': ..." message, fault and disturbance lists
// parse, and expect: bounds evaluate to the right pass/fail lines.
// Run from the repository root (robots from plant/robots, or
// $TAUQ_ROBOTS_DIR).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "host/scenario/expectations.hpp"
#include "host/scenario/scenario_loader.hpp"

#include "support/cmocka.hpp"

namespace sc = tauq::scenario;
namespace fs = std::filesystem;

namespace {

sc::LoadOptions options() {
    sc::LoadOptions o;
    const char* env = std::getenv("TAUQ_ROBOTS_DIR");
    if (env != nullptr && *env != '\0') o.robots_dir = env;
    return o;
}

// A valid scenario; the error cases change one line of it.
const char* kBase =
    "robot: rrr3\n"      // 1
    "duration_s: 1\n"    // 2
    "initial:\n"         // 3
    "  q: [0, 0, 0]\n"   // 4
    "controller:\n"      // 5
    "  kind: pd\n"       // 6
    "  kp: 1\n"          // 7
    "  kd: 1\n"          // 8
    "reference:\n"       // 9
    "  kind: step\n"     // 10
    "  q: [0, 0, 0]\n";  // 11

sc::Scenario load(const std::string& text, const std::string& name = "dir/t.yaml") {
    return sc::load_scenario_text(text, name, options());
}

// The message of the ScenarioError that loading `text` (or the file `path`) throws ("" if none).
std::string error_of(const std::string& text, const std::string& name = "dir/t.yaml") {
    try {
        load(text, name);
    } catch (const sc::ScenarioError& e) {
        return e.what();
    }
    return "";
}
std::string error_of_file(const std::string& path) {
    try {
        sc::load_scenario(path, options());
    } catch (const sc::ScenarioError& e) {
        return e.what();
    }
    return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) {
        std::fprintf(stderr, "test bug: '%s' not in the base scenario\n", from.c_str());
        std::abort();
    }
    return text.replace(at, from.size(), to);
}

// A scenario text and the exact message loading it must give.
struct ErrorCase {
    std::string text;
    std::string message;
};

// ---------------------------------------------------------------------------

void every_example_loads(void** /*state*/) {
    int count = 0;
    std::vector<std::string> kinds, references;
    for (const auto& entry : fs::directory_iterator("host/scenarios")) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string path = entry.path().string();
        try {
            const sc::Scenario s = sc::load_scenario(path, options());
            assert_string_equal(s.name.c_str(), entry.path().stem().string().c_str());
            assert_true(s.ticks > 0);
            assert_false(s.expect.empty());
            kinds.push_back(s.controller.kind);
            references.push_back(sc::reference_name(s.reference.kind));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", e.what());
            fail();
        }
        ++count;
    }
    std::printf("# %d example scenarios load\n", count);
    assert_true(count >= 45);
    const auto has = [](const std::vector<std::string>& v, const std::string& x) {
        for (const std::string& s : v) {
            if (s == x) return true;
        }
        return false;
    };
    for (const char* k : {"pid", "p", "pd", "pd_gravity", "computed_torque", "clik", "js_id_ik", "os_id", "impedance",
                          "task_jt", "task_pinv", "task_dpinv", "task_nullspace"}) {
        if (!has(kinds, k)) std::fprintf(stderr, "no example uses controller %s\n", k);
        assert_true(has(kinds, k));
    }
    for (const char* r : {"step", "joint_move", "waypoints", "sinusoid", "line", "circle"}) {
        if (!has(references, r)) std::fprintf(stderr, "no example uses reference %s\n", r);
        assert_true(has(references, r));
    }
}

void seed_values_read_back(void** /*state*/) {
    const sc::Scenario s = sc::load_scenario("host/scenarios/rrr3_js_full.yaml", options());
    assert_int_equal(s.dof, 3);
    assert_true(std::fabs(s.initial.q[1] - M_PI / 4) < 1e-15);
    assert_true(std::fabs(s.initial.q[2] + M_PI / 2) < 1e-15);
    assert_string_equal(s.controller.variant.c_str(), "full");
    assert_true(std::fabs(s.controller.gains.at("wn").at(2) - 4 * M_PI) < 1e-12);
    assert_int_equal(static_cast<int>(s.sensors.kind), static_cast<int>(sc::SensorKind::kIdeal));

    const sc::Scenario w = sc::load_scenario("host/scenarios/omni3_js_id_load.yaml", options());
    assert_int_equal(static_cast<int>(w.reference.points.size()), 3);
    assert_true(w.reference.initial_hold_s == 2);
    assert_true(w.reference.points[0].hold_s == 1);
    assert_int_equal(static_cast<int>(w.disturbances.size()), 1);
    assert_true(w.disturbances[0].value[1] == 0.1 && std::isinf(w.disturbances[0].end_s));
    assert_int_equal(static_cast<int>(w.expect[0].hi.size()), 3);  // per-joint bound
}

void defaults_applied(void** /*state*/) {
    const sc::Scenario s = load(kBase, "some/dir/my_case.yaml");
    assert_string_equal(s.name.c_str(), "my_case");
    assert_string_equal(error_of(kBase, "x/my case.yaml").c_str(),
                        "x/my case.yaml:1:1: field 'name': 'my case' is not a valid name (letters, digits, '_', '-', "
                        "'.'; not starting with '.'); it comes from the file name, give name:");
    assert_string_equal(error_of("", "x/e.yaml").c_str(), "x/e.yaml: empty scenario file");
    // A URDF path instead of a built-in name: relative to the scenario file's directory.
    const sc::Scenario u =
        load(replace(kBase, "robot: rrr3", "robot: ../../plant/robots/omni3.urdf"), "host/scenarios/by_path.yaml");
    assert_string_equal(u.urdf_path.c_str(), "host/scenarios/../../plant/robots/omni3.urdf");
    assert_int_equal(u.dof, 3);
    assert_string_equal(u.chain.name.c_str(), "omni3");
    assert_string_equal(s.robot.c_str(), "rrr3");
    assert_int_equal(s.dof, 3);
    assert_int_equal(s.rate_hz, 1000);
    assert_int_equal(s.ticks, 1000);
    assert_int_equal(static_cast<int>(s.scalar), static_cast<int>(sc::Scalar::kFixed));
    assert_true(s.initial.qd == std::vector<double>(3, 0.0));
    assert_false(s.initial.ee.has_value());
    assert_true(s.reference.start_s == 0);
    assert_string_equal(s.reference.profile.c_str(), "trapezoid");
    assert_int_equal(s.plant.substeps, 0);  // not given: the engine's default
    assert_int_equal(sc::plant_substeps(s.plant), 4);
    assert_int_equal(s.plant.counts_per_rev, 1 << 20);
    assert_int_equal(s.plant.counts_per_m, 1 << 20);
    assert_true(s.plant.viscous == std::vector<double>(3, 0.0) && s.plant.coulomb == std::vector<double>(3, 0.0));
    assert_true(s.plant.payload_kg == 0 && s.plant.noise_counts == 0 && !s.plant.brake && s.plant.seed == 1);
    assert_int_equal(static_cast<int>(s.sensors.kind), static_cast<int>(sc::SensorKind::kEncoders));
    assert_true(s.sensors.cutoff_hz == 200);
    assert_true(s.disturbances.empty() && s.faults.empty() && s.expect.empty());
    assert_true(s.controller.gains.at("kp").at(2) == 1);  // a scalar gain applies to every joint

    // Kind-specific defaults.
    const sc::Scenario c =
        load(replace(replace(kBase, "  kind: pd\n  kp: 1\n  kd: 1\n",
                             "  kind: clik\n  wn: 5\n  zeta: 1\n  kp_task: 10\n  kd_task: 2\n"),
                     "  kind: step\n  q: [0, 0, 0]\n", "  kind: line\n  to: [1, 0, 1]\n  duration_s: 0.5\n"));
    assert_string_equal(c.controller.loop.c_str(), "closed");
    assert_false(c.reference.from.has_value());
    assert_false(c.reference.accel_time_s.has_value());
    const sc::Scenario i =
        load(replace(kBase, "  kind: pd\n  kp: 1\n  kd: 1\n", "  kind: impedance\n  kp: 100\n  kd: 20\n"));
    assert_true(i.controller.gains.at("md").at(0) == 1);
    const sc::Scenario n = load(replace(kBase, "  q: [0, 0, 0]\ncontroller", "  ee: [1, 0, 1]\ncontroller"));
    assert_true(n.initial.ee.has_value() && n.initial.q.empty());
}

void full_sections(void** /*state*/) {
    const std::string text = std::string(kBase) +
                             "rate_hz: 500\n"
                             "scalar: double\n"
                             "plant:\n"
                             "  substeps: 8\n"
                             "  friction: {viscous: [1, 2, 3], coulomb: 0.5}\n"
                             "  payload_kg: 2\n"
                             "  encoder: {counts_per_rev: 4096, counts_per_m: 100000, noise_counts: 1.5}\n"
                             "  seed: 42\n"
                             "  brake: true\n"
                             "sensors: {kind: encoders, cutoff_hz: 50}\n"
                             "disturbances:\n"
                             "  - {kind: ee_force, value: [1, 2, 3], start_s: 0.2, end_s: 0.4}\n"
                             "faults:\n"
                             "  - {kind: encoder_jump, t_s: 0.5, joint: 2, params: {counts: 1000}}\n"
                             "  - {kind: frame_drop, t_s: 0.1}\n"
                             "expect:\n"
                             "  final_state: stopped\n"
                             "  faults: {includes: [encoder_jump]}\n"
                             "  fault_detection_ticks: {max: 2}\n";
    const sc::Scenario s = load(text);
    assert_int_equal(s.rate_hz, 500);
    assert_int_equal(s.ticks, 500);
    assert_int_equal(static_cast<int>(s.scalar), static_cast<int>(sc::Scalar::kDouble));
    assert_int_equal(s.plant.substeps, 8);
    assert_true(s.plant.viscous[2] == 3 && s.plant.coulomb[1] == 0.5);
    assert_true(s.plant.counts_per_rev == 4096 && s.plant.counts_per_m == 100000 && s.plant.noise_counts == 1.5);
    assert_true(s.plant.seed == 42 && s.plant.brake && s.plant.payload_kg == 2);
    assert_true(s.sensors.cutoff_hz == 50);
    assert_true(s.disturbances[0].end_s == 0.4);
    assert_int_equal(static_cast<int>(s.faults.size()), 2);
    assert_true(s.faults[0].joint == 2 && s.faults[0].params.at("counts") == 1000);
    assert_false(s.faults[1].joint.has_value());
    assert_int_equal(static_cast<int>(s.expect.size()), 3);
    assert_int_equal(s.expect[0].line, 28);
    assert_int_equal(s.expect[0].column, 3);
}

// commands: (docs/scenario-format.md): values read back; supervisor.stop_jerk.
void timed_commands(void** /*state*/) {
    const sc::Scenario s = load(std::string(kBase) +
                                "supervisor: {stop_jerk: 50}\n"
                                "commands:\n"
                                "  - {at: 0.25, trajectory: {kind: joint_move, to: [0.5, 1, -1], vmax: 1, amax: 2, jmax: [10, 20, 30]}}\n"
                                "  - {at: 0.5, trajectory: {kind: joint_velocity, v: 0.5, vmax: 1, amax: 2, jmax: 10}}\n"
                                "  - {at: 0.75, stop: 1}\n");
    assert_int_equal(static_cast<int>(s.commands.size()), 3);
    assert_int_equal(static_cast<int>(s.commands[0].kind), static_cast<int>(sc::TimedCommand::Kind::kJointMove));
    assert_true(s.commands[0].at_s == 0.25 && s.commands[0].values[2] == -1 && s.commands[0].limits.jmax->at(2) == 30);
    assert_int_equal(static_cast<int>(s.commands[1].kind), static_cast<int>(sc::TimedCommand::Kind::kJointVelocity));
    assert_true(s.commands[1].values.size() == 3 && s.commands[1].values[1] == 0.5);
    assert_int_equal(static_cast<int>(s.commands[2].kind), static_cast<int>(sc::TimedCommand::Kind::kStop));
    assert_int_equal(s.commands[2].stop_category, 1);
    assert_true(s.supervisor.stop_jerk && (*s.supervisor.stop_jerk)[2] == 50);
}

// plant.robot and plant.perturb (host/scenario/plant_mismatch.hpp): values
// read back, perturb friction adds to plant.friction, and each bad field
// gives its located message.
void model_mismatch(void** /*state*/) {
    const std::string plant = std::string(kBase) +
                              "plant:\n"                                                       // 12
                              "  robot: rrr3\n"                                                // 13
                              "  friction: {viscous: [1, 2, 3], coulomb: 0.5}\n"               // 14
                              "  perturb:\n"                                                   // 15
                              "    mass_scale: [1.2, 1, 0.8]\n"                                // 16
                              "    inertia_scale: 1.5\n"                                       // 17
                              "    com_offset: [[0, 0, 0.01], [0, 0, 0], [0.02, 0, 0]]\n"      // 18
                              "    viscous: [0.5, -1, 0]\n"                                    // 19
                              "    coulomb: 0.25\n";                                           // 20
    const sc::Scenario s = load(plant);
    assert_string_equal(s.plant.robot.c_str(), "rrr3");
    assert_true(s.plant.body.has_value() && s.plant.body->dof() == 3);
    assert_true(s.plant.perturb.mass_scale == std::vector<double>({1.2, 1, 0.8}));
    assert_true(s.plant.perturb.inertia_scale == std::vector<double>(3, 1.5));
    assert_true(s.plant.perturb.com_offset[2][0] == 0.02 && s.plant.perturb.com_offset[0][2] == 0.01);
    assert_true(s.plant.viscous == std::vector<double>({1.5, 1, 3}));
    assert_true(s.plant.coulomb == std::vector<double>(3, 0.75));
    const sc::Scenario nominal = load(kBase);
    assert_false(nominal.plant.body.has_value());
    assert_true(nominal.plant.perturb.empty());

    const std::vector<ErrorCase> cases = {
        {replace(plant, "  robot: rrr3\n", "  robot: planar2\n"),
         "dir/t.yaml:13:10: field 'plant.robot': robot 'planar2' has 2 movable joints, the scenario's robot 'rrr3' 3; "
         "the plant must have the firmware's joints"},
        {replace(plant, "  robot: rrr3\n", "  robot: nosuch\n"),
         "dir/t.yaml:13:10: field 'plant.robot': unknown robot 'nosuch': not a built-in robot (rrr3, planar2, rprp4, "
         "omni3, iiwa14) and no file dir/nosuch"},
        {replace(plant, "mass_scale: [1.2, 1, 0.8]", "mass_scale: [1.2, 0, 0.8]"),
         "dir/t.yaml:16:23: field 'plant.perturb.mass_scale[1]': must be greater than 0, got 0"},
        {replace(plant, "mass_scale: [1.2, 1, 0.8]", "mass_scale: [1.2, 1]"),
         "dir/t.yaml:16:17: field 'plant.perturb.mass_scale': expected 3 values (one per link of rrr3), got 2"},
        {replace(plant, "[0.02, 0, 0]]", "[0.02, 0]]"),
         "dir/t.yaml:18:43: field 'plant.perturb.com_offset[2]': expected 3 values, got 2"},
        {replace(plant, "viscous: [0.5, -1, 0]", "viscous: [0.5, -3, 0]"),
         "dir/t.yaml:19:20: field 'plant.perturb.viscous[1]': joint 2: plant.friction.viscous + this is -1, friction "
         "must stay >= 0"},
        {replace(plant, "    coulomb: 0.25\n", "    coulomb: 0.25\n    mass: 2\n"),
         "dir/t.yaml:21:5: field 'plant.perturb.mass': unknown field for plant.perturb (fields: com_offset, coulomb, "
         "inertia_scale, mass_scale, viscous)"},
    };
    for (const ErrorCase& c : cases) {
        const std::string got = error_of(c.text);
        if (got != c.message) std::fprintf(stderr, "got:  %s\nwant: %s\n", got.c_str(), c.message.c_str());
        assert_string_equal(got.c_str(), c.message.c_str());
    }
}

void numbers_with_pi(void** /*state*/) {
    const auto is = [](const char* t, double v) {
        const std::optional<double> got = sc::parse_number(t);
        return got.has_value() && std::fabs(*got - v) < 1e-15;
    };
    assert_true(is("-pi/2", -M_PI / 2));
    assert_true(is("3*pi/4", 3 * M_PI / 4));
    assert_true(is("0.5 * pi", M_PI / 2));
    assert_true(is("-2", -2));
    assert_true(is("1e-3", 1e-3));
    assert_true(is("pi", M_PI));
    for (const char* bad : {"", "abc", "pi/0", "nan", "inf", "0x10", "2**pi", "pi/", "1 2"}) {
        if (sc::parse_number(bad).has_value()) std::fprintf(stderr, "'%s' parsed\n", bad);
        assert_false(sc::parse_number(bad).has_value());
    }
}

// One case per class of error; the position is that of the offending
// key or value (1-based line:column).
void error_messages(void** /*state*/) {
    const std::string b = kBase;
    const ErrorCase cases[] = {
        // Unknown key (at the key), with the allowed fields.
        {b + "colour: red\n",
         "dir/t.yaml:12:1: field 'colour': unknown field for a scenario (fields: commands, controller, description, "
         "disturbances, duration_s, expect, faults, initial, name, plant, rate_hz, reference, robot, scalar, "
         "sensors, supervisor)"},
        {replace(b, "  kd: 1\n", "  kd: 1\n  ki: 3\n"),
         "dir/t.yaml:9:3: field 'controller.ki': unknown field for controller kind 'pd' (fields: friction, kd, kind, kp)"},
        // Wrong type.
        {replace(b, "duration_s: 1", "duration_s: soon"),
         "dir/t.yaml:2:13: field 'duration_s': expected a number (decimal, or a product/quotient with pi such "
         "as -pi/2), got 'soon'"},
        {replace(b, "  q: [0, 0, 0]\ncontroller", "  q: 0\ncontroller"),
         "dir/t.yaml:4:6: field 'initial.q': expected a list of 3 numbers (one per joint of rrr3), got '0'"},
        {replace(b, "reference:\n", "sensors: ideal\nreference:\n"),
         "dir/t.yaml:9:10: field 'sensors': expected a map, got 'ideal'"},
        // Out of range.
        {replace(b, "duration_s: 1", "duration_s: -1"),
         "dir/t.yaml:2:13: field 'duration_s': must be positive, got -1"},
        {b + "rate_hz: 0\n", "dir/t.yaml:12:10: field 'rate_hz': must be in [1, 65535], got '0'"},
        {replace(b, "duration_s: 1", "duration_s: 0.0005"),
         "dir/t.yaml:2:13: field 'duration_s': is not a whole number of control periods at 1000 Hz"},
        {replace(b, "  kp: 1\n", "  kp: [1, -2, 1]\n"),
         "dir/t.yaml:7:11: field 'controller.kp[1]': must be at least 0, got -2"},
        // Wrong list length against the robot's DOF.
        {replace(b, "  q: [0, 0, 0]\ncontroller", "  q: [0, 0]\ncontroller"),
         "dir/t.yaml:4:6: field 'initial.q': expected 3 values (one per joint of rrr3), got 2"},
        {replace(b, "  kd: 1\n", "  kd: [1, 1, 1, 1]\n"),
         "dir/t.yaml:8:7: field 'controller.kd': expected 3 values, got 4"},
        // Outside the joint limits (at the element).
        {replace(b, "  kind: step\n  q: [0, 0, 0]\n", "  kind: step\n  q: [0, 7, 0]\n"),
         "dir/t.yaml:11:10: field 'reference.q[1]': joint 2 (rrr3_joint_2) = 7 rad is outside its limits "
         "[-6.28319, 6.28319] rad"},
        // os_id's orientation flag against the robot: position only on 3 joints, the pose on 6 or more.
        {replace(b, "  kind: pd\n", "  kind: os_id\n  orientation: true\n"),
         "dir/t.yaml:7:16: field 'controller.orientation': os_id on a 3-joint robot controls the end-effector "
         "position only: orientation must be false"},
        {"robot: iiwa14\nduration_s: 1\ninitial:\n  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]\ncontroller:\n  kind: os_id\n"
         "  kp: 1\n  kd: 1\nreference:\n  kind: step\n  ee: [0.5, 0, 0.5]\n",
         "dir/t.yaml:6:3: field 'controller': os_id on a 7-joint robot controls the end-effector pose: give "
         "orientation: true"},
        // Unknown kind.
        {replace(b, "  kind: pd\n", "  kind: lqr\n"),
         "dir/t.yaml:6:9: field 'controller.kind': unknown value 'lqr' (one of: pid, p, pd, pd_gravity, "
         "computed_torque, clik, js_id_ik, os_id, impedance, task_jt, task_pinv, task_dpinv, task_nullspace)"},
        {b + "faults:\n  - {kind: gremlin, t_s: 0}\n",
         "dir/t.yaml:13:12: field 'faults[0].kind': unknown value 'gremlin' (one of: encoder_stuck, "
         "encoder_jump, encoder_noise, encoder_dropout, torque_loss, torque_weak, actuator_saturation, "
         "impact_force, payload_change, frame_drop, frame_corrupt, frame_delay, frame_duplicate)"},
        // Missing required field (at the enclosing map).
        {replace(b, "  kd: 1\n", ""), "dir/t.yaml:6:3: field 'controller.kd': missing required field"},
        {replace(b, "robot: rrr3\n", ""), "dir/t.yaml:1:1: field 'robot': missing required field"},
        // Timed commands: range, time order, |v| <= vmax, one of trajectory / stop.
        {b + "commands:\n  - {at: 0.5, stop: 2}\n", "dir/t.yaml:13:21: field 'commands[0].stop': must be in [0, 1], got '2'"},
        {b + "commands:\n  - {at: 1, stop: 1}\n",
         "dir/t.yaml:13:10: field 'commands[0].at': must be before the end of the run (duration_s 1 s)"},
        {b + "commands:\n  - {at: 0.5, stop: 1}\n  - {at: 0.2, stop: 0}\n",
         "dir/t.yaml:14:10: field 'commands[1].at': commands must be in time order (the one before is at 0.5 s)"},
        {b + "commands:\n  - {at: 0.5}\n", "dir/t.yaml:13:5: field 'commands[0].trajectory': missing required field (give trajectory or stop)"},
        {b + "commands:\n  - {at: 0.5, trajectory: {kind: joint_velocity, v: [0, 2, 0], vmax: 1, amax: 2, jmax: 10}}\n",
         "dir/t.yaml:13:53: field 'commands[0].trajectory.v': joint 2: |v| 2 exceeds vmax 1"},
        {b + "faults:\n  - {kind: torque_loss, t_s: 0.5}\n",
         "dir/t.yaml:13:5: field 'faults[0].joint': missing required field"},
        {replace(b, "  kind: pd\n  kp: 1\n  kd: 1\n", "  kind: pid\n  wn: 3\n"),
         "dir/t.yaml:6:3: field 'controller.zeta': missing required field"},
        // Contradictions.
        {replace(b, "  kd: 1\n", "  kd: 1\n  wn: 2\n").replace(b.find("kind: pd"), 8, "kind: pid"),
         "dir/t.yaml:7:7: field 'controller.kp': give either kp/kd or wn/zeta, not both"},
        // Unknown metric, bad bound shapes.
        {b + "expect:\n  happiness: {min: 1}\n",
         "dir/t.yaml:13:3: field 'expect.happiness': unknown metric (metrics: rms_joint_error_rad, "
         "max_joint_error_rad, overshoot_pct, peak_torque_nm, peak_ref_jerk, stopping_distance, settling_time_s, "
         "rms_ee_error_m, max_ee_error_m, final_ee_error_m, peak_ee_speed_mps, time_to_within_1mm_s, "
         "time_to_within_3mm_s, torque_saturation_ticks, fault_detection_ticks, real_time_factor, "
         "wall_time_s, final_state, faults)"},
        {b + "expect:\n  rms_ee_error_m: {max: [1, 2, 3]}\n",
         "dir/t.yaml:13:25: field 'expect.rms_ee_error_m.max': expected a number (rms_ee_error_m is one value)"},
        {b + "expect:\n  overshoot_pct: {max: [1, 2]}\n",
         "dir/t.yaml:13:24: field 'expect.overshoot_pct.max': expected 3 values, got 2"},
        {b + "expect:\n  overshoot_pct: {below: 1}\n",
         "dir/t.yaml:13:19: field 'expect.overshoot_pct.below': unknown field for a bound (max, min, between) "
         "(fields: between, max, min)"},
        {b + "expect:\n  final_state: asleep\n",
         "dir/t.yaml:13:16: field 'expect.final_state': unknown value 'asleep' (one of: boot, idle, run, "
         "stopping, stopped, fault)"},
        // Duplicate key, empty value, unknown robot, syntax.
        {b + "duration_s: 2\n", "dir/t.yaml:12:1: field 'duration_s': duplicate key"},
        {replace(b, "  kd: 1\n", "  kd:\n"), "dir/t.yaml:8:3: field 'controller.kd': has no value"},
        {replace(b, "robot: rrr3", "robot: r2d2"),
         "dir/t.yaml:1:8: field 'robot': unknown robot 'r2d2': not a built-in robot (rrr3, planar2, rprp4, "
         "omni3, iiwa14) and no file dir/r2d2"},
        {replace(b, "  q: [0, 0, 0]\ncontroller", "  q: [0, 0, 0\ncontroller"),
         "dir/t.yaml:5:11: YAML syntax: end of sequence flow not found"},
        // Cross-field checks.
        {b + "disturbances:\n  - {kind: ee_force, value: [1, 0, 0], start_s: 2, end_s: 1}\n",
         "dir/t.yaml:13:59: field 'disturbances[0].end_s': must be after start_s (2 s), got 1"},
        {replace(b, "  kind: step\n  q: [0, 0, 0]\n", "  kind: step\n  q: [0, 0, 0]\n  start_s: 1\n"),
         "dir/t.yaml:12:12: field 'reference.start_s': must be before the end of the run (duration_s 1 s), "
         "got 1 s"},
        {replace(b, "  kind: step\n  q: [0, 0, 0]\n", "  kind: joint_move\n  to: [1, 1, 1]\n  vmax: 1\n"),
         "dir/t.yaml:10:3: field 'reference.amax': missing required field (a trapezoid move without "
         "duration_s needs vmax, amax)"},
        {b + "---\nrobot: rrr3\n", "dir/t.yaml:12:1: a second YAML document ('---'); a scenario file holds one"},
        {"# a comment\n, robot: rrr3\n",
         "dir/t.yaml:2:1: YAML syntax: no document could be read from here (a ',' outside brackets?)"},
        {replace(b, "duration_s: 1", "duration_s: 3000000"),
         "dir/t.yaml:2:13: field 'duration_s': is too long: 3000000000 ticks at 1000 Hz (at most 2147483647)"},
        {b + "name: my case\n",
         "dir/t.yaml:12:7: field 'name': 'my case' is not a valid name (letters, digits, '_', '-', '.'; not "
         "starting with '.')"},
        {b + "sensors: {kind: encoders, cutoff_hz: 600}\n",
         "dir/t.yaml:12:38: field 'sensors.cutoff_hz': cutoff_hz 600 Hz must be below half the control rate "
         "(500 Hz)"},
    };
    int mismatches = 0;
    for (const ErrorCase& c : cases) {
        const std::string got = error_of(c.text);
        if (got == c.message) continue;
        std::fprintf(stderr, "expected: %s\n     got: %s\n", c.message.c_str(), got.c_str());
        ++mismatches;
    }
    std::printf("# %zu error cases\n", sizeof cases / sizeof cases[0]);
    assert_int_equal(mismatches, 0);
}

void loading_a_file(void** /*state*/) {
    const fs::path dir = fs::temp_directory_path() / ("tauq_scenario_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "case.yaml";
    {
        std::FILE* f = std::fopen(file.c_str(), "w");
        assert_non_null(f);
        const std::string text = replace(kBase, "duration_s: 1", "duration_s: -3");
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
    }
    const auto before = fs::last_write_time(file);
    const std::string want = file.string() + ":2:13: field 'duration_s': must be positive, got -3";
    assert_string_equal(error_of_file(file.string()).c_str(), want.c_str());
    // Loading writes nothing: the directory holds only the file, unchanged.
    assert_true(fs::last_write_time(file) == before);
    assert_int_equal(static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator())), 1);
    const std::string missing = (dir / "missing.yaml").string();
    assert_string_equal(error_of_file(missing).c_str(), (missing + ": cannot open the scenario file").c_str());
    fs::remove_all(dir);
}

void expectations_pass_and_fail(void** /*state*/) {
    const sc::Scenario s = load(std::string(kBase) +
                                "expect:\n"
                                "  rms_joint_error_rad: {max: [0.01, 0.02, 0.03]}\n"
                                "  overshoot_pct: {between: [[0, 1], [0, 2], [5, 10]]}\n"
                                "  settling_time_s: {min: 0.1, max: 0.5}\n"
                                "  peak_ee_speed_mps: {max: 5}\n"
                                "  final_state: {equals: stopped}\n"
                                "  faults: {none: true}\n");
    sc::Metrics m;
    m.values["rms_joint_error_rad"] = {0.005, 0.025, 0.03};  // joint 2 fails
    m.values["overshoot_pct"] = {0.5, 2, 4};                 // joint 3 fails (below 5)
    m.values["settling_time_s"] = {0.3};
    m.final_state = "fault";
    m.faults = {"following_error"};
    const std::vector<sc::CheckResult> r = sc::evaluate(s.expect, m);
    std::vector<std::string> lines;
    for (const sc::CheckResult& c : r) lines.push_back(c.line);
    const std::vector<std::string> want{
        "PASS rms_joint_error_rad q1 = 0.005 (max 0.01)",   "FAIL rms_joint_error_rad q2 = 0.025 (max 0.02)",
        "PASS rms_joint_error_rad q3 = 0.03 (max 0.03)",    "PASS overshoot_pct q1 = 0.5 (between 0 and 1)",
        "PASS overshoot_pct q2 = 2 (between 0 and 2)",      "FAIL overshoot_pct q3 = 4 (between 5 and 10)",
        "PASS settling_time_s = 0.3 (between 0.1 and 0.5)", "FAIL peak_ee_speed_mps: not measured (max 5)",
        "FAIL final_state = fault (expected stopped)",      "FAIL faults: following_error (expected none)",
    };
    assert_int_equal(static_cast<int>(lines.size()), static_cast<int>(want.size()));
    for (size_t i = 0; i < want.size(); ++i) {
        if (lines[i] != want[i])
            std::fprintf(stderr, "line %zu: '%s', expected '%s'\n", i, lines[i].c_str(), want[i].c_str());
        assert_string_equal(lines[i].c_str(), want[i].c_str());
    }
    assert_false(sc::all_pass(r));

    // The same bounds all met; a NaN never passes; includes.
    m.values["rms_joint_error_rad"] = {0.005, 0.015, 0.01};
    m.values["overshoot_pct"] = {0.5, 2, 6};
    m.values["peak_ee_speed_mps"] = {4.9};
    m.final_state = "stopped";
    m.faults.clear();
    assert_true(sc::all_pass(sc::evaluate(s.expect, m)));
    m.values["peak_ee_speed_mps"] = {std::nan("")};
    assert_false(sc::all_pass(sc::evaluate(s.expect, m)));

    const sc::Scenario f = load(std::string(kBase) + "expect:\n  faults: {includes: [encoder_jump, watchdog]}\n");
    sc::Metrics fm;
    fm.faults = {"encoder_jump"};
    const std::vector<sc::CheckResult> fr = sc::evaluate(f.expect, fm);
    assert_int_equal(static_cast<int>(fr.size()), 2);
    assert_string_equal(fr[0].line.c_str(), "PASS faults include encoder_jump");
    assert_string_equal(fr[1].line.c_str(), "FAIL faults lack watchdog");
}

// Mutated examples (a character deleted, replaced by YAML punctuation, or a
// line doubled) must load or fail with a ScenarioError, never anything else.
void mutations_give_scenario_errors(void** /*state*/) {
    const char punct[] = ":-[]{},#&*!|>'\"%@` \n0.";
    uint32_t rng = 12345;
    const auto next = [&rng] { return rng = rng * 1664525u + 1013904223u; };
    int loaded = 0, rejected = 0;
    for (const auto& entry : fs::directory_iterator("host/scenarios")) {
        if (entry.path().extension() != ".yaml") continue;
        std::FILE* f = std::fopen(entry.path().c_str(), "rb");
        assert_non_null(f);
        std::string text;
        char buf[4096];
        for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
        std::fclose(f);
        for (int i = 0; i < 40; ++i) {
            std::string m = text;
            const size_t at = next() % m.size();
            switch (next() % 3) {
                case 0: m.erase(at, 1); break;
                case 1: m[at] = punct[next() % (sizeof punct - 1)]; break;
                default: {
                    const size_t start = m.rfind('\n', at) == std::string::npos ? 0 : m.rfind('\n', at) + 1;
                    const size_t end = m.find('\n', at);
                    m.insert(start, m.substr(start, end == std::string::npos ? std::string::npos : end - start + 1));
                }
            }
            try {
                load(m, entry.path().string());
                ++loaded;
            } catch (const sc::ScenarioError&) {
                ++rejected;
            } catch (const std::exception& e) {
                std::fprintf(stderr, "%s, mutation %d: not a ScenarioError: %s\n", entry.path().c_str(), i, e.what());
                fail();
            }
        }
    }
    std::printf("# mutations: %d still load, %d rejected with a ScenarioError\n", loaded, rejected);
    assert_true(rejected > 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_example_loads),
        cmocka_unit_test(seed_values_read_back),
        cmocka_unit_test(defaults_applied),
        cmocka_unit_test(full_sections),
        cmocka_unit_test(numbers_with_pi),
        cmocka_unit_test(error_messages),
        cmocka_unit_test(loading_a_file),
        cmocka_unit_test(expectations_pass_and_fail),
        cmocka_unit_test(mutations_give_scenario_errors),
        cmocka_unit_test(model_mismatch),
        cmocka_unit_test(timed_commands),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
