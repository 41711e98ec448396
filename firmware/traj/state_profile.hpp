// A jerk-limited profile of one axis from any state to any state: a
// velocity change A from the start to a velocity vp at zero acceleration,
// a cruise at vp, and a velocity change B from vp to the target velocity and
// acceleration (seven stretches in all, each of constant jerk). The split at
// the velocity extremum vp is the decomposition of Haschke, Weitnauer and
// Ritter (2008); traj/state_planner.hpp chooses vp and the cruise time.
//
// A's stretches start from states integrated forward from the start, B's
// from states integrated backward from the target, and the cruise joins the
// two linearly in position: the target is met exactly (whatever the
// rounding of the scalar), and the last sample of the profile is the target.
// Open-ended profiles (velocity targets, jogging) have no B: they cruise at
// vp for ever after A.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"
#include "traj/jerk_limits.hpp"
#include "traj/jerk_segment.hpp"
#include "traj/stretch_polynomial.hpp"
#include "traj/velocity_change.hpp"

namespace tauq::traj {

template <typename S>
class StateProfile {
public:
    static constexpr int kStretches = 7;
    static constexpr int kCruise = 3;

    // A from `start`, then tc seconds at vp, then B (given time-reversed, as
    // the change from (-vf, af) to (-vp, 0)) into `target`.
    // Configuring anew keeps nothing of a former profile that sampling reads
    // before sample_in and clamp_to set it (the planner configures its output in
    // place: a copy of the ~660 bytes cost ~500 instructions a joint on the M3).
    void configure(const KinState<S>& start, const VelocityChange<S>& a, S vp, S tc,
                   const VelocityChange<S>& b_reversed, const KinState<S>& target, S jmax) {
        unclamp();
        open_ = false;
        target_ = target;
        vp_ = vp;
        const KinState<S> x = begin_with(start, a, jmax);
        seg_[kCruise] = {tc, S(0)};
        from_[kCruise] = {x.p, vp, S(0)};
        // Backward from the target: y(tau) = x(T - tau) has velocity -v and jerk -j.
        KinState<S> y{target.p, S(-target.v), target.a};
        for (int r = 0; r < 3; ++r) {
            const S j = knot_jerk(b_reversed, r, y.a, jmax);
            y = advance(y, j, b_reversed.seg[r].t);  // after_stretch() with its jerk computed once
            y.a = b_reversed.knot[r];
            const int i = kStretches - 1 - r;
            seg_[i] = {b_reversed.seg[r].t, S(-j)};
            from_[i] = {y.p, S(-y.v), y.a};
        }
        cruise_to_ = from_[kCruise + 1].p;
        finish_times();
    }

    // A from `start` to velocity vp (exactly, after A), then vp for ever.
    void configure_open(const KinState<S>& start, const VelocityChange<S>& a, S vp, S jmax) {
        unclamp();
        open_ = true;
        const KinState<S> x = begin_with(start, a, jmax);
        vp_ = vp;
        for (int i = kCruise; i < kStretches; ++i) seg_[i] = {S(0), S(0)}, from_[i] = {x.p, x.v, S(0)};
        from_[kCruise].v = vp_;
        target_ = from_[kCruise];
        cruise_to_ = x.p;
        finish_times();
    }

    // Every stretch's start state and jerk through f(x, j, y, jy) (a profile
    // scaled onto another axis), ending exactly on `target`.
    template <typename F>
    void map(F f, const KinState<S>& target) {
        KinState<S> y;
        S jy(0);
        for (int i = 0; i < kStretches; ++i) {
            f(from_[i], seg_[i].j, y, jy);
            from_[i] = y, seg_[i].j = jy;
        }
        f(start_, S(0), y, jy);
        start_ = y;
        a_ends_kept_ = false;  // clamp_to integrates the mapped stretches
        f(KinState<S>{cruise_to_, S(0), S(0)}, S(0), y, jy);
        cruise_to_ = y.p;
        vp_ = from_[kCruise].v;
        target_ = target;
    }

