// Every robot against Orocos KDL (an independent implementation, test-only
// oracle, chain built from the same URDF): FK, J, M, g, C q', tau (with an
// end-effector wrench) and J'q' at 1000 random states within the limits,
// to 1e-9 relative in double.
#include <cmath>
#include <random>
#include <string>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "plant/urdf_chain.hpp"
#include "support/cmocka.hpp"
#include "support/kdl_chain.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

namespace {

using namespace tauq::model;

// Relative to the largest entry; a floor keeps all-zero results (rprp4 has
// no gravity torque) from dividing by zero.
double rel(double err, double scale) { return err / (scale > 1e-6 ? scale : 1e-6); }

template <int N>
void compare_with_kdl(const char* name, unsigned seed) {
    const tauq::plant::Chain chain = tauq::plant::load_chain(std::string("plant/robots/") + name + ".urdf");
    const ChainParams<double, N> p = tauq::plant::to_params<N>(chain);
    const KDL::Chain kc = tauq::test::to_kdl(chain);
    assert_int_equal(kc.getNrOfJoints(), N);
    const KDL::Vector g(p.gravity[0], p.gravity[1], p.gravity[2]);
    KDL::ChainFkSolverPos_recursive fk(kc);
    KDL::ChainJntToJacSolver jac(kc);
    KDL::ChainDynParam dyn(kc, g);
    KDL::ChainIdSolver_RNE id(kc, g);
    KDL::ChainJntToJacDotSolver jacdot(kc);

    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1);
    double worst[7] = {};
    for (int trial = 0; trial < 1000; ++trial) {
        VecN<double, N> q, qd, qdd;
        KDL::JntArray kq(N), kqd(N), kqdd(N);
        for (int i = 0; i < N; ++i) {
            const auto& j = p.joints[i];
            q(i) = j.q_min + (j.q_max - j.q_min) * (0.5 + 0.5 * unit(rng));
            qd(i) = j.qd_max * unit(rng);
            qdd(i) = 5 * unit(rng);
            kq(i) = q(i), kqd(i) = qd(i), kqdd(i) = qdd(i);
        }
        // FK of the end effector.
        const auto poses = forward_kinematics(p, q);
        KDL::Frame f;
        fk.JntToCart(kq, f);
        double e = 0;
        for (int r = 0; r < 3; ++r) {
            e = std::max(e, std::fabs(poses.ee_pos(r) - f.p(r)));
            for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(poses.ee_rot(r, c) - f.M(r, c)));
        }
        worst[0] = std::max(worst[0], rel(e, poses.ee_pos.norm()));
        // Jacobian.
        KDL::Jacobian kj(N);
        jac.JntToJac(kq, kj);
        const auto J = jacobian(p, poses);
        worst[1] = std::max(worst[1], rel((J - kj.data).cwiseAbs().maxCoeff(), J.cwiseAbs().maxCoeff()));
        // Mass matrix, gravity, Coriolis.
        KDL::JntSpaceInertiaMatrix km(N);
        KDL::JntArray kg(N), kc_(N);
        dyn.JntToMass(kq, km);
        dyn.JntToGravity(kq, kg);
        dyn.JntToCoriolis(kq, kqd, kc_);
        const auto M = mass_matrix(p, q);
        worst[2] = std::max(worst[2], rel((M - km.data).cwiseAbs().maxCoeff(), M.cwiseAbs().maxCoeff()));
        const auto G = gravity(p, q);
        worst[3] = std::max(worst[3], rel((G - kg.data).cwiseAbs().maxCoeff(), G.cwiseAbs().maxCoeff()));
        const auto C = coriolis(p, q, qd);
        worst[4] = std::max(worst[4], rel((C - kc_.data).cwiseAbs().maxCoeff(), C.cwiseAbs().maxCoeff()));
        // Inverse dynamics with a wrench on the end effector. KDL takes one
        // wrench per segment, in that segment's frame, at its origin; ours is
        // in the base frame at the end-effector origin (the last segment's tip).
        Wrench<double> w{Vec3<double>(unit(rng), unit(rng), unit(rng)) * 20,
                         Vec3<double>(unit(rng), unit(rng), unit(rng)) * 5};
        KDL::Wrenches kw(kc.getNrOfSegments(), KDL::Wrench::Zero());
        const KDL::Rotation ree = f.M;
        kw.back() = KDL::Wrench(ree.Inverse(KDL::Vector(w.force(0), w.force(1), w.force(2))),
                                ree.Inverse(KDL::Vector(w.moment(0), w.moment(1), w.moment(2))));
        KDL::JntArray ktau(N);
        if (id.CartToJnt(kq, kqd, kqdd, kw, ktau) < 0) fail_msg("%s: KDL RNE failed", name);
        const auto tau = rnea(p, q, qd, qdd, &w);
        worst[5] = std::max(worst[5], rel((tau - ktau.data).cwiseAbs().maxCoeff(), tau.cwiseAbs().maxCoeff()));
        // J'q'.
        KDL::Twist jdqd;
        jacdot.JntToJacDot(KDL::JntArrayVel(kq, kqd), jdqd);
        const auto a = jdot_qdot(p, q, qd);
        double ea = 0;
        for (int r = 0; r < 3; ++r) {
            ea = std::max(ea, std::fabs(a(r) - jdqd.vel(r)));
            ea = std::max(ea, std::fabs(a(3 + r) - jdqd.rot(r)));
        }
        worst[6] = std::max(worst[6], rel(ea, a.cwiseAbs().maxCoeff()));
    }
    const char* what[7] = {"FK", "J", "M", "g", "Cq'", "tau", "J'q'"};
    for (int k = 0; k < 7; ++k) {
        print_message("%s %s: worst relative difference %.2e\n", name, what[k], worst[k]);
        if (worst[k] > 1e-9) fail_msg("%s %s differs from KDL by %.3g relative", name, what[k], worst[k]);
    }
}

void test_rrr3(void**) { compare_with_kdl<3>("rrr3", 1); }
void test_planar2(void**) { compare_with_kdl<2>("planar2", 2); }
void test_rprp4(void**) { compare_with_kdl<4>("rprp4", 3); }
void test_omni3(void**) { compare_with_kdl<3>("omni3", 4); }
void test_iiwa14(void**) { compare_with_kdl<7>("iiwa14", 5); }

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rrr3),   cmocka_unit_test(test_planar2), cmocka_unit_test(test_rprp4),
        cmocka_unit_test(test_omni3),  cmocka_unit_test(test_iiwa14),
    };
    return cmocka_run_group_tests_name("model vs Orocos KDL", tests, nullptr, nullptr);
}
