// Host reference (long double) of the minimum time of a jerk-limited move of
// one axis from any state to any state, written independently of
// firmware/traj/state_planner.hpp to check it: the same decomposition at the
// velocity extremum vp (Haschke et al. 2008), but every velocity change is
// the fastest of all its candidate shapes (both directions, with and without
// plateau) that is feasible, and the roots of d(vp) = D are searched on a
// fine grid (kScan points) with long-double bisection to convergence.
#pragma once

#include <cmath>

namespace tauq::test {

struct RefLimits {
    long double vmax, vmin, amax, amin, jmax;
};

// Time and distance of the fastest change from (v0, a0) to (v1, 0).
struct RefChange {
    long double time = 0, distance = 0;
};

namespace ref_detail {

// Distance of a piece of constant jerk j lasting t from (v, a); advances v, a.
inline long double piece(long double& v, long double& a, long double j, long double t) {
    const long double d = v * t + a * t * t / 2 + j * t * t * t / 6;
    v += a * t + j * t * t / 2;
    a += j * t;
    return d;
}

}  // namespace ref_detail

inline RefChange ref_change(long double v0, long double a0, long double v1, const RefLimits& l) {
    using ref_detail::piece;
    const long double j = l.jmax;
    RefChange best;
    bool found = false;
    const long double eps = 1e-15L * (1 + std::fabs(v1 - v0) + std::fabs(a0));
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        // Ramp at sgn*j to the peak, (plateau), ramp at -sgn*j to zero.
        const long double cap = sgn > 0 ? l.amax : -l.amin;
        // Triangle: peak a_p = sgn * sqrt((sgn * 2 j (v1 - v0) + a0^2) / 2).
        const long double q = (sgn * 2 * j * (v1 - v0) + a0 * a0) / 2;
        if (q >= -eps) {
            const long double ap = sgn * std::sqrt(std::fmax(q, 0.0L));
            const long double t1 = (ap - a0) / (sgn * j), t3 = ap / (sgn * j);
            if (t1 >= -eps && t3 >= -eps && std::fabs(ap) <= cap * (1 + 1e-15L)) {
                long double v = v0, a = a0;
                const long double d = piece(v, a, sgn * j, std::fmax(t1, 0.0L)) + piece(v, a, -sgn * j, std::fmax(t3, 0.0L));
                const long double t = std::fmax(t1, 0.0L) + std::fmax(t3, 0.0L);
                if (!found || t < best.time) best = {t, d};
                found = true;
            }
        }
        // Plateau at sgn*cap, the first ramp rising or falling to it.
        const long double ap = sgn * cap;
        const long double t1 = std::fabs(ap - a0) / j, t3 = cap / j;
        const long double j1 = ap > a0 ? j : -j;
        const long double dv = (ap * ap - a0 * a0) / (2 * j1) + sgn * cap * cap / (2 * j);
        const long double t2 = (v1 - v0 - dv) / ap;
        if (t2 >= -eps) {
            long double v = v0, a = a0;
            const long double d = piece(v, a, j1, t1) + piece(v, a, 0, std::fmax(t2, 0.0L)) + piece(v, a, -sgn * j, t3);
            const long double t = t1 + std::fmax(t2, 0.0L) + t3;
            if (!found || t < best.time) best = {t, d};
            found = true;
        }
    }
    return best;
}

struct RefState {
    long double p, v, a;
};

// d(vp) and t(vp) of the two changes around a cruise at vp.
inline void ref_shape(const RefState& x0, const RefState& xf, const RefLimits& l, long double vp, long double& d,
                      long double& t) {
    const RefChange a = ref_change(x0.v, x0.a, vp, l);
    const RefChange b = ref_change(-xf.v, xf.a, -vp, l);  // B time-reversed
    d = a.distance - b.distance;
    t = a.time + b.time;
}

// The minimum duration (s); negative if none was found.
inline long double ref_min_time(const RefState& x0, const RefState& xf, const RefLimits& l, int scan = 4000) {
    const long double dist = xf.p - x0.p;
    long double best = -1;
    const auto consider = [&](long double t) {
        if (best < 0 || t < best) best = t;
    };
    long double d, t;
    ref_shape(x0, xf, l, l.vmax, d, t);
    if (d <= dist) consider(t + (dist - d) / l.vmax);
    ref_shape(x0, xf, l, l.vmin, d, t);
    if (d >= dist) consider(t + (dist - d) / l.vmin);
    const auto residual = [&](long double vp) {
        long double dd, tt;
        ref_shape(x0, xf, l, vp, dd, tt);
        return dd - dist;
    };
    // The scan, plus the velocities where a change switches shape (its
    // distance has a kink there, and two roots may sit close beside it).
    long double pts[8];
    int np = 0;
    const auto kinks = [&](long double v, long double a, long double sign) {
        const long double j = l.jmax;
        pts[np++] = sign * (v + a * std::fabs(a) / (2 * j));
        pts[np++] = sign * (v + (2 * l.amax * l.amax - a * a) / (2 * j));
        pts[np++] = sign * (v - (2 * l.amin * l.amin - a * a) / (2 * j));
    };
    kinks(x0.v, x0.a, 1);
    kinks(-xf.v, xf.a, -1);
    long double v_prev = l.vmin, r_prev = residual(v_prev);
    for (int i = 1; i <= scan; ++i) {
        long double v = l.vmin + (l.vmax - l.vmin) * i / scan;
        bool kink = false;
        for (int k = 0; k < np; ++k)  // a kink inside this interval: scan to it first
            if (pts[k] > v_prev && pts[k] < v) v = pts[k], kink = true;
        if (kink) --i;
        const long double r = residual(v);
        if ((r_prev < 0) != (r < 0) || r == 0) {
            long double lo = v_prev, hi = v;
            const bool lo_neg = r_prev < 0;
            for (int k = 0; k < 200 && hi - lo > 0; ++k) {
                const long double mid = (lo + hi) / 2;
                if (mid == lo || mid == hi) break;
                ((residual(mid) < 0) == lo_neg ? lo : hi) = mid;
            }
            ref_shape(x0, xf, l, (lo + hi) / 2, d, t);
            consider(t);
        }
        v_prev = v, r_prev = r;
    }
    return best;
}

}  // namespace tauq::test
