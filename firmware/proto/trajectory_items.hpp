// The TRAJECTORY kinds (proto/param_codec.hpp): one struct per kind byte,
// its values in wire order, and the table TrajectoryItems. The reference
// starts at the START command (tick 0); moves are planned at START from the
// measured joint positions. Values are checked by the application;
// docs/protocol.md is generated from this file (make protocol-doc).
#pragma once

#include <cstdint>

#include "proto/param_codec.hpp"

namespace tauq::proto::trajectory {

constexpr const char* kProfileValues = "0 trapezoid, 1 cubic, 2 quintic, 3 S-curve (joint moves only)";

// Move limits of the joint generators, each > 0 (the last fields of a joint move and a waypoint list).
struct MoveLimits {
    int32_t vmax[kMaxJoints], amax[kMaxJoints], jmax[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.joints({"vmax", Rep::kQ16, "rad/s (m/s), > 0"}, vmax);
        w.joints({"amax", Rep::kQ16, "rad/s² (m/s²), > 0"}, amax);
        w.joints({"jmax", Rep::kQ16, "rad/s³ (m/s³), > 0"}, jmax);
    }
};

struct Hold {
    static constexpr uint8_t kKind = 1;
    static constexpr const char* kName = "hold";
    static constexpr const char* kDoc = "step to q (inside the joint limits) and hold it";
    int32_t q[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.joints({"q", Rep::kQ16, "rad (m)"}, q);
    }
};
struct JointMove {
    static constexpr uint8_t kKind = 2;
    static constexpr const char* kName = "joint_move";
    static constexpr const char* kDoc = "a synchronised point-to-point move to q1 (0x45 if it cannot be planned)";
    int32_t profile, duration_ticks, q1[kMaxJoints];
    MoveLimits limits;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"profile", Rep::kInt, kProfileValues}, profile);
        w.one({"duration", Rep::kInt, "ticks (0: minimum time)"}, duration_ticks);
        w.joints({"q1", Rep::kQ16, "rad (m)"}, q1);
        limits.fields(w);
    }
};
struct Sinusoid {
    static constexpr uint8_t kKind = 3;
    static constexpr const char* kName = "sinusoid";
    static constexpr const char* kDoc = "q = offset + amplitude sin(2π f t + phase), inside the joint limits";
    int32_t offset[kMaxJoints], amplitude[kMaxJoints], freq_hz[kMaxJoints], phase[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.joints({"offset", Rep::kQ16, "rad (m)"}, offset);
        w.joints({"amplitude", Rep::kQ16, "rad (m)"}, amplitude);
        w.joints({"freq_hz", Rep::kQ16, "Hz"}, freq_hz);
        w.joints({"phase", Rep::kQ16, "rad"}, phase);
    }
};
struct WaypointsBegin {
    static constexpr uint8_t kKind = 4;
    static constexpr const char* kName = "waypoints";
    static constexpr const char* kDoc = "begins a waypoint list; point 0 is the arm's position at START";
    int32_t profile, start_hold_ticks;
    MoveLimits limits;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"profile", Rep::kInt, kProfileValues}, profile);
        w.one({"start_hold", Rep::kInt, "ticks"}, start_hold_ticks);
        limits.fields(w);
    }
};
struct Waypoint {
    static constexpr uint8_t kKind = 5;
    static constexpr const char* kName = "waypoint";
    static constexpr const char* kDoc = "one more point (at most 15)";
    int32_t hold_ticks, duration_ticks, q[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.one({"hold", Rep::kInt, "ticks"}, hold_ticks);
        w.one({"duration", Rep::kInt, "ticks (0: minimum time)"}, duration_ticks);
        w.joints({"q", Rep::kQ16, "rad (m)"}, q);
    }
};
struct WaypointsEnd {
    static constexpr uint8_t kKind = 6;
    static constexpr const char* kName = "waypoints_end";
    static constexpr const char* kDoc = "plans the staged points from the current position (0x45 if a segment cannot be planned)";
    template <class W>
    constexpr void fields(W&) {}
};
struct StartDelay {
    static constexpr uint8_t kKind = 7;
    static constexpr const char* kName = "start_delay";
    static constexpr const char* kDoc = "hold the start position this long before the reference begins";
    int32_t ticks;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"ticks", Rep::kInt, "ticks, >= 0"}, ticks);
    }
};
// End-effector references (task-space controllers), from the EE pose at START, orientation held.
struct EeHold {
    static constexpr uint8_t kKind = 8;
    static constexpr const char* kName = "ee_hold";
    static constexpr const char* kDoc = "step to an end-effector position and hold it";
    int32_t x[3];
    template <class W>
    constexpr void fields(W& w) {
        w.three({"x", Rep::kQ20, "m"}, x);
    }
};
// The profile of a Cartesian path.
struct PathProfile {
    int32_t profile, duration_ticks, accel_ticks, amax;
    template <class W>
    constexpr void profile_fields(W& w) {
        w.one({"profile", Rep::kInt, "0 trapezoid, 1 cubic, 2 quintic"}, profile);
        w.one({"duration", Rep::kInt, "ticks, > 0"}, duration_ticks);
        w.one({"accel", Rep::kInt, "ticks (trapezoid; 0: from amax)"}, accel_ticks);
        w.one({"amax", Rep::kQ16, "m/s²"}, amax);
    }
};
struct Line : PathProfile {
    static constexpr uint8_t kKind = 9;
    static constexpr const char* kName = "line";
    static constexpr const char* kDoc = "a straight line from the start position";
    int32_t to[3];
    template <class W>
    constexpr void fields(W& w) {
        profile_fields(w);
        w.three({"to", Rep::kQ20, "m"}, to);
    }
};
struct Circle : PathProfile {
    static constexpr uint8_t kKind = 10;
    static constexpr const char* kName = "circle";
    static constexpr const char* kDoc = "a circle through the start position";
    int32_t radius, centre[3], normal[3];
    template <class W>
    constexpr void fields(W& w) {
        profile_fields(w);
        w.one({"radius", Rep::kQ20, "m (0: centre and normal given)"}, radius);
        w.three({"centre", Rep::kQ20, "m"}, centre);
        w.three({"normal", Rep::kQ20, "unit vector"}, normal);
    }
};

