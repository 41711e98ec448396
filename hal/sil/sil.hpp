// Host binding of the HAL: the firmware's hardware calls go to a Backend (the
// plant) in-process, and time advances only when the SIL runner says so
// (lockstep). Without a bound backend the HAL serves zero joints and the link
// writes to stdout, which is all the self-test needs.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauq::hal::sil {

// What a plant must offer to sit behind the HAL.
class Backend {
public:
    virtual ~Backend() = default;
    virtual unsigned joint_count() const = 0;
    // false: the encoders flag their data invalid (the HAL answers kFault).
    virtual bool read_encoders(int32_t* counts, unsigned n) const = 0;
    // Raw Q16.16 N·m per joint; the backend clamps to its actuator limits.
    virtual void apply_torques(const int32_t* torque_raw, unsigned n) = 0;
    virtual void disable() = 0;
    virtual void enable() {}
    // Joint rates, raw Q16.16 (rad/s, m/s); false: no velocity sensor.
    virtual bool read_velocities(int32_t* rate_raw, unsigned n) const {
        (void)rate_raw;
        (void)n;
        return false;
    }
    virtual void set_brake(bool engaged) = 0;
};

// Where link bytes go and come from (an in-memory pipe to the host side).
class Link {
public:
    virtual ~Link() = default;
    virtual std::size_t read(uint8_t* buf, std::size_t cap) = 0;
    virtual std::size_t write(const uint8_t* data, std::size_t len) = 0;
};

void bind(Backend* backend);  // nullptr unbinds
void bind_link(Link* link);   // nullptr: writes to stdout, reads nothing
void set_tick_hz(uint32_t hz);
void advance_tick();          // one control period has elapsed
void set_estop(bool active);
unsigned watchdog_kicks();    // for tests: how often the firmware kicked

}  // namespace tauq::hal::sil
