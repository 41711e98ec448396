// The model algorithms against closed forms from the seeds, on the robots'
// URDF files: rrr3's D(q), G(q) (seed 001) and C(q,q')q' from the Christoffel
// symbols of that D; rprp4's end-effector position and planar Jacobian
// determinant (seed 003 §1.1-1.4); and properties that hold for any chain.
#include <cmath>
#include <random>
#include <string>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "plant/urdf_chain.hpp"
#include "support/robots.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq::model;
using V3 = VecN<double, 3>;
using M3 = Eigen::Matrix<double, 3, 3>;

constexpr double kM = 10, kL = 1, kG = 9.81;
constexpr double kIa = kM * kL * kL / 12, kIb = kM * 0.01 * kL * kL;

using tauq::test::robot;

// Seed 001, printed closed form.
M3 seed_D(const V3& q) {
    const double c2 = std::cos(q(1)), c3 = std::cos(q(2)), c23 = std::cos(q(1) + q(2));
    const double s2 = std::sin(q(1)), s23 = std::sin(q(1) + q(2));
    const double mL2 = kM * kL * kL;
    M3 D = M3::Zero();
    D(0, 0) = 0.25 * mL2 * c2 * c2 + 0.25 * mL2 * (c23 + 2 * c2) * (c23 + 2 * c2) + kIb + kIa * (c2 * c2 + c23 * c23) +
              kIb * (s2 * s2 + s23 * s23);
    D(1, 1) = 1.5 * mL2 + mL2 * c3 + 2 * kIa;
    D(1, 2) = D(2, 1) = 0.25 * mL2 + 0.5 * mL2 * c3 + kIa;
    D(2, 2) = 0.25 * mL2 + kIa;
    return D;
}

V3 seed_G(const V3& q) {
    const double c2 = std::cos(q(1)), c23 = std::cos(q(1) + q(2));
    return V3(0, 0.5 * kM * kG * kL * (3 * c2 + c23), 0.5 * kM * kG * kL * c23);
}

V3 random_q(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    return V3(u(rng), u(rng), u(rng));
}

void test_rrr3_mass_matrix_and_gravity(void**) {
    const auto p = robot<3>("rrr3");
    std::mt19937 rng(1);
    for (int k = 0; k < 500; ++k) {
        const V3 q = random_q(rng);
        const M3 D = seed_D(q);
        const double eD = (mass_matrix(p, q) - D).norm() / D.norm();
        const double eG = (gravity(p, q) - seed_G(q)).norm() / (kM * kG * kL);
        if (eD > 1e-12 || eG > 1e-12) fail_msg("q=(%g,%g,%g): D rel err %.3g, G rel err %.3g", q(0), q(1), q(2), eD, eG);
    }
}

// c_i = sum_jk (d_ij/dq_k - 1/2 d_jk/dq_i) q'_j q'_k, derivatives of the seed's
// D by central differences (h = 1e-5: truncation ~1e-9 relative).
V3 christoffel_coriolis(const V3& q, const V3& qd) {
    const double h = 1e-5;
    M3 dD[3];
    for (int k = 0; k < 3; ++k) {
        const V3 e = V3::Unit(k) * h;
        dD[k] = (seed_D(q + e) - seed_D(q - e)) / (2 * h);
    }
    V3 c = V3::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c(i) += (dD[k](i, j) - 0.5 * dD[i](j, k)) * qd(j) * qd(k);
    return c;
}

void test_rrr3_coriolis_christoffel(void**) {
    const auto p = robot<3>("rrr3");
    std::mt19937 rng(2);
    for (int k = 0; k < 200; ++k) {
        const V3 q = random_q(rng), qd = random_q(rng);
        const V3 want = christoffel_coriolis(q, qd);
        const double scale = kM * kL * kL * qd.squaredNorm();
        const double err = (coriolis(p, q, qd) - want).norm() / scale;
        if (err > 1e-8) fail_msg("C q' relative error %.3g", err);
    }
}

