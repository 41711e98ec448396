// The Wilson score interval of a binomial proportion (Wilson 1927): k
// successes in n trials at z standard deviations (1.96: 95 %). Unlike
// p ± z·sqrt(p(1-p)/n) it stays inside [0, 1] and is not empty at k = 0 or
// k = n, which is where a robustness sweep usually is.
#pragma once

#include <cmath>
#include <utility>

namespace tauq::sweep {

inline std::pair<double, double> wilson_interval(long k, long n, double z = 1.959963984540054) {
    if (n <= 0) return {0.0, 1.0};
    const double p = static_cast<double>(k) / n, z2 = z * z, nn = static_cast<double>(n);
    const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
    const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
    return {std::fmax(0.0, centre - half), std::fmin(1.0, centre + half)};
}

}  // namespace tauq::sweep
