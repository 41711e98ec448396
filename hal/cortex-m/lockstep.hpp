// Lockstep sensing on a Cortex-M board under processor-in-the-loop: the
// plant runs on the host, so encoder counts (and the plant's ideal joint
// rates) arrive as SENSOR frames over the board's link UART and the torques
// leave as ACTUATOR frames. The control program hands each SENSOR sample to
// this mailbox before it ticks the application; the HAL's read_encoders /
// read_velocities serve it and command_torques fills the outgoing side
// (lockstep_hal.cpp: the HAL's encoder, motor and brake calls, the same on
// every board). Nothing here reads time.
#pragma once

#include <cstdint>

#include "tauq/hal/lockstep_mailbox.hpp"

namespace tauq::hal::cortex_m::lockstep {

// Joints the HAL serves from now on (0 until called: the self-test image).
void serve(unsigned joints);
// The sample of this tick; rates may be null (no velocity sensor); valid
// false when the sensors flagged it (read_encoders answers kFault).
void deliver(const int32_t* counts, const int32_t* rates, unsigned n, bool valid = true);

// What the firmware did to the actuators since the last deliver().
using Actuation = LockstepMailbox::Actuation;
Actuation actuation();

}  // namespace tauq::hal::cortex_m::lockstep
