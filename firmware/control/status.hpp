// Result codes of the controllers' configure step, and the checks behind
// them. A configure that returns anything but kOk leaves the controller (its
// configuration and its state) exactly as it was.
#pragma once

#include <cstdint>

#include "model/spatial.hpp"

namespace tauq::control {

enum class ControlStatus : uint8_t {
    kOk = 0,
    kInvalidGain = 1,      // a gain negative, NaN, or zero where it must be positive
    kInvalidTimeStep = 2,  // dt <= 0 or NaN
    kInvalidFilter = 3,    // derivative filter time constant <= 0 or NaN
    kInvalidLimit = 4,     // a torque / integrator / velocity limit <= 0 (< 0) or NaN
    kMissingModel = 5,     // the variant needs the robot model and none was given
    kInvalidModel = 6,     // e.g. a non-positive inertia or friction in a gain design
};

namespace detail {

// NaN fails every comparison, so these reject it too.
template <typename S>
bool positive(S x) {
    return x > S(0);
}
template <typename S>
bool nonnegative(S x) {
    return x >= S(0);
}
template <typename S, int N>
bool all_positive(const model::VecN<S, N>& v) {
    for (int i = 0; i < N; ++i)
        if (!positive(v(i))) return false;
    return true;
}
template <typename S, int N>
bool all_nonnegative(const model::VecN<S, N>& v) {
    for (int i = 0; i < N; ++i)
        if (!nonnegative(v(i))) return false;
    return true;
}
// Finite (not NaN, not +-inf) for floating scalars; always for fixed point.
template <typename S>
bool finite(S x) {
    return x - x == S(0);
}
template <typename S, int N>
bool all_finite(const model::VecN<S, N>& v) {
    for (int i = 0; i < N; ++i)
        if (!finite(v(i))) return false;
    return true;
}

// Both gain vectors finite and >= 0 (the check of every PD-shaped law).
template <typename S, int N>
bool valid_gains(const model::VecN<S, N>& kp, const model::VecN<S, N>& kd) {
    return all_nonnegative(kp) && all_nonnegative(kd) && all_finite(kp) && all_finite(kd);
}

}  // namespace detail
}  // namespace tauq::control
