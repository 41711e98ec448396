// A SIL scenario as plain data: what host/scenario/scenario_loader.cpp reads
// from a YAML file (docs/scenario-format.md) after validation. SI units,
// radians; joint vectors have the robot's DOF entries; times in seconds as
// written (the runner turns them into ticks). Nothing here is interpreted:
// solving an `ee` initial state by IK, designing gains from wn / zeta and
// running the reference are the runner's and the controllers' work.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plant/perturbation.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::scenario {

enum class Scalar { kFixed, kDouble, kFloat };
const char* scalar_name(Scalar s);  // "fixed", "double", "float"

using Vec3 = std::array<double, 3>;
constexpr double kForever = std::numeric_limits<double>::infinity();

// Where the arm starts: joint values, or an end-effector position that the
// runner solves by IK (from ik_guess, default the zero configuration).
struct Initial {
    std::vector<double> q;         // given, or empty when ee is
    std::optional<Vec3> ee;        // m, base frame
    std::vector<double> ik_guess;  // optional IK starting point for ee
    std::vector<double> qd;        // default zeros
};

// A gain as written: one value for every joint / task axis, or one per entry.
struct Gain {
    std::vector<double> values;  // 1 entry (broadcast) or one per joint / axis
    double at(size_t i) const { return values.size() == 1 ? values[0] : values.at(i); }
};

// `controller.friction`: the friction model the controller compensates
// (firmware/control/friction.hpp). off (default); model: the robot file's
// <dynamics damping friction> per joint; or explicit per-joint values.
struct FrictionSpec {
    std::string mode = "off";  // off | model | values
    std::vector<double> viscous, coulomb, offset, band;  // mode values: DOF entries each
};

struct Controller {
    std::string kind;          // pid, p, pd, pd_gravity, computed_torque, clik, js_id_ik, os_id, impedance, task_*
    std::string variant;       // computed_torque: full | gravity | decentralized; else empty
    std::string loop;          // clik / js_id_ik: open | closed; else empty
    bool feedforward = false;  // pid: add the model feedforward (seed 002 eq. 7)
    bool orientation = false;  // os_id / clik / js_id_ik: 6-D task (position + orientation)
    std::map<std::string, Gain> gains;  // name -> value (kp, kd, wn, zeta, kp_task, kn, vmax, ...)
    std::vector<double> rest;           // task_nullspace: resting posture (DOF entries), else empty
    unsigned task_axes = 7;             // task_*: controlled position axes, bit 0 x, 1 y, 2 z
    FrictionSpec friction;              // compensated by computed_torque, os_id, pd_gravity, pid (feedforward), ...

    bool has(const std::string& gain) const { return gains.count(gain) != 0; }
};

// Time-law limits of joint moves and waypoints (per joint; absent = none).
struct MoveLimits {
    std::optional<Gain> vmax, amax, jmax;
};

struct WaypointSpec {
    std::vector<double> q;
    double hold_s = 0;                 // at rest there after arriving
    std::optional<double> duration_s;  // of the move into this point (default: minimum time)
};

enum class ReferenceKind { kStep, kJointMove, kWaypoints, kSinusoid, kLine, kCircle, kFourier };
const char* reference_name(ReferenceKind k);  // "step", "joint_move", ...

struct Reference {
    ReferenceKind kind = ReferenceKind::kStep;
    double start_s = 0;  // the reference holds the initial state until then

    // step: exactly one of q / ee. joint_move: q is `to`.
    std::vector<double> q;
    std::optional<Vec3> ee;

    // joint_move, waypoints, line, circle
    std::string profile = "trapezoid";  // trapezoid | cubic | quintic | scurve (scurve: joint only)
    MoveLimits limits;                  // joint_move / waypoints
    std::optional<double> duration_s;   // joint_move (optional), line / circle (required)

    // waypoints
    double initial_hold_s = 0;
    std::vector<WaypointSpec> points;

    // sinusoid: q_des = offset + amplitude sin(2 pi freq t + phase); offset defaults to the initial q
    std::vector<double> offset, amplitude, freq_hz, phase;

    // fourier (firmware/traj/fourier.hpp): q = offset + sum_l a_l/(w l) sin(w l t) - b_l/(w l) cos(w l t),
    // w = 2 pi / period_s; `offset` above; a, b: per joint, one value per harmonic
    double period_s = 0;
    std::vector<std::vector<double>> fourier_a, fourier_b;

    // line / circle
    std::optional<Vec3> from;            // default: the end effector at start_s
    std::optional<Vec3> to;              // line
    std::optional<double> radius;        // circle: centre from + radius * y, normal x (seed 000) ...
    std::optional<Vec3> centre;          // ... or an explicit centre (radius = |from - centre|)
    std::optional<Vec3> normal;          // with centre; default x
    std::optional<double> accel_time_s;  // trapezoid: blend time ...
    std::optional<double> amax;          // ... or peak path acceleration, m/s²
};

// The plant's dynamics: the ODE rigid-body plant (contacts, Coulomb
// friction, payloads) or the RK4 reference plant (the model's own forward
// dynamics in double; faster, smooth effects only).
enum class PlantEngine { kOde, kReference };
const char* engine_name(PlantEngine e);  // "ode", "reference"
// The engine named `name`; false if there is none.
bool parse_engine(const std::string& name, PlantEngine* out);
struct PlantOptions;
// Plant steps per control tick: plant.substeps, else the engine's default
// (ODE 4 dWorldSteps, docs/plant.md; the reference plant 1 RK4 step).
int plant_substeps(const PlantOptions& p);

