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

template <typename S, int N>
ChainPoses<S, N> forward_kinematics(const ChainParams<S, N>& p, const LocalPoses<S, N>& local) {
    ChainPoses<S, N> out;
    out.link_rot[0] = local.joint[0].rot;
    out.link_pos[0] = local.joint[0].pos;
    for (int i = 1; i < N; ++i) {
        const Mat3<S>& rot = out.link_rot[i - 1];
        out.link_pos[i] = out.link_pos[i - 1] + detail::mat_vec(rot, local.joint[i].pos);
        out.link_rot[i] = detail::mat_mat(rot, local.joint[i].rot);
    }
    const Mat3<S>& rot = out.link_rot[N - 1];
    const Vec3<S>& pos = out.link_pos[N - 1];
    out.ee_pos = pos + detail::mat_vec(rot, load_vec3(p.ee_xyz));
    out.ee_rot = detail::mat_mat(rot, load_mat3(p.ee_rot));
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
