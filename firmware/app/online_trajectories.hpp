// Whether this image has the online references: TRAJECTORY joint_move and
// joint_velocity in RUN, staged jogs and the jerk-limited category-1 stop
// (traj/state_move.hpp, about 10 KB of Cortex-M3 flash for 7 joints). An
// image that cannot spare the flash builds with -DTAUQ_ONLINE_TRAJ=0 (the
// Makefile: iiwa14, 74 KB with them against 64 KiB) and NACKs them.
#pragma once

#include <type_traits>

#ifndef TAUQ_ONLINE_TRAJ
#define TAUQ_ONLINE_TRAJ 1
#endif

namespace tauq::app {

inline constexpr bool kOnlineTrajectories = TAUQ_ONLINE_TRAJ != 0;

// A member that only images with the online references hold (no RAM otherwise).
struct NoOnline {};
template <typename T>
using IfOnline = std::conditional_t<kOnlineTrajectories, T, NoOnline>;

}  // namespace tauq::app
