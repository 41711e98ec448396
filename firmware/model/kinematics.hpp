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
ChainPoses<S, N> forward_kinematics(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    ChainPoses<S, N> out;
    Mat3<S> rot = Mat3<S>::Identity();
    Vec3<S> pos = Vec3<S>::Zero();
    for (int i = 0; i < N; ++i) {
        const LocalPose<S> local = joint_pose(p.joints[i], q(i));
        pos = pos + detail::mat_vec(rot, local.pos);
        rot = detail::mat_mat(rot, local.rot);
        out.link_rot[i] = rot;
        out.link_pos[i] = pos;
    }
    out.ee_pos = pos + detail::mat_vec(rot, load_vec3(p.ee_xyz));
    out.ee_rot = detail::mat_mat(rot, load_mat3(p.ee_rot));
    return out;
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
