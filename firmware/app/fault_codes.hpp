// Fault codes of the supervisor: one bit each in the 16-bit `fault` word of
// ACTUATOR and TELEMETRY (latched until RESET), and the stop category each
// one triggers (IEC 60204-1): category 0 removes torque and engages the brake
// at once; category 1 decelerates under control first. A fault that leaves
// the joint state or the torque command untrustworthy is category 0.
#pragma once

#include <cstdint>

namespace tauq::app {

enum FaultBit : uint16_t {
    kFaultPositionLimit = 1u << 0,      // a joint beyond its limit by more than the margin
    kFaultVelocityLimit = 1u << 1,      // a joint faster than its velocity limit
    kFaultTorqueSaturation = 1u << 2,   // torque clamped for longer than allowed
    kFaultFollowingError = 1u << 3,     // |q_des - q| above the joint limit
    kFaultTaskFollowingError = 1u << 4, // end-effector error above the Cartesian limit
    kFaultEncoderJump = 1u << 5,        // a step no joint can make in one tick
    kFaultEncoderStuck = 1u << 6,       // counts frozen while the reference moves
    kFaultEncoderStatus = 1u << 7,      // the encoder reported invalid data
    kFaultCommLoss = 1u << 8,           // no SENSOR frame for too long (target)
    kFaultDeadline = 1u << 9,           // a tick overran its period
    kFaultArithmetic = 1u << 10,        // fixed-point saturation in the control path
    kFaultEstop = 1u << 11,             // the external e-stop input
    kFaultStopFailed = 1u << 12,        // a category-1 stop left its ramp or did not reach rest in time
};

constexpr int kFaultBits = 13;

// Faults that stop in category 0.
constexpr uint16_t kCategory0Faults = kFaultEncoderJump | kFaultEncoderStuck | kFaultEncoderStatus |
                                      kFaultArithmetic | kFaultEstop | kFaultStopFailed;

// The name of one fault bit as used by scenario files and metrics ("" if none).
constexpr const char* fault_name(uint16_t bit) {
    switch (bit) {
        case kFaultPositionLimit: return "position_limit";
        case kFaultVelocityLimit: return "velocity_limit";
        case kFaultTorqueSaturation: return "torque_saturation";
        case kFaultFollowingError: return "following_error";
        case kFaultTaskFollowingError: return "task_following_error";
        case kFaultEncoderJump: return "encoder_jump";
        case kFaultEncoderStuck: return "encoder_stuck";
        case kFaultEncoderStatus: return "encoder_status";
        case kFaultCommLoss: return "comm_loss";
        case kFaultDeadline: return "deadline";
        case kFaultArithmetic: return "arithmetic";
        case kFaultEstop: return "estop";
        case kFaultStopFailed: return "stop_failed";
        default: return "";
    }
}

}  // namespace tauq::app
