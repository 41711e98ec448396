// s(t) as one polynomial in the normalised time u = k / K (seed 000 sec. 1.b):
//   cubic    s = u (a1 + u (a2 + u a3)), s(0) = 0, s(1) = 1, ds/du = v0, v1 at
//            the ends (rest-to-rest: 3u^2 - 2u^3);
//   quintic  s = u^3 (10 - 15u + 6u^2), zero velocity and acceleration at both ends.
// Boundary velocities are ds/du, i.e. in units of the mean velocity 1/T; they
// are limited to [-1, 1] so that s, ds/du, d2s/du2 stay inside the Precise format.
#pragma once

#include <cstdint>

#include "traj/abscissa.hpp"
#include "traj/status.hpp"

namespace tauq::traj {

template <typename S>
class PolynomialProfile {
public:
    using P = PreciseT<S>;

    TrajError configure_cubic(Tick k, S v0 = S(0), S v1 = S(0)) {
        if (!fx::is_finite(v0) || !fx::is_finite(v1)) return TrajError::kNotFinite;
        if (!valid_duration(k)) return TrajError::kBadDuration;
        const S one(1);
        if (v0 < -one || v0 > one || v1 < -one || v1 > one) return TrajError::kBadBoundaryVelocity;
        const P p0 = fx::convert<P>(v0), p1 = fx::convert<P>(v1);
        quintic_ = false;
        a1_ = p0;
        a2_ = P(3) - P(2) * p0 - p1;
        a3_ = p0 + p1 - P(2);
        total_ = k;
        return TrajError::kOk;
    }

    TrajError configure_quintic(Tick k) {
        if (!valid_duration(k)) return TrajError::kBadDuration;
        quintic_ = true;
        total_ = k;
        return TrajError::kOk;
    }

    Tick duration() const { return total_; }
    bool quintic() const { return quintic_; }

    AbscissaSample<S> sample(Tick k) const {
        AbscissaSample<S> out;
        if (sample_at_rest(k, total_, out)) return out;
        const P u = fx::ratio<P>(k, total_);
        if (quintic_) {
            const P w = u * (P(1) - u);  // u (1 - u), at most 1/4
            out.s = u * u * u * (P(10) + u * (P(6) * u - P(15)));
            // 30 w^2 and 60 w (1 - 2u), with constants inside Q5.27's +-16
            out.d1 = P(15) * (P(2) * w * w);
            out.d2 = P(15) * (P(4) * w) * (P(1) - P(2) * u);
        } else {
            out.s = u * (a1_ + u * (a2_ + u * a3_));
            out.d1 = a1_ + u * (P(2) * a2_ + P(3) * a3_ * u);
            out.d2 = P(2) * (a2_ + P(3) * a3_ * u);
        }
        out.segment = total_;
        return out;
    }

private:
    P a1_{0}, a2_{3}, a3_{-2};
    Tick total_ = 0;
    bool quintic_ = false;
};

}  // namespace tauq::traj
