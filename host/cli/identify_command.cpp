// `tauq identify` and `tauq excite`: see identify_command.hpp.
#include "host/cli/identify_command.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "host/cli/child_runs.hpp"
#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/plot_tool.hpp"
#include "host/identify/base_params.hpp"
#include "host/identify/excitation.hpp"
#include "host/identify/identification.hpp"
#include "host/identify/log_csv.hpp"
#include "host/identify/regressor.hpp"
#include "host/identify/urdf_writer.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/json.hpp"
#include "host/sil/run_log.hpp"
#include "plant/encoders.hpp"
#include "plant/perturbation.hpp"

namespace fs = std::filesystem;

namespace tauq::cli {
namespace {

using identify::Trajectory;
using sil::json_number;
using sil::json_numbers;
using sil::json_quote;

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// The log's q as encoders of `counts` per revolution (per metre) with noise would report it.
void apply_encoders(identify::Log& log, const plant::Chain& chain, double counts, double noise, unsigned seed) {
    plant::PlantOptions o;
    o.counts_per_rev = counts;
    o.counts_per_metre = counts;
    o.noise_counts = noise;
    o.seed = seed;
    std::vector<bool> revolute;
    for (const auto& j : chain.joints) revolute.push_back(j.type == model::JointType::kRevolute);
    plant::Encoders enc;
    enc.configure(revolute, o);
    const std::size_t n = static_cast<size_t>(log.dof);
    std::vector<double> q(n);
    for (std::size_t k = 0; k < log.size(); ++k) {
        for (std::size_t j = 0; j < n; ++j) q[j] = log.q[k * n + j];
        enc.sample(q);
        for (std::size_t j = 0; j < n; ++j) log.q[k * n + j] = enc.counts()[j] / enc.scale(static_cast<int>(j));
    }
}

struct Validation {
    std::string source;
    // per joint, N m: over the samples where the joint moves at least min_speed (the model's
    // domain: a joint slower than that may stick), and over all samples
    std::vector<double> rms_error, rms_torque, rms_error_all, rms_torque_all;
    Trajectory traj;
    std::vector<double> predicted;
};

// `filtered`: the prediction through the measured torques' low-pass (identify::predict_filtered).
Validation validate(const identify::Regressor& y, const identify::Log& log, const identify::FilterOptions& fo,
                    const std::vector<double>& theta, const std::string& source, double min_speed, bool filtered) {
    Validation v;
    v.source = source;
    v.traj = identify::prepare(log, fo);
    const Trajectory& tr = v.traj;
    v.predicted = filtered ? identify::predict_filtered(y, log, theta, fo) : identify::predict(y, tr, theta);
    const int n = tr.dof;
    const auto z = std::vector<double>(static_cast<size_t>(n), 0.0);
    v.rms_error = v.rms_torque = v.rms_error_all = v.rms_torque_all = z;
    std::vector<double> count = z;
    for (std::size_t k = 0; k < tr.size(); ++k)
        for (int j = 0; j < n; ++j) {
            const auto u = static_cast<size_t>(j);
            const std::size_t o = k * static_cast<size_t>(n) + u;
            const double e = v.predicted[o] - tr.tau[o];
            v.rms_error_all[u] += e * e;
            v.rms_torque_all[u] += tr.tau[o] * tr.tau[o];
            if (std::fabs(tr.qd[o]) < min_speed) continue;
            v.rms_error[u] += e * e;
            v.rms_torque[u] += tr.tau[o] * tr.tau[o];
            count[u] += 1;
        }
    for (int j = 0; j < n; ++j) {
        const auto u = static_cast<size_t>(j);
        v.rms_error[u] = std::sqrt(v.rms_error[u] / std::max(1.0, count[u]));
        v.rms_torque[u] = std::sqrt(v.rms_torque[u] / std::max(1.0, count[u]));
        v.rms_error_all[u] = std::sqrt(v.rms_error_all[u] / static_cast<double>(tr.size()));
        v.rms_torque_all[u] = std::sqrt(v.rms_torque_all[u] / static_cast<double>(tr.size()));
    }
    return v;
}

// The plant's parameters of a SIL scenario: its body, with the scenario's plant friction.
std::vector<double> truth_of(const std::string& file, const plant::Chain& prior) {
    scenario::LoadOptions lo;
    lo.robots_dir = robots_dir();
    const scenario::Scenario sc = scenario::load_scenario(file, lo);
    // The plant's body: plant.robot (default the scenario's robot), perturbed (as host/runner/run_plant.cpp builds it).
    plant::Chain truth = plant::perturbed(sc.plant.body ? *sc.plant.body : sc.chain, sc.plant.perturb);
    if (truth.dof() != prior.dof())
        throw InputError("--truth-scenario " + file + ": robot has " + std::to_string(truth.dof()) + " joints, --robot " +
                         std::to_string(prior.dof()));
    for (int j = 0; j < truth.dof(); ++j) {
        truth.joints[static_cast<size_t>(j)].viscous = sc.plant.viscous.at(static_cast<size_t>(j));
        truth.joints[static_cast<size_t>(j)].coulomb = sc.plant.coulomb.at(static_cast<size_t>(j));
    }
    return identify::parameters_of(truth);
}

std::string validation_csv(const Validation& v) {
    const int n = v.traj.dof;
    std::string s = "t";
    for (int j = 1; j <= n; ++j) s += ",tau" + std::to_string(j) + ",tau_pred" + std::to_string(j);
    s += "\n";
    char buf[64];
    for (std::size_t k = 0; k < v.traj.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.9g", v.traj.t[k]);
        s += buf;
        for (int j = 0; j < n; ++j) {
            const std::size_t o = k * static_cast<size_t>(n) + static_cast<size_t>(j);
            std::snprintf(buf, sizeof buf, ",%.9g,%.9g", v.traj.tau[o], v.predicted[o]);
            s += buf;
        }
        s += "\n";
    }
    return s;
}

}  // namespace

void run_identify(const IdentifyOptions& o, std::ostream& out) {
    const auto t0 = std::chrono::steady_clock::now();
    if (o.logs.empty()) throw InputError("at least one LOG.csv is required");
    if (o.torque_timing != "hold" && o.torque_timing != "sample")
        throw InputError("--torque-timing must be hold or sample, got '" + o.torque_timing + "'");
    if (!(o.cutoff_hz >= 0)) throw InputError("--cutoff must be >= 0 Hz");
    if (!(o.band > 0)) throw InputError("--band must be > 0 rad/s");
    if (!(o.min_speed >= 0)) throw InputError("--min-speed must be >= 0 rad/s");
    if (o.encoder_noise > 0 && !(o.encoder_counts > 0)) throw InputError("--encoder-noise needs --encoder-counts");
    const plant::Chain chain = plant::load_chain(resolve_robot(o.robot));
    const int n = chain.dof();
    const identify::Regressor y(chain, o.band);
    const identify::BaseParameters base = identify::find_base_parameters(chain, y);
    const std::vector<std::string> names = identify::parameter_names(n);
    const std::vector<double> prior = identify::parameters_of(chain);
    std::vector<double> truth;
    if (!o.truth_scenario.empty()) truth = truth_of(o.truth_scenario, chain);

    identify::FilterOptions fo;
    fo.cutoff_hz = o.cutoff_hz;
    fo.decimate = o.decimate;
    fo.torque_hold = o.torque_timing == "hold";
    const auto load = [&](const std::string& path) {
        identify::Log log = identify::read_log(path, n);
        if (o.encoder_counts > 0) apply_encoders(log, chain, o.encoder_counts, o.encoder_noise, o.seed);
        return log;
    };
    std::vector<Trajectory> data;
    for (const std::string& f : o.logs) {
        const identify::Log log = load(f);
        data.push_back(identify::prepare(log, fo));
        data.back().coulomb = identify::filtered_coulomb(y, log, fo);  // like the measured torques
    }
    identify::FitOptions fit;
    fit.min_speed = o.min_speed;
    fit.weighted = !o.ols;
    const identify::Estimate e = identify::fit(y, base, data, prior, fit);
    const std::vector<std::string> failures = identify::consistency_failures(e.theta, n);
    Validation v = o.validate.empty() ? validate(y, load(o.logs.front()), fo, e.theta, o.logs.front() + " (training data)",
                                                 o.min_speed, o.filtered_prediction)
                                      : validate(y, load(o.validate), fo, e.theta, o.validate, o.min_speed,
                                                 o.filtered_prediction);
    const plant::Chain identified = identify::chain_with(chain, e.theta);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // --- identified.json
    const std::vector<double> beta_true = truth.empty() ? std::vector<double>{} : base.of(truth);
    const std::vector<double> beta_error =
        truth.empty() ? std::vector<double>{} : identify::relative_errors(y, base, data, e.beta, beta_true);
    std::string j = "{\n";
    j += "  \"robot\": " + json_quote(chain.name) + ",\n  \"robot_file\": " + json_quote(resolve_robot(o.robot)) + ",\n";
    j += "  \"logs\": [";
    for (size_t i = 0; i < o.logs.size(); ++i) j += (i ? ", " : "") + json_quote(o.logs[i]);
    j += "],\n  \"dof\": " + std::to_string(n) + ",\n";
    j += "  \"method\": " + json_quote(o.ols ? "ols" : "wls") + ",\n";
    j += "  \"filter\": {\"cutoff_hz\": " + json_number(o.cutoff_hz) + ", \"torque_timing\": " +
         json_quote(o.torque_timing) + "},\n";
    j += "  \"friction_band\": " + json_number(o.band) + ",\n";
    j += "  \"equations\": " + std::to_string(e.equations) + ",\n";
    j += "  \"condition_number\": " + json_number(e.condition) + ",\n";
    j += "  \"residual_std\": " + json_numbers(e.joint_sigma) + ",\n";
    j += "  \"base_parameters\": [\n";
    for (int i = 0; i < base.rank(); ++i) {
        const auto u = static_cast<size_t>(i);
        j += "    {\"expression\": " + json_quote(base.describe(i, names)) + ", \"value\": " + json_number(e.beta[u]) +
             ", \"std\": " + json_number(e.beta_std[u]);
        if (!beta_true.empty())
            j += ", \"true\": " + json_number(beta_true[u]) + ", \"relative_error\": " + json_number(beta_error[u]);
        j += "}" + std::string(i + 1 < base.rank() ? "," : "") + "\n";
    }
    j += "  ],\n  \"unidentifiable\": [";
    bool first = true;
    for (int d : base.dependent) {
        j += (first ? "" : ", ") + json_quote(names[static_cast<size_t>(d)]);
        first = false;
    }
    j += "],\n  \"not_excited\": [";
    for (size_t i = 0; i < e.not_excited.size(); ++i)
        j += (i ? ", " : "") + json_quote(base.describe(e.not_excited[i], names));
    j += "],\n  \"friction\": [\n";
    for (int k = 0; k < n; ++k) {
        const std::size_t f = static_cast<size_t>(identify::kInertialPerLink * n + identify::kFrictionPerJoint * k);
        j += "    {\"joint\": " + json_quote(chain.joint_names[static_cast<size_t>(k)]) +
             ", \"viscous\": " + json_number(e.theta[f]) + ", \"coulomb\": " + json_number(e.theta[f + 1]) +
             ", \"offset\": " + json_number(e.theta[f + 2]);
        if (!truth.empty()) j += ", \"viscous_true\": " + json_number(truth[f]) + ", \"coulomb_true\": " + json_number(truth[f + 1]);
        j += "}" + std::string(k + 1 < n ? "," : "") + "\n";
    }
    j += "  ],\n  \"parameters\": {";
    for (size_t i = 0; i < names.size(); ++i) j += (i ? ", " : "") + json_quote(names[i]) + ": " + json_number(e.theta[i]);
    j += "},\n  \"consistency_failures\": [";
    for (size_t i = 0; i < failures.size(); ++i) j += (i ? ", " : "") + json_quote(failures[i]);
    j += "],\n  \"validation\": {\"log\": " + json_quote(v.source) + ", \"rms_error\": " + json_numbers(v.rms_error) +
         ", \"rms_torque\": " + json_numbers(v.rms_torque) + ", \"min_speed\": " + json_number(o.min_speed) +
         ", \"rms_error_all_samples\": " + json_numbers(v.rms_error_all) +
         ", \"rms_torque_all_samples\": " + json_numbers(v.rms_torque_all) +
         ", \"prediction_filtered\": " + (o.filtered_prediction ? "true" : "false") + "},\n";
    j += "  \"seconds\": " + json_number(seconds) + "\n}\n";

    // The prior as --robot gave it: a robot's name stays true in another checkout, its resolved path not.
    const std::string urdf = identify::urdf_text(
        identified, chain.name + "_identified",
        "identified by tauq identify from " + std::to_string(o.logs.size()) + " log(s) with " + o.robot +
            " as the prior; base parameters in identified.json");

    // Write everything, then the figures, then the summary.
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec) throw InputError("-o " + o.out_dir + ": cannot create (" + ec.message() + ")");
    sil::write_file_atomic((fs::path(o.out_dir) / "identified.json").string(), j);
    sil::write_file_atomic((fs::path(o.out_dir) / "identified.urdf").string(), urdf);
    const std::string vcsv = (fs::path(o.out_dir) / "validation.csv").string();
    sil::write_file_atomic(vcsv, validation_csv(v));
    std::string figure;
    if (o.plots) {
        const std::string py = python_interpreter(o.python);
        const std::string script = (fs::path(plot_dir()) / "identify_plot.py").string();
        const std::string fig_dir = (fs::path(o.out_dir) / "figures").string();
        fs::create_directories(fig_dir);
        ChildResult r;
        run_children({ChildJob{{py, script, vcsv, fig_dir}, (fs::path(o.out_dir) / "plot.log").string()}}, 1, 120,
                     [&](size_t, const ChildResult& x) { r = x; });
        if (!r.started || r.exit_status != 0)
            throw std::runtime_error(script + " failed (see " + (fs::path(o.out_dir) / "plot.log").string() + ")");
        fs::remove(fs::path(o.out_dir) / "plot.log", ec);
        figure = (fs::path(fig_dir) / "validation_tau.png").string();
    }

