// `tauq gains --km k1,... --tm t1,... --wn W --zeta Z [--json]` and
// `tauq gains --robot ROBOT --wn W --zeta Z [--json]`: the decentralized PID
// of seed 002 (eq. 3-7, firmware/control/gain_design.hpp) per joint, in
// parallel form (kp, ki, kd), and the eq. 7 reference feedforward
// coefficients (ff_vel = 1/Kp, s; ff_acc = 1/(Kp Km Kv), s^2). With --robot,
// Km = 1/F and Tm = B_bar/F come from the robot description: B_bar = diag M(0)
// (seed 001's average inertia), F = the joint's viscous damping.
//
// Bad input throws InputError (host/cli/model_command.hpp), which the CLI
// turns into exit status 2 with the message on stderr and nothing on stdout.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tauq::cli {

// Registers the `gains` subcommand.
void add_gains_command(CLI::App& app);

struct GainsOptions {
    std::string km, tm;  // comma-separated, one per joint
    std::string robot;   // instead of km/tm
    double wn = 0;       // rad/s, > 0 (required)
    double zeta = 0;     // > 0 (required)
    bool json = false;
};

struct GainsReport {
    double wn = 0, zeta = 0;
    std::vector<double> km, tm, kp, ki, kd, ff_vel, ff_acc;
};

// Parses, validates and designs; throws InputError naming the option.
GainsReport compute_gains(const GainsOptions& options);

// {"kp": [...], "ki": [...], "kd": [...], "ff_vel": [...], "ff_acc": [...],
//  "km": [...], "tm": [...], "wn": W, "zeta": Z}, numbers as %.17g.
void print_gains_json(std::ostream& out, const GainsReport& r);
void print_gains_table(std::ostream& out, const GainsReport& r);

// The whole command, for tests: writes to `out` only once all succeeded.
void run_gains(const GainsOptions& options, std::ostream& out);

}  // namespace tauq::cli
