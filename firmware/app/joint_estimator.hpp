// Joint positions and rates from encoder counts: q = 2 pi counts / cpr
// (revolute, counts per revolution) or counts / cpm (prismatic, counts per
// metre), multi-turn counts from the HAL; q' from the difference of
// successive samples through a first-order low-pass (Tustin, cutoff fc):
//   x_k = rate (c_k - c_{k-1}) converted like q,
//   v_k = a v_{k-1} + (1 - a)/2 (x_k + x_{k-1}),  a = (2 tau rate - 1) / (2 tau rate + 1),
//   tau = 1 / (2 pi fc).
// In fixed point q and x are each one exact integer division (nothing is
// carried from tick to tick), so a joint at rest reads exactly its encoder
// position. Scales are integers because a 2^20-count encoder has 166886
// counts per rad, more than Q16.16 holds. q_fine(): the angle modulo 1 rad
// in Q0.32 (control::FineAngles), which keeps a 2^24-count encoder's
// 0.37 urad that Q11.20 (0.95 urad) and Q16.16 (15 urad) round away.
#pragma once

#include <cstdint>
#include <type_traits>

#include "control/types.hpp"
#include "fx/generic.hpp"
#include "model/spatial.hpp"

namespace tauq::app {

enum class EstimatorStatus : uint8_t { kOk = 0, kBadScale, kBadCutoff, kBadRate };

struct EncoderScale {
    int32_t counts = 1 << 20;  // per revolution (revolute) or per metre (prismatic), > 0
    bool revolute = true;
};

namespace detail {

// counts -> rad or m, one rounding; what configure() prepares per joint is
// made once, here, from the encoder's scale.
template <typename S>
class CountsToUnits {
public:
    CountsToUnits() = default;
    explicit CountsToUnits(EncoderScale e) {
        if constexpr (fx::kIsFixed<S>) {
            constexpr int kF = S::kFracBits;
            mul_ = e.revolute ? kTwoPiQ28 : int32_t{1} << kF;
            den_ = e.revolute ? int64_t{e.counts} << (28 - kF) : int64_t{e.counts};
            // A 2^n-count encoder (the usual kind) divides by a power of two: a
            // shift, where the 64-bit division is a libgcc call of ~100-350
            // instructions per joint and sample on the M3. The same value: for
            // den = 2^s and num >= 0, (num + den/2) / den == (num + 2^(s-1)) >> s,
            // and for num < 0 both negate the result for -num (div_round, round_shift).
            const uint32_t counts_u = static_cast<uint32_t>(e.counts);  // > 0 (configure())
            shift_ = counts_u != 0 && (counts_u & (counts_u - 1)) == 0
                         ? __builtin_ctz(counts_u) + (e.revolute ? 28 - kF : 0)
                         : -1;
            set_fine_scale(e);
        } else {
            scale_ = e.revolute ? fx::kTwoPi / e.counts : 1.0 / e.counts;
        }
    }

    // Counts of a sample: one 32 x 32-bit product.
    TAUQ_FX_INLINE S operator()(int32_t counts) const {
        if constexpr (fx::kIsFixed<S>) {
            return from_product(int64_t{counts} * mul_);
        } else {
            return static_cast<S>(static_cast<double>(counts) * scale_);
        }
    }

    // Any count (a rate's difference times the rate), clamped to int32 (2^31
    // counts/s: 2048 turns/s of a 2^20-count encoder) and then one 32 x 32-bit
    // product. The clamp is tested on the high word, not as counts ==
    // int32(counts), after which the compiler multiplied counts itself, 64 x
    // 64 bits (5 instructions a joint and sample on the M3, not 1).
    TAUQ_FX_INLINE S operator()(int64_t counts) const {
        if constexpr (fx::kIsFixed<S>) {
            const int32_t low = static_cast<int32_t>(counts);
            const int32_t high = static_cast<int32_t>(static_cast<uint64_t>(counts) >> 32);
            if (high == (low < 0 ? -1 : 0)) return (*this)(low);
            return (*this)(high < 0 ? INT32_MIN : INT32_MAX);
        } else {
            return static_cast<S>(static_cast<double>(counts) * scale_);
        }
    }