    std::ostringstream s;
    s << "identified " << chain.name << " from " << o.logs.size() << " log(s): " << e.equations << " equations, "
      << base.rank() << " base parameters of " << base.full << ", condition number " << fmt("%.4g", e.condition)
      << ", " << fmt("%.2f", seconds) << " s\n";
    s << "base parameters (value, std" << (beta_true.empty() ? "" : ", true, error %") << "):\n";
    for (int i = 0; i < base.rank(); ++i) {
        const auto u = static_cast<size_t>(i);
        s << "  " << fmt("%+.6e", e.beta[u]) << "  " << fmt("%.2e", e.beta_std[u]);
        if (!beta_true.empty())
            s << "  " << fmt("%+.6e", beta_true[u]) << "  "
              << fmt("%7.3f", 100 * beta_error[u]);
        s << "  " << base.describe(i, names) << "\n";
    }
    if (!beta_true.empty()) {
        // inertial base parameters; friction (viscous, Coulomb) relative; offsets (true 0) absolute
        double worst = 0, fworst = 0, oworst = 0;
        for (int i = 0; i < base.rank(); ++i)
            if (base.independent[static_cast<size_t>(i)] < identify::kInertialPerLink * n)
                worst = std::max(worst, beta_error[static_cast<size_t>(i)]);
        for (int k = 0; k < n; ++k) {
            const std::size_t f = static_cast<size_t>(identify::kInertialPerLink * n + identify::kFrictionPerJoint * k);
            for (std::size_t m = 0; m < 2; ++m)
                if (truth[f + m] > 0) fworst = std::max(fworst, std::fabs(e.theta[f + m] - truth[f + m]) / truth[f + m]);
            oworst = std::max(oworst, std::fabs(e.theta[f + 2] - truth[f + 2]));
        }
        s << "against the truth: inertial base parameters within " << fmt("%.3f", 100 * worst)
          << " % (of max(|true|, the value giving 1 % of the RMS torque)), friction (viscous, Coulomb) within "
          << fmt("%.3f", 100 * fworst) << " %, offsets within " << fmt("%.3g", oworst) << " N m\n";
    }
    if (!e.not_excited.empty()) {
        s << "not excited by these logs (kept at the prior's value):";
        for (int c : e.not_excited) s << " " << base.describe(c, names);
        s << "\n";
    }
    s << "not identifiable on their own (folded into the base parameters or no effect):";
    for (int d : base.dependent) s << " " << names[static_cast<size_t>(d)];
    s << "\nfriction per joint (viscous N m s/rad, Coulomb N m, offset N m):\n";
    for (int k = 0; k < n; ++k) {
        const std::size_t f = static_cast<size_t>(identify::kInertialPerLink * n + identify::kFrictionPerJoint * k);
        s << "  " << chain.joint_names[static_cast<size_t>(k)] << ": " << fmt("%.5g", e.theta[f]) << "  "
          << fmt("%.5g", e.theta[f + 1]) << "  " << fmt("%.4g", e.theta[f + 2]);
        if (!truth.empty()) s << "   (true " << fmt("%.5g", truth[f]) << ", " << fmt("%.5g", truth[f + 1]) << ")";
        s << "\n";
    }
    if (failures.empty()) {
        s << "physically consistent: every link has a positive mass and a positive-definite inertia\n";
    } else {
        s << "physical consistency FAILS (the base parameters are still valid for the model):\n";
        for (const std::string& f : failures) s << "  " << f << "\n";
    }
    s << "validation on " << v.source << ": torque RMS error per joint (N m, % of the joint's RMS torque) while it "
      << "moves faster than " << fmt("%g", o.min_speed) << " rad/s; [over all samples, sticking included]"
      << (o.filtered_prediction ? " (prediction through the same low-pass as the measured torques)" : "") << ":\n";
    for (int k = 0; k < n; ++k) {
        const auto u = static_cast<size_t>(k);
        s << "  joint " << k + 1 << ": " << fmt("%.4g", v.rms_error[u]) << "  ("
          << fmt("%.2f", 100 * v.rms_error[u] / std::max(1e-12, v.rms_torque[u])) << " %)  ["
          << fmt("%.2f", 100 * v.rms_error_all[u] / std::max(1e-12, v.rms_torque_all[u])) << " %]\n";
    }
    s << "wrote " << (fs::path(o.out_dir) / "identified.json").string() << ", "
      << (fs::path(o.out_dir) / "identified.urdf").string() << ", " << vcsv << (figure.empty() ? "" : ", " + figure)
      << "\n";
    out << s.str();
}

