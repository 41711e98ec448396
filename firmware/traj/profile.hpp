// One s(t) profile of any kind, and its planning: the minimum-time profile of
// a kind for a distance under velocity/acceleration(/jerk) limits, the same
// stretched uniformly to a given duration (Orocos KDL's convention: velocity
// scaled by k, acceleration by k^2), and the trapezoid with given duration
// and maximum acceleration (seed 002 Q6).
//
// Planning rounds every segment up to whole ticks and keeps the distance, so
// the rounded profile is never faster than the continuous one: limits hold
// up to the rounding of the scalar.
#pragma once

#include <cmath>
#include <cstdint>

#include "fx/generic.hpp"
#include "fx/sqrt.hpp"
#include "fx/status.hpp"
#include "traj/abscissa.hpp"
#include "traj/piecewise_profile.hpp"
#include "traj/polynomial_profile.hpp"
#include "traj/status.hpp"

namespace tauq::traj {

enum class ProfileKind : uint8_t { kTrapezoid = 0, kCubic = 1, kQuintic = 2, kSCurve = 3 };

// Limits on |ds/dt|-like quantities of one axis, in its units per s, s^2, s^3.
template <typename S>
struct Limits {
    S v{0};
    S a{0};
    S j{0};  // used by the S-curve only
};

template <typename S>
class Profile {
public:
    TrajError set_trapezoid(Tick k, Tick kc) { return set_piecewise(ProfileKind::kTrapezoid, [&](auto& p) { return p.configure_trapezoid(k, kc); }); }
    TrajError set_scurve(Tick kj, Tick ka, Tick kv) {
        return set_piecewise(kj == 0 ? ProfileKind::kTrapezoid : ProfileKind::kSCurve,
                             [&](auto& p) { return p.configure(kj, ka, kv); });
    }
    TrajError set_cubic(Tick k, S v0 = S(0), S v1 = S(0)) {
        PolynomialProfile<S> p;
        const TrajError e = p.configure_cubic(k, v0, v1);
        if (e == TrajError::kOk) {
            poly_ = p;
            kind_ = ProfileKind::kCubic;
        }
        return e;
    }
    TrajError set_quintic(Tick k) {
        PolynomialProfile<S> p;
        const TrajError e = p.configure_quintic(k);
        if (e == TrajError::kOk) {
            poly_ = p;
            kind_ = ProfileKind::kQuintic;
        }
        return e;
    }

    ProfileKind kind() const { return kind_; }
    bool piecewise() const { return kind_ == ProfileKind::kTrapezoid || kind_ == ProfileKind::kSCurve; }
    const PiecewiseProfile<S>& pieces() const { return pw_; }
    Tick duration() const { return piecewise() ? pw_.duration() : poly_.duration(); }
    AbscissaSample<S> sample(Tick k) const { return piecewise() ? pw_.sample(k) : poly_.sample(k); }

private:
    template <typename Configure>
    TrajError set_piecewise(ProfileKind kind, Configure configure) {
        PiecewiseProfile<S> p;
        const TrajError e = configure(p);
        if (e == TrajError::kOk) {
            pw_ = p;
            kind_ = kind;
        }
        return e;
    }

