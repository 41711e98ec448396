// Excitation trajectories for identification: a finite Fourier series per
// joint (firmware/traj/fourier.hpp, Swevers et al. 1997) that starts at rest
// at q_start, stays inside the position, velocity and acceleration limits,
// and minimises the condition number of the base regressor stacked over one
// period (its columns scaled to unit norm).
//
// Start at rest: a_i1 = -sum_{l>1} a_il (qd(0) = 0), b_i1 = -sum_{l>1} l b_il
// (qdd(0) = 0), q0_i = q_start_i + sum_l b_il / (w l) (q(0) = q_start); the
// free coefficients are a_il, b_il for l = 2..L. With `free_start_acceleration`
// b_i1 is free too (qd(0) = 0 only): the reference's acceleration steps at the
// start and the end, and at every period boundary each joint crosses zero
// speed at qdd(0) instead of touching zero speed with zero acceleration (where
// Coulomb stiction holds it: the all-samples validation error,
// docs/identification.md). Limits: the coefficients of
// each joint are scaled by the largest factor that keeps q within
// [q_min + margin, q_max - margin], |qd| <= vmax, |qdd| <= amax on a fine
// grid over the period. The optimiser: random restarts, then a (1+1)
// evolution strategy with the 1/5 success rule on the free coefficients;
// deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include "plant/urdf_chain.hpp"

namespace tauq::identify {

struct ExcitationOptions {
    double period_s = 10;
    int harmonics = 5;
    uint32_t rate_hz = 1000;
    std::vector<double> q_start;  // default: the middle of each joint's limits (clipped to +-pi)
    double margin = 0.1;          // rad (m) inside the position limits
    std::vector<double> vmax;     // default: 0.8 of each joint's velocity limit
    std::vector<double> amax;     // default: 5 rad/s^2 (m/s^2)
    int evaluations = 400;
    int samples = 120;            // regressor samples per period for the condition number
    double band = 0.01;           // friction band of the regressor, rad/s
    bool free_start_acceleration = false;  // qd(0) = 0 only (default: qd(0) = qdd(0) = 0)
    unsigned seed = 1;
};

struct Excitation {
    uint32_t period_ticks = 0;
    int harmonics = 0;
    std::vector<double> q_start;         // where it starts and ends, at rest
    std::vector<double> offset;          // q0 per joint
    std::vector<std::vector<double>> a;  // per joint, harmonics values (rad/s)
    std::vector<std::vector<double>> b;
    double condition = 0;                // of the stacked base regressor
    double initial_condition = 0;        // of the best random start
    std::vector<double> q_lo, q_hi, qd_peak, qdd_peak;  // per joint, over a period
};

// Throws std::runtime_error on a bad option (naming it).
Excitation design_excitation(const plant::Chain& chain, const ExcitationOptions& opt);

}  // namespace tauq::identify
