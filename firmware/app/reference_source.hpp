// The application's joint reference: a request staged by TRAJECTORY items
// and planned at START from the measured joint positions (a move starts
// where the arm is), then sampled once per tick. The reference holds the
// start position for `start_delay` ticks first.
//
// Online (RUN): a joint move (S-curve, minimum time) or a joint velocity
// (jogging) replans from the reference's current state, position, velocity
// and acceleration, so the reference stays continuous in all three: the
// new plan's tick 0 is the tick whose reference was last sampled, and the
// next tick samples its tick 1 (traj/state_move.hpp).
#pragma once

#include <cstdint>

#include "app/commands.hpp"
#include "app/online_trajectories.hpp"
#include "control/op_space_pose.hpp"
#include "control/types.hpp"
#include "model/fine_kinematics.hpp"
#include "model/kinematics.hpp"
#include "traj/cartesian_path.hpp"
#include "traj/fourier.hpp"
#include "traj/joint_move.hpp"
#include "traj/sinusoid.hpp"
#include "traj/state_move.hpp"
#include "traj/waypoints.hpp"

namespace tauq::app {

template <typename S, int N>
class ReferenceSource {
public:
    using Vec = model::VecN<S, N>;
    static constexpr int kMaxPoints = 16;

    enum class Kind : uint8_t { kNone, kHold, kJointMove, kSinusoid, kWaypoints, kEeHold, kLine, kCircle, kFourier, kStateMove };

    ReferenceSource(const model::ChainParams<S, N>& robot, uint32_t rate_hz) : robot_(robot), rate_(rate_hz) {
        fine_ = kFineStart && model::fine_position_fits(robot);
    }

    // End-effector references: poses for task-space controllers.
    bool cartesian() const { return request_ == Kind::kEeHold || request_ == Kind::kLine || request_ == Kind::kCircle; }

    bool stage_ee_hold(const model::Vec3<S>& x) {
        request_ = Kind::kEeHold;
        ee_target_ = x;
        return true;
    }
    // Line to `to`, or circle (radius > 0: the seed's circle; else about centre / normal),
    // driven by a profile of `duration` ticks (trapezoid: accel_ticks, or amax when 0).
    bool stage_path(bool circle, traj::ProfileKind profile, traj::Tick duration, traj::Tick accel_ticks, S amax,
                    const model::Vec3<S>& to, S radius, const model::Vec3<S>& centre, const model::Vec3<S>& normal) {
        if (profile == traj::ProfileKind::kSCurve || !valid_profile(profile) || duration == 0) return false;
        request_ = circle ? Kind::kCircle : Kind::kLine;
        profile_ = profile, duration_ = duration, accel_ticks_ = accel_ticks, amax_ = amax;
        ee_target_ = to, radius_ = radius, centre_ = centre, normal_ = normal;
        return true;
    }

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
    // A WAYPOINTS_BEGIN and at least one point staged.
    bool waypoints_staged() const { return staging_points_ && count_ >= 2; }
    // Checks the staged points from `q_now` (the arm's current position).
    bool stage_waypoints_end(const Vec& q_now) {
        if (!staging_points_ || count_ < 2) return false;
        points_[0].q = q_now;
        if (traj::WaypointPath<S, N, kMaxPoints>::check(points_, count_, limits_, profile_, rate_) != traj::TrajError::kOk)
            return false;
        staging_points_ = false;
        request_ = Kind::kWaypoints;
        return true;
    }
    // Jogging from START: each joint to velocity v under the limits (jerk-limited).
    bool stage_joint_velocity(const Vec& v, const traj::JointLimits<S, N>& lim) {
        for (int i = 0; i < N; ++i)
            if (v(i) > lim.v[i] || v(i) < S(-lim.v[i])) return false;
        request_ = Kind::kStateMove;
        velocity_ = v, limits_ = lim;
        return true;
    }
    void set_start_delay(traj::Tick ticks) { delay_ = ticks; }

    // RUN: a new plan from `now`, the reference sampled at tick `tick_now`
    // (since START), to the joint target q1 at rest (minimum time), or, with
    // q1 null, to the joint velocities v. The reference is unchanged on error.
    traj::TrajError replan(const control::JointReference<S, N>& now, uint64_t tick_now, const Vec* q1, const Vec& v,
                           const traj::JointLimits<S, N>& lim) {
        typename traj::StateMove<S, N>::States x0, xf;
        typename traj::StateMove<S, N>::Limits l;
        for (int i = 0; i < N; ++i) {
            x0[i] = {now.q(i), now.qd(i), now.qdd(i)};
            xf[i] = {q1 != nullptr ? (*q1)(i) : S(0), S(0), S(0)};
            l[i] = traj::symmetric_limits(lim.v[i], lim.a[i], lim.j[i]);
        }
        traj::StateMove<S, N> m;
        const traj::TrajError e =
            q1 != nullptr ? m.configure(x0, xf, l, rate_) : m.configure_velocity(x0, v, l, rate_);
        if (e != traj::TrajError::kOk) return e;
        state_move_ = m;
        state_origin_ = tick_now;
        active_ = Kind::kStateMove;
        return traj::TrajError::kOk;
    }

