// The application's joint reference: a request staged by TRAJECTORY items
// and planned at START from the measured joint positions (a move starts
// where the arm is), then sampled once per tick. The reference holds the
// start position for `start_delay` ticks first.
#pragma once

#include <cstdint>

#include "app/commands.hpp"
#include "control/types.hpp"
#include "traj/joint_move.hpp"
#include "traj/sinusoid.hpp"
#include "traj/waypoints.hpp"

namespace tauq::app {

template <typename S, int N>
class ReferenceSource {
public:
    using Vec = model::VecN<S, N>;
    static constexpr int kMaxPoints = 16;

    enum class Kind : uint8_t { kNone, kHold, kJointMove, kSinusoid, kWaypoints };

    explicit ReferenceSource(uint32_t rate_hz) : rate_(rate_hz) {}

    // --- staging (TRAJECTORY items); false: the values are refused --------
    bool stage_hold(const Vec& q) {
        request_ = Kind::kHold;
        hold_q_ = q;
        return true;
    }
    bool stage_joint_move(traj::ProfileKind profile, traj::Tick duration, const Vec& q1,
                          const traj::JointLimits<S, N>& lim) {
        if (!valid_profile(profile)) return false;
        request_ = Kind::kJointMove;
        profile_ = profile, duration_ = duration, target_ = q1, limits_ = lim;
        return true;
    }
    bool stage_sinusoid(const traj::SineParams<S, N>& p) {
        traj::Sinusoid<S, N> probe;
        if (probe.configure(p, rate_) != traj::TrajError::kOk) return false;
        request_ = Kind::kSinusoid;
        sine_ = probe;
        return true;
    }
    bool stage_waypoints_begin(traj::ProfileKind profile, traj::Tick first_hold, const traj::JointLimits<S, N>& lim) {
        if (!valid_profile(profile)) return false;
        staging_points_ = true;
        profile_ = profile, limits_ = lim;
        count_ = 1;
        points_[0].hold = first_hold;
        return true;
    }
    bool stage_waypoint(traj::Tick hold, traj::Tick duration, const Vec& q) {
        if (!staging_points_ || count_ >= kMaxPoints) return false;
        points_[count_].q = q, points_[count_].hold = hold, points_[count_].duration = duration;
        ++count_;
        return true;
    }
    // Checks the staged points from `q_now` (the arm's current position).
    bool stage_waypoints_end(const Vec& q_now) {
        if (!staging_points_ || count_ < 2) return false;
        points_[0].q = q_now;
        traj::WaypointPath<S, N, kMaxPoints> probe;
        if (probe.configure(points_, count_, limits_, profile_, rate_) != traj::TrajError::kOk) return false;
        staging_points_ = false;
        request_ = Kind::kWaypoints;
        return true;
    }
    void set_start_delay(traj::Tick ticks) { delay_ = ticks; }

    Kind requested() const { return request_; }

    // --- START: plan from the measured position --------------------------
    traj::TrajError begin(const Vec& q_now) {
        start_q_ = q_now;
        switch (request_) {
            case Kind::kNone:
            case Kind::kHold:
            case Kind::kSinusoid:
                break;
            case Kind::kJointMove: {
                traj::JointMove<S, N> m;
                const traj::TrajError e = m.configure(q_now, target_, limits_, profile_, rate_, duration_);
                if (e == traj::TrajError::kZeroLength) {  // already there: hold the target
                    move_.configure(q_now, q_now, limits_, profile_, rate_, 1);
                    break;
                }
                if (e != traj::TrajError::kOk) return e;
                move_ = m;
                break;
            }
            case Kind::kWaypoints: {
                points_[0].q = q_now;
                const traj::TrajError e = path_.configure(points_, count_, limits_, profile_, rate_);
                if (e != traj::TrajError::kOk) return e;
                break;
            }
        }
        active_ = request_;
        return traj::TrajError::kOk;
    }

    // The reference at tick k since START.
    control::JointReference<S, N> sample(uint64_t k) const {
        if (active_ == Kind::kNone || k < delay_) return control::JointReference<S, N>::hold(start_q_);
        const uint64_t t = k - delay_;
        const traj::Tick tick = t > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<traj::Tick>(t);
        traj::JointSample<S, N> s;
        switch (active_) {
            case Kind::kHold: return control::JointReference<S, N>::hold(hold_q_);
            case Kind::kJointMove: s = move_.sample(tick); break;
            case Kind::kSinusoid: s = sine_.sample(t); break;
            case Kind::kWaypoints: s = path_.sample(tick); break;
            default: return control::JointReference<S, N>::hold(start_q_);
        }
        return {s.q, s.qd, s.qdd, Vec::Zero()};
    }

private:
    static bool valid_profile(traj::ProfileKind p) {
        return p == traj::ProfileKind::kTrapezoid || p == traj::ProfileKind::kCubic ||
               p == traj::ProfileKind::kQuintic || p == traj::ProfileKind::kSCurve;
    }

    uint32_t rate_;
    Kind request_ = Kind::kNone, active_ = Kind::kNone;
    Vec hold_q_ = Vec::Zero(), target_ = Vec::Zero(), start_q_ = Vec::Zero();
    traj::ProfileKind profile_ = traj::ProfileKind::kTrapezoid;
    traj::Tick duration_ = 0, delay_ = 0;
    traj::JointLimits<S, N> limits_;
    traj::JointMove<S, N> move_;
    traj::Sinusoid<S, N> sine_;
    traj::Waypoint<S, N> points_[kMaxPoints];
    int count_ = 0;
    bool staging_points_ = false;
    traj::WaypointPath<S, N, kMaxPoints> path_;
};

}  // namespace tauq::app
