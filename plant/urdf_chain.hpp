// Host-side URDF loader: a serial chain of revolute / prismatic joints, read
// with urdfdom, fixed joints folded away, validated, in the frame convention
// of tauq::model::ChainParams (see firmware/model/chain_params.hpp).
//
// Folding rules:
//  - fixed joints before a movable joint compose into that joint's origin;
//  - links hanging off a moving link by fixed joints only (sensor, tool,
//    payload, the leaf itself) are rigid parts of it: their mass, COM and
//    inertia are merged into it (parallel-axis theorem, rotations handled);
//  - the fixed transform from the last moving link to the ee link is ee_xyz /
//    ee_rot;
//  - links hanging off the base side before the first movable joint are
//    static and ignored.
// A movable joint off the base -> ee path after the first moving link is an
// error (the chain would drop moving mass).
//
// Continuous joints are revolute joints with position limits of
// ±kContinuousLimit rad (infinity has no fixed-point representation; URDF
// ignores lower/upper on continuous joints, so do we). They still need a
// <limit effort=".." velocity=".."/>.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "model/chain_params.hpp"

namespace tauq::plant {

// Every problem with a model file; the message names the file and the link
// or joint concerned.
class ModelError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Position limit of continuous joints, rad: far beyond any run, and inside
// the range of Q16.16 (±32768).
constexpr double kContinuousLimit = 1000.0;

// The most movable joints a chain may have (ChainParams allows 1..7).
constexpr int kMaxJoints = 7;

struct Chain {
    std::string name;  // robot name from the URDF
    std::string base_link, ee_link;
    std::vector<std::string> joint_names;  // movable joints, base to tip
    std::vector<tauq::model::JointParams<double>> joints;
    double ee_xyz[3];                   // ee link frame in the last moving link's frame
    double ee_rot[3][3];                // row-major, last moving link <- ee
    double gravity[3] = {0, 0, -9.81};  // base frame, m/s² (URDF has none)

    int dof() const { return static_cast<int>(joints.size()); }
};

// Loads the chain from base_link (default: the root link) to ee_link
// (default: the single leaf; if the tree branches, give ee_link). Throws
// ModelError.
Chain load_chain(const std::string& urdf_path, const std::string& base_link = "", const std::string& ee_link = "");

// The chain as the fixed-size aggregate the model code uses. Throws
// ModelError if the chain does not have exactly N movable joints.
template <int N>
tauq::model::ChainParams<double, N> to_params(const Chain& chain) {
    if (chain.dof() != N) {
        throw ModelError("robot '" + chain.name + "' (" + chain.base_link + " -> " + chain.ee_link + "): has " +
                         std::to_string(chain.dof()) + " movable joints, expected " + std::to_string(N));
    }
    tauq::model::ChainParams<double, N> p{};
    for (int i = 0; i < N; ++i) p.joints[i] = chain.joints[static_cast<size_t>(i)];
    for (int r = 0; r < 3; ++r) {
        p.ee_xyz[r] = chain.ee_xyz[r];
        p.gravity[r] = chain.gravity[r];
        for (int c = 0; c < 3; ++c) p.ee_rot[r][c] = chain.ee_rot[r][c];
    }
    return p;
}

}  // namespace tauq::plant
