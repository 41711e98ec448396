// The HAL's encoder, motor and brake calls on a Cortex-M board under PIL:
// served by the lockstep mailbox (lockstep.hpp), the same on every board.
#include "lockstep.hpp"

#include "tauq/hal/hal.hpp"

namespace tauq::hal {

namespace {
LockstepMailbox g_lockstep;
}  // namespace

void cortex_m::lockstep::serve(unsigned joints) { g_lockstep.serve(joints); }
void cortex_m::lockstep::deliver(const int32_t* counts, const int32_t* rates, unsigned n, bool valid) {
    g_lockstep.deliver(counts, rates, n, valid);
}
cortex_m::lockstep::Actuation cortex_m::lockstep::actuation() { return g_lockstep.actuation(); }

// Joints served: those of the lockstep plant (0 for the self-test image).
unsigned joint_count() { return g_lockstep.joints(); }
Status read_encoders(int32_t* counts, unsigned n) { return g_lockstep.read_encoders(counts, n); }
Status command_torques(const int32_t* torque_raw, unsigned n) { return g_lockstep.command_torques(torque_raw, n); }
Status read_velocities(int32_t* rate_raw, unsigned n) { return g_lockstep.read_velocities(rate_raw, n); }
void motors_disable() { g_lockstep.motors_disable(); }
void motors_enable() { g_lockstep.motors_enable(); }
void set_brake(bool engaged) { g_lockstep.set_brake(engaged); }

}  // namespace tauq::hal
