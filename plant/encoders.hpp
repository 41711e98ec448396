// Joint encoders of a plant: multi-turn joint positions (rad or m) to int32
// counts, with optional Gaussian noise. Shared by the ODE and reference
// plants so both quantize identically.
#pragma once

#include <cstdint>
#include <vector>

#include "plant/noise.hpp"
#include "plant/plant_options.hpp"

namespace tauq::plant {

class Encoders {
public:
    // revolute[i]: joint i counts per revolution, else per metre.
    void configure(const std::vector<bool>& revolute, const PlantOptions& opts);

    // Samples all joints (one noise draw per joint when noise is on); the
    // result stays in counts() until the next sample.
    void sample(const std::vector<double>& q);
    const std::vector<int32_t>& counts() const { return counts_; }

    // Counts per rad (revolute) or per m (prismatic) of joint i.
    double scale(int i) const { return scale_[static_cast<size_t>(i)]; }

private:
    std::vector<double> scale_;
    std::vector<int32_t> counts_;
    double noise_counts_ = 0;
    Noise noise_;
};

// round-half-away-from-zero(x), saturated to the int32 range (NaN -> 0).
int32_t to_counts(double x);

}  // namespace tauq::plant