    // Fourier series: begin (period, L, q0), then every harmonic once; the
    // series is planned (and its reach checked against the joint limits)
    // when the last arrives.
    bool stage_fourier_begin(uint32_t period_ticks, int harmonics, const Vec& q0) {
        if (period_ticks < 2 || harmonics < 1 || harmonics > traj::kMaxHarmonics) return false;
        fourier_params_ = traj::FourierParams<S, N>{};
        fourier_params_.period_ticks = period_ticks;
        fourier_params_.harmonics = harmonics;
        for (int i = 0; i < N; ++i) fourier_params_.offset[i] = q0(i);
        fourier_staged_ = 0;
        return true;
    }
    // The harmonics of the series begun (0: none begun).
    int fourier_harmonics() const { return fourier_params_.harmonics; }
    // Harmonic l (0..fourier_harmonics() - 1, the caller checks) of every
    // joint; false if it completes a series that leaves the joint limits.
    bool stage_fourier_harmonic(int l, const Vec& a, const Vec& b) {
        for (int i = 0; i < N; ++i) {
            fourier_params_.a[i][l] = a(i);
            fourier_params_.b[i][l] = b(i);
        }
        fourier_staged_ |= 1u << l;
        if (fourier_staged_ != (1u << fourier_params_.harmonics) - 1u) return true;
        traj::FourierSeries<S, N> probe;
        bool ok = probe.configure(fourier_params_, rate_) == traj::TrajError::kOk;
        for (int i = 0; ok && i < N; ++i) ok = probe.inside(i, robot_.joints[i].q_min, robot_.joints[i].q_max, rate_);
        if (!ok) {
            fourier_staged_ &= ~(1u << l);  // refused: the harmonic must be sent again
            return false;
        }
        fourier_ = probe;
        request_ = Kind::kFourier;
        return true;
    }

    Kind requested() const { return request_; }

    // --- START: plan from the measured position --------------------------
    // The end effector's position at q as the pose controllers measure it
    // (their finer one, kFineStart), else fk_pos (the forward kinematics' at q).
    model::Vec3<S> ee_position(const Vec& q, const uint32_t* fine_frac, const model::Vec3<S>& fk_pos) const {
        if constexpr (kFineStart) {
            if (fine_) return model::fine_ee_position_in(robot_, q, fine_frac);
        }
        (void)q, (void)fine_frac;
        return fk_pos;
    }

    // fine_frac (optional): the encoder's fine angles of q_now (control::FineAngles).
    traj::TrajError begin(const Vec& q_now, const uint32_t* fine_frac = nullptr) {
        start_q_ = q_now;
        {
            const model::ChainPoses<S, N> pose = model::forward_kinematics(robot_, q_now);
            start_p_ = ee_position(q_now, fine_frac, pose.ee_pos);
            start_r_ = pose.ee_rot;
        }
        switch (request_) {
            case Kind::kNone:
            case Kind::kHold:
            case Kind::kSinusoid:
            case Kind::kFourier:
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
            case Kind::kStateMove: {  // jogging from rest at the measured position
                if constexpr (kOnlineTrajectories) {
                    const control::JointReference<S, N> rest = control::JointReference<S, N>::hold(q_now);
                    if (const traj::TrajError e = replan(rest, delay_, nullptr, velocity_, limits_);
                        e != traj::TrajError::kOk)
                        return e;
                }
                break;
            }
            case Kind::kEeHold:
            case Kind::kLine:
            case Kind::kCircle: {
                if (request_ == Kind::kEeHold) break;
                traj::CartesianMove<S> m;
                m.rate_hz = rate_;
                traj::TrajError e = request_ == Kind::kLine ? m.path.configure_line(start_p_, ee_target_)
                                    : radius_ > S(0)       ? m.path.configure_circle(start_p_, radius_)
                                                           : m.path.configure_circle(start_p_, centre_, normal_);
                if (e != traj::TrajError::kOk) return e;
                m.path.set_orientation(start_r_);
                if (profile_ == traj::ProfileKind::kTrapezoid) {
                    e = accel_ticks_ > 0 ? m.profile.set_trapezoid(duration_, accel_ticks_)
                                         : traj::plan_trapezoid_accel(m.path.length(), amax_, rate_, duration_, m.profile);
                } else {
                    e = profile_ == traj::ProfileKind::kCubic ? m.profile.set_cubic(duration_)
                                                              : m.profile.set_quintic(duration_);
                }
                if (e != traj::TrajError::kOk) return e;
                cart_ = m;
                break;
            }
        }
        active_ = request_;
        return traj::TrajError::kOk;
    }

