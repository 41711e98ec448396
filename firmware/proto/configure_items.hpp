// The CONFIGURE items (proto/param_codec.hpp): one struct per kind byte, its
// values in wire order, and the table ConfigureItems. Staging items only
// store values; the controller item (40) applies them (firmware/app). Values
// and ranges are checked by the application; docs/protocol.md is generated
// from this file (make protocol-doc).
#pragma once

#include <cstdint>

#include "proto/param_codec.hpp"

namespace tauq::proto::config {

// Per-joint vectors staged for the controllers: one shape, many kinds.
template <uint8_t Kind>
struct JointVector {
    static constexpr uint8_t kKind = Kind;
    int32_t v[kMaxJoints];
};

#define TAUQ_JOINT_VECTOR_ITEM(Type, kind, name, rep, unit, doc)                   \
    struct Type : JointVector<kind> {                                               \
        static constexpr const char* kName = name;                                  \
        static constexpr const char* kDoc = doc;                                    \
        template <class W>                                                          \
        constexpr void fields(W& w) {                                               \
            w.joints({name, rep, unit}, v);                                         \
        }                                                                           \
    }

// Items of one value: an int32 field `field`.
#define TAUQ_ONE_VALUE_ITEM(Type, kind, name, field, rep, unit, doc)             \
    struct Type {                                                                \
        static constexpr uint8_t kKind = kind;                                   \
        static constexpr const char* kName = name;                               \
        static constexpr const char* kDoc = doc;                                 \
        int32_t field;                                                           \
        template <class W>                                                       \
        constexpr void fields(W& w) {                                            \
            w.one({#field, rep, unit}, field);                                   \
        }                                                                        \
    }

// A tick count (the supervisor's set_limit takes any Ticks).
struct Ticks {
    int32_t ticks;
};
#define TAUQ_TICKS_ITEM(Type, kind, name, unit, doc)                             \
    struct Type : Ticks {                                                        \
        static constexpr uint8_t kKind = kind;                                   \
        static constexpr const char* kName = name;                               \
        static constexpr const char* kDoc = doc;                                 \
        template <class W>                                                       \
        constexpr void fields(W& w) {                                            \
            w.one({"ticks", Rep::kInt, unit}, ticks);                            \
        }                                                                        \
    }

// --- staged per-joint controller gains -------------------------------------------
TAUQ_JOINT_VECTOR_ITEM(Kp, 1, "kp", Rep::kQ16, "N·m/rad (pid, pd) or 1/s² (computed torque)", "proportional gains");
TAUQ_JOINT_VECTOR_ITEM(Ki, 2, "ki", Rep::kQ16, "N·m/(rad·s)", "integral gains (pid)");
TAUQ_JOINT_VECTOR_ITEM(Kd, 3, "kd", Rep::kQ16, "N·m·s/rad or 1/s", "derivative gains");
TAUQ_JOINT_VECTOR_ITEM(FilterTime, 4, "filter_time", Rep::kQ16, "s", "pid derivative filter time constant");
TAUQ_JOINT_VECTOR_ITEM(TauMax, 5, "tau_max", Rep::kQ16, "N·m",
                       "effort limits, in (0, the robot's] (default the robot's; 0x47 outside)");
TAUQ_JOINT_VECTOR_ITEM(FfVel, 6, "ff_vel", Rep::kQ16, "N·m·s/rad", "pid velocity feedforward");
TAUQ_JOINT_VECTOR_ITEM(FfAcc, 7, "ff_acc", Rep::kQ16, "N·m·s²/rad", "pid acceleration feedforward");
TAUQ_JOINT_VECTOR_ITEM(MassDiag, 8, "mass_diag", Rep::kQ16, "kg·m²",
                       "decentralized computed torque: constant diagonal mass (all 0: diag M(0))");
TAUQ_JOINT_VECTOR_ITEM(BackCalc, 9, "back_calc", Rep::kQ16, "1/s", "pid back-calculation gain 1/Tt");
TAUQ_JOINT_VECTOR_ITEM(IntegratorMax, 10, "integrator_max", Rep::kQ16, "N·m", "pid integrator clamp");
struct Friction {
    static constexpr uint8_t kKind = 11;
    static constexpr const char* kName = "friction";
    static constexpr const char* kDoc =
        "the joint friction tau_f = viscous qd + coulomb clamp(qd / band, -1, 1) + offset compensated by the next "
        "controller applied (control/friction.hpp, docs/identification.md); default off; 0x46 if a value is out of "
        "range or coulomb / band does not fit Q16.16";
    int32_t on, viscous[kMaxJoints], coulomb[kMaxJoints], offset[kMaxJoints], band[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.one({"on", Rep::kInt, "0 off (the other values ignored), 1 on"}, on);
        w.joints({"viscous", Rep::kQ16, "N·m·s/rad (N·s/m), >= 0"}, viscous);
        w.joints({"coulomb", Rep::kQ16, "N·m (N), >= 0"}, coulomb);
        w.joints({"offset", Rep::kQ16, "N·m (N)"}, offset);
        w.joints({"band", Rep::kQ16, "rad/s (m/s), > 0"}, band);
    }
};

// --- sensing and telemetry ----------------------------------------------------------
TAUQ_JOINT_VECTOR_ITEM(Encoders, 20, "counts", Rep::kInt, "counts per revolution (revolute) or per metre (prismatic)",
                       "encoder resolution, > 0; only in BOOT/IDLE/STOPPED");
struct Sensors {
    static constexpr uint8_t kKind = 21;
    static constexpr const char* kName = "sensors";
    static constexpr const char* kDoc = "joint-rate source and the rate filter's cutoff (below rate/2); only in BOOT/IDLE/STOPPED";
    int32_t mode, cutoff_hz;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"mode", Rep::kInt, "0 encoders (filtered difference), 1 ideal (the plant's rates)"}, mode);
        w.one({"cutoff_hz", Rep::kQ16, "Hz"}, cutoff_hz);
    }
};
TAUQ_ONE_VALUE_ITEM(Telemetry, 22, "telemetry", every, Rep::kInt, "ticks, >= 0",
                    "send TELEMETRY every k ticks (0: never; default 1)");

