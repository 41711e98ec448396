// Sinusoidal joint references q_i = offset_i + A_i sin(2 pi f_i t + phi_i)
// (seed 003 sec. 2.4 tracks 2 Hz and 0.5 Hz). The phase is formed from the
// integer tick, exactly: in fixed point as a 32-bit binary angle
// frac(f k / rate) * 2^32, so an hour-long reference has the same phase
// accuracy at its end as at its start.
#pragma once

#include <cmath>
#include <cstdint>

#include "fx/generic.hpp"
#include "fx/trig.hpp"
#include "traj/joint_move.hpp"

namespace tauq::traj {

template <typename S, int N>
struct SineParams {
    S offset[N] = {};
    S amplitude[N] = {};
    S freq_hz[N] = {};
    S phase[N] = {};  // rad
};

template <typename S, int N>
class Sinusoid {
public:
    TrajError configure(const SineParams<S, N>& p, uint32_t rate_hz) {
        if (rate_hz == 0 || rate_hz >= (uint32_t{1} << 16)) return TrajError::kBadRate;
        for (int i = 0; i < N; ++i) {
            if (!fx::is_finite(p.offset[i]) || !fx::is_finite(p.amplitude[i]) || !fx::is_finite(p.freq_hz[i]) ||
                !fx::is_finite(p.phase[i]))
                return TrajError::kNotFinite;
            if (p.freq_hz[i] < S(0)) return TrajError::kBadLimit;
        }
        p_ = p;
        rate_ = rate_hz;
        return TrajError::kOk;
    }

    JointSample<S, N> sample(uint64_t k) const {
        JointSample<S, N> out;
        for (int i = 0; i < N; ++i) {
            S sn, cs, w;
            phase_at(i, k, sn, cs, w);
            const S a = p_.amplitude[i];
            out.q(i) = p_.offset[i] + a * sn;
            out.qd(i) = a * w * cs;
            out.qdd(i) = -(a * w * w * sn);
        }
        return out;
    }

private:
    // sin, cos of 2 pi f t + phi and w = 2 pi f.
    void phase_at(int i, uint64_t k, S& sn, S& cs, S& w) const {
        const S f = p_.freq_hz[i];
        if constexpr (fx::kIsFixed<S>) {
            constexpr int kF = S::kFracBits;
            // cycles = f_raw k / (rate 2^F); only its fraction matters.
            const uint64_t den = uint64_t{rate_} << kF;
            const uint64_t m = (static_cast<uint64_t>(f.raw()) * k) % den;  // f_raw < 2^31, k < 2^32
            const uint32_t bam = static_cast<uint32_t>((m << 32) / den) + fx::to_binary_angle(p_.phase[i]);
            const auto sc = fx::sincos_bam<kF>(bam);
            sn = sc.sin;
            cs = sc.cos;
            w = fx::mul_as<S>(f, fx::Fixed<28>::from_raw(1686629713));  // 2 pi in Q3.28
        } else {
            const double cycles = static_cast<double>(f) * static_cast<double>(k) / rate_;
            const double angle = fx::kTwoPi * (cycles - std::floor(cycles)) + static_cast<double>(p_.phase[i]);
            sn = static_cast<S>(std::sin(angle));
            cs = static_cast<S>(std::cos(angle));
            w = static_cast<S>(fx::kTwoPi * static_cast<double>(f));
        }
    }

    SineParams<S, N> p_;
    uint32_t rate_ = 1000;
};

}  // namespace tauq::traj
