// Finite Fourier series joint references (Swevers et al. 1997), the
// excitation trajectories of identification (docs/identification.md):
//   q_i(t)   = q0_i + sum_l (a_il / (w l)) sin(w l t) - (b_il / (w l)) cos(w l t)
//   qd_i(t)  = sum_l a_il cos(w l t) + b_il sin(w l t)
//   qdd_i(t) = sum_l w l (b_il cos(w l t) - a_il sin(w l t))
// l = 1..L, w = 2 pi / T with the period T an integer number of ticks, so
// the phase of tick k is exact: the binary angle (k mod T) 2^32 / T, times l
// for harmonic l (wrapping mod 2^32 is the angle's own wrap). Periodic: a
// log of whole periods can be averaged; q, qd, qdd are smooth.
//
// Fixed point: the coefficients a/(w l), b/(w l), w l a, w l b are formed
// once at configure; a tick costs N L table sin/cos and 6 N L multiplies.
#pragma once

#include <cmath>
#include <cstdint>

#include "fx/generic.hpp"
#include "fx/trig.hpp"
#include "traj/joint_move.hpp"

namespace tauq::traj {

constexpr int kMaxHarmonics = 6;

template <typename S, int N>
struct FourierParams {
    uint32_t period_ticks = 0;  // T, > 1
    int harmonics = 0;          // L, 1..kMaxHarmonics
    S offset[N] = {};           // q0, rad (m)
    S a[N][kMaxHarmonics] = {};  // rad/s (m/s)
    S b[N][kMaxHarmonics] = {};
};

template <typename S, int N>
class FourierSeries {
public:
    TrajError configure(const FourierParams<S, N>& p, uint32_t rate_hz) {
        if (rate_hz == 0 || rate_hz >= (uint32_t{1} << 16)) return TrajError::kBadRate;
        const uint32_t period = p.period_ticks;
        if (period < 2 || period > (uint32_t{1} << 31)) return TrajError::kBadDuration;
        if (p.harmonics < 1 || p.harmonics > kMaxHarmonics) return TrajError::kBadKind;
        for (int i = 0; i < N; ++i) {
            if (!fx::is_finite(p.offset[i])) return TrajError::kNotFinite;
            for (int l = 0; l < p.harmonics; ++l)
                if (!fx::is_finite(p.a[i][l]) || !fx::is_finite(p.b[i][l])) return TrajError::kNotFinite;
        }
        FourierSeries next;
        next.period_ = p.period_ticks;
        next.harmonics_ = p.harmonics;
        const S wf = omega(p.period_ticks, rate_hz);
        for (int i = 0; i < N; ++i) {
            next.offset_[i] = p.offset[i];
            for (int l = 0; l < p.harmonics; ++l) {
                const S wl = wf * S(l + 1);
                next.qs_[i][l] = p.a[i][l] / wl;
                next.qc_[i][l] = S(-(p.b[i][l] / wl));
                next.vc_[i][l] = p.a[i][l];
                next.vs_[i][l] = p.b[i][l];
                next.as_[i][l] = S(-(p.a[i][l] * wl));
                next.ac_[i][l] = p.b[i][l] * wl;
            }
        }
        *this = next;
        return TrajError::kOk;
    }

    // Joint i stays inside [lo, hi] over a period: checked at kChecks ticks
    // spread over it, each with a margin of the largest speed (sum of the
    // velocity amplitudes) times half their spacing. At staging only: N L
    // kChecks table sin/cos.
    static constexpr uint32_t kChecks = 512;
    bool inside(int i, S lo, S hi, uint32_t rate_hz) const {
        S vmax(0);
        for (int l = 0; l < harmonics_; ++l) vmax = vmax + abs_of(vc_[i][l]) + abs_of(vs_[i][l]);
        // half the spacing between checks, s: period / (2 kChecks rate)
        const S margin = vmax * S(static_cast<int32_t>(period_ / kChecks + 1)) / S(static_cast<int32_t>(2 * rate_hz));
        for (uint32_t c = 0; c < kChecks; ++c) {
            const uint64_t k = static_cast<uint64_t>(c) * period_ / kChecks;
            const S q = sample(k).q(i);
            if (q - margin < lo || q + margin > hi) return false;
        }
        return true;
    }

    JointSample<S, N> sample(uint64_t k) const {
        JointSample<S, N> out;
        const uint32_t base = fundamental_angle(k);
        for (int i = 0; i < N; ++i) {
            S q = offset_[i], qd(0), qdd(0);
            uint32_t angle = 0;
            for (int l = 0; l < harmonics_; ++l) {
                angle += base;  // (l + 1) times the fundamental, mod 2^32
                S sn, cs;
                sincos_at(angle, sn, cs);
                q = q + qs_[i][l] * sn + qc_[i][l] * cs;
                qd = qd + vc_[i][l] * cs + vs_[i][l] * sn;
                qdd = qdd + as_[i][l] * sn + ac_[i][l] * cs;
            }
            out.q(i) = q;
            out.qd(i) = qd;
            out.qdd(i) = qdd;
        }
        return out;
    }

private:
    static S abs_of(S x) { return x < S(0) ? S(-x) : x; }

    // 2 pi rate / T.
    static S omega(uint32_t period, uint32_t rate_hz) {
        if constexpr (fx::kIsFixed<S>) {
            // 2 pi in Q3.28 times rate / T, rounded once: (2pi_q28 * rate / T) >> (28 - F)
            constexpr int kF = S::kFracBits;
            const uint64_t num = uint64_t{1686629713} * rate_hz;  // < 2^47
            const uint64_t q28 = (num + period / 2) / period;
            const uint64_t raw = (q28 + (uint64_t{1} << (27 - kF))) >> (28 - kF);
            return S::from_raw(static_cast<int32_t>(raw > 0x7FFFFFFFu ? 0x7FFFFFFFu : raw));
        } else {
            return static_cast<S>(fx::kTwoPi * rate_hz / period);
        }
    }
    // (k mod T) 2^32 / T.
    uint32_t fundamental_angle(uint64_t k) const {
        const uint64_t m = k % period_;
        return static_cast<uint32_t>((m << 32) / period_);
    }

    static void sincos_at(uint32_t bam, S& sn, S& cs) {
        if constexpr (fx::kIsFixed<S>) {
            const auto sc = fx::sincos_bam<S::kFracBits>(bam);
            sn = sc.sin;
            cs = sc.cos;
        } else {
            const double angle = fx::kTwoPi * (static_cast<double>(bam) / 4294967296.0);
            sn = static_cast<S>(std::sin(angle));
            cs = static_cast<S>(std::cos(angle));
        }
    }

    uint32_t period_ = 1000;
    int harmonics_ = 0;
    S offset_[N] = {};
    S qs_[N][kMaxHarmonics] = {}, qc_[N][kMaxHarmonics] = {};  // position: sin, cos coefficients
    S vc_[N][kMaxHarmonics] = {}, vs_[N][kMaxHarmonics] = {};  // velocity
    S as_[N][kMaxHarmonics] = {}, ac_[N][kMaxHarmonics] = {};  // acceleration
};

}  // namespace tauq::traj
