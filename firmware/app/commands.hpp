// What the application reads from CONFIGURE and TRAJECTORY parameter blocks
// (proto::ParamBlock: kind byte, count, int32 values). Real quantities are
// raw Q16.16 in SI units (value * 65536: rad, rad/s, N·m, gains in SI),
// durations and counts plain int32. Per-joint vectors have exactly the
// robot's N values. Staging items only store values; an "apply" item
// validates everything it uses and takes effect atomically, or is NACKed
// with the firmware's state unchanged. docs/protocol.md lists the layouts.
#pragma once

#include <cstdint>

namespace tauq::app {

// CONFIGURE kinds.
enum class ConfigItem : uint8_t {
    // staged per-joint vectors (N values, raw Q16.16)
    kKp = 1,             // N·m/rad (pid, pd) or 1/s^2 (computed torque)
    kKi = 2,             // N·m/(rad s)
    kKd = 3,             // N·m s/rad or 1/s
    kFilterTime = 4,     // pid derivative filter time constant, s
    kTauMax = 5,         // effort limits, N·m (default: the robot's)
    kFfVel = 6,          // pid velocity feedforward, N·m s/rad
    kFfAcc = 7,          // pid acceleration feedforward, N·m s^2/rad
    kMassDiag = 8,       // decentralized computed torque: constant diagonal mass (all 0: diag M(0))
    kBackCalc = 9,       // pid back-calculation gain 1/Tt, 1/s
    kIntegratorMax = 10, // pid integrator clamp, N·m
    // sensing and telemetry
    kEncoders = 20,      // N values: counts per revolution (revolute) or per metre (prismatic), int32 > 0
    kSensors = 21,       // [mode: 0 encoders, 1 ideal (plant velocity), cutoff_hz raw Q16.16]
    kTelemetry = 22,     // [every: send TELEMETRY every k ticks, 0 = never]
    // task-space controllers (raw Q16.16)
    kTaskKp = 30,        // 3 (position) or 6 (position, orientation) values, 1/s^2 (impedance: N/m)
    kTaskKd = 31,        // 1/s (impedance: N s/m)
    kTaskVmax = 32,      // [v]: op-space velocity limit, m/s (0: none)
    kTaskMd = 33,        // impedance: desired apparent mass per axis, kg (3 values)
    kNullDamping = 34,   // [kn]: null-space joint damping of the pose controller, 1/s
    kRestPose = 35,      // N values: task-space null-space resting posture, rad
    kRestGain = 36,      // [k]: gain toward the resting posture, 1/s
    kTaskDamping = 37,   // [w0, lambda_max, lambda_min]: damped pseudoinverse schedule (control/damped_pinv.hpp)
    kTaskAxes = 38,      // [mask]: position axes the task-space kinematic controllers control (bit 0 x, 1 y, 2 z; 1..7)
    // apply the staged gains to a controller: [ControllerKind, variant, anti-windup]
    kController = 40,
    // supervisor limits (app/supervisor.hpp; only in BOOT, IDLE or STOPPED; 0 switches a monitor off)
    kLimitVelocity = 50,       // N values: |qd| allowed, rad/s (m/s), >= 0
    kLimitPositionMargin = 51, // [m]: allowed beyond the joint limits, rad (m); < 0: off
    kLimitFollowing = 52,      // N values: |q_des - q| allowed, rad (m), >= 0
    kLimitTaskFollowing = 53,  // [e]: end-effector error allowed, m, >= 0
    kLimitSaturation = 54,     // [ticks]: consecutive ticks with clamped torque allowed, >= 0
    kLimitEncoderJump = 55,    // N values: the largest plausible step per tick, rad (m), >= 0
    kLimitEncoderStuck = 56,   // [ticks, speed: N]: frozen counts allowed while |qd_des| > speed (>= 0)
    kStopDecel = 57,           // N values: category-1 deceleration, rad/s^2 (m/s^2), > 0
    kStopTimeout = 58,         // [ticks]: category-1 stop to rest within, > 0
    kRestSpeed = 59,           // N values: at rest below, rad/s (m/s), > 0
    kArithmeticMonitor = 60,   // [on]: 1 (default) latch arithmetic saturation as a fault, 0 off
    kLimitCommTimeout = 61,    // [ticks]: a sensor sample at most this many ticks after the last, >= 0
    kStopJerk = 62,            // N values: category-1 jerk limit, rad/s^3 (m/s^3), >= 0; all > 0: jerk-limited stop
};

enum class ControllerKind : uint8_t {
    kNone = 0,            // zero torque
    kPid = 1,             // control/pid.hpp (variant unused; anti-windup 0 back-calculation, 1 conditional)
    kPd = 2,              // control/pd.hpp (kd = 0: P)
    kPdGravity = 3,       // PD + g(q)
    kComputedTorque = 4,  // control/computed_torque.hpp (variant 0 full, 1 gravity only, 2 decentralized)
    kOpSpace = 5,         // operational-space inverse dynamics: position (3 joints), pose with null space (6+ joints)
    kImpedance = 6,       // control/impedance.hpp (3 joints)
    kIkComputedTorque = 7,  // second-order differential IK (variant 0 open loop, 1 CLIK) -> full computed torque
    kTaskKinematic = 8,     // seed 003 sec. 2.6: J^T / J^+ / damped J^+ / null space (variant 0..3) -> qd_cmd,
                            // integrated to q_d and tracked by an inner computed torque (kp 1/s^2, kd 1/s)
};

// These follow an end-effector reference (the others a joint reference).
constexpr bool is_task_space(ControllerKind k) {
    return k == ControllerKind::kOpSpace || k == ControllerKind::kImpedance || k == ControllerKind::kIkComputedTorque ||
           k == ControllerKind::kTaskKinematic;
}

// TRAJECTORY kinds. The reference starts at the START command (tick 0).
// Commands the application answered, by answer: every command is counted
// once, ACKed or by the code of its NACK (firmware/proto/error.hpp). Frames
// refused before they reach the application are counted by the endpoint
// (proto::EndpointCounters).
struct CommandCounters {
    uint32_t acked = 0;
    uint32_t bad_payload = 0;   // 0x20
    uint32_t bad_state = 0;     // 0x40
    uint32_t bad_value = 0;     // 0x41
    uint32_t busy = 0;          // 0x42
    uint32_t unknown_kind = 0;  // 0x43
};

enum class TrajItem : uint8_t {
    kHold = 1,            // [q: N]: step to q and hold it
    kJointMove = 2,       // [profile, duration ticks (0: minimum time), q1: N, vmax: N, amax: N, jmax: N]
    kSinusoid = 3,        // [offset: N, amplitude: N, freq_hz: N, phase: N]
    kWaypointsBegin = 4,  // [profile, start hold ticks, vmax: N, amax: N, jmax: N]; point 0 = the arm's q at START
    kWaypoint = 5,        // [hold ticks, duration ticks (0: minimum time), q: N]
    kWaypointsEnd = 6,    // []: plans the staged points (NACK if any segment is invalid)
    kStartDelay = 7,      // [ticks]: hold the start position this long before the reference begins
    // end-effector references (task-space controllers), from the EE pose at START, orientation held
    kEeHold = 8,          // [x: 3]: step to an EE position and hold it, m
    kLine = 9,            // [profile, duration ticks, accel ticks (trapezoid; 0: from amax), amax m/s^2, to: 3]
    kCircle = 10,         // [profile, duration ticks, accel ticks, amax, radius (0: centre given), centre: 3, normal: 3]
    // Jogging: each joint to velocity v (jerk-limited, then v until the next item or STOP).
    kJointVelocity = 11,  // [v: N, vmax: N, amax: N, jmax: N]; also in RUN (kJointMove too, scurve, duration 0)
};

// Supervisor states as reported in ACTUATOR / TELEMETRY (app/application.hpp).
enum class State : uint8_t { kBoot = 0, kIdle = 1, kRun = 2, kStopping = 3, kStopped = 4, kFault = 5 };

constexpr const char* state_name(State s) {
    switch (s) {
        case State::kBoot: return "boot";
        case State::kIdle: return "idle";
        case State::kRun: return "run";
        case State::kStopping: return "stopping";
        case State::kStopped: return "stopped";
        case State::kFault: return "fault";
    }
    return "unknown";
}

}  // namespace tauq::app
