// 3-vectors, rotations and the joint transform of a chain, for any scalar
// (double, float, fx::Fixed<F>). Loads parameters from the plain arrays of
// ChainParams into fixed-size Eigen types.
#pragma once

#include <cmath>

#include "fx/eigen.hpp"
#include "fx/trig.hpp"
#include "model/accumulator.hpp"
#include "model/chain_params.hpp"

namespace tauq::model {

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <typename S, int N>
using VecN = Eigen::Matrix<S, N, 1>;

template <typename S>
Vec3<S> load_vec3(const S (&v)[3]) {
    return Vec3<S>(v[0], v[1], v[2]);
}

template <typename S>
Mat3<S> load_mat3(const S (&m)[3][3]) {
    Mat3<S> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
    return r;
}

template <typename S>
struct SinCos {
    S sin;
    S cos;
};

inline SinCos<double> sincos_of(double x) { return {std::sin(x), std::cos(x)}; }
inline SinCos<float> sincos_of(float x) { return {std::sin(x), std::cos(x)}; }
template <int F>
TAUQ_FX_INLINE inline SinCos<fx::Fixed<F>> sincos_of(fx::Fixed<F> x) {
    const auto r = fx::sincos(x);
    return {r.sin, r.cos};
}

inline double atan2_of(double y, double x) { return std::atan2(y, x); }
inline float atan2_of(float y, float x) { return std::atan2(y, x); }
template <int F>
fx::Fixed<F> atan2_of(fx::Fixed<F> y, fx::Fixed<F> x) {
    return fx::atan2(y, x);
}

// Rotation by angle (given as sin, cos) about a unit axis (Rodrigues).
template <typename S>
Mat3<S> axis_rotation(const Vec3<S>& a, SinCos<S> sc) {
    const S one(1);
    const S v = one - sc.cos;
    Mat3<S> r;
    r(0, 0) = sc.cos + a(0) * a(0) * v;
    r(0, 1) = a(0) * a(1) * v - a(2) * sc.sin;
    r(0, 2) = a(0) * a(2) * v + a(1) * sc.sin;
    r(1, 0) = a(1) * a(0) * v + a(2) * sc.sin;
    r(1, 1) = sc.cos + a(1) * a(1) * v;
    r(1, 2) = a(1) * a(2) * v - a(0) * sc.sin;
    r(2, 0) = a(2) * a(0) * v - a(1) * sc.sin;
    r(2, 1) = a(2) * a(1) * v + a(0) * sc.sin;
    r(2, 2) = sc.cos + a(2) * a(2) * v;
    return r;
}

// Pose of link i in link i-1 at joint position q: rotation and origin.
template <typename S>
struct LocalPose {
    Mat3<S> rot;  // parent <- child
    Vec3<S> pos;  // child origin in the parent frame
};

// A revolute joint about its link's own +z axis (every joint of the built-in
// robots): its rotation needs no Rodrigues formula and no 3x3 product.
// Inlined: it is a handful of compares, asked per joint by every pass.
template <typename S>
TAUQ_ACC_INLINE bool revolute_about_z(const JointParams<S>& j) {
    return j.type == JointType::kRevolute && j.axis[0] == S(0) && j.axis[1] == S(0) && j.axis[2] == S(1);
}

// R0 Rz(q) into r: columns 0 and 1 of R0 turned by q, column 2 kept; one
// rounding per entry.
template <typename S>
void rotate_about_z(const S (&r0)[3][3], SinCos<S> sc, Mat3<S>& r) {
    TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) {
        detail::ExactAcc<S> c0, c1;
        c0.add(r0[k][0], sc.cos);
        c0.add(r0[k][1], sc.sin);
        c1.add(r0[k][1], sc.cos);
        c1.sub(r0[k][0], sc.sin);
        r.coeffRef(k, 0) = c0.get();
        r.coeffRef(k, 1) = c1.get();
        r.coeffRef(k, 2) = r0[k][2];
    }
}

// The joint's local pose at q, written into out (in place: at -Os a returned
// pose is an out-of-line copy of its 12 entries).
template <typename S>
void joint_pose(const JointParams<S>& j, S q, LocalPose<S>& out) {
    if (revolute_about_z(j)) {
        rotate_about_z(j.rot, sincos_of(q), out.rot);
        for (int k = 0; k < 3; ++k) out.pos.coeffRef(k) = j.xyz[k];
        return;
    }
    const Mat3<S> r0 = load_mat3(j.rot);
    const Vec3<S> axis = load_vec3(j.axis);
    if (j.type == JointType::kPrismatic) {
        out.rot = r0;
        out.pos = load_vec3(j.xyz) + r0 * (axis * q);
    } else {
        out.rot = r0 * axis_rotation(axis, sincos_of(q));
        out.pos = load_vec3(j.xyz);
    }
}

// Every joint's local pose at q, computed once per tick and shared by the
// model algorithms one controller update calls (RNEA, CRBA, FK, J'q'): the
// sin/cos and rotations are then not recomputed by each of them.
template <typename S, int N>
struct LocalPoses {
    LocalPose<S> joint[N];
};

template <typename S, int N>
LocalPoses<S, N> local_poses(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    LocalPoses<S, N> out;
    for (int i = 0; i < N; ++i) joint_pose(p.joints[i], q.coeff(i), out.joint[i]);
    return out;
}

}  // namespace tauq::model