    // The counts of a sample as the fine angle (control::FineAngles: q mod 1
    // rad or m in Q0.32, at the encoder's resolution): round(2^32 q) mod 2^32
    // is the high word of counts x M + 2^31 modulo 2^64, M = 2^64 2 pi / cpr
    // (or 2^64 / cpm) mod 2^64 rounded, split so that it is one SMULL, one
    // MLA and the carry (fine_lo_ signed, fine_hi_ taking its borrow). Within
    // 0.5 + |counts| / 2^33 LSB of Q32 (M's rounding), for any count scale.
    TAUQ_FX_INLINE uint32_t fine(int32_t counts) const {
        static_assert(fx::kIsFixed<S>, "fine angles in fixed point only");
        const uint64_t rounded = static_cast<uint64_t>(int64_t{counts} * fine_lo_ + (int64_t{1} << 31));
        return static_cast<uint32_t>(rounded >> 32) + static_cast<uint32_t>(counts) * fine_hi_;
    }

private:
    // The shift by 32 cannot leave the int32 (|num| <= 2^62, a product of two
    // int32, so |r| <= 2^30): no clamp there.
    TAUQ_FX_INLINE S from_product(int64_t num) const {
        if (shift_ == 32) return S::from_raw(static_cast<int32_t>(fx::detail::round_shift(num, 32)));
        const int64_t r = shift_ >= 0 ? fx::detail::round_shift(num, shift_) : fx::detail::div_round(num, den_);
        return S::from_raw(fx::detail::saturate(r));
    }

    // round(2^64 x / d) mod 2^64, x = w0 + w1 2^-32 + w2 2^-64 + w3 2^-96: long
    // division by 32-bit words (configure() only; no 128-bit integers on the M3).
    static constexpr uint64_t fine_scale(const uint32_t (&w)[4], uint32_t d) {
        uint32_t q[4] = {};
        uint64_t rem = 0;
        for (int k = 0; k < 4; ++k) {
            const uint64_t cur = rem << 32 | w[k];
            q[k] = static_cast<uint32_t>(cur / d);
            rem = cur % d;
        }
        return (uint64_t{q[1]} << 32 | q[2]) + (q[3] >> 31);
    }
    void set_fine_scale(EncoderScale e) {
        static constexpr uint32_t kTwoPiQ96[4] = {0x6, 0x487ED511, 0x0B4611A6, 0x2633145C};  // 2 pi 2^96, truncated
        static constexpr uint32_t kOneQ96[4] = {1, 0, 0, 0};
        const uint64_t m = fine_scale(e.revolute ? kTwoPiQ96 : kOneQ96, static_cast<uint32_t>(e.counts));
        fine_lo_ = static_cast<int32_t>(static_cast<uint32_t>(m));
        fine_hi_ = static_cast<uint32_t>(m >> 32) + (fine_lo_ < 0 ? 1u : 0u);  // m = fine_hi_ 2^32 + fine_lo_
    }

    static constexpr int32_t kTwoPiQ28 = 1686629713;  // 2 pi 2^28
    int32_t mul_ = 0;  // fixed: num = counts mul, units = num / den
    int64_t den_ = 1;
    int shift_ = -1;  // den = 2^shift_, or -1
    int32_t fine_lo_ = 0;  // fixed: the fine angle's scale M = fine_hi_ 2^32 + fine_lo_ (fine())
    uint32_t fine_hi_ = 0;
    std::conditional_t<fx::kIsFixed<S>, int32_t, double> scale_ = 0;  // floating scalars only
};

}  // namespace detail

template <typename S, int N>
class JointEstimator {
public:
    using Vec = model::VecN<S, N>;

