#include "plant/plant_backend.hpp"

#include <algorithm>
#include <cmath>

#include "tauq/hal/hal.hpp"

namespace tauq::plant {

PlantBackend::PlantBackend(Plant& plant) : plant_(plant), tau_(static_cast<size_t>(plant.dof()), 0.0) {}

unsigned PlantBackend::joint_count() const { return static_cast<unsigned>(plant_.dof()); }

bool PlantBackend::read_encoders(int32_t* counts, unsigned n) const {
    const std::vector<int32_t>& c = plant_.encoders();
    for (unsigned j = 0; j < n && j < c.size(); ++j) counts[j] = c[j];
    return true;
}

bool PlantBackend::read_velocities(int32_t* rate_raw, unsigned n) const {
    const std::vector<double>& qd = plant_.qd();
    for (unsigned j = 0; j < n && j < qd.size(); ++j) rate_raw[j] = to_counts(std::ldexp(qd[j], hal::kTorqueFracBits));
    return true;
}

void PlantBackend::apply_torques(const int32_t* torque_raw, unsigned n) {
    if (disabled_) return;
    for (unsigned j = 0; j < n && j < tau_.size(); ++j) tau_[j] = std::ldexp(torque_raw[j], -hal::kTorqueFracBits);
}

void PlantBackend::disable() {
    disabled_ = true;
    std::fill(tau_.begin(), tau_.end(), 0.0);
}

void PlantBackend::set_brake(bool engaged) { plant_.set_brake(engaged); }

void PlantBackend::tick() { plant_.step(tau_.data(), plant_.dof()); }

}  // namespace tauq::plant
