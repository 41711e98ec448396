// The end-effector position in a finer format than the tick's, for the
// pose controllers: Q4.27 for Fixed<F> (F <= 27), the scalar itself for
// double and float.
//
// Why: in Q11.20 the forward kinematics' roundings (a link rotation's entry,
// 0.5 LSB, times the lever to the end effector, over seven joints) put the
// end effector 1.46 µm RMS and 3.5 µm at worst off the double FK at the
// same q along iiwa14_os_circle_cubic: as much as double's whole tracking
// error, and the loop regulates to that point. Here what is left is the
// parameters' Q11.20 rounding, 0.41 µm RMS (docs/fixed-point.md, "What
// limits double").
//
// By the backward recursion
//   v = ee_xyz;  v <- xyz_i + R0_i Rz(q_i) v   (i = N-1 .. 0);  p = v,
// which only ever turns a vector by one joint's rotation: no product of
// rotations is formed (nor rounded), two roundings in Q4.27 per joint. The
// parameters are the scalar's own, widened exactly (no second table in
// flash); q is the tick's q corrected by the encoder's fine angle (Q0.32,
// control::FineAngles) when there is one, so the encoder's angle is not
// rounded to Q11.20 on its way in. For chains of revolute joints about
// their own z (every built-in robot) whose offsets add up to less than 8 m
// (Q4.27 holds +-16): fine_position_fits().
#pragma once

#include <cstdint>
#include <type_traits>

#include "fx/generic.hpp"
#include "model/spatial.hpp"

namespace tauq::model {

template <typename S>
using KinematicT = fx::FinerT<S, 27>;

// Whether S has a finer kinematic format than itself.
template <typename S>
inline constexpr bool kFineKinematics = !std::is_same_v<KinematicT<S>, S>;

// Whether fine_ee_position() takes the chain p.
template <typename S, int N>
bool fine_position_fits(const ChainParams<S, N>& p) {
    S reach(0);
    const auto add = [&reach](const S (&v)[3]) {
        for (int k = 0; k < 3; ++k) reach = reach + (v[k] < S(0) ? S(-v[k]) : v[k]);
    };
    for (int i = 0; i < N; ++i) {
        if (!revolute_about_z(p.joints[i])) return false;
        add(p.joints[i].xyz);
    }
    add(p.ee_xyz);
    return reach < S(8);
}

// q in K: the tick's q widened and, when there is a fine angle (round(2^32 q)
// mod 2^32), corrected by what the tick's rounding dropped: their difference
// in Q0.32, within half the tick's LSB.
template <typename K, typename S, int N>
VecN<K, N> fine_angles(const VecN<S, N>& q, const uint32_t* fine_frac) {
    (void)fine_frac;  // floating point: no fine angle
    VecN<K, N> out;
    for (int i = 0; i < N; ++i) {
        out.coeffRef(i) = fx::convert<K>(q.coeff(i));
        if constexpr (fx::kIsFixed<S> && fx::kIsFixed<K>) {
            constexpr int F = S::kFracBits, G = K::kFracBits;
            static_assert(G > F && G <= 32, "a finer format, at most Q0.32");
            if (fine_frac != nullptr) {
                const uint32_t tick_q32 = static_cast<uint32_t>(q.coeff(i).raw()) << (32 - F);
                const int32_t dropped = static_cast<int32_t>(fine_frac[i] - tick_q32);  // |.| <= 2^(31-F)
                out.coeffRef(i) = K::from_raw(out.coeff(i).raw() +
                                              static_cast<int32_t>(fx::detail::round_shift(dropped, 32 - G)));
            }
        }
    }
    return out;
}

// The end-effector position at q (in K) by the recursion above; p must
// pass fine_position_fits().
template <typename K, typename S, int N>
Vec3<K> fine_ee_position(const ChainParams<S, N>& p, const VecN<K, N>& q) {
    K v[3];
    for (int k = 0; k < 3; ++k) v[k] = fx::convert<K>(p.ee_xyz[k]);
    for (int i = N - 1; i >= 0; --i) {
        const JointParams<S>& j = p.joints[i];
        const SinCos<K> sc = sincos_of(q.coeff(i));
        detail::ExactAcc<K> w0, w1;  // Rz(q) v
        w0.add(sc.cos, v[0]);
        w0.sub(sc.sin, v[1]);
        w1.add(sc.sin, v[0]);
        w1.add(sc.cos, v[1]);
        const K w[3] = {w0.get(), w1.get(), v[2]};
        TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) {
            detail::ExactAcc<K> acc;
            acc.add(fx::convert<K>(j.xyz[r]));
            TAUQ_UNROLL3 for (int k = 0; k < 3; ++k)
                if (j.rot[r][k] != S(0)) acc.add(fx::convert<K>(j.rot[r][k]), w[k]);  // an axis-aligned R0: 1 of 3
            v[r] = acc.get();
        }
    }
    return Vec3<K>(v[0], v[1], v[2]);
}

// fine_ee_position() in S, each entry rounded once.
template <typename S, int N>
Vec3<S> fine_ee_position_in(const ChainParams<S, N>& p, const VecN<S, N>& q, const uint32_t* fine_frac) {
    using K = KinematicT<S>;
    const Vec3<K> x = fine_ee_position(p, fine_angles<K>(q, fine_frac));
    return Vec3<S>(fx::convert<S>(x.coeff(0)), fx::convert<S>(x.coeff(1)), fx::convert<S>(x.coeff(2)));
}

}  // namespace tauq::model
