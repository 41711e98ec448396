// Our convention (chain_params.hpp): link i = origin_i · motion(axis_i, q_i),
// axis in the child frame. A KDL segment moves as joint.pose(q) · f_tip with
// the joint axis in the parent frame, through the joint origin: with
// axis_parent = R_origin · axis and f_tip = origin both agree (for rotation
// about a line through the origin point, and for translation alike).
#include "support/kdl_chain.hpp"

#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace tauq::test {
namespace {

KDL::Rotation rotation(const double r[3][3]) {
    return KDL::Rotation(r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
}

KDL::Vector vector(const double v[3]) { return KDL::Vector(v[0], v[1], v[2]); }

}  // namespace

KDL::Chain to_kdl(const tauq::plant::Chain& chain) {
    KDL::Chain out;
    for (size_t i = 0; i < chain.joints.size(); ++i) {
        const tauq::model::JointParams<double>& j = chain.joints[i];
        const KDL::Frame origin(rotation(j.rot), vector(j.xyz));
        const KDL::Joint::JointType type =
            j.type == tauq::model::JointType::kPrismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
        // scale 1, offset 0, rotor inertia 0, no KDL damping / stiffness.
        const KDL::Joint joint(chain.joint_names[i], origin.p, origin.M * vector(j.axis), type, 1, 0, 0, 0, 0);
        // KDL: mass, COM from the tip frame origin, rotational inertia about
        // the COM, all in the tip (= link) frame.
        const KDL::RotationalInertia inertia(j.inertia[0][0], j.inertia[1][1], j.inertia[2][2], j.inertia[0][1],
                                             j.inertia[0][2], j.inertia[1][2]);
        out.addSegment(
            KDL::Segment(chain.joint_names[i], joint, origin, KDL::RigidBodyInertia(j.mass, vector(j.com), inertia)));
    }
    out.addSegment(KDL::Segment(chain.ee_link, KDL::Joint(chain.ee_link + "_fixed", KDL::Joint::Fixed),
                                KDL::Frame(rotation(chain.ee_rot), vector(chain.ee_xyz))));
    return out;
}

}  // namespace tauq::test
