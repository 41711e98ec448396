// `tauq identify LOG.csv... --robot R [-o DIR] [--validate LOG.csv]`: the
// base dynamic parameters and joint friction of robot R from logged motion
// (host/identify/, docs/identification.md). R gives the kinematics and the
// prior (CAD) inertial data; DIR gets
//   identified.json  base parameters (expressions, values, standard
//                    deviations), friction per joint, residuals, condition
//                    number, physical-consistency findings, validation
//   identified.urdf  R with the identified inertial data and friction, usable
//                    as a scenario's robot (the firmware's model) while
//                    `plant.robot` keeps the true one
//   validation.csv   t, measured and predicted torque per joint of the held-out
//                    log, and figures/validation_tau.png (matplotlib)
// and stdout a summary. Bad input: exit 2, nothing written.
//
// `tauq excite --robot R [--period S] [--harmonics L] ...`: an optimised
// Fourier excitation (host/identify/excitation.hpp), printed as a scenario
// `reference:` block.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tauq::cli {

void add_identify_command(CLI::App& app);
void add_excite_command(CLI::App& app);

struct IdentifyOptions {
    std::vector<std::string> logs;
    std::string robot;
    std::string out_dir = "identified";
    std::string validate;        // held-out log (empty: the residuals of the training logs)
    std::string truth_scenario;  // compare with the plant of this scenario (SIL)
    double cutoff_hz = 20;
    int decimate = 0;
    double band = 0.01;
    double min_speed = 0.1;
    std::string torque_timing = "hold";  // hold | sample
    double encoder_counts = 0;           // > 0: quantize the logged q as an encoder of this many counts/rev
    double encoder_noise = 0;            // counts (standard deviation), with encoder_counts
    unsigned seed = 1;
    bool plots = true;
    bool ols = false;
    bool filtered_prediction = true;  // validation: the prediction through the measured torques' low-pass
    std::string python;
};

// The whole command; writes DIR and the summary to `out` only once everything succeeded.
void run_identify(const IdentifyOptions& options, std::ostream& out);

}  // namespace tauq::cli
