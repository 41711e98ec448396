// A sequence of joint configurations visited rest-to-rest with holds (seed
// 002 Q1: hold 2 s at the start, then through recorded configurations with
// trapezoidal segments). Point 0 is the start; each point has a hold (ticks
// spent at rest there before moving on; the last point's hold ends the
// path) and each segment is a JointMove into that point (minimum time under
// the limits, or its own duration).
#pragma once

#include <cstdint>

#include "traj/joint_move.hpp"

namespace tauq::traj {

template <typename S, int N>
struct Waypoint {
    model::VecN<S, N> q;
    Tick hold = 0;      // ticks at rest at this point (after arriving)
    Tick duration = 0;  // ticks of the move into this point; 0: minimum time (ignored for point 0)
};

template <typename S, int N, int M = 16>
class WaypointPath {
public:
    static constexpr int kMaxPoints = M;

    // Plans the path through points[0..count); refused (kOk not returned):
    // nothing changes. Planned twice, checked then in place: a second path on
    // the stack would be 3.8 KB for 7 joints (a quarter of the board's RAM).
    TrajError configure(const Waypoint<S, N>* points, int count, const JointLimits<S, N>& lim, ProfileKind kind,
                        uint32_t rate_hz) {
        const TrajError e = plan(points, count, lim, kind, rate_hz, nullptr);
        return e != TrajError::kOk ? e : plan(points, count, lim, kind, rate_hz, this);
    }
    // What configure would answer, planning one segment at a time.
    static TrajError check(const Waypoint<S, N>* points, int count, const JointLimits<S, N>& lim, ProfileKind kind,
                           uint32_t rate_hz) {
        return plan(points, count, lim, kind, rate_hz, nullptr);
    }

    Tick duration() const { return total_; }
    int count() const { return count_; }

    JointSample<S, N> sample(Tick k) const {
        JointSample<S, N> out;
        out.q = start_q_;
        out.qd.setZero();
        out.qdd.setZero();
        for (int i = count_ - 2; i >= 0; --i) {
            const Segment& g = seg_[i];
            if (k < g.start) continue;
            if (g.move_ticks == 0) {
                out.q = g.target;
            } else {
                out = g.move.sample(k - g.start);
            }
            break;
        }
        return out;
    }

private:
    struct Segment {
        JointMove<S, N> move;
        model::VecN<S, N> target = model::VecN<S, N>::Zero();
        Tick start = 0;  // first tick of the move
        Tick move_ticks = 0;
        Tick hold = 0;
    };

    // The segments into *out, or (out null) only the answer.
    static TrajError plan(const Waypoint<S, N>* points, int count, const JointLimits<S, N>& lim, ProfileKind kind,
                          uint32_t rate_hz, WaypointPath* out) {
        if (count < 1) return TrajError::kZeroLength;
        if (count > M) return TrajError::kTooManyPoints;
        if (rate_hz == 0) return TrajError::kBadRate;
        Segment scratch;
        uint64_t t = 0;
        t += points[0].hold;
        for (int i = 1; i < count; ++i) {
            Segment& g = out ? out->seg_[i - 1] : scratch;
            const bool still = points[i].q == points[i - 1].q;
            if (still && points[i].duration == 0) {
                g.move_ticks = 0;  // no motion: only the hold counts
            } else {
                const TrajError e = g.move.configure(points[i - 1].q, points[i].q, lim, kind, rate_hz, points[i].duration);
                if (e != TrajError::kOk) return e;
                g.move_ticks = g.move.duration();
            }
            g.target = points[i].q;
            g.start = static_cast<Tick>(t);
            g.hold = points[i].hold;
            t += uint64_t{g.move_ticks} + g.hold;
            if (t > kMaxTicks) return TrajError::kBadDuration;
        }
        if (out) {
            out->count_ = count;
            out->start_q_ = points[0].q;
            out->total_ = static_cast<Tick>(t);
        }
        return TrajError::kOk;
    }

    Segment seg_[M > 1 ? M - 1 : 1];
    model::VecN<S, N> start_q_ = model::VecN<S, N>::Zero();
    Tick total_ = 0;
    int count_ = 0;
};

}  // namespace tauq::traj