// Jogging (traj/state_move.hpp): each joint to velocity v, jerk-limited, then v
// until the next item or STOP. Also in RUN, as is joint_move (S-curve, minimum
// time): both replanned from the reference's current state.
struct JointVelocity {
    static constexpr uint8_t kKind = 11;
    static constexpr const char* kName = "joint_velocity";
    static constexpr const char* kDoc =
        "jog: each joint to velocity v (|v| <= vmax), jerk-limited; in RUN from the current reference";
    int32_t v[kMaxJoints];
    MoveLimits limits;
    template <class W>
    constexpr void fields(W& w) {
        w.joints({"v", Rep::kQ16, "rad/s (m/s)"}, v);
        limits.fields(w);
    }
};

// Fourier series joint reference (traj/fourier.hpp), q_i(t) = q0_i + sum_l a_il/(w l) sin(w l t) - b_il/(w l) cos(w l t):
// a begin, then one item per harmonic (all L); the last one staged checks the joint limits.
struct FourierBegin {
    static constexpr uint8_t kKind = 12;
    static constexpr const char* kName = "fourier";
    static constexpr const char* kDoc = "begins a Fourier series (traj/fourier.hpp, docs/identification.md); its harmonics follow";
    int32_t period_ticks, harmonics, q0[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.one({"period", Rep::kInt, "ticks, > 1"}, period_ticks);
        w.one({"harmonics", Rep::kInt, "L, 1..6"}, harmonics);
        w.joints({"q0", Rep::kQ16, "rad (m)"}, q0);
    }
};
struct FourierHarmonic {
    static constexpr uint8_t kKind = 13;
    static constexpr const char* kName = "fourier_harmonic";
    static constexpr const char* kDoc =
        "one harmonic of the series begun; once all L are staged the series is checked against the joint limits "
        "(0x41 if it leaves them, as a sinusoid: that harmonic must be sent again)";
    int32_t l, a[kMaxJoints], b[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.one({"l", Rep::kInt, "harmonic index 0..L-1 (frequency (l + 1) / period)"}, l);
        w.joints({"a", Rep::kQ16, "rad/s (m/s)"}, a);
        w.joints({"b", Rep::kQ16, "rad/s (m/s)"}, b);
    }
};

// Every TRAJECTORY kind. Adding one: its struct above and an entry here (and
// what it does in the application).
using TrajectoryItems = ItemList<Hold, JointMove, Sinusoid, WaypointsBegin, Waypoint, WaypointsEnd, StartDelay, EeHold,
                                 Line, Circle, JointVelocity, FourierBegin, FourierHarmonic>;

}  // namespace tauq::proto::trajectory
