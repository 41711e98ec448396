// The DH helper (firmware/model/dh.hpp): a standard DH table turned into
// ChainParams origins/axes gives the same FK as the product of the DH
// transforms and as the robot's URDF, for the tables of seed 003 (rprp4) and
// seed 001 (rrr3) that docs/robots.md built those URDF files from.
#include <cmath>
#include <random>
#include <string>

#include "fx/eigen.hpp"
#include "model/dh.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"
#include "plant/urdf_chain.hpp"
#include "support/robots.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::model;
using tauq::fx::q16;

using tauq::test::robot;

constexpr double kPi = M_PI;
constexpr double kL1 = 0.5;  // rprp4's l1 (docs/robots.md)

// Seed 003 §1.1, standard DH: theta, d, a, alpha (offsets for the joint variable).
const DhRow<double> kRprp4[4] = {
    {JointType::kRevolute, kPi / 2, kL1, 0, kPi / 2},  // theta1 = q1 + pi/2, d1 = l1
    {JointType::kPrismatic, kPi, 0, 0, kPi / 2},       // theta2 = pi, d2 = q2
    {JointType::kRevolute, -kPi, 0, 0, kPi / 2},       // theta3 = q3 - pi
    {JointType::kPrismatic, 0, 0, 0, 0},               // d4 = q4
};

// Seed 001 (docs/robots.md, rrr3): L = 1.
const DhRow<double> kRrr3[3] = {
    {JointType::kRevolute, 0, 1, 0, kPi / 2},
    {JointType::kRevolute, 0, 0, 1, 0},
    {JointType::kRevolute, 0, 0, 1, 0},
};

double max_abs_diff(const Mat3<double>& a, const Mat3<double>& b) { return (a - b).cwiseAbs().maxCoeff(); }
double max_abs_diff(const Vec3<double>& a, const Vec3<double>& b) { return (a - b).cwiseAbs().maxCoeff(); }

template <int N>
VecN<double, N> random_q(const ChainParams<double, N>& p, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    VecN<double, N> q;
    for (int i = 0; i < N; ++i) q(i) = p.joints[i].q_min + (p.joints[i].q_max - p.joints[i].q_min) * u(rng);
    return q;
}

// dh_transform is Rz(theta) Tz(d) Tx(a) Rx(alpha).
void test_dh_transform_definition(void**) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-4, 4);
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
        const double th = u(rng), d = u(rng), a = u(rng), al = u(rng);
        const LocalPose<double> t = dh_transform(th, d, a, al);
        const Mat3<double> rz = Eigen::AngleAxisd(th, Vec3<double>::UnitZ()).toRotationMatrix();
        const Mat3<double> rx = Eigen::AngleAxisd(al, Vec3<double>::UnitX()).toRotationMatrix();
        // Rz Tz Tx Rx: rotation Rz Rx, origin d z + Rz (a x).
        const Vec3<double> pos = Vec3<double>(0, 0, d) + rz * Vec3<double>(a, 0, 0);
        worst = std::max({worst, max_abs_diff(t.rot, Mat3<double>(rz * rx)), max_abs_diff(t.pos, pos)});
        if (std::fabs(t.rot.determinant() - 1) > 1e-12) fail_msg("det R = %.17g", t.rot.determinant());
    }
    print_message("dh_transform vs Rz Tz Tx Rx: worst %.2e\n", worst);
    if (worst > 1e-14) fail_msg("dh_transform differs by %.3g", worst);
}

