// Identification of a serial chain's base parameters and joint friction from
// logged motion (docs/identification.md):
//   1. each log: q and tau through a zero-phase low-pass (a second-order
//      Butterworth run forward and backward), qd and qdd by central
//      differences of the filtered q, every `decimate`-th sample kept;
//   2. the regressor Y (regressor.hpp) at every kept sample, reduced to the
//      base columns (base_params.hpp); one equation per joint and sample,
//      except where |qd_j| < min_speed (the Coulomb term is not known there);
//   3. ordinary least squares, then weighted least squares with each joint's
//      equations divided by its residual standard deviation (Gautier);
//      standard deviations of beta from sigma^2 (W Y)^T (W Y)^-1.
#pragma once

#include <string>
#include <vector>

#include "host/identify/base_params.hpp"
#include "host/identify/regressor.hpp"

namespace tauq::identify {

// One log: sampled at a constant period. q, tau: samples x dof, row-major.
struct Log {
    std::string file;
    int dof = 0;
    std::vector<double> t;
    std::vector<double> q, tau;
    std::size_t size() const { return t.size(); }
};

struct FilterOptions {
    double cutoff_hz = 20;     // low-pass of q and tau (0: none)
    int decimate = 0;          // keep every k-th sample (0: from the cutoff, rate / (10 cutoff))
    bool torque_hold = true;   // tau of sample k is held until sample k+1 (tauq logs): average k-1, k
};

// q, qd, qdd, tau at the kept samples of one log (samples x dof each).
struct Trajectory {
    int dof = 0;
    std::vector<double> t, q, qd, qdd, tau;
    // The Coulomb columns (samples x dof) through the torques' low-pass
    // (filtered_coulomb): the fit's like with like. Empty: sgn_band(qd).
    std::vector<double> coulomb;
    std::size_t size() const { return t.size(); }
};

// Throws std::runtime_error naming the log when it is too short or not uniformly sampled.
Trajectory prepare(const Log& log, const FilterOptions& opt);

// The Coulomb columns y.coulomb_column(qd) at every sample of `log`, passed
// through the same zero-phase low-pass as the measured torques, at the
// samples prepare(log, opt) keeps (samples x dof). Near a reversal the
// measured torque's Coulomb step is spread over about 1 / cutoff while the
// sign of the filtered velocity steps sharply: with the unfiltered column
// the equations within that spread bias the fit (omni3's inertial base
// parameters 1.10 % instead of 0.55 %; docs/identification.md).
std::vector<double> filtered_coulomb(const Regressor& y, const Log& log, const FilterOptions& opt);

struct Estimate {
    std::vector<double> beta, beta_std;  // base parameters and their standard deviations
    std::vector<double> theta;           // the full parameters nearest the prior with these base parameters
    std::vector<double> joint_sigma;     // residual standard deviation per joint, N m
    std::vector<int> not_excited;        // base parameters (indices) the logs do not move: kept at the prior's value
    double condition = 0;                // of the weighted base regressor
    std::size_t equations = 0;
};

struct FitOptions {
    // rad/s: equations of a joint slower than this are left out (around zero
    // speed a real joint sticks: its friction is anything up to Coulomb's)
    double min_speed = 0.1;
    bool weighted = true;
};

Estimate fit(const Regressor& y, const BaseParameters& base, const std::vector<Trajectory>& data,
             const std::vector<double>& prior, const FitOptions& opt);

// Torques Y theta at every sample of `traj` (samples x dof).
std::vector<double> predict(const Regressor& y, const Trajectory& traj, const std::vector<double>& theta);

// The validation's prediction: Y theta along `log`'s motion at every sample,
// its Coulomb terms passed through the same zero-phase low-pass as the
// measured torques, at the samples prepare(log, opt) keeps. Like with like:
// the filter spreads the measured torque's Coulomb step at a reversal over
// about 1 / cutoff, but the sign of the filtered velocity steps sharply (an
// unfiltered prediction would charge that spread to the model); the other
// terms come from the filtered q already (filtering them again would smooth
// an acceleration step twice).
std::vector<double> predict_filtered(const Regressor& y, const Log& log, const std::vector<double>& theta,
                                     const FilterOptions& opt);

// Physical consistency of theta, per link: positive mass, and a positive-
// definite inertia about the centre of mass satisfying the triangle
// inequalities. One line per failing link ("link 3: mass -0.2 kg <= 0").
std::vector<std::string> consistency_failures(const std::vector<double>& theta, int dof);

// Relative error of each estimated base parameter against the true one:
//   |beta_i - true_i| / max(|true_i|, s_i),  s_i = 0.01 rms(tau) / rms(Y_i)
// s_i: the value at which parameter i contributes 1 % of the RMS torque
// over `data` (a parameter that is truly 0 or negligible is judged by what
// its error does to the torques, not by a division by 0).
std::vector<double> relative_errors(const Regressor& y, const BaseParameters& base, const std::vector<Trajectory>& data,
                                    const std::vector<double>& beta, const std::vector<double>& truth);

// The condition number of Y stacked at the samples (base columns, columns
// scaled to unit norm): the excitation's figure of merit.
double stacked_condition(const Regressor& y, const BaseParameters& base, const Trajectory& traj);

}  // namespace tauq::identify
