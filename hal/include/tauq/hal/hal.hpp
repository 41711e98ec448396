// The HAL contract: everything the firmware may ask of the hardware.
//
// Bound at link time: exactly one binding (hal/sil, hal/mps2-an385, hal/mock)
// provides these functions in an executable. The firmware never learns which.
// Units: torques are raw Q16.16 N·m (int32), encoders raw counts (int32,
// multi-turn), time in whole control ticks. Nothing here reads wall time.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauq::hal {

// Upper bound on joints any binding serves (serial chains of up to 7 joints).
constexpr unsigned kMaxJoints = 7;
// Fraction bits of the raw torque command (Q16.16 N·m).
constexpr int kTorqueFracBits = 16;

enum class Status : int32_t {
    kOk = 0,
    kBadArgument = 1,  // joint count out of range, null buffer
    kNotReady = 2,     // no data yet (e.g. no sensor sample this tick)
    kFault = 3,        // hardware reported a fault
};

// Bring the board (or the binding's backend) up. Called once, before anything else.
void init();

// --- time -----------------------------------------------------------------
// Control ticks per second of the binding's time base.
uint32_t tick_hz();
// Ticks elapsed since init(); advanced by the time base (SysTick or plant).
uint32_t now_ticks();

// --- encoders and motors ----------------------------------------------------
// Number of joints this binding serves (<= kMaxJoints).
unsigned joint_count();
// Raw encoder counts (multi-turn, unwrapped) for joints 0..n-1.
Status read_encoders(int32_t* counts, unsigned n);
// Joint rates for joints 0..n-1, raw Q16.16 rad/s (m/s), where the binding has
// a velocity sensor (the SIL plant's ideal sensors); kNotReady where it has none.
Status read_velocities(int32_t* rate_raw, unsigned n);
// Torque command for joints 0..n-1, raw Q16.16 N·m; the binding clamps to the
// actuator's limits. Takes effect until the next call or motors_disable().
Status command_torques(const int32_t* torque_raw, unsigned n);
// Zero torque and open the power stage; motors_enable() closes it again.
void motors_disable();
void motors_enable();

// --- brake, watchdog, e-stop --------------------------------------------------
void set_brake(bool engaged);
void watchdog_kick();
// True while the external fault / e-stop input is asserted.
bool estop_active();

// --- byte-stream link (commands in, telemetry out) ----------------------------
// Non-blocking: returns the number of bytes copied into buf (0 if none).
std::size_t link_read(uint8_t* buf, std::size_t cap);
// Queues len bytes; returns the number accepted (blocking bindings accept all).
std::size_t link_write(const uint8_t* data, std::size_t len);

// --- end of run -----------------------------------------------------------------
// Ends the program with a status (0 = success). On the board: semihosting exit.
[[noreturn]] void exit(int status);

}  // namespace tauq::hal