// Chain from the table: FK = DH product and = the URDF's FK (position and
// rotation of the ee frame; joint origins too). The other DhLinkFrame gives
// other origins but the same FK.
template <int N>
void check_table(const char* name, const DhRow<double> (&table)[N], DhLinkFrame frame, unsigned seed) {
    const ChainParams<double, N> urdf = robot<N>(name);
    ChainParams<double, N> dh = urdf;  // inertials and limits from the URDF
    for (int i = 0; i < N; ++i) {  // poison the geometry: dh_to_chain must write all of it
        dh.joints[i].type = i % 2 ? JointType::kRevolute : JointType::kPrismatic;
        for (int r = 0; r < 3; ++r) {
            dh.joints[i].xyz[r] = dh.joints[i].axis[r] = 7;
            for (int c = 0; c < 3; ++c) dh.joints[i].rot[r][c] = 7;
        }
    }
    dh_to_chain(table, dh, frame);
    ChainParams<double, N> other = dh;  // the other link-frame choice: same FK
    dh_to_chain(table, other, frame == DhLinkFrame::kJointOutput ? DhLinkFrame::kAxisFoot : DhLinkFrame::kJointOutput);
    double origin = 0;
    for (int i = 0; i < N; ++i) {
        assert_int_equal(static_cast<int>(dh.joints[i].type), static_cast<int>(urdf.joints[i].type));
        assert_true(dh.joints[i].axis[0] == 0 && dh.joints[i].axis[1] == 0 && dh.joints[i].axis[2] == 1);
        origin = std::max({origin, max_abs_diff(load_vec3(dh.joints[i].xyz), load_vec3(urdf.joints[i].xyz)),
                           max_abs_diff(load_mat3(dh.joints[i].rot), load_mat3(urdf.joints[i].rot))});
        // The mass data were left alone.
        assert_true(dh.joints[i].mass == urdf.joints[i].mass && dh.joints[i].q_max == urdf.joints[i].q_max);
    }
    std::mt19937 rng(seed);
    double vs_product = 0, vs_urdf = 0;
    for (int k = 0; k < 1000; ++k) {
        const VecN<double, N> q = random_q(urdf, rng);
        const ChainPoses<double, N> f = forward_kinematics(dh, q);
        const LocalPose<double> t = dh_forward_kinematics(table, q);
        const ChainPoses<double, N> fu = forward_kinematics(urdf, q);
        vs_product = std::max({vs_product, max_abs_diff(f.ee_pos, t.pos), max_abs_diff(f.ee_rot, t.rot)});
        vs_urdf = std::max({vs_urdf, max_abs_diff(f.ee_pos, fu.ee_pos), max_abs_diff(f.ee_rot, fu.ee_rot)});
        const ChainPoses<double, N> fo = forward_kinematics(other, q);
        vs_product = std::max({vs_product, max_abs_diff(fo.ee_pos, t.pos), max_abs_diff(fo.ee_rot, t.rot)});
    }
    print_message("%s: DH chain FK vs DH product %.2e, vs URDF FK %.2e, joint origins vs URDF %.2e\n", name,
                  vs_product, vs_urdf, origin);
    if (vs_product > 1e-12) fail_msg("%s: FK of the DH chain differs from the DH product by %.3g", name, vs_product);
    if (vs_urdf > 1e-12) fail_msg("%s: FK of the DH chain differs from the URDF by %.3g", name, vs_urdf);
    if (origin > 1e-12) fail_msg("%s: joint origins differ from the URDF by %.3g", name, origin);
}

// rprp4.urdf puts Tz(d) of a row into its own joint's origin, rrr3.urdf into
// the next one (docs/robots.md): one DhLinkFrame each.
void test_rprp4_table(void**) { check_table<4>("rprp4", kRprp4, DhLinkFrame::kJointOutput, 1); }
void test_rrr3_table(void**) { check_table<3>("rrr3", kRrr3, DhLinkFrame::kAxisFoot, 2); }

// rprp4's closed-form end-effector position (seed 003 / docs/robots.md):
// x = (q4 c13 + q2 c1, q4 s13 + q2 s1, l1).
void test_rprp4_closed_form(void**) {
    ChainParams<double, 4> dh{};
    dh_to_chain(kRprp4, dh);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-3, 3);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
        const VecN<double, 4> q(u(rng), u(rng), u(rng), u(rng));
        const Vec3<double> x(q(3) * std::cos(q(0) + q(2)) + q(1) * std::cos(q(0)),
                             q(3) * std::sin(q(0) + q(2)) + q(1) * std::sin(q(0)), kL1);
        worst = std::max(worst, max_abs_diff(forward_kinematics(dh, q).ee_pos, x));
    }
    print_message("rprp4 DH chain vs closed form x_end: %.2e\n", worst);
    if (worst > 1e-12) fail_msg("rprp4 ee position differs from the closed form by %.3g", worst);
}

// The same helper in Q16.16 (table quantised once): the chain's FK stays
// within a few LSB of double.
void test_rprp4_table_q16(void**) {
    DhRow<q16> table[4];
    for (int i = 0; i < 4; ++i) {
        const auto f = [](double v) { return q16::from_double(v); };
        table[i] = {kRprp4[i].type, f(kRprp4[i].theta), f(kRprp4[i].d), f(kRprp4[i].a), f(kRprp4[i].alpha)};
    }
    ChainParams<q16, 4> dh{};
    tauq::fx::clear_status();
    dh_to_chain(table, dh);
    const ChainParams<double, 4> urdf = robot<4>("rprp4");
    std::mt19937 rng(5);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
        const VecN<double, 4> q = random_q(urdf, rng);
        const VecN<q16, 4> qf = q.unaryExpr([](double v) { return q16::from_double(v); });
        const Vec3<double> x = forward_kinematics(dh, qf).ee_pos.unaryExpr([](q16 v) { return v.to_double(); });
        worst = std::max(worst, max_abs_diff(x, forward_kinematics(urdf, q).ee_pos));
    }
    print_message("rprp4 Q16 DH chain vs URDF (double): worst ee position error %.2e m (%.1f LSB)\n", worst,
                  worst * 65536);
    assert_int_equal(tauq::fx::status(), 0);
    if (worst > 2e-4) fail_msg("Q16 DH chain ee position error %.3g m", worst);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dh_transform_definition), cmocka_unit_test(test_rprp4_table),
        cmocka_unit_test(test_rrr3_table),              cmocka_unit_test(test_rprp4_closed_form),
        cmocka_unit_test(test_rprp4_table_q16),
    };
    return cmocka_run_group_tests_name("model: DH tables", tests, nullptr, nullptr);
}