void test_rprp4_fk_and_planar_singularity(void**) {
    const auto p = robot<4>("rprp4");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ang(-M_PI, M_PI), ext(0.2, 0.9);
    for (int k = 0; k < 300; ++k) {
        VecN<double, 4> q(ang(rng), ext(rng), ang(rng), ext(rng));
        const auto poses = forward_kinematics(p, q);
        const double c1 = std::cos(q(0)), s1 = std::sin(q(0));
        const double c13 = std::cos(q(0) + q(2)), s13 = std::sin(q(0) + q(2));
        const double x = q(3) * c13 + q(1) * c1, y = q(3) * s13 + q(1) * s1;
        if (std::fabs(poses.ee_pos(0) - x) > 1e-12 || std::fabs(poses.ee_pos(1) - y) > 1e-12)
            fail_msg("x_end (%g, %g) want (%g, %g)", poses.ee_pos(0), poses.ee_pos(1), x, y);
        if (k > 0 && std::fabs(poses.ee_pos(2) - forward_kinematics(p, VecN<double, 4>::Zero().eval()).ee_pos(2)) > 1e-12)
            fail_msg("z of the end effector must stay l1");
        // Revolute columns (1, 3), rows (x, y): det = q2 q4 sin(q3).
        const auto J = jacobian(p, poses);
        const double det = J(0, 0) * J(1, 2) - J(0, 2) * J(1, 0);
        if (std::fabs(det - q(1) * q(3) * std::sin(q(2))) > 1e-12) fail_msg("planar det %g", det);
    }
}

template <int N>
void check_properties(const char* name, unsigned seed) {
    const auto p = robot<N>(name);
    std::mt19937 rng(seed);
    for (int k = 0; k < 200; ++k) {
        VecN<double, N> q, qd, tau;
        for (int i = 0; i < N; ++i) {
            std::uniform_real_distribution<double> range(p.joints[i].q_min, p.joints[i].q_max);
            std::uniform_real_distribution<double> rate(-p.joints[i].qd_max, p.joints[i].qd_max);
            std::uniform_real_distribution<double> effort(-p.joints[i].tau_max, p.joints[i].tau_max);
            q(i) = range(rng);
            qd(i) = rate(rng);
            tau(i) = effort(rng);
        }
        const auto M = mass_matrix(p, q);
        if (!M.isApprox(M.transpose(), 1e-14)) fail_msg("%s: M not symmetric", name);
        if (M.ldlt().vectorD().minCoeff() <= 0) fail_msg("%s: M not positive definite", name);
        // q'^T (M' - 2C) q' = 0 with M' = dM/dt along q'.
        const double h = 1e-6;
        const Eigen::Matrix<double, N, N> Mdot =
            (mass_matrix(p, (q + h * qd).eval()) - mass_matrix(p, (q - h * qd).eval())) / (2 * h);
        const double skew = qd.dot(Mdot * qd) - 2 * qd.dot(coriolis(p, q, qd));
        const double scale = qd.dot(M * qd) * (1 + qd.norm());
        if (std::fabs(skew) > 1e-6 * scale) fail_msg("%s: q'(M'-2C)q' = %g (scale %g)", name, skew, scale);
        // Forward dynamics inverts RNEA.
        const VecN<double, N> qdd = forward_dynamics(p, q, qd, tau);
        const double e = (rnea(p, q, qd, qdd) - tau).norm() / (1 + tau.norm());
        if (e > 1e-10) fail_msg("%s: rnea(fd(tau)) != tau, rel err %g", name, e);
    }
}

void test_properties_all_robots(void**) {
    check_properties<3>("rrr3", 10);
    check_properties<2>("planar2", 11);
    check_properties<4>("rprp4", 12);
    check_properties<3>("omni3", 13);
    check_properties<7>("iiwa14", 14);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rrr3_mass_matrix_and_gravity),
        cmocka_unit_test(test_rrr3_coriolis_christoffel),
        cmocka_unit_test(test_rprp4_fk_and_planar_singularity),
        cmocka_unit_test(test_properties_all_robots),
    };
    return cmocka_run_group_tests_name("model closed forms", tests, nullptr, nullptr);
}
