// The plant side of a SIL or PIL run: the plant of the scenario (plant.engine:
// ODE or the RK4 reference plant; payload,
// friction, encoder model, end-effector force) at its initial state, behind a
// hal::sil::Backend that adds the scenario's joint-torque disturbances to
// whatever the firmware commands and injects its faults
// (host/runner/fault_injector.hpp). tick() advances one control period.
#pragma once

#include <memory>
#include <vector>

#include "host/scenario/scenario.hpp"
#include "sil/sil.hpp"

namespace tauq::runner {

class RunPlant {
public:
    // Throws std::runtime_error for a disturbance the plant cannot model.
    RunPlant(const scenario::Scenario& sc, const std::vector<double>& q0, const std::vector<double>& qd0);
    ~RunPlant();

    // What the session reads the SENSOR samples from and applies the ACTUATOR frames to.
    hal::sil::Backend& backend();
    // One control period under the held torques; throws if the plant diverged.
    void tick();
    const std::vector<double>& q() const;
    const std::vector<double>& qd() const;

    struct Parts;

private:
    std::unique_ptr<Parts> parts_;
    double half_tick_ = 0;
};

}  // namespace tauq::runner