    ProfileKind kind_ = ProfileKind::kTrapezoid;
    PiecewiseProfile<S> pw_;
    PolynomialProfile<S> poly_;
};

namespace detail {

constexpr int64_t kMaxTicks = traj::kMaxTicks;

// Flags fixed-point overflow during planning without disturbing what the
// caller had already seen (the sticky flags are restored and extended).
class RangeWatch {
public:
    RangeWatch() : saved_(fx::status()) { fx::clear_status(); }
    ~RangeWatch() { fx::raise(saved_); }
    bool overflowed() const { return (fx::status() & (fx::kSaturated | fx::kDivByZero)) != 0; }

private:
    uint32_t saved_;
};

// ceil(seconds * rate) if it is a valid tick count.
template <typename S>
bool to_ticks(S seconds, uint32_t rate_hz, int64_t& ticks) {
    if (!fx::is_finite(seconds) || seconds < S(0)) return false;
    if constexpr (!fx::kIsFixed<S>) {
        if (static_cast<double>(seconds) * rate_hz > static_cast<double>(kMaxTicks)) return false;
    }
    ticks = fx::ceil_ticks(seconds, rate_hz);
    return ticks <= kMaxTicks;
}

// sqrt for every scalar (fx::sqrt by argument-dependent lookup).
template <typename S>
S square_root(S x) {
    using std::sqrt;
    return sqrt(x);
}

// Cube root by Newton's method from above (planning only; x >= 0).
template <typename S>
S cube_root(S x) {
    S r = x > S(1) ? x : S(1);
    for (int i = 0; i < 100; ++i) {
        const S next = (S(2) * r + x / (r * r)) / S(3);
        if (!(next < r)) break;
        r = next;
    }
    return r;
}

template <typename S>
TrajError check_move(S distance, const Limits<S>& lim, uint32_t rate_hz, bool jerk) {
    if (rate_hz == 0) return TrajError::kBadRate;
    if (!fx::is_finite(distance) || !fx::is_finite(lim.v) || !fx::is_finite(lim.a) || (jerk && !fx::is_finite(lim.j)))
        return TrajError::kNotFinite;
    if (!(lim.v > S(0)) || !(lim.a > S(0)) || (jerk && !(lim.j > S(0)))) return TrajError::kBadLimit;
    if (!(distance > S(0))) return TrajError::kZeroLength;
    return TrajError::kOk;
}

// Continuous-time segment durations (s) of the minimum-time piecewise profile.
template <typename S>
void piecewise_times(S d, const Limits<S>& lim, bool jerk, S& tj, S& ta, S& tv) {
    const S two(2);
    const S v = lim.v, a = lim.a;
    if (!jerk) {  // trapezoid: reach vmax if the distance allows, else triangular
        tj = S(0);
        if (!fx::product_less(d, a, v, v)) {
            ta = v / a;
            tv = d / v - ta;
        } else {
            ta = square_root(d / a);
            tv = S(0);
        }
        return;
    }
    const S j = lim.j;
    if (fx::product_less(v, j, a, a)) {  // amax is not reached on the way to vmax
        tj = square_root(v / j);
        ta = S(0);
    } else {
        tj = a / j;
        ta = v / a - tj;
    }
    const S d_acc = v * (two * tj + ta);  // speeding up to vmax and back to rest
    if (!(d_acc > d)) {
        tv = (d - d_acc) / v;
        return;
    }
    tv = S(0);  // vmax not reached: peak speed vp with amax reached solves vp^2/a + vp tj = d
    tj = a / j;
    const S vp = a * (square_root(tj * tj + S(4) * d / a) - tj) / two;
    ta = vp / a - tj;
    if (!(ta > S(0))) {  // amax not reached either: d = 2 j tj^3
        ta = S(0);
        tj = cube_root(d / (two * j));
    }
}

// Polynomial profiles: T = max(peak(ds/du) d / v, sqrt(peak(d2s/du2) d / a)).
template <typename S>
S polynomial_time(ProfileKind kind, S d, const Limits<S>& lim) {
    const bool quintic = kind == ProfileKind::kQuintic;
    const S vpeak = quintic ? S(15) / S(8) : S(3) / S(2);                  // 1.875, 1.5
    const S apeak = quintic ? fx::ratio<S>(577350269, 100000000) : S(6);  // 10/sqrt(3), 6
    const S tv = vpeak * d / lim.v;
    const S ta = square_root(apeak * d / lim.a);
    return tv > ta ? tv : ta;
}

template <typename S>
bool is_known(ProfileKind kind) {
    return kind == ProfileKind::kTrapezoid || kind == ProfileKind::kCubic || kind == ProfileKind::kQuintic ||
           kind == ProfileKind::kSCurve;
}

}  // namespace detail

// The minimum-time rest-to-rest profile of `kind` over `distance` (> 0).
template <typename S>
TrajError plan_min_time(ProfileKind kind, S distance, const Limits<S>& lim, uint32_t rate_hz, Profile<S>& out) {
    if (!detail::is_known<S>(kind)) return TrajError::kBadKind;
    const bool jerk = kind == ProfileKind::kSCurve;
    if (const TrajError e = detail::check_move(distance, lim, rate_hz, jerk); e != TrajError::kOk) return e;
    detail::RangeWatch watch;
    Profile<S> p;
    TrajError e = TrajError::kOk;
    if (kind == ProfileKind::kCubic || kind == ProfileKind::kQuintic) {
        int64_t k = 0;
        const S t = detail::polynomial_time(kind, distance, lim);
        if (watch.overflowed() || !detail::to_ticks(t, rate_hz, k)) return TrajError::kOutOfRange;
        if (k < 1) k = 1;
        e = kind == ProfileKind::kCubic ? p.set_cubic(static_cast<Tick>(k)) : p.set_quintic(static_cast<Tick>(k));
    } else {
        S tj, ta, tv;
        detail::piecewise_times(distance, lim, jerk, tj, ta, tv);
        int64_t kj = 0, ka = 0, kv = 0;
        if (watch.overflowed() || !detail::to_ticks(tj, rate_hz, kj) ||
            !detail::to_ticks(ta > S(0) ? ta : S(0), rate_hz, ka) || !detail::to_ticks(tv > S(0) ? tv : S(0), rate_hz, kv))
            return TrajError::kOutOfRange;
        if (jerk && kj < 1) kj = 1;
        if (!jerk) {
            // Trapezoid: the cruise speed is set by Ka + Kv >= (ta + tv) rate alone,
            // so round that sum up once (total at most 2 ticks over the optimum).
            int64_t rest = 0;
            if (ka < 1) ka = 1;
            if (!detail::to_ticks(ta + (tv > S(0) ? tv : S(0)), rate_hz, rest)) return TrajError::kOutOfRange;
            kv = rest > ka ? rest - ka : 0;
        }
        if (4 * kj + 2 * ka + kv > detail::kMaxTicks) return TrajError::kOutOfRange;
        e = p.set_scurve(static_cast<Tick>(kj), static_cast<Tick>(ka), static_cast<Tick>(kv));
    }
    if (e == TrajError::kOk) out = p;
    return e;
}

// The minimum-time profile stretched uniformly to exactly `k` ticks.
template <typename S>
TrajError plan_stretched(ProfileKind kind, S distance, const Limits<S>& lim, uint32_t rate_hz, Tick k, Profile<S>& out) {
    if (k == 0 || int64_t{k} > detail::kMaxTicks) return TrajError::kBadDuration;
    Profile<S> p;
    if (const TrajError e = plan_min_time(kind, distance, lim, rate_hz, p); e != TrajError::kOk) return e;
    const uint64_t kmin = p.duration();
    if (k < kmin) return TrajError::kInfeasible;
    TrajError e = TrajError::kOk;
    if (p.piecewise()) {
        // Floors keep every segment at least as long as in the minimum-time
        // profile, so the stretched one is no faster anywhere.
        const uint64_t kj = uint64_t{p.pieces().jerk_ticks()} * k / kmin;
        const uint64_t ka = uint64_t{p.pieces().accel_ticks()} * k / kmin;
        e = p.set_scurve(static_cast<Tick>(kj), static_cast<Tick>(ka), static_cast<Tick>(k - 4 * kj - 2 * ka));
    } else {
        e = kind == ProfileKind::kCubic ? p.set_cubic(k) : p.set_quintic(k);
    }
    if (e == TrajError::kOk) out = p;
    return e;
}

// Trapezoid over `distance` lasting exactly `k` ticks whose acceleration is
// amax: tc = T/2 - sqrt(T^2/4 - distance/amax); kInfeasible if amax < 4 distance / T^2.
template <typename S>
TrajError plan_trapezoid_accel(S distance, S amax, uint32_t rate_hz, Tick k, Profile<S>& out) {
    const Limits<S> lim{S(1), amax, S(0)};
    if (const TrajError e = detail::check_move(distance, lim, rate_hz, false); e != TrajError::kOk) return e;
    if (k == 0 || int64_t{k} > detail::kMaxTicks) return TrajError::kBadDuration;
    detail::RangeWatch watch;
    // x = distance / (amax T^2), dimensionless; feasible for x <= 1/4.
    const S x = fx::scale_ratio(fx::scale_ratio(distance / amax, rate_hz, k), rate_hz, k);
    if (watch.overflowed()) return TrajError::kOutOfRange;
    const S quarter = S(1) / S(4);
    if (x > quarter) return TrajError::kInfeasible;
    const S frac = S(1) / S(2) - detail::square_root(quarter - x);  // tc / T
    int64_t kc = fx::ceil_ticks(frac, k);
    if (kc < 1) kc = 1;
    if (2 * kc > int64_t{k}) kc = k / 2;  // at the feasibility border: rounding only
    if (kc < 1) return TrajError::kInfeasible;
    Profile<S> p;
    const TrajError e = p.set_trapezoid(k, static_cast<Tick>(kc));
    if (e == TrajError::kOk) out = p;
    return e;
}

}  // namespace tauq::traj
