// Joint friction of the controller's model, per joint (SI units):
//   tau_f(qd) = viscous qd + coulomb sgn_band(qd) + offset
//   sgn_band(v) = clamp(v / band, -1, 1)
// a Coulomb term made continuous by a linear band |qd| < band (a sign
// function in a feedback loop chatters: seed 000's friction compensation
// went unstable). Linear in (viscous, coulomb, offset), so the same law is
// a column set of the identification regressor (host/identify/regressor.hpp).
// The controllers that compensate friction (computed torque, operational
// space, PD + gravity, the PID feedforward) add torque(qd) when given one.
//
// Fixed point: coulomb / band is formed once, at configure (no division per
// tick), in a format 6 bits coarser than the scalar (SlopeT): a narrow band
// under a large Coulomb torque (2 N m over 0.0003 rad/s: 6,667 N m s/rad)
// exceeds Q11.20's 2048. The tick costs two multiplies, a clamp and two adds
// per joint.
#pragma once

#include "control/status.hpp"
#include "fx/generic.hpp"
#include "model/spatial.hpp"

namespace tauq::control {

template <typename S, int N>
struct JointFriction {
    model::VecN<S, N> viscous;  // N m s/rad (N s/m), >= 0
    model::VecN<S, N> coulomb;  // N m (N), >= 0
    model::VecN<S, N> offset;   // N m (N), any finite value
    model::VecN<S, N> band;     // rad/s (m/s), > 0: |qd| below which the Coulomb term is linear
};

// The default band, rad/s: a hundredth of a typical joint speed, above the
// encoder-difference velocity noise (docs/identification.md).
template <typename S>
S default_friction_band() {
    return S(1) / S(100);
}

// sgn_band(v) in double, for the host (the regressor's Coulomb column).
inline double smooth_sign(double v, double band) {
    const double s = v / band;
    return s > 1 ? 1.0 : (s < -1 ? -1.0 : s);
}

template <typename S>
struct SlopeFormat {
    using type = S;
};
template <int F>
struct SlopeFormat<fx::Fixed<F>> {
    using type = fx::Fixed<F - 6>;
};
template <typename S>
using SlopeT = typename SlopeFormat<S>::type;

template <typename S, int N>
class FrictionModel {
public:
    // Validates everything before taking anything.
    ControlStatus configure(const JointFriction<S, N>& f) {
        SlopeT<S> slope[N];
        for (int i = 0; i < N; ++i) {
            if (!detail::nonnegative(f.viscous(i)) || !detail::nonnegative(f.coulomb(i)) ||
                !detail::finite(f.viscous(i)) || !detail::finite(f.coulomb(i)) ||
                !detail::finite(f.offset(i)))
                return ControlStatus::kInvalidModel;
            if (!detail::positive(f.band(i)) || !detail::finite(f.band(i)))
                return ControlStatus::kInvalidModel;
            if constexpr (fx::kIsFixed<S>) {
                slope[i] = SlopeT<S>::from_ratio(f.coulomb(i).raw(), f.band(i).raw());
            } else {
                slope[i] = f.coulomb(i) / f.band(i);
            }
            // coulomb / band must fit SlopeT (Q16.16: below 2^21): slope * band gives coulomb back
            const S back = fx::mul_as<S>(slope[i], f.band(i));
            const S err = back > f.coulomb(i) ? S(back - f.coulomb(i)) : S(f.coulomb(i) - back);
            if (err > f.coulomb(i) / S(100) + f.band(i)) return ControlStatus::kInvalidModel;
        }
        f_ = f;
        for (int i = 0; i < N; ++i) slope_[i] = slope[i];
        return ControlStatus::kOk;
    }

    // tau_f at joint rates qd.
    model::VecN<S, N> torque(const model::VecN<S, N>& qd) const {
        model::VecN<S, N> t;
        for (int i = 0; i < N; ++i) {
            // Outside the band the Coulomb term is +-coulomb: the slope times
            // a fast qd would leave the scalar's range (and flag it).
            const S v = qd.coeff(i), band = f_.band.coeff(i), lim = f_.coulomb.coeff(i);
            S c = v >= band ? lim : (v <= S(-band) ? S(-lim) : fx::mul_as<S>(slope_[i], v));
            if (c > lim) c = lim;  // the slope's rounding
            if (c < -lim) c = S(-lim);
            t.coeffRef(i) = f_.viscous.coeff(i) * qd.coeff(i) + c + f_.offset.coeff(i);
        }
        return t;
    }

    const JointFriction<S, N>& params() const { return f_; }

private:
    JointFriction<S, N> f_{model::VecN<S, N>::Zero(), model::VecN<S, N>::Zero(), model::VecN<S, N>::Zero(), model::VecN<S, N>::Ones()};
    SlopeT<S> slope_[N] = {};
};

}  // namespace tauq::control
