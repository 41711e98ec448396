// Parameters of a serial chain of N joints (revolute or prismatic), in the
// URDF convention: joint i's origin is the pose of link i's frame in link
// (i-1)'s frame at q = 0 (link -1 is the base), and the joint moves link i
// about / along `axis`, expressed in link i's frame. Inertial data of link i
// are in link i's frame, the inertia tensor about the link's centre of mass.
//
// A plain aggregate of scalars so that it can be a constexpr table in the
// image (generated from the URDF) or filled at run time by the host loader.
// SI units: m, rad, kg, kg·m², N·m (N for prismatic), rad/s (m/s).
#pragma once

#include <cstdint>

namespace tauq::model {

enum class JointType : uint8_t { kRevolute = 0, kPrismatic = 1 };

template <typename S>
struct JointParams {
    JointType type;
    S xyz[3];     // origin translation in the parent link frame
    S rot[3][3];  // origin rotation (row-major), parent <- child
    S axis[3];    // unit axis in the child (link i) frame
    // Inertial data of link i (fixed children already merged in).
    S mass;
    S com[3];         // centre of mass in link i's frame
    S inertia[3][3];  // about the COM, in link i's frame axes
    // Limits and joint friction.
    S q_min, q_max;  // position limits
    S qd_max;        // velocity limit (> 0)
    S tau_max;       // effort limit (> 0)
    S viscous;       // viscous friction coefficient, N·m·s/rad (N·s/m)
    S coulomb;       // Coulomb friction, N·m (N)
};

template <typename S, int N>
struct ChainParams {
    static_assert(N >= 1 && N <= 7, "serial chains of 1..7 joints");
    static constexpr int kDof = N;

    JointParams<S> joints[N];
    // End effector: the leaf link's frame in link N-1's frame (fixed joints folded).
    S ee_xyz[3];
    S ee_rot[3][3];
    // Gravity acceleration in the base frame, m/s² (URDF: none; default -9.81 z).
    S gravity[3];
};

}  // namespace tauq::model
