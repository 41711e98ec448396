// A synchronized point-to-point move of N joints from q0 to q1.
//
// All joints share one profile s(t), q_i = q0_i + s (q1_i - q0_i), so they
// start and finish on the same ticks and move on a straight line in joint
// space. The shared profile is planned for the joint with the largest travel
// D under the tightest of the joints' limits scaled to that travel
// (v = min_i vmax_i D / |dq_i|, likewise a and j): the slowest joint sets the
// duration, the others are time-scaled, and none exceeds its own limits.
// Without a duration the move takes minimum time; with one, the minimum-time
// profile is stretched uniformly (kInfeasible if the duration is too short).
// A move of zero length is allowed only with a duration (a hold).
#pragma once

#include <cstdint>

#include "model/spatial.hpp"
#include "traj/profile.hpp"

namespace tauq::traj {

template <typename S, int N>
struct JointLimits {
    S v[N] = {};
    S a[N] = {};
    S j[N] = {};  // S-curve only
};

template <typename S, int N>
struct JointSample {
    model::VecN<S, N> q, qd, qdd;
};

template <typename S, int N>
class JointMove {
public:
    using Vec = model::VecN<S, N>;

    // duration 0: minimum time.
    TrajError configure(const Vec& q0, const Vec& q1, const JointLimits<S, N>& lim, ProfileKind kind,
                        uint32_t rate_hz, Tick duration = 0) {
        if (rate_hz == 0) return TrajError::kBadRate;
        const bool jerk = kind == ProfileKind::kSCurve;
        Vec delta;
        S dmax(0);
        int ref = 0;
        for (int i = 0; i < N; ++i) {
            if (!fx::is_finite(q0(i)) || !fx::is_finite(q1(i))) return TrajError::kNotFinite;
            if (!fx::is_finite(lim.v[i]) || !fx::is_finite(lim.a[i]) || (jerk && !fx::is_finite(lim.j[i])))
                return TrajError::kNotFinite;
            if (!(lim.v[i] > S(0)) || !(lim.a[i] > S(0)) || (jerk && !(lim.j[i] > S(0)))) return TrajError::kBadLimit;
            delta(i) = q1(i) - q0(i);
            const S d = delta(i) < S(0) ? -delta(i) : delta(i);
            if (d > dmax) {
                dmax = d;
                ref = i;
            }
        }
        Profile<S> p;
        if (dmax == S(0)) {  // a hold
            if (duration == 0) return TrajError::kZeroLength;
            if (const TrajError e = p.set_quintic(duration); e != TrajError::kOk) return e;
        } else {
            Limits<S> shared{lim.v[ref], lim.a[ref], jerk ? lim.j[ref] : S(0)};
            for (int i = 0; i < N; ++i) {
                const S d = delta(i) < S(0) ? -delta(i) : delta(i);
                if (d == S(0)) continue;
                tighten(shared.v, lim.v[i], dmax, d);
                tighten(shared.a, lim.a[i], dmax, d);
                if (jerk) tighten(shared.j, lim.j[i], dmax, d);
            }
            const TrajError e = duration == 0 ? plan_min_time(kind, dmax, shared, rate_hz, p)
                                              : plan_stretched(kind, dmax, shared, rate_hz, duration, p);
            if (e != TrajError::kOk) return e;
        }
        q0_ = q0;
        q1_ = q1;
        delta_ = delta;
        profile_ = p;
        rate_ = rate_hz;
        return TrajError::kOk;
    }

    Tick duration() const { return profile_.duration(); }
    uint32_t rate_hz() const { return rate_; }
    const Profile<S>& profile() const { return profile_; }
    const Vec& start() const { return q0_; }
    const Vec& target() const { return q1_; }

    // At tick k from the start of the move; the target exactly from the last tick on.
    JointSample<S, N> sample(Tick k) const {
        JointSample<S, N> out;
        if (k >= profile_.duration()) {
            out.q = q1_;
            out.qd.setZero();
            out.qdd.setZero();
            return out;
        }
        const AbscissaSample<S> a = profile_.sample(k);
        for (int i = 0; i < N; ++i) {
            out.q(i) = along(a, q0_(i), delta_(i));
            out.qd(i) = rate1(a, delta_(i), rate_);
            out.qdd(i) = rate2(a, delta_(i), rate_);
        }
        return out;
    }

private:
    // shared = min(shared, lim * dmax / d), computed only when it is smaller
    // (then it is below shared and cannot overflow).
    static void tighten(S& shared, S lim, S dmax, S d) {
        if (fx::product_less(lim, dmax, shared, d)) shared = fx::mul_div(lim, dmax, d);
    }

    Vec q0_ = Vec::Zero(), q1_ = Vec::Zero(), delta_ = Vec::Zero();
    Profile<S> profile_;
    uint32_t rate_ = 1000;
};

}  // namespace tauq::traj
