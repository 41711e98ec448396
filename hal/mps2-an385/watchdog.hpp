// The CMSDK APB watchdog (AN385 at 0x40008000, clocked at 25 MHz; its
// interrupt is the core's NMI). Armed, it counts down from the timeout; a
// kick reloads it. If it runs out, NMI_Handler puts the power stage in its
// safe state (torque off, brake on, through the HAL), says so on the host's
// stderr (semihosting) and ends the run with kFaultExitStatus: a firmware
// whose main loop stopped must never keep driving the motors.
#pragma once

#include <cstdint>

namespace tauq::hal::mps2::watchdog {

constexpr uint32_t kClockHz = 25'000'000u;

// Arms (or re-arms) the watchdog: NMI after `counts` clock counts without a kick (> 0).
void start(uint32_t counts);
// Reloads the countdown; nothing if the watchdog is not armed.
void kick();
bool armed();

}  // namespace tauq::hal::mps2::watchdog

// Vector-table entry (vector_table.cpp).
extern "C" void NMI_Handler();
