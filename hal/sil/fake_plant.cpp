#include "sil/fake_plant.hpp"

#include <cmath>

namespace tauq::hal::sil {

FakePlant::FakePlant(unsigned joints, double counts_per_rad, double dt)
    : joints_(joints < kMaxJoints ? joints : kMaxJoints), counts_per_rad_(counts_per_rad), dt_(dt) {}

bool FakePlant::read_encoders(int32_t* counts, unsigned n) const {
    for (unsigned j = 0; j < n && j < joints_; ++j)
        counts[j] = static_cast<int32_t>(std::floor(q_[j] * counts_per_rad_));
    return true;
}

void FakePlant::apply_torques(const int32_t* torque_raw, unsigned n) {
    for (unsigned j = 0; j < n && j < joints_; ++j) tau_[j] = std::ldexp(torque_raw[j], -kTorqueFracBits);
}

void FakePlant::disable() {
    for (double& t : tau_) t = 0;
}

void FakePlant::step() {
    for (unsigned j = 0; j < joints_; ++j) {
        if (brake_) {
            qd_[j] = 0;
            continue;
        }
        qd_[j] += tau_[j] * dt_;
        q_[j] += qd_[j] * dt_;
    }
}

}  // namespace tauq::hal::sil