// --- task-space controllers -----------------------------------------------------------
template <uint8_t Kind>
struct TaskGains {
    static constexpr uint8_t kKind = Kind;
    int32_t v[6];
    uint8_t count;  // 3: position (the orientation gains repeat them), 6: position and orientation
};
struct TaskKp : TaskGains<30> {
    static constexpr const char* kName = "task_kp";
    static constexpr const char* kDoc =
        "3 (position) or 6 (position, orientation) values; the task-space kinematic controllers and CLIK use the "
        "first as their task gain (1/s)";
    template <class W>
    constexpr void fields(W& w) {
        w.three_or_six({"kp", Rep::kQ16, "1/s² (impedance: N/m)"}, v, count);
    }
};
struct TaskKd : TaskGains<31> {
    static constexpr const char* kName = "task_kd";
    static constexpr const char* kDoc = "3 or 6 values, as task_kp";
    template <class W>
    constexpr void fields(W& w) {
        w.three_or_six({"kd", Rep::kQ16, "1/s (impedance: N·s/m)"}, v, count);
    }
};
TAUQ_ONE_VALUE_ITEM(TaskVmax, 32, "task_vmax", v, Rep::kQ16, "m/s",
                    "operational-space end-effector speed limit (0: none)");
struct TaskMd {
    static constexpr uint8_t kKind = 33;
    static constexpr const char* kName = "task_md";
    static constexpr const char* kDoc = "impedance: desired apparent mass per axis";
    int32_t md[3];
    template <class W>
    constexpr void fields(W& w) {
        w.three({"md", Rep::kQ16, "kg"}, md);
    }
};
TAUQ_ONE_VALUE_ITEM(NullDamping, 34, "null_damping", kn, Rep::kQ16, "1/s",
                    "null-space joint damping of the pose controllers");
TAUQ_JOINT_VECTOR_ITEM(RestPose, 35, "rest_pose", Rep::kQ16, "rad (m)", "task-space null-space resting posture");
TAUQ_ONE_VALUE_ITEM(RestGain, 36, "rest_gain", k, Rep::kQ16, "1/s", "gain toward the resting posture");
struct TaskDamping {
    static constexpr uint8_t kKind = 37;
    static constexpr const char* kName = "task_damping";
    static constexpr const char* kDoc =
        "the damped-pseudoinverse schedule of control/damped_pinv.hpp (default 0.02, 0.05, 0.001; 0x46 if invalid)";
    int32_t w0, lambda_max, lambda_min;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"w0", Rep::kQ16, "manipulability threshold"}, w0);
        w.one({"lambda_max", Rep::kQ16, "damping"}, lambda_max);
        w.one({"lambda_min", Rep::kQ16, "damping"}, lambda_min);
    }
};
TAUQ_ONE_VALUE_ITEM(TaskAxes, 38, "task_axes", mask, Rep::kInt, "bit 0 x, 1 y, 2 z; 1..7",
                    "position axes the task-space kinematic controllers control (default 7); a planar arm "
                    "controls its two in-plane axes");

// --- apply the staged gains to a controller ----------------------------------------------
struct Controller {
    static constexpr uint8_t kKind = 40;
    static constexpr const char* kName = "controller";
    static constexpr const char* kDoc =
        "apply the staged gains to a controller (kinds: app/controller_kinds.hpp); only in BOOT/IDLE/STOPPED; "
        "0x46 if the controller refuses the gains";
    int32_t kind, variant, anti_windup;
    template <class W>
    constexpr void fields(W& w) {
        w.one({"kind", Rep::kInt, "a controller kind"}, kind);
        w.one({"variant", Rep::kInt, "computed torque: 0 full, 1 gravity only, 2 decentralized; IK: 0 open loop, 1 CLIK; "
                                     "task-space: 0 Jᵀ, 1 J⁺, 2 damped J⁺, 3 null space"},
              variant);
        w.one({"anti_windup", Rep::kInt, "pid: 0 back-calculation, 1 conditional"}, anti_windup);
    }
};

