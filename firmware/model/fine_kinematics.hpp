// The forward kinematics in a finer format than the tick's, for the
// operational-space controllers: Q4.27 for Fixed<F> (F <= 27), the scalar
// itself for double and float.
//
// Why: in Q11.20 the chain's roundings (a rotation entry's 0.5 LSB times the
// lever to the end effector, over seven joints) put the end effector 1.46 µm
// RMS, 3.5 µm at worst, off the double FK at the same q along
// iiwa14_os_circle_cubic, as much as double's whole tracking error; the
// loop regulates to that point. In Q4.27 the chain's own error is 0.02 µm
// and what is left is the parameters' Q11.20 rounding (0.42 µm RMS;
// docs/fixed-point.md "What limits double").
//
// The parameters are the scalar's own, widened exactly (no second table in
// flash); q is the tick's q, with the encoder's fine angle (control::
// FineAngles, Q0.32) when given, so a 2^20-count encoder's angle is not
// rounded to Q11.20 on its way in. Range: Q4.27 holds +-16; a chain whose
// offsets add up to 8 m or more is not given a fine model (has_fine_model()).
#pragma once

#include <cstdint>
#include <type_traits>

#include "fx/generic.hpp"
#include "model/kinematics.hpp"

namespace tauq::model {

template <typename S>
using KinematicT = fx::FinerT<S, 27>;

// Whether S has a finer kinematic format than itself.
template <typename S>
inline constexpr bool kFineKinematics = !std::is_same_v<KinematicT<S>, S>;

// The kinematic part of p (types, origins, rotations, axes, the end
// effector) widened into K; the dynamic part zero. false: the chain does not
// fit K with headroom (the sum of its offsets >= 8).
template <typename K, typename S, int N>
bool fine_model(const ChainParams<S, N>& p, ChainParams<K, N>& out) {
    out = ChainParams<K, N>{};
    S reach(0);
    const auto widen3 = [&reach](K (&d)[3], const S (&s)[3], bool length) {
        for (int k = 0; k < 3; ++k) {
            d[k] = fx::convert<K>(s[k]);
            if (length) reach = reach + (s[k] < S(0) ? S(-s[k]) : s[k]);
        }
    };
    for (int i = 0; i < N; ++i) {
        out.joints[i].type = p.joints[i].type;
        widen3(out.joints[i].xyz, p.joints[i].xyz, true);
        for (int r = 0; r < 3; ++r) widen3(out.joints[i].rot[r], p.joints[i].rot[r], false);
        widen3(out.joints[i].axis, p.joints[i].axis, false);
    }
    widen3(out.ee_xyz, p.ee_xyz, true);
    for (int r = 0; r < 3; ++r) widen3(out.ee_rot[r], p.ee_rot[r], false);
    return reach < S(8);
}

// q in K: the tick's q widened, and within half its LSB corrected by the
// fine angle (round(2^32 q) mod 2^32) when there is one: their difference
// in Q0.32 is what the tick's rounding dropped.
template <typename K, typename S, int N>
VecN<K, N> fine_angles(const VecN<S, N>& q, const uint32_t* fine_frac) {
    (void)fine_frac;  // floating point: no fine angle
    VecN<K, N> out;
    for (int i = 0; i < N; ++i) {
        out.coeffRef(i) = fx::convert<K>(q.coeff(i));
        if constexpr (fx::kIsFixed<S> && fx::kIsFixed<K>) {
            constexpr int F = S::kFracBits, G = K::kFracBits;
            static_assert(G > F && G <= 32, "a finer format below Q0.32");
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

// The poses in S, each entry rounded once.
template <typename S, typename K, int N>
ChainPoses<S, N> narrow_poses(const ChainPoses<K, N>& p) {
    ChainPoses<S, N> out;
    const auto rot = [](Mat3<S>& d, const Mat3<K>& s) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) d.coeffRef(r, c) = fx::convert<S>(s.coeff(r, c));
    };
    const auto pos = [](Vec3<S>& d, const Vec3<K>& s) {
        for (int r = 0; r < 3; ++r) d.coeffRef(r) = fx::convert<S>(s.coeff(r));
    };
    for (int i = 0; i < N; ++i) {
        rot(out.link_rot[i], p.link_rot[i]);
        pos(out.link_pos[i], p.link_pos[i]);
    }
    rot(out.ee_rot, p.ee_rot);
    pos(out.ee_pos, p.ee_pos);
    return out;
}

}  // namespace tauq::model