    // Samples clamped to the limits' velocity and acceleration bands (a start
    // inside them: the rounding of the scalar's stretch durations, up to
    // a few LSB in fixed point, then never shows beyond a limit).
    void clamp_to(const JerkLimits<S>& l) {
        clamp_ = true;
        lim_ = l;
        cruise_v_ = clamped(KinState<S>{S(0), vp_, S(0)}).v;
        clamp_v_ = clamp_a_ = 0;
        for (int i = 0; i < kStretches; ++i) {
            const KinState<S>& x = from_[i];
            // The end as advance() gives it: A's kept from begin_with(); the cruise's is its
            // start (jerk 0 from a = 0: exactly); B's integrated here.
            const KinState<S> y = i < 3 && a_ends_kept_ ? a_end_[i]
                                  : i == kCruise     ? x
                                                     : advance(x, seg_[i].j, seg_[i].t);
            // Monotone between x and y unless a changes sign inside (an extremum of v there).
            const bool v_turns = (x.a < S(0) && y.a > S(0)) || (x.a > S(0) && y.a < S(0));
            if (v_turns || near_limit(x.v, y.v, l.vmin, l.vmax)) clamp_v_ |= static_cast<uint8_t>(1u << i);
            if (near_limit(x.a, y.a, l.amin, l.amax)) clamp_a_ |= static_cast<uint8_t>(1u << i);
        }
    }

    S duration() const { return end_; }
    bool open_ended() const { return open_; }
    S cruise_velocity() const { return vp_; }
    const JerkSegment<S>& stretch(int i) const { return seg_[i]; }
    const KinState<S>& stretch_start(int i) const { return from_[i]; }
    const KinState<S>& start() const { return start_; }
    const KinState<S>& target() const { return target_; }

    // The state t seconds after the start (the start before 0; after the end,
    // the open cruise, or the target continued at its acceleration).
    KinState<S> at(S t) const { return clamped(unclamped(t)); }

    // Sampling in `ticks` ticks (k = ticks is the end): the instants are
    // k * duration() / ticks; open-ended profiles pass ticks = 0 and their
    // clock's rate: the instants are k / rate_hz. In fixed point the instant's
    // step per tick, in FineTimeT<S>, as a whole part and a 32-bit fraction,
    // so that sampling needs no division (two 64-bit ones cost ~300
    // instructions per joint and tick on the M3), and the cruise's position
    // as the fraction tau / tc of its travel from a precomputed reciprocal
    // (its mul_div was a 64-bit division per tick).
    void sample_in(uint32_t ticks, uint32_t rate_hz) {
        ticks_ = ticks, rate_ = rate_hz;
        if constexpr (fx::kIsFixed<S>) {
            using Fine = FineTimeT<S>;
            constexpr int kExtra = Fine::kFracBits - S::kFracBits;
            const int64_t span = ticks != 0 ? int64_t{end_.raw()} << kExtra : int64_t{1} << Fine::kFracBits;
            const uint32_t den = ticks != 0 ? ticks : (rate_hz != 0 ? rate_hz : 1);
            // span / den and the remainder's fraction by the hardware UDIV (fx::detail::divide_64_by_32)
            // where the quotient fits 32 bits, instead of two 64-bit libgcc divisions.
            const uint64_t uspan = static_cast<uint64_t>(span);
            const uint64_t whole = (uspan >> 32) < den ? fx::detail::divide_64_by_32(static_cast<uint32_t>(uspan >> 32),
                                                                                     static_cast<uint32_t>(uspan), den)
                                                       : uspan / den;
            step_ = static_cast<int64_t>(whole);
            step_frac_ = fx::detail::divide_64_by_32(static_cast<uint32_t>(uspan - whole * den), 0u, den);
            // The regions of the cursor: bound_[0] and bound_[kStretches] are the instants whose
            // Q16.16 rounding leaves (0, end) (sampled by at()); stretch i lies in
            // [bound_[i], bound_[i + 1]), clipped to them (monotone: a stretch may be empty).
            const int64_t lo = int64_t{1} << (kExtra - 1);
            const int64_t hi = (int64_t{end_.raw()} << kExtra) - lo;
            bound_[0] = lo, bound_[kStretches] = hi;
            for (int i = 0; i < kStretches; ++i) {
                fine_begin_[i] = int64_t{begin_[i].raw()} << kExtra;
                if (i > 0) bound_[i] = fine_begin_[i] < lo ? lo : (fine_begin_[i] > hi ? hi : fine_begin_[i]);
                poly_[i] = i == kCruise ? StretchPolynomial{} : stretch_polynomial(from_[i], seg_[i].j, seg_[i].t);
            }
            // tau / tc in Q0.32 as (tau >> cruise_pre_) * cruise_recip_ >> cruise_shift_, the
            // reciprocal floor((2^(32+m) - 1) / tc') of tc' = tc >> cruise_pre_ < 2^32, 2^m <= tc'
            // < 2^(m+1): below 2^32 and at least 2^31, so that u is 3 units of 2^-32 short at most.
            uint64_t tc = static_cast<uint64_t>(int64_t{seg_[kCruise].t.raw()} << kExtra);
            cruise_pre_ = 0;
            while (tc >= (uint64_t{1} << 32)) tc >>= 1, ++cruise_pre_;  // at most 31 - kExtra times
            cruise_shift_ = tc != 0 ? 31 - __builtin_clz(static_cast<uint32_t>(tc)) : 0;
            // (2^(32+m) - 1) / tc': its high word 2^m - 1 is below tc', the quotient fits 32 bits.
            cruise_recip_ = tc != 0 ? fx::detail::divide_64_by_32((1u << cruise_shift_) - 1u, 0xFFFFFFFFu,
                                                                  static_cast<uint32_t>(tc))
                                    : 0;
            cruise_v_ = clamped(KinState<S>{S(0), vp_, S(0)}).v;
            cursor_ = 1;
        }
    }

