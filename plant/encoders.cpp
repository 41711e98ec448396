#include "plant/encoders.hpp"

#include <cmath>
#include <limits>

namespace tauq::plant {

int32_t to_counts(double x) {
    if (std::isnan(x)) return 0;
    constexpr double lo = std::numeric_limits<int32_t>::min(), hi = std::numeric_limits<int32_t>::max();
    const double r = std::round(x);
    return r <= lo ? std::numeric_limits<int32_t>::min()
                   : r >= hi ? std::numeric_limits<int32_t>::max() : static_cast<int32_t>(r);
}

void Encoders::configure(const std::vector<bool>& revolute, const PlantOptions& opts) {
    scale_.clear();
    for (bool r : revolute) scale_.push_back(r ? opts.counts_per_rev / (2 * M_PI) : opts.counts_per_metre);
    counts_.assign(revolute.size(), 0);
    noise_counts_ = opts.noise_counts;
    noise_.reseed(opts.seed);
}

void Encoders::sample(const std::vector<double>& q) {
    for (size_t i = 0; i < scale_.size(); ++i) {
        double x = q[i] * scale_[i];
        if (noise_counts_ > 0) x += noise_counts_ * noise_.gaussian();
        counts_[i] = to_counts(x);
    }
}

}  // namespace tauq::plant