    // The end-effector pose reference at tick k since START (Cartesian kinds).
    control::PoseReference<S> sample_pose(uint64_t k) const {
        control::PoseReference<S> out{start_p_, start_r_, control::Vec6<S>::Zero(), control::Vec6<S>::Zero()};
        if (k < delay_) return out;
        if (active_ == Kind::kEeHold) {
            out.p = ee_target_;
            return out;
        }
        if (active_ != Kind::kLine && active_ != Kind::kCircle) return out;
        const uint64_t t = k - delay_;
        const traj::CartesianSample<S> c = cart_.sample(t > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<traj::Tick>(t));
        out.p = c.p;
        out.r = c.r;
        out.v << c.v, c.omega;
        out.a << c.a, c.alpha;
        return out;
    }

    // The reference at tick k since START.
    control::JointReference<S, N> sample(uint64_t k) const {
        if constexpr (kOnlineTrajectories) {
            if (active_ == Kind::kStateMove) {  // from its own origin (a replan may come during the start delay)
                const uint64_t since = k > state_origin_ ? k - state_origin_ : 0;
                const traj::JointSample<S, N> m =
                    state_move_.sample(since > 0x7FFFFFFFu ? 0x7FFFFFFFu : static_cast<traj::Tick>(since));
                return {m.q, m.qd, m.qdd, Vec::Zero()};
            }
        }
        if (active_ == Kind::kNone || k < delay_) return control::JointReference<S, N>::hold(start_q_);
        const uint64_t t = k - delay_;
        const traj::Tick tick = t > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<traj::Tick>(t);
        traj::JointSample<S, N> s;
        switch (active_) {
            case Kind::kHold: return control::JointReference<S, N>::hold(hold_q_);
            case Kind::kJointMove: s = move_.sample(tick); break;
            case Kind::kSinusoid: s = sine_.sample(t); break;
            case Kind::kFourier: s = fourier_.sample(t); break;
            case Kind::kWaypoints: s = path_.sample(tick); break;
            default: return control::JointReference<S, N>::hold(start_q_);
        }
        return {s.q, s.qd, s.qdd, Vec::Zero()};
    }

private:
    // The pose controllers' (N >= 6, control/op_space_pose.hpp) finer
    // end-effector position for the path's start (and the stop's hold), so
    // that the path starts where they measure the end effector to be.
    static constexpr bool kFineStart = N >= 6 && model::kFineKinematics<S>;

    static bool valid_profile(traj::ProfileKind p) {
        return p == traj::ProfileKind::kTrapezoid || p == traj::ProfileKind::kCubic ||
               p == traj::ProfileKind::kQuintic || p == traj::ProfileKind::kSCurve;
    }

    const model::ChainParams<S, N>& robot_;
    bool fine_ = false;  // kFineStart and the chain fits
    uint32_t rate_;
    Kind request_ = Kind::kNone, active_ = Kind::kNone;
    model::Vec3<S> ee_target_ = model::Vec3<S>::Zero(), centre_ = model::Vec3<S>::Zero(), normal_ = model::Vec3<S>::Zero();
    model::Vec3<S> start_p_ = model::Vec3<S>::Zero();
    model::Mat3<S> start_r_ = model::Mat3<S>::Identity();
    traj::Tick accel_ticks_ = 0;
    S amax_{0}, radius_{0};
    traj::CartesianMove<S> cart_;
    Vec hold_q_ = Vec::Zero(), target_ = Vec::Zero(), start_q_ = Vec::Zero();
    traj::ProfileKind profile_ = traj::ProfileKind::kTrapezoid;
    traj::Tick duration_ = 0, delay_ = 0;
    traj::JointLimits<S, N> limits_;
    traj::JointMove<S, N> move_;
    traj::Sinusoid<S, N> sine_;
    traj::FourierParams<S, N> fourier_params_;  // being staged
    uint32_t fourier_staged_ = 0;               // harmonics staged (bit l)
    traj::FourierSeries<S, N> fourier_;
    traj::Waypoint<S, N> points_[kMaxPoints];
    int count_ = 0;
    bool staging_points_ = false;
    traj::WaypointPath<S, N, kMaxPoints> path_;
    Vec velocity_ = Vec::Zero();
    IfOnline<traj::StateMove<S, N>> state_move_;
    uint64_t state_origin_ = 0;  // the tick since START of the state move's tick 0
};

}  // namespace tauq::app
