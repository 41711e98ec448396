#include "plant/perturbation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tauq::plant {
namespace {

void check_size(size_t got, const Chain& chain, const char* what) {
    if (got != 0 && got != static_cast<size_t>(chain.dof()))
        throw std::invalid_argument(std::string("perturbation ") + what + ": " + std::to_string(got) +
                                    " entries, the chain has " + std::to_string(chain.dof()) + " links");
}

double scale_at(const std::vector<double>& v, size_t i, const char* what) {
    if (v.empty()) return 1.0;
    if (!(v[i] > 0) || !std::isfinite(v[i]))
        throw std::invalid_argument(std::string("perturbation ") + what + "[" + std::to_string(i) +
                                    "] must be finite and > 0");
    return v[i];
}

}  // namespace

Chain perturbed(const Chain& chain, const Perturbation& p) {
    check_size(p.mass_scale.size(), chain, "mass_scale");
    check_size(p.inertia_scale.size(), chain, "inertia_scale");
    check_size(p.com_offset.size(), chain, "com_offset");
    Chain out = chain;
    for (size_t i = 0; i < out.joints.size(); ++i) {
        auto& link = out.joints[i];
        link.mass *= scale_at(p.mass_scale, i, "mass_scale");
        const double k = scale_at(p.inertia_scale, i, "inertia_scale");
        for (auto& row : link.inertia)
            for (double& x : row) x *= k;
        if (p.com_offset.empty()) continue;
        for (int r = 0; r < 3; ++r) {
            const double d = p.com_offset[i][static_cast<size_t>(r)];
            if (!std::isfinite(d)) throw std::invalid_argument("perturbation com_offset must be finite");
            link.com[r] += d;
        }
    }
    return out;
}

}  // namespace tauq::plant
