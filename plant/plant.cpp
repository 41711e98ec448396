#include "plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tauq::plant {

Plant::Plant(const Chain& chain, const PlantOptions& opts) : chain_(chain), opts_(opts) {
    const size_t n = static_cast<size_t>(chain.dof());
    auto bad = [](const std::string& what) { throw std::invalid_argument("plant options: " + what); };
    if (n == 0) bad("chain has no joints");
    if (!(opts.control_period > 0) || !std::isfinite(opts.control_period)) bad("control_period must be > 0");
    if (opts.substeps < 1) bad("substeps must be >= 1");
    if (!(opts.counts_per_rev > 0) || !(opts.counts_per_metre > 0)) bad("encoder resolution must be > 0");
    if (!(opts.noise_counts >= 0)) bad("noise_counts must be >= 0");
    if (!opts.viscous.empty() && opts.viscous.size() != n) bad("viscous needs one value per joint");
    if (!opts.coulomb.empty() && opts.coulomb.size() != n) bad("coulomb needs one value per joint");
    for (double b : opts.viscous)
        if (!(b >= 0)) bad("viscous friction must be >= 0");
    for (double c : opts.coulomb)
        if (!(c >= 0)) bad("coulomb friction must be >= 0");
    if (!(opts.brake_torque >= 0)) bad("brake_torque must be >= 0");
    if (!(opts.coulomb_speed > 0) || !std::isfinite(opts.coulomb_speed)) bad("coulomb_speed must be > 0");
    q_.assign(n, 0);
    qd_.assign(n, 0);
    applied_.assign(n, 0);
    saturated_.assign(n, false);
    std::vector<bool> revolute;
    for (const auto& j : chain.joints) revolute.push_back(j.type == model::JointType::kRevolute);
    encoders_.configure(revolute, opts_);
}

void Plant::begin_reset(const double* q0, const double* qd0) {
    for (size_t i = 0; i < q_.size(); ++i) {
        q_[i] = q0[i];
        qd_[i] = qd0 != nullptr ? qd0[i] : 0.0;
    }
    std::fill(applied_.begin(), applied_.end(), 0.0);
    std::fill(saturated_.begin(), saturated_.end(), false);
    ticks_ = saturated_ticks_ = 0;
    brake_ = diverged_ = false;
    std::vector<bool> revolute;
    for (const auto& j : chain_.joints) revolute.push_back(j.type == model::JointType::kRevolute);
    encoders_.configure(revolute, opts_);  // reseeds the noise: runs repeat exactly
    encoders_.sample(q_);
}

void Plant::clamp_torques(const double* tau, int n) {
    if (n != dof()) {
        throw std::invalid_argument("plant step: " + std::to_string(n) + " torques for " + std::to_string(dof()) +
                                    " joints");
    }
    bool any = false;
    for (size_t i = 0; i < applied_.size(); ++i) {
        const double limit = chain_.joints[i].tau_max;
        const double t = std::isfinite(tau[i]) ? tau[i] : 0.0;  // a NaN command drives nothing
        applied_[i] = std::clamp(t, -limit, limit);
        saturated_[i] = applied_[i] != t || !std::isfinite(tau[i]);
        any = any || saturated_[i];
    }
    if (any) ++saturated_ticks_;
}

void Plant::end_tick() {
    ++ticks_;
    for (size_t i = 0; i < q_.size(); ++i) diverged_ = diverged_ || !std::isfinite(q_[i]) || !std::isfinite(qd_[i]);
    encoders_.sample(q_);
}

}  // namespace tauq::plant
