// Base parameters of a regressor: the combinations of theta that the joint
// torques depend on (Gautier-Khalil), found numerically by QR with column
// pivoting of Y stacked at random states:
//   Y P = Q [R1 R2],  rank r (|R_ii| > tol |R_00|),
//   beta = theta_1 + K theta_2,  K = R1^-1 R2,   tau = Y_1 beta
// theta_1: the r independent columns, theta_2 the rest (each of them a
// combination of independent ones, or a column that is identically zero).
#pragma once

#include <string>
#include <vector>

#include "host/identify/regressor.hpp"

namespace tauq::identify {

struct BaseParameters {
    int full = 0;                 // P, all columns
    std::vector<int> independent;  // column indices of theta_1, r of them, in base order
    std::vector<int> dependent;    // the others
    // K, r rows x dependent.size() columns, row-major: beta_i = theta[independent[i]] + sum_j K_ij theta[dependent[j]]
    std::vector<double> k;
    double tolerance = 0;  // the rank tolerance used (relative to |R_00|)

    int rank() const { return static_cast<int>(independent.size()); }
    // beta of a full theta.
    std::vector<double> of(const std::vector<double>& theta) const;
    // The theta closest to `prior` (least squares) whose base parameters are `beta`.
    std::vector<double> nearest_theta(const std::vector<double>& beta, const std::vector<double>& prior) const;
    // "m_3 + 0.4 mcz_3 - ..." for base parameter i (coefficients below 1e-9 dropped).
    std::string describe(int i, const std::vector<std::string>& names) const;
};

// From `samples` random states inside the joint limits (velocities up to the
// limits, accelerations up to 10 rad/s^2), seeded: deterministic.
BaseParameters find_base_parameters(const plant::Chain& chain, const Regressor& y, int samples = 400,
                                    double tolerance = 1e-8, unsigned seed = 1);

}  // namespace tauq::identify
