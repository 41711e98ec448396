// Rest-to-rest s(t) made of constant-jerk pieces on whole ticks: the
// jerk-limited S-curve (7 segments: jerk up, constant acceleration, jerk
// down, cruise, and the mirror image) and, with no jerk segments, the
// trapezoidal velocity profile (seed 000 sec. 1.a: acceleration time tc,
// s''c = 1/(tc (tf - tc))).
//
// Segment lengths in ticks: Kj (each jerk segment), Ka (constant
// acceleration), Kv (cruise); duration K = 4 Kj + 2 Ka + Kv. With
// H = 2 Kj + Ka + Kv and G = Kj + Ka the cruise speed is 1/H per tick, the
// peak acceleration 1/(H G) per tick^2 and the jerk 1/(H G Kj) per tick^3;
// each segment is stored as s = s0 + tau (c1 + tau (c2 + tau c3)) over its
// normalised time tau, with coefficients that are products of tick ratios
// no larger than 1, so they are exact to the Precise format.
#pragma once

#include <cstdint>

#include "traj/abscissa.hpp"
#include "traj/status.hpp"

namespace tauq::traj {

template <typename S>
class PiecewiseProfile {
public:
    using P = PreciseT<S>;

    // The S-curve with the given segment lengths (Kj = 0: trapezoid).
    TrajError configure(Tick kj, Tick ka, Tick kv) {
        const uint64_t total = 4 * uint64_t{kj} + 2 * uint64_t{ka} + kv;
        if (!valid_duration(total)) return TrajError::kBadDuration;
        if (kj == 0 && ka == 0) return TrajError::kBadAccelTime;
        kj_ = kj;
        ka_ = ka;
        kv_ = kv;
        total_ = static_cast<Tick>(total);
        const int64_t h = 2 * int64_t{kj} + ka + kv;
        const int64_t g = int64_t{kj} + ka;
        const P c3 = fx::ratio<P>(kj, 6 * h) * fx::ratio<P>(kj, g);
        seg_[0] = {P(0), P(0), P(0), c3, kj};
        const P s1 = seg_[0].s0 + c3;
        seg_[1] = {s1, fx::ratio<P>(kj, 2 * h) * fx::ratio<P>(ka, g), fx::ratio<P>(ka, 2 * h) * fx::ratio<P>(ka, g), P(0),
                   ka};
        const P s2 = s1 + seg_[1].c1 + seg_[1].c2;
        seg_[2] = {s2, fx::ratio<P>(kj, h) * fx::ratio<P>(int64_t{kj} + 2 * int64_t{ka}, 2 * g),
                   fx::ratio<P>(kj, 2 * h) * fx::ratio<P>(kj, g), -c3, kj};
        const P s3 = s2 + seg_[2].c1 + seg_[2].c2 + seg_[2].c3;
        seg_[3] = {s3, fx::ratio<P>(kv, h), P(0), P(0), kv};
        return TrajError::kOk;
    }

    // The trapezoid of seed 000 with duration K and acceleration time Kc.
    TrajError configure_trapezoid(Tick k, Tick kc) {
        if (!valid_duration(k)) return TrajError::kBadDuration;
        if (kc == 0 || 2 * uint64_t{kc} > k) return TrajError::kBadAccelTime;
        return configure(0, kc, k - 2 * kc);
    }

    Tick duration() const { return total_; }
    Tick jerk_ticks() const { return kj_; }
    Tick accel_ticks() const { return ka_; }
    Tick cruise_ticks() const { return kv_; }

    // s at tick k (0 before, 1 from the last tick on).
    AbscissaSample<S> sample(Tick k) const {
        AbscissaSample<S> out;
        if (sample_at_rest(k, total_, out)) return out;
        // Second half: s(k) = 1 - s(K - k), ds the same, d2s negated.
        const bool mirrored = 2 * uint64_t{k} > total_;
        const Tick kk = mirrored ? total_ - k : k;
        Tick start = 0;
        int i = 0;
        for (; i < 3; ++i) {
            if (kk < start + seg_[i].length) break;
            start += seg_[i].length;
        }
        while (seg_[i].length == 0) {  // the midpoint of a profile without cruise: end of the last segment
            --i;
            start -= seg_[i].length;
        }
        const Segment& g = seg_[i];
        const P tau = fx::ratio<P>(kk - start, g.length);
        const P two(2), three(3), six(6);
        out.s = g.s0 + tau * (g.c1 + tau * (g.c2 + tau * g.c3));
        out.d1 = g.c1 + tau * (two * g.c2 + three * g.c3 * tau);
        out.d2 = two * g.c2 + six * g.c3 * tau;
        out.segment = g.length;
        if (mirrored) {
            out.s = P(1) - out.s;
            out.d2 = -out.d2;
        }
        return out;
    }

private:
    struct Segment {
        P s0, c1, c2, c3;
        Tick length;
    };
    Segment seg_[4] = {};
    Tick kj_ = 0, ka_ = 0, kv_ = 0, total_ = 0;
};

}  // namespace tauq::traj
