// `tauq model ROBOT --q q1,...,qN [--qd ...] [--qdd ...] [--scalar double|float|fixed] [--json]`:
// evaluates the firmware model code (firmware/model/) of one robot at one
// state and prints every quantity the controller uses: end-effector pose,
// Jacobian, M(q), g(q), C(q, q')q', RNEA torque and J'q'.
//
// The pieces are separate so that tests can call them without the CLI:
// resolve_robot -> plant::load_chain -> parse_joint_values / check_positions
// -> compute_model -> print_json / print_table. Every function reports bad
// input by throwing InputError (or plant::ModelError for the URDF), with a
// message that names the option, the joint or the file.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/cli/input_error.hpp"
#include "host/scenario/scenario.hpp"
#include "plant/urdf_chain.hpp"

namespace CLI {
class App;
}

namespace tauq::cli {

// Registers the `model` subcommand on the tauq application.
void add_model_command(CLI::App& app);

// The scalar enum and its names are the scenario's (host/scenario/scenario.hpp).
using scenario::Scalar;
using scenario::scalar_name;
Scalar parse_scalar(const std::string& name);  // throws InputError naming --scalar

// The built-in robots, plant/robots/NAME.urdf (scenario::builtin_robot_names).
const std::vector<std::string>& builtin_robots();

// Where built-in robots are looked up: $TAUQ_ROBOTS_DIR if set and not
// empty, else ../../../plant/robots relative to the executable
// (build/host/bin/tauq -> the repository's plant/robots).
std::string robots_dir();

// ROBOT argument -> URDF path. A built-in name resolves to
// robots_dir()/NAME.urdf (which must exist); anything else must be an
// existing file. Throws InputError naming the built-ins otherwise.
std::string resolve_robot(const std::string& robot);

// "v1,v2,...,vN" -> N finite doubles; `option` (e.g. "--q") and `robot`
// only label the messages. An empty text with allow_empty means zeros.
// Throws InputError: wrong count ("--q expects 7 values for iiwa14, got 3"),
// an empty or non-numeric value, a non-finite value.
std::vector<double> parse_joint_values(const std::string& option, const std::string& text, const plant::Chain& chain,
                                       bool allow_empty);

// Throws InputError if a position lies outside its joint's [q_min, q_max].
void check_positions(const plant::Chain& chain, const std::vector<double>& q);

// Everything `tauq model` prints, in double, SI units. Matrices are
// row-major vectors of rows.
struct ModelReport {
    std::string robot;  // the URDF's robot name
    Scalar scalar = Scalar::kDouble;
    int dof = 0;
    std::vector<std::string> joint_names;
    std::vector<model::JointType> joint_types;
    std::vector<double> q, qd, qdd;  // the inputs, as given
    double gravity_vector[3] = {0, 0, 0};  // base frame, m/s²

    std::array<double, 3> ee_position{};                // m, base frame
    std::array<std::array<double, 3>, 3> ee_rotation{};  // base <- ee
    std::array<std::vector<double>, 6> jacobian;         // rows vx vy vz wx wy wz, N columns
    std::vector<std::vector<double>> mass_matrix;        // N x N
    std::vector<double> gravity;                         // g(q), N·m (N)
    std::vector<double> coriolis;                        // C(q, q') q'
    std::vector<double> tau;                             // rnea(q, q', q''), no external wrench
    std::array<double, 6> jdot_qdot{};                   // J'q': m/s² then rad/s²

    // Scalar::kFixed only: fx::status() after the run (cleared before the
    // parameters are converted), and whether it has fx::kSaturated.
    uint32_t fx_status = 0;
    bool saturated = false;
};

// Runs the model algorithms in `scalar` (fixed: Q16.16, parameters converted
// once with q16::from_double, inputs quantised once, outputs back with
// to_double). q, qd, qdd must have chain.dof() entries (std::invalid_argument
// otherwise); no limit checks here.
ModelReport compute_model(const plant::Chain& chain, const std::vector<double>& q, const std::vector<double>& qd,
                          const std::vector<double>& qdd, Scalar scalar);

// One JSON object (keys dof, robot, scalar, [saturated,] ee_position,
// ee_rotation, jacobian, mass_matrix, gravity, coriolis, tau, jdot_qdot),
// numbers as %.17g; "saturated" only for the fixed scalar.
void print_json(std::ostream& out, const ModelReport& r);

// The same as readable tables with units in the headings.
void print_table(std::ostream& out, const ModelReport& r);

// The whole command, for tests: resolves and loads ROBOT, parses and checks
// the values, computes, and writes JSON or the table to `out` only once all
// of that succeeded. Throws InputError / plant::ModelError.
struct ModelOptions {
    std::string robot;
    std::string q, qd, qdd;
    std::string scalar = "double";
    bool json = false;
};
void run_model(const ModelOptions& options, std::ostream& out);

}  // namespace tauq::cli
