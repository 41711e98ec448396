// A minimal stand-in plant for exercising the SIL binding before the ODE
// plant exists: independent joints of unit inertia (q'' = tau), explicit
// symplectic Euler per tick, encoders quantised to counts.
#pragma once

#include <cstdint>

#include "sil/sil.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::hal::sil {

class FakePlant final : public Backend {
public:
    FakePlant(unsigned joints, double counts_per_rad, double dt);

    unsigned joint_count() const override { return joints_; }
    bool read_encoders(int32_t* counts, unsigned n) const override;
    void apply_torques(const int32_t* torque_raw, unsigned n) override;
    void disable() override;
    void set_brake(bool engaged) override { brake_ = engaged; }

    void step();  // integrate one control period with the held torques
    double position(unsigned j) const { return q_[j]; }

private:
    unsigned joints_;
    double counts_per_rad_;
    double dt_;
    bool brake_ = false;
    double q_[kMaxJoints] = {};
    double qd_[kMaxJoints] = {};
    double tau_[kMaxJoints] = {};
};

}  // namespace tauq::hal::sil
