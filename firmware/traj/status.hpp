// Result codes of the trajectory generators' configure steps. A generator that
// returns anything but kOk keeps the trajectory it had before the call.
#pragma once

#include <cstdint>

namespace tauq::traj {

enum class TrajError : uint8_t {
    kOk = 0,
    kBadRate,              // control rate of 0 Hz
    kBadDuration,          // duration of 0 ticks, or more than 2^31 ticks
    kBadAccelTime,         // acceleration time not in (0, duration/2]
    kBadLimit,             // a velocity, acceleration or jerk limit <= 0 (or NaN)
    kBadBoundaryVelocity,  // cubic boundary velocity beyond the mean velocity
    kNotFinite,            // NaN or infinity in a parameter (floating-point builds)
    kZeroLength,           // a move or path of zero length
    kZeroRadius,           // a circle of zero radius
    kBadGeometry,          // circle normal not perpendicular to the radius, zero axis
    kInfeasible,           // the duration is too short for the limits (e.g. amax < 4L/T^2)
    kOutOfRange,           // planning does not fit the scalar's range
    kTooManyPoints,        // more waypoints than the generator holds
    kBadKind,              // unknown profile or path kind
    kBadTarget,            // a target velocity or acceleration outside the limits
};

constexpr const char* error_name(TrajError e) {
    switch (e) {
        case TrajError::kOk: return "ok";
        case TrajError::kBadRate: return "bad rate";
        case TrajError::kBadDuration: return "bad duration";
        case TrajError::kBadAccelTime: return "acceleration time not in (0, duration/2]";
        case TrajError::kBadLimit: return "limit not positive";
        case TrajError::kBadBoundaryVelocity: return "boundary velocity beyond the mean velocity";
        case TrajError::kNotFinite: return "parameter not finite";
        case TrajError::kZeroLength: return "zero length";
        case TrajError::kZeroRadius: return "zero radius";
        case TrajError::kBadGeometry: return "bad geometry";
        case TrajError::kInfeasible: return "infeasible: duration too short for the limits";
        case TrajError::kOutOfRange: return "out of the scalar's range";
        case TrajError::kTooManyPoints: return "too many points";
        case TrajError::kBadKind: return "unknown kind";
        case TrajError::kBadTarget: return "target velocity or acceleration outside the limits";
    }
    return "unknown error";
}

}  // namespace tauq::traj
