// Trajectory samples of any scalar read back as doubles, for comparisons.
#pragma once

#include "fx/generic.hpp"
#include "traj/abscissa.hpp"
#include "traj/profile.hpp"

namespace tauq::test {

template <typename T>
double to_d(T x) {
    if constexpr (fx::kIsFixed<T>) {
        return x.to_double();
    } else {
        return static_cast<double>(x);
    }
}

template <typename T>
T from_d(double x) {
    if constexpr (fx::kIsFixed<T>) {
        return T::from_double(x);
    } else {
        return static_cast<T>(x);
    }
}

// s, ds/dt, d2s/dt2 of a profile at tick k, in double.
struct Sd {
    double s, sd, sdd;
};

template <typename S>
Sd abscissa_at(const traj::Profile<S>& p, traj::Tick k, uint32_t rate_hz) {
    const traj::AbscissaSample<S> a = p.sample(k);
    return {to_d(a.s), to_d(traj::rate1(a, S(1), rate_hz)), to_d(traj::rate2(a, S(1), rate_hz))};
}

// The same with the profile scaling a quantity `delta` (q0 = 0).
template <typename S>
Sd scaled_at(const traj::Profile<S>& p, traj::Tick k, uint32_t rate_hz, S delta) {
    const traj::AbscissaSample<S> a = p.sample(k);
    return {to_d(traj::along(a, S(0), delta)), to_d(traj::rate1(a, delta, rate_hz)),
            to_d(traj::rate2(a, delta, rate_hz))};
}

}  // namespace tauq::test
