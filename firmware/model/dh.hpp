// Standard Denavit-Hartenberg tables -> the URDF convention of ChainParams.
//
// Standard DH (Spong; Siciliano): frame i in frame i-1 is
//   T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
// theta_i = q_i + theta_i' for a revolute joint, d_i = q_i + d_i' for a
// prismatic one (' = the table's constant offset), and joint i moves about /
// along z_{i-1}.
//
// ChainParams (model/chain_params.hpp): joint i's origin places link i's
// frame in link i-1's frame at q = 0 and the joint turns / slides link i
// about / along `axis` in link i's frame (joint frame = child link frame), so
// the joint axis z_{i-1} must pass through link i's origin. Since Rz and Tz
// commute, Rz(q + theta') Tz(d) = Rz(theta') Tz(d) Rz(q) and Rz(theta)
// Tz(q + d') = Rz(theta) Tz(d') Tz(q); the constant Tz(d') can sit on either
// side of the joint motion, which moves link i's frame (and with it where
// the link's inertial data are expressed) but not the FK. Two choices:
//
//  DhLinkFrame::kJointOutput (default; rprp4.urdf, docs/robots.md):
//    link i's frame = F_{i-1} Rz(theta_i) Tz(d_i)
//    origin_1 = Rz(theta_1') Tz(d_1')                              (F_0 = base)
//    origin_i = Tx(a_{i-1}) Rx(alpha_{i-1}) Rz(theta_i') Tz(d_i')  (i > 1)
//    ee       = Tx(a_N) Rx(alpha_N)
//  DhLinkFrame::kAxisFoot (rrr3.urdf): link i's frame = F_{i-1} turned by
//    theta_i (and slid by q_i if prismatic); the constant Tz(d_i') moves to
//    the next origin:
//    origin_1 = Rz(theta_1'),  origin_i = Tz(d_{i-1}') Tx(a_{i-1}) Rx(alpha_{i-1}) Rz(theta_i'),
//    ee       = Tz(d_N') Tx(a_N) Rx(alpha_N)
// In both, axis_i = z (0, 0, 1), the ee frame is DH frame N, and the chain's
// FK is prod_i T_i exactly. Inertial data, limits and friction are not part
// of a DH table: dh_to_chain leaves them as they are in `out`.
//
// Generic in S (double, float, fx::Fixed<F>): angles go through the same
// sincos_of as the model code, so a Q16 chain can be built on the target.
#pragma once

#include <cstdint>

#include "model/chain_params.hpp"
#include "model/spatial.hpp"

namespace tauq::model {

// One row of a standard DH table. For a revolute joint theta is the offset
// added to q; for a prismatic joint d is the offset added to q.
template <typename S>
struct DhRow {
    JointType type;
    S theta;  // rad
    S d;      // m
    S a;      // m
    S alpha;  // rad
};

// Rz(theta) Tz(d) Tx(a) Rx(alpha), as rotation and origin (model/spatial.hpp's
// LocalPose: frame i in frame i-1).
template <typename S>
LocalPose<S> dh_transform(S theta, S d, S a, S alpha) {
    const SinCos<S> t = sincos_of(theta);
    const SinCos<S> al = sincos_of(alpha);
    LocalPose<S> out;
    out.rot << t.cos, -t.sin * al.cos, t.sin * al.sin,  //
        t.sin, t.cos * al.cos, -t.cos * al.sin,         //
        S(0), al.sin, al.cos;
    out.pos = Vec3<S>(a * t.cos, a * t.sin, d);
    return out;
}

// The transform of DH row `row` at joint position q.
template <typename S>
LocalPose<S> dh_transform(const DhRow<S>& row, S q) {
    if (row.type == JointType::kPrismatic) return dh_transform(row.theta, row.d + q, row.a, row.alpha);
    return dh_transform(row.theta + q, row.d, row.a, row.alpha);
}

// a then b: the pose of b's child in a's parent frame (rotation, origin).
template <typename S>
LocalPose<S> compose_poses(const LocalPose<S>& a, const LocalPose<S>& b) {
    return {a.rot * b.rot, a.pos + a.rot * b.pos};
}

// Product of the DH transforms: DH frame N (the end effector) in frame 0.
template <typename S, int N>
LocalPose<S> dh_forward_kinematics(const DhRow<S> (&table)[N], const VecN<S, N>& q) {
    LocalPose<S> t{Mat3<S>::Identity(), Vec3<S>::Zero()};
    for (int i = 0; i < N; ++i) t = compose_poses(t, dh_transform(table[i], q(i)));
    return t;
}

enum class DhLinkFrame : uint8_t {
    kJointOutput = 0,  // link i = F_{i-1} Rz(theta_i) Tz(d_i)
    kAxisFoot = 1,     // link i = F_{i-1} Rz(theta_i) (Tz(q_i) if prismatic); Tz(d') goes outward
};

// Writes the joint types, origins (xyz, rot), axes and the end-effector
// transform of the DH table into `out`; every other field is left alone.
template <typename S, int N>
void dh_to_chain(const DhRow<S> (&table)[N], ChainParams<S, N>& out,
                 DhLinkFrame frame = DhLinkFrame::kJointOutput) {
    const bool d_inside = frame == DhLinkFrame::kJointOutput;
    // What row i-1 leaves for origin i: Tx(a) Rx(alpha), after Tz(d') for
    // kAxisFoot; identity before row 1.
    LocalPose<S> prev{Mat3<S>::Identity(), Vec3<S>::Zero()};
    for (int i = 0; i < N; ++i) {
        const DhRow<S>& row = table[i];
        // The joint's constant part: Rz(theta') and, for kJointOutput, Tz(d').
        const LocalPose<S> own = dh_transform(row.theta, d_inside ? row.d : S(0), S(0), S(0));
        const LocalPose<S> origin = compose_poses(prev, own);
        JointParams<S>& j = out.joints[i];
        j.type = row.type;
        for (int r = 0; r < 3; ++r) {
            j.xyz[r] = origin.pos(r);
            j.axis[r] = S(r == 2 ? 1 : 0);
            for (int c = 0; c < 3; ++c) j.rot[r][c] = origin.rot(r, c);
        }
        prev = dh_transform(S(0), d_inside ? S(0) : row.d, row.a, row.alpha);
    }
    for (int r = 0; r < 3; ++r) {
        out.ee_xyz[r] = prev.pos(r);
        for (int c = 0; c < 3; ++c) out.ee_rot[r][c] = prev.rot(r, c);
    }
}

}  // namespace tauq::model
