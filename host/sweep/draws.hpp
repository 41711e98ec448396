// The random numbers of a sweep: one counter-based stream per (seed,
// sample, parameter, entry), so a draw depends only on those four and not
// on how many runs came before, which engine ran them or in what order.
// splitmix64 (Steele, Lea, Flood 2014) hashes the key; uniform from its
// top 53 bits; normal by Box-Muller. Portable: integer arithmetic and libm
// (the same on every platform that runs the same libm).
#pragma once

#include <cmath>
#include <cstdint>

namespace tauq::sweep {

inline uint64_t splitmix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// Uniform on (0, 1): never 0 (log-safe), never 1.
inline double unit_draw(uint64_t seed, uint64_t sample, uint64_t parameter, uint64_t entry, uint64_t which = 0) {
    uint64_t h = splitmix64(seed);
    for (uint64_t k : {sample, parameter, entry, which}) h = splitmix64(h ^ k);
    return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

// Standard normal (Box-Muller from two independent unit draws).
inline double normal_draw(uint64_t seed, uint64_t sample, uint64_t parameter, uint64_t entry) {
    const double u1 = unit_draw(seed, sample, parameter, entry, 0), u2 = unit_draw(seed, sample, parameter, entry, 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace tauq::sweep
