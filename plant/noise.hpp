// Seeded, portable noise source for the plants: xorshift64* and Box-Muller,
// so a run is bit-identical across machines and standard libraries
// (std::normal_distribution is implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>

namespace tauq::plant {

class Noise {
public:
    explicit Noise(uint64_t seed = 1) { reseed(seed); }

    // Seed 0 would stick xorshift at 0: map it to a fixed non-zero state.
    void reseed(uint64_t seed) { state_ = seed != 0 ? seed : 0x9E3779B97F4A7C15ull; }

    uint64_t next() {
        state_ ^= state_ >> 12;
        state_ ^= state_ << 25;
        state_ ^= state_ >> 27;
        return state_ * 0x2545F4914F6CDD1Dull;
    }

    // Uniform in (0, 1): 53 random bits, never 0 (log below).
    double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

    // Standard normal; one Box-Muller pair per call (the second is dropped
    // to keep the state a single integer).
    double gaussian() {
        const double u1 = uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

private:
    uint64_t state_;
};

}  // namespace tauq::plant