// --- supervisor limits (app/supervisor.hpp; only in BOOT/IDLE/STOPPED; 0x47 out of range) ----------
TAUQ_JOINT_VECTOR_ITEM(LimitVelocity, 50, "qd_max", Rep::kQ16, "rad/s (m/s), >= 0 (0: off)",
                       "velocity limit; default 1.25 × the URDF velocity");
TAUQ_ONE_VALUE_ITEM(LimitPositionMargin, 51, "position_margin", margin, Rep::kQ16, "rad (m)",
                    "allowed beyond the joint limits; < 0: off; default 0.05");
TAUQ_JOINT_VECTOR_ITEM(LimitFollowing, 52, "follow_max", Rep::kQ16, "rad (m), >= 0", "|q_des − q| allowed; default 0 (off)");
TAUQ_ONE_VALUE_ITEM(LimitTaskFollowing, 53, "task_following", e, Rep::kQ16, "m, >= 0",
                    "end-effector error allowed; default 0 (off)");
TAUQ_TICKS_ITEM(LimitSaturation, 54, "saturation", "ticks, >= 0",
                "consecutive ticks with a clamped torque allowed; default rate / 10");
TAUQ_JOINT_VECTOR_ITEM(LimitEncoderJump, 55, "jump_max", Rep::kQ16, "rad (m), >= 0",
                       "largest plausible step per tick; default 10 × velocity / rate");
struct LimitEncoderStuck : Ticks {
    static constexpr uint8_t kKind = 56;
    static constexpr const char* kName = "encoder_stuck";
    static constexpr const char* kDoc = "frozen counts allowed while |q̇_des| > speed; default rate / 50, velocity / 20";
    int32_t speed[kMaxJoints];
    template <class W>
    constexpr void fields(W& w) {
        w.one({"ticks", Rep::kInt, "ticks, >= 0"}, ticks);
        w.joints({"speed", Rep::kQ16, "rad/s (m/s), >= 0"}, speed);
    }
};
TAUQ_JOINT_VECTOR_ITEM(StopDecel, 57, "stop_decel", Rep::kQ16, "rad/s² (m/s²), > 0",
                       "category-1 deceleration; default 5 × velocity");
TAUQ_TICKS_ITEM(StopTimeout, 58, "stop_timeout", "ticks, > 0", "a category-1 stop reaches rest within; default rate / 2");
TAUQ_JOINT_VECTOR_ITEM(RestSpeed, 59, "rest_speed", Rep::kQ16, "rad/s (m/s), > 0", "at rest below; default velocity / 50");
TAUQ_ONE_VALUE_ITEM(ArithmeticMonitor, 60, "arithmetic_monitor", on, Rep::kInt, "0 or 1",
                    "Q16.16 saturation in the control path is a fault (default 1)");
TAUQ_TICKS_ITEM(LimitCommTimeout, 61, "comm_timeout", "ticks, >= 0",
                "a SENSOR sample more than this many ticks after the last latches comm_loss (0: off); default "
                "rate/200, at least 2");
TAUQ_JOINT_VECTOR_ITEM(StopJerk, 62, "stop_jerk", Rep::kQ16, "rad/s³ (m/s³), >= 0",
                       "category-1 jerk limit: all > 0, the stop is jerk-limited (traj/state_move.hpp); default 0");

// --- timing (the control loop's, app/control_loop.hpp; docs/hil.md) ---------------------
TAUQ_ONE_VALUE_ITEM(Timing, 70, "timing", mode, Rep::kInt, "0 lockstep, 1 free-running",
                    "how ticks are driven: 0 one tick per SENSOR frame (default; PIL, SIL); 1 the board's periodic "
                    "timer at the HELLO rate, on the newest SENSOR sample (HIL); answered by the control loop, in any "
                    "state; 0x41 if the mode is unknown or the board has no timer");

#undef TAUQ_JOINT_VECTOR_ITEM
#undef TAUQ_ONE_VALUE_ITEM
#undef TAUQ_TICKS_ITEM

// Every CONFIGURE item. Adding one: its struct above and an entry here (and
// what it does in the application).
using ConfigureItems =
    ItemList<Kp, Ki, Kd, FilterTime, TauMax, FfVel, FfAcc, MassDiag, BackCalc, IntegratorMax, Friction, Encoders, Sensors, Telemetry,
             TaskKp, TaskKd, TaskVmax, TaskMd, NullDamping, RestPose, RestGain, TaskDamping, TaskAxes, Controller,
             LimitVelocity, LimitPositionMargin, LimitFollowing, LimitTaskFollowing, LimitSaturation, LimitEncoderJump,
             LimitEncoderStuck, StopDecel, StopTimeout, RestSpeed, ArithmeticMonitor, LimitCommTimeout, StopJerk,
             Timing>;

}  // namespace tauq::proto::config
