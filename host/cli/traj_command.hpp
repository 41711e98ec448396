// `tauq traj profile|joint|path ...`: samples the firmware's trajectory
// generators (firmware/traj/) and prints CSV on stdout (a header line, SI
// units, one row per tick from 0 to the end of the move inclusive):
//   profile  t,s,sd,sdd
//   joint    t,q1..qN,qd1..qdN,qdd1..qddN (with --from-vel ... --amin: the
//            jerk-limited move from any state to any state)
//   path     t,s,x,y,z,vx,vy,vz,ax,ay,az
// --scalar double|float|fixed (default fixed: what the firmware computes).
// Invalid arguments: a message on stderr, exit 2, no CSV.
#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tauq::cli {

void add_traj_command(CLI::App& app);

// The options of all three forms; the ones a form does not use stay empty.
struct TrajOptions {
    std::string form;  // "profile", "joint" or "path"
    std::string kind;  // profile kind (profile, joint) or path kind (path)
    std::string profile = "trapezoid";  // path: the s(t) profile
    std::string scalar = "fixed";
    double duration = 0;  // s; 0: not given
    double accel_time = 0;  // s; 0: not given
    double amax_path = 0;   // m/s^2 (path --amax); 0: not given
    double dt = 0.001;      // s
    double radius = 0;      // m
    std::string from, to, center, normal;  // comma-separated lists
    std::string vmax, amax, jmax;          // joint: per-joint or one value for all
    // joint --kind scurve from any state (traj/state_move.hpp): boundary rates
    // and the lower (negative) limits; empty: not given (rest, -vmax, -amax).
    std::string from_vel, from_acc, to_vel, to_acc, vmin, amin;
};

// Runs one form and writes the whole CSV to `out` once it succeeded; throws
// InputError (host/cli/model_command.hpp) on bad input.
void run_traj(const TrajOptions& options, std::ostream& out);

}  // namespace tauq::cli
