// Limits of one axis for jerk-limited motion from any state: an asymmetric
// velocity band vmin < 0 < vmax, an asymmetric acceleration band
// amin < 0 < amax and a jerk bound jmax > 0 (SI units per s, s^2, s^3).
#pragma once

#include "fx/generic.hpp"
#include "traj/status.hpp"

namespace tauq::traj {

template <typename S>
struct JerkLimits {
    S vmax{0}, vmin{0};
    S amax{0}, amin{0};
    S jmax{0};
};

// Symmetric limits +-v, +-a, j.
template <typename S>
JerkLimits<S> symmetric_limits(S v, S a, S j) {
    return {v, S(-v), a, S(-a), j};
}

template <typename S>
TrajError check_limits(const JerkLimits<S>& l) {
    if (!fx::is_finite(l.vmax) || !fx::is_finite(l.vmin) || !fx::is_finite(l.amax) || !fx::is_finite(l.amin) ||
        !fx::is_finite(l.jmax))
        return TrajError::kNotFinite;
    if (!(l.vmax > S(0)) || !(l.vmin < S(0)) || !(l.amax > S(0)) || !(l.amin < S(0)) || !(l.jmax > S(0)))
        return TrajError::kBadLimit;
    return TrajError::kOk;
}

}  // namespace tauq::traj