    // The state at tick k of the sampling set by sample_in, resolved to
    // FineTimeT<S> inside the stretches of non-zero jerk. Fixed point: the
    // stretch found from the last one sampled (a cursor: ticks in order
    // compare once or twice).
    KinState<S> at_tick(uint32_t k) const {
        if constexpr (!fx::kIsFixed<S>) {
            return at(ticks_ != 0 ? end_ * static_cast<S>(k) / static_cast<S>(ticks_)
                                  : static_cast<S>(k) / static_cast<S>(rate_));
        } else {
            using Fine = FineTimeT<S>;
            constexpr int kExtra = Fine::kFracBits - S::kFracBits;
            // step k + floor(frac k / 2^32): 32x32 -> 64 products (UMULL).
            const int64_t t = static_cast<int64_t>(static_cast<uint64_t>(step_) * k +
                                                   ((static_cast<uint64_t>(step_frac_) * k) >> 32));
            int c = cursor_;  // 1 + the stretch of the last sample inside (0, end)
            if (t < bound_[c - 1]) c = t < bound_[0] ? 0 : 1;
            while (c != 0 && c <= kStretches && t >= bound_[c]) ++c;
            if (c == 0 || c > kStretches) return at(S::from_raw(fx::detail::saturate(fx::detail::round_shift(t, kExtra))));
            cursor_ = static_cast<uint8_t>(c);
            const int i = c - 1;
            const int64_t tau = t - fine_begin_[i];
            if (i == kCruise) {
                const uint32_t tau_c = static_cast<uint32_t>(static_cast<uint64_t>(tau) >> cruise_pre_);
                const uint32_t u = static_cast<uint32_t>((static_cast<uint64_t>(tau_c) * cruise_recip_) >> cruise_shift_);
                const int32_t travel = (cruise_to_ - from_[i].p).raw();
                const int64_t dp = (int64_t{travel} * static_cast<int64_t>(u) + (int64_t{1} << 31)) >> 32;
                return {S::from_raw(fx::detail::add_saturated(from_[i].p.raw(), static_cast<int32_t>(dp))), cruise_v_,
                        S(0)};
            }
            KinState<S> x = poly_[i].recip != 0
                                ? sample_polynomial(from_[i], poly_[i], static_cast<uint32_t>(tau))
                                : advance_fine(from_[i], seg_[i].j, Fine::from_raw(fx::detail::saturate(tau)));
            if (clamp_v_ & (1u << i)) x.v = x.v > lim_.vmax ? lim_.vmax : (x.v < lim_.vmin ? lim_.vmin : x.v);
            if (clamp_a_ & (1u << i)) x.a = x.a > lim_.amax ? lim_.amax : (x.a < lim_.amin ? lim_.amin : x.a);
            return x;
        }
    }

private:
    void unclamp() {
        clamp_ = false;
        clamp_v_ = clamp_a_ = 0;
    }