    // cutoff_hz > 0 and below the Nyquist rate.
    EstimatorStatus configure(const EncoderScale (&scale)[N], S cutoff_hz, uint32_t rate_hz) {
        if (rate_hz == 0 || rate_hz > 65535) return EstimatorStatus::kBadRate;
        for (int i = 0; i < N; ++i)
            if (scale[i].counts <= 0) return EstimatorStatus::kBadScale;
        if (!(cutoff_hz > S(0)) || !fx::is_finite(cutoff_hz) || !(cutoff_hz < S(static_cast<int>(rate_hz / 2))))
            return EstimatorStatus::kBadCutoff;
        // 2 tau rate = rate / (pi fc)
        const S two_tau_rate = S(static_cast<int>(rate_hz)) / (fx::ratio<S>(314159265, 100000000) * cutoff_hz);
        const S a = (two_tau_rate - S(1)) / (two_tau_rate + S(1));
        // |a| < 1 (2 tau rate > 0; in fixed point at most the format's max,
        // so a <= 1 - 2 / (max + 1)) and 0 < (1 - a)/2 < 1: filter_step's
        // products cannot leave the format.
        if (!(a < S(1) && a > S(-1))) return EstimatorStatus::kBadCutoff;
        a_ = a;
        half_b_ = (S(1) - a_) / S(2);
        // q of the last sample read again in the new scale (a finer encoder
        // configured after the first sample: q and what is taken from it agree).
        for (int i = 0; i < N; ++i) {
            to_units_[i] = detail::CountsToUnits<S>(scale[i]);
            q_(i) = to_units_[i](last_[i]);
            if constexpr (fx::kIsFixed<S>) fine_.frac[i] = to_units_[i].fine(last_[i]);
        }
        rate_ = rate_hz;
        primed_ = false;
        return EstimatorStatus::kOk;
    }

    // Forget the history: the next update starts at rest.
    void reset() { primed_ = false; }

    // counts of this sample, `elapsed` ticks (>= 1) after the previous one:
    // more than 1 when samples were lost, so the difference spans that time.
    void update(const int32_t (&counts)[N], uint32_t elapsed = 1) {
        for (int i = 0; i < N; ++i) {
            q_(i) = to_units_[i](counts[i]);
            if constexpr (fx::kIsFixed<S>) fine_.frac[i] = to_units_[i].fine(counts[i]);
            const int64_t step = primed_ ? int64_t{counts[i]} - last_[i] : 0;
            const int64_t scaled = step * rate_;
            const S x = to_units_[i](elapsed > 1 ? fx::detail::div_round(scaled, int64_t{elapsed}) : scaled);
            qd_(i) = primed_ ? filter_step(qd_(i), x + x_prev_(i)) : S(0);
            x_prev_(i) = x;
            last_[i] = counts[i];
        }
        primed_ = true;
    }

    const Vec& q() const { return q_; }
    // q at the encoder's resolution (control::FineAngles; fixed point), from the last sample's counts.
    const control::FineAnglesT<S, N>& q_fine() const { return fine_; }
    const Vec& qd() const { return qd_; }

private:
    // a v + (1 - a)/2 (x_k + x_{k-1}); fixed point: its two products inlined
    // (this runs per joint every tick) and unclamped, as |a|, |(1 - a)/2| < 1
    // (configure()) keep each below its other factor, an int32.
    S filter_step(S v, S x_sum) const {
        if constexpr (fx::kIsFixed<S>) {
            return mul_below_one(a_, v) + mul_below_one(half_b_, x_sum);
        } else {
            return a_ * v + half_b_ * x_sum;
        }
    }

    // c x, rounded, for |c| < 1: |c raw x raw| < 2^(31+F), so the result fits.
    static TAUQ_FX_INLINE S mul_below_one(S c, S x) {
        return S::from_raw(static_cast<int32_t>(fx::detail::round_shift(int64_t{c.raw()} * x.raw(), S::kFracBits)));
    }

    detail::CountsToUnits<S> to_units_[N];
    control::FineAnglesT<S, N> fine_{};
    Vec q_ = Vec::Zero(), qd_ = Vec::Zero(), x_prev_ = Vec::Zero();
    S a_{0}, half_b_{0};
    int32_t last_[N] = {};
    uint32_t rate_ = 1000;
    bool primed_ = false;
};

}  // namespace tauq::app