void add_identify_command(CLI::App& app) {
    auto options = std::make_shared<IdentifyOptions>();
    CLI::App* cmd = app.add_subcommand(
        "identify",
        "identify base dynamic parameters and joint friction from logs (tauq sil/pil/hil log.csv, or a CSV with "
        "t, q1..qN, tau1..tauN columns); docs/identification.md");
    cmd->add_option("logs", options->logs, "training logs")->required();
    cmd->add_option("--robot", options->robot,
                    "built-in robot or URDF: the kinematics and the prior (CAD) inertial data")
        ->required();
    cmd->add_option("-o,--out", options->out_dir, "output directory (default: identified)");
    cmd->add_option("--validate", options->validate, "held-out log for the validation report");
    cmd->add_option("--truth-scenario", options->truth_scenario,
                    "SIL scenario the logs came from: compare with its plant's parameters");
    cmd->add_option("--cutoff", options->cutoff_hz, "zero-phase low-pass of q and tau, Hz (default 20; 0: none)");
    cmd->add_option("--decimate", options->decimate, "keep every k-th sample (default: rate / (10 cutoff))");
    cmd->add_option("--band", options->band, "linear band of the Coulomb term, rad/s (default 0.01)");
    cmd->add_option("--min-speed", options->min_speed,
                    "leave out a joint's equations while it is slower than this, rad/s (default 0.1)");
    cmd->add_option("--torque-timing", options->torque_timing,
                    "hold: tau of a row acts until the next row (tauq logs; default); sample: tau measured at t");
    cmd->add_option("--encoder-counts", options->encoder_counts,
                    "quantize the logged q as encoders of this many counts per revolution (SIL logs carry the "
                    "plant's exact q)");
    cmd->add_option("--encoder-noise", options->encoder_noise, "encoder noise, counts (standard deviation)");
    cmd->add_option("--seed", options->seed, "seed of the encoder noise (default 1)");
    cmd->add_flag("!--unfiltered-prediction", options->filtered_prediction,
                  "validation: compare the measured (filtered) torques with the unfiltered prediction (default: the "
                  "prediction through the same low-pass)");
    cmd->add_flag("--ols", options->ols, "ordinary least squares (default: weighted by each joint's residual)");
    cmd->add_flag("!--no-plots", options->plots, "skip the matplotlib figure");
    cmd->add_option("--python", options->python, "Python interpreter for the figure (default /usr/bin/python3)");
    cmd->callback([options] { run_identify(*options, std::cout); });
}