    // Change A's stretches from `start`, integrated forward; the state after them.
    KinState<S> begin_with(const KinState<S>& start, const VelocityChange<S>& a, S jmax) {
        start_ = start;
        KinState<S> x = start;
        for (int i = 0; i < 3; ++i) {
            seg_[i] = {a.seg[i].t, knot_jerk(a, i, x.a, jmax)};
            from_[i] = x;
            x = advance(x, seg_[i].j, seg_[i].t);  // after_stretch() with its jerk computed once
            a_end_[i] = x;
            x.a = a.knot[i];
        }
        a_ends_kept_ = true;
        return x;
    }

    // A range [min(x, y), max(x, y)] within kClampMargin of [lo, hi] or beyond: its samples
    // (rounded differently from advance()'s end state) may pass a limit.
    static bool near_limit(S x, S y, S lo, S hi) {
        const S m = clamp_margin();
        const S top = x > y ? x : y, bottom = x > y ? y : x;
        return !(top < S(hi - m)) || !(bottom > S(lo + m));
    }
    static S clamp_margin() {
        if constexpr (fx::kIsFixed<S>) {
            return S::from_raw(16);  // the sample's and advance()'s roundings differ by a few LSB
        } else {
            return S(1e-9);
        }
    }

    TAUQ_FX_INLINE KinState<S> clamped(KinState<S> x) const {
        if (clamp_) {
            x.v = x.v > lim_.vmax ? lim_.vmax : (x.v < lim_.vmin ? lim_.vmin : x.v);
            x.a = x.a > lim_.amax ? lim_.amax : (x.a < lim_.amin ? lim_.amin : x.a);
        }
        return x;
    }

    KinState<S> unclamped(S t) const {
        if (!(t > S(0))) return start_;
        if (open_ && !(t < end_)) return {target_.p + vp_ * (t - end_), vp_, S(0)};
        if (!(t < end_)) {  // beyond the target at its acceleration
            const S tau = t - end_;
            return {target_.p + tau * (target_.v + fx::divide_by(S(target_.a * tau), 2)),
                    target_.v + target_.a * tau, target_.a};
        }
        int i = 0;
        while (i < kStretches - 1 && !(t < begin_[i + 1])) ++i;
        const S tau = t - begin_[i];
        if (i == kCruise) {
            const S tc = seg_[kCruise].t;
            const S p = tc > S(0) ? from_[i].p + fx::mul_div(cruise_to_ - from_[i].p, tau, tc) : from_[i].p;
            return {p, vp_, S(0)};
        }
        return advance(from_[i], seg_[i].j, tau);
    }

    void finish_times() {
        S t(0);
        for (int i = 0; i < kStretches; ++i) {
            begin_[i] = t;
            t = t + seg_[i].t;
        }
        end_ = t;
    }

    JerkSegment<S> seg_[kStretches];
    KinState<S> from_[kStretches];
    KinState<S> a_end_[3];  // A's stretches' ends by advance(), before their knots (clamp_to's ranges)
    S begin_[kStretches] = {};
    KinState<S> start_, target_;
    S vp_{0}, cruise_to_{0}, end_{0};
    uint32_t ticks_ = 0, rate_ = 1000;  // sample_in
    // Fixed point (sample_in): the instant's step per tick, FineTimeT<S> raw and its fraction / 2^32;
    // the stretches' starts and the inside of (0, end) in it; the cruise's reciprocal and velocity.
    int64_t step_ = 0;
    uint32_t step_frac_ = 0;
    int64_t fine_begin_[kStretches] = {};
    int64_t bound_[kStretches + 1] = {};
    StretchPolynomial poly_[kStretches];  // the stretches' polynomials in tau / T (recip 0: advance_fine)
    uint32_t cruise_recip_ = 0;
    int cruise_pre_ = 0, cruise_shift_ = 0;
    S cruise_v_{0};
    mutable uint8_t cursor_ = 1;  // at_tick: 1 + the stretch of the last tick sampled
    uint8_t clamp_v_ = 0, clamp_a_ = 0;  // at_tick: the stretches whose v, a samples are clamped
    bool open_ = false, clamp_ = false;
    bool a_ends_kept_ = false;  // a_end_ holds A's ends (not after map())
    JerkLimits<S> lim_;
};

}  // namespace tauq::traj