struct PlantOptions {
    PlantEngine engine = PlantEngine::kOde;
    int substeps = 0;                           // plant steps per control tick; 0: the engine's (plant_substeps)
    std::vector<double> viscous;                // N·m·s/rad per joint, default zeros
    std::vector<double> coulomb;                // N·m per joint, default zeros
    double payload_kg = 0;                      // point mass at the end effector
    int64_t counts_per_rev = int64_t{1} << 20;  // revolute encoders
    int64_t counts_per_m = int64_t{1} << 20;    // prismatic encoders
    double noise_counts = 0;                    // standard deviation of encoder noise
    uint64_t seed = 1;                          // of every random draw in the plant
    bool brake = false;                         // the arm has a holding brake
    // Model mismatch (host/scenario/plant_mismatch.hpp): the body the plant
    // simulates when it is not the firmware's model. viscous / coulomb above
    // already include plant.perturb's friction.
    std::string robot;                  // plant.robot as written; empty: the scenario's robot
    std::string urdf_path;              // plant.robot resolved; empty: the scenario's
    std::optional<plant::Chain> body;   // plant.robot's chain, when given
    plant::Perturbation perturb;        // per link: mass, inertia, COM
};

enum class SensorKind { kEncoders, kIdeal };

struct Sensors {
    SensorKind kind = SensorKind::kEncoders;  // ideal: the plant's q and q' (as in the seeds)
    double cutoff_hz = 200;                   // encoders: low-pass of the velocity difference
};

struct Disturbance {
    std::string kind;  // ee_force (3 values, N, base frame) | joint_torque (DOF values, N·m)
    std::vector<double> value;
    double start_s = 0;
    double end_s = kForever;  // exclusive
};

// `supervisor:` limits, sent as CONFIGURE 50..61 (firmware/app/supervisor.hpp);
// an absent field keeps the firmware's default; 0 (or `off`) switches a monitor off.
struct SupervisorOptions {
    std::optional<std::vector<double>> velocity_limit;   // rad/s (m/s) per joint
    std::optional<double> position_margin;               // rad (m) beyond the joint limits; off: -1
    std::optional<std::vector<double>> following_error;  // rad (m) per joint
    std::optional<double> task_following_error;          // m
    std::optional<double> saturation_s;                  // clamped torque allowed for, s
    std::optional<std::vector<double>> encoder_jump;     // rad (m) per tick
    std::optional<double> encoder_stuck_s;               // frozen counts allowed for, s
    std::optional<std::vector<double>> stop_decel;       // rad/s^2 (m/s^2), > 0
    std::optional<double> stop_timeout_s;                // > 0
    std::optional<bool> arithmetic;                      // Q16.16 saturation in the control path is a fault
    std::optional<double> comm_timeout_s;                // longest gap between sensor samples ridden through, s
    std::optional<std::vector<double>> stop_jerk;        // rad/s^3 (m/s^3), > 0: the category-1 stop jerk-limited
};

// `commands:` sent during the run (after START), each at its tick: a joint
// move or a joint velocity (jog) replanned from the reference's current
// state (docs/trajectories.md "Online"), or a STOP of category 0 or 1.
struct TimedCommand {
    enum class Kind { kJointMove, kJointVelocity, kStop };
    Kind kind = Kind::kJointMove;
    double at_s = 0;
    std::vector<double> values;  // joint_move: to (rad); joint_velocity: v (rad/s)
    MoveLimits limits;           // vmax, amax, jmax (required)
    int stop_category = 1;
};

struct Fault {
    std::string kind;  // see fault_kinds()
    double t_s = 0;
    std::optional<int> joint;              // 1-based
    std::map<std::string, double> params;  // free-form, interpreted by the fault injector
};

// The fault kinds `faults:` accepts (issue 10 item 2).
const std::vector<std::string>& fault_kinds();
bool fault_needs_joint(const std::string& kind);

// One `expect:` bound.
enum class BoundKind { kMax, kMin, kBetween, kEquals, kIncludes, kNone };

struct Expectation {
    std::string metric;
    BoundKind kind = BoundKind::kMax;
    // kMax / kMin / kBetween: bounds per entry (1 = every entry, or one per joint);
    // kMax uses hi, kMin lo, kBetween both.
    std::vector<double> lo, hi;
    std::string state;               // kEquals (final_state)
    std::vector<std::string> codes;  // kIncludes (faults)
    int line = 0, column = 0;        // in the scenario file, for reports
};

struct Scenario {
    std::string file;       // as given to the loader
    std::string name;       // default: the file's stem
    std::string robot;      // as written
    std::string urdf_path;  // resolved
    plant::Chain chain;     // loaded from urdf_path
    int dof = 0;
    uint32_t rate_hz = 1000;
    double duration_s = 0;
    int64_t ticks = 0;  // duration_s * rate_hz
    Scalar scalar = Scalar::kFixed;
    Initial initial;
    Controller controller;
    Reference reference;
    PlantOptions plant;
    Sensors sensors;
    std::vector<Disturbance> disturbances;
    SupervisorOptions supervisor;
    std::vector<Fault> faults;
    std::vector<TimedCommand> commands;
    std::vector<Expectation> expect;
};

}  // namespace tauq::scenario