void add_excite_command(CLI::App& app) {
    auto o = std::make_shared<identify::ExcitationOptions>();
    auto robot = std::make_shared<std::string>();
    auto start = std::make_shared<std::string>();
    auto vmax = std::make_shared<std::string>();
    auto amax = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "excite", "design a Fourier excitation trajectory minimising the regressor's condition number; prints a "
                  "scenario reference: block (docs/identification.md)");
    cmd->add_option("--robot", *robot, "built-in robot or URDF")->required();
    cmd->add_option("--period", o->period_s, "period of the series, s (default 10)");
    cmd->add_option("--harmonics", o->harmonics, "harmonics per joint, 2..6 (default 5)");
    cmd->add_option("--start", *start, "start (and rest) position, rad, comma-separated (default: mid-range)");
    cmd->add_option("--margin", o->margin, "distance kept from the position limits, rad (default 0.1)");
    cmd->add_option("--vmax", *vmax, "velocity limits, rad/s, one or per joint (default 0.8 of the robot's)");
    cmd->add_option("--amax", *amax, "acceleration limits, rad/s^2, one or per joint (default 5)");
    cmd->add_option("--evaluations", o->evaluations, "condition-number evaluations (default 400)");
    cmd->add_option("--seed", o->seed, "optimiser seed (default 1)");
    cmd->add_flag("--free-start-acceleration", o->free_start_acceleration,
                  "start at rest with qd(0) = 0 only (default also qdd(0) = 0): the joints then cross zero speed at "
                  "every period boundary instead of touching it, where stiction holds them; the acceleration steps at "
                  "the start and the end");
    cmd->callback([=] {
        const plant::Chain chain = plant::load_chain(resolve_robot(*robot));
        if (!start->empty()) o->q_start = parse_joint_values("--start", *start, chain, false);
        // one value stands for every joint
        const auto limits = [&](const char* name, const std::string& text) {
            const bool one = text.find(',') == std::string::npos;
            std::string all = text;
            for (int i = 1; one && i < chain.dof(); ++i) all += "," + text;
            return parse_joint_values(name, all, chain, false);
        };
        if (!vmax->empty()) o->vmax = limits("--vmax", *vmax);
        if (!amax->empty()) o->amax = limits("--amax", *amax);
        const identify::Excitation e = identify::design_excitation(chain, *o);
        const auto list = [](const std::vector<double>& v) {
            std::string s = "[";
            for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt("%.6g", v[i]);
            return s + "]";
        };
        std::ostringstream s;
        s << "# tauq excite --robot " << *robot << ": condition number " << fmt("%.4g", e.condition)
          << " (best random start " << fmt("%.4g", e.initial_condition) << ")\n";
        s << "# per joint over a period: q in";
        for (size_t i = 0; i < e.q_lo.size(); ++i) s << " [" << fmt("%.3f", e.q_lo[i]) << ", " << fmt("%.3f", e.q_hi[i]) << "]";
        s << "\n# |qd| max " << list(e.qd_peak) << " rad/s, |qdd| max " << list(e.qdd_peak) << " rad/s^2\n";
        s << "# initial: {q: " << list(e.q_start) << "}\n";
        s << "reference:\n  kind: fourier\n  period_s: " << fmt("%.9g", e.period_ticks / double(o->rate_hz)) << "\n";
        s << "  offset: " << list(e.offset) << "\n  a:\n";
        for (const auto& a : e.a) s << "    - " << list(a) << "\n";
        s << "  b:\n";
        for (const auto& b : e.b) s << "    - " << list(b) << "\n";
        std::cout << s.str();
    });
}

}  // namespace tauq::cli
