// Forward kinematics and the geometric Jacobian of a serial chain.
#pragma once

#include "model/fused_products.hpp"
#include "model/spatial.hpp"

namespace tauq::model {

// Every link frame and the end-effector frame, in the base frame.
template <typename S, int N>
struct ChainPoses {
    Mat3<S> link_rot[N];
    Vec3<S> link_pos[N];
    Mat3<S> ee_rot;
    Vec3<S> ee_pos;
};

namespace detail {

// a b and a v skipping the zero entries of b (v): a joint's local rotation
// about an axis-aligned origin has 4 zeros of 9, its offset 2 of 3. Bit for
// bit mat_mat / mat_vec: a zero product adds exactly nothing to the sum.
template <typename S>
void mat_mat_sparse_rhs(const Mat3<S>& a, const Mat3<S>& b, Mat3<S>& out) {
    for (int c = 0; c < 3; ++c) {
        Acc<S> acc[3];
        TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) {
            const S bk = b.coeff(k, c);
            if (bk == S(0)) continue;
            TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) acc[r].add(a.coeff(r, k), bk);
        }
        TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) out.coeffRef(r, c) = acc[r].get();
    }
}

// base + a v, each entry one rounding of a v added to base (as base + mat_vec(a, v)).
template <typename S>
void add_mat_vec_sparse_rhs(const Vec3<S>& base, const Mat3<S>& a, const Vec3<S>& v, Vec3<S>& out) {
    Acc<S> acc[3];
    TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) {
        const S vk = v.coeff(k);
        if (vk == S(0)) continue;
        TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) acc[r].add(a.coeff(r, k), vk);
    }
    TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) out.coeffRef(r) = base.coeff(r) + acc[r].get();
}

}  // namespace detail

template <typename S, int N>
ChainPoses<S, N> forward_kinematics(const ChainParams<S, N>& p, const LocalPoses<S, N>& local) {
    ChainPoses<S, N> out;
    out.link_rot[0] = local.joint[0].rot;
    out.link_pos[0] = local.joint[0].pos;
    for (int i = 1; i < N; ++i) {
        const Mat3<S>& rot = out.link_rot[i - 1];
        detail::add_mat_vec_sparse_rhs(out.link_pos[i - 1], rot, local.joint[i].pos, out.link_pos[i]);
        detail::mat_mat_sparse_rhs(rot, local.joint[i].rot, out.link_rot[i]);
    }
    const Mat3<S>& rot = out.link_rot[N - 1];
    const Vec3<S>& pos = out.link_pos[N - 1];
    detail::add_mat_vec_sparse_rhs(pos, rot, load_vec3(p.ee_xyz), out.ee_pos);
    detail::mat_mat_sparse_rhs(rot, load_mat3(p.ee_rot), out.ee_rot);
    return out;
}

template <typename S, int N>
ChainPoses<S, N> forward_kinematics(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    return forward_kinematics(p, local_poses(p, q));
}

// Geometric Jacobian, 6 x N, base frame, linear rows first, reference point
// at the end-effector origin: [v; w] = J q'.
template <typename S, int N>
Eigen::Matrix<S, 6, N> jacobian(const ChainParams<S, N>& p, const ChainPoses<S, N>& poses) {
    Eigen::Matrix<S, 6, N> J;
    for (int i = 0; i < N; ++i) {
        const Vec3<S> z = revolute_about_z(p.joints[i]) ? Vec3<S>(poses.link_rot[i].col(2))
                                                        : detail::mat_vec(poses.link_rot[i], load_vec3(p.joints[i].axis));
        if (p.joints[i].type == JointType::kPrismatic) {
            J.template block<3, 1>(0, i) = z;
            J.template block<3, 1>(3, i) = Vec3<S>::Zero();
        } else {
            J.template block<3, 1>(0, i) = detail::cross3(z, Vec3<S>(poses.ee_pos - poses.link_pos[i]));
            J.template block<3, 1>(3, i) = z;
        }
    }
    return J;
}

template <typename S, int N>
Eigen::Matrix<S, 6, N> jacobian(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    return jacobian(p, forward_kinematics(p, q));
}

}  // namespace tauq::model
