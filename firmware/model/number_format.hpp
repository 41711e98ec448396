// The fixed-point format of a robot's control tick, chosen from its ranges
// (issue 22): Q16.16's resolution (1.5e-5 rad, m, N·m) sets a floor on the
// tracking error where double tracks to micrometres (the wrist joints of
// iiwa14: one torque LSB over a 0.001 kg m² link is 15 µrad at K_P = 100),
// so a robot whose quantities all fit a finer format runs in it.
//
// The bounds, from the robot's table (URDF) alone, per quantity class:
//   angle      max |q_min|, |q_max| (rad; m for prismatic joints)
//   rate       max qd_max (rad/s, m/s)
//   torque     max tau_max (N·m, N), times kTorqueHeadroom: the computed
//              torque M (qdd + K_P e + K_D e') + c + g before the limit
//   gravity    |g| sum of m_i times the reach (N·m), times kTorqueHeadroom
//   reach      sum of the joint offsets and the tool offset (m)
//   inv_inertia 1 / the smallest own inertia of a link about its joint axis
//              (kg m², kg for prismatic): an estimate of M⁻¹'s largest
//              entry (M_ii is at least link i's own inertia), which the
//              operational-space controllers form; not a bound, because the
//              joints couple: times kCoupling, which
//              tests/unit/test_number_format.cpp checks over random poses
//              and the limits' corners (measured: iiwa14 1.11, omni3 1.86)
// Every other class times kHeadroom must lie inside the format's range.
// The formats: Q11.20 (±2048, 9.5e-7) where it holds, else Q16.16. Two,
// because the SIL instantiates the whole firmware for each.
//
// constexpr and without sqrt or log, so the image evaluates it at compile
// time from its double table (no floating point reaches the target).
#pragma once

#include "fx/fixed.hpp"
#include "model/chain_params.hpp"

namespace tauq::model {

constexpr int kFineFracBits = 20;    // Q11.20
constexpr int kCoarseFracBits = 16;  // Q16.16
constexpr double kHeadroom = 2;        // every class: one bit for the tick's sums
constexpr double kTorqueHeadroom = 2;  // torques: one more bit (the command before its limit)
constexpr double kCoupling = 2;        // the inverse-inertia estimate's factor (see above)

struct RangeBounds {
    double angle = 0, rate = 0, torque = 0, gravity = 0, reach = 0, inv_inertia = 0;
    // The largest class with its headroom: what the format must hold.
    constexpr double required() const {
        double m = 0;
        const double v[] = {angle, rate, torque * kTorqueHeadroom, gravity * kTorqueHeadroom, reach};
        for (double x : v) m = x > m ? x : m;
        m *= kHeadroom;
        return inv_inertia * kCoupling > m ? inv_inertia * kCoupling : m;
    }
};

namespace detail {
constexpr double absd(double x) { return x < 0 ? -x : x; }
constexpr double maxd(double a, double b) { return a > b ? a : b; }
}  // namespace detail

template <int N>
constexpr RangeBounds range_bounds(const ChainParams<double, N>& p) {
    RangeBounds b{};
    double mass = 0, min_inertia = 0;
    for (int i = 0; i < N; ++i) {
        const JointParams<double>& j = p.joints[i];
        b.angle = detail::maxd(b.angle, detail::maxd(detail::absd(j.q_min), detail::absd(j.q_max)));
        b.rate = detail::maxd(b.rate, j.qd_max);
        b.torque = detail::maxd(b.torque, j.tau_max);
        for (int k = 0; k < 3; ++k) b.reach += detail::absd(j.xyz[k]);
        mass += j.mass;
        // link i about its own axis a through the joint: a' I_c a + m |c x a|²
        double own = j.mass;
        if (j.type == JointType::kRevolute) {
            const double* a = j.axis;
            const double* c = j.com;
            double iaa = 0;
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 3; ++k) iaa += a[r] * j.inertia[r][k] * a[k];
            const double cx[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
            own = iaa + j.mass * (cx[0] * cx[0] + cx[1] * cx[1] + cx[2] * cx[2]);
        }
        min_inertia = i == 0 || own < min_inertia ? own : min_inertia;
    }
    for (int k = 0; k < 3; ++k) b.reach += detail::absd(p.ee_xyz[k]);
    const double g = detail::absd(p.gravity[0]) + detail::absd(p.gravity[1]) + detail::absd(p.gravity[2]);
    b.gravity = g * mass * b.reach;
    b.inv_inertia = min_inertia > 0 ? 1 / min_inertia : 1e300;
    return b;
}

// The largest magnitude Fixed<F> holds: 2^(31 - F).
constexpr double format_range(int frac_bits) { return static_cast<double>(int64_t{1} << (31 - frac_bits)); }

// The fraction bits of the robot's control format.
template <int N>
constexpr int control_frac_bits(const ChainParams<double, N>& p) {
    return range_bounds(p).required() < format_range(kFineFracBits) ? kFineFracBits : kCoarseFracBits;
}

// A double of the table in Fixed<F>, rounded to nearest, at compile time
// (the image's table) or on the host; saturates like the scalar's rules.
template <typename T>
constexpr T table_value(double v) {
    const double scaled = v * static_cast<double>(T::kOneRaw);
    if (scaled >= 2147483647.0) return T::max();
    if (scaled <= -2147483648.0) return T::min();
    return T::from_raw(static_cast<int32_t>(scaled >= 0 ? scaled + 0.5 : scaled - 0.5));
}

}  // namespace tauq::model
