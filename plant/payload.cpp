#include "plant/payload.hpp"

#include <cmath>
#include <stdexcept>

namespace tauq::plant {

Chain with_payload(const Chain& chain, double mass, const double (&offset_ee)[3]) {
    if (!(mass >= 0) || !std::isfinite(mass)) throw std::invalid_argument("payload mass must be finite and >= 0");
    Chain out = chain;
    if (mass == 0 || out.joints.empty()) return out;
    auto& link = out.joints.back();
    double p[3];  // payload in the last link's frame
    for (int r = 0; r < 3; ++r) {
        p[r] = chain.ee_xyz[r];
        for (int c = 0; c < 3; ++c) p[r] += chain.ee_rot[r][c] * offset_ee[c];
    }
    const double m = link.mass + mass;
    double com[3];
    for (int r = 0; r < 3; ++r) com[r] = (link.mass * link.com[r] + mass * p[r]) / m;
    // Parallel axis: I_new = I + m_link (|d|²E - d dᵀ) + m_payload (|e|²E - e eᵀ) about the new COM.
    double d[3], e[3];
    for (int r = 0; r < 3; ++r) d[r] = link.com[r] - com[r], e[r] = p[r] - com[r];
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            link.inertia[r][c] += link.mass * ((r == c ? dd : 0) - d[r] * d[c]) + mass * ((r == c ? ee : 0) - e[r] * e[c]);
    link.mass = m;
    for (int r = 0; r < 3; ++r) link.com[r] = com[r];
    return out;
}

}  // namespace tauq::plant
