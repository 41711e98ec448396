// The per-robot control format (model/number_format.hpp): which format each
// built-in robot gets, the compile-time table conversion against the host's,
// and, per robot in the fine format, the proof over random states inside the
// limits: no saturation, the model's error against double well below
// Q16.16's, and M⁻¹ (the inverse-inertia class, an estimate) inside its bound.
#include <cmath>
#include <random>
#include <string>

#include "fx/eigen.hpp"  // before any Eigen header

#include <Eigen/LU>

#include "model/fine_kinematics.hpp"
#include "model/number_format.hpp"
#include "model/params_convert.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/omni3.gen.hpp"
#include "robots/planar2.gen.hpp"
#include "robots/rprp4.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/cmocka.hpp"
#include "support/model_fx_error.hpp"

namespace {

using namespace tauq;
using Fine = fx::Fixed<model::kFineFracBits>;

void test_formats_per_robot(void**) {
    namespace r = robots;
    // iiwa14: 320 N·m twice over twice is 1280, its wrist's 1/0.001 kg m² times kCoupling 2000: inside ±2048.
    assert_int_equal(model::control_frac_bits(r::iiwa14::kParams), 20);
    assert_int_equal(model::control_frac_bits(r::omni3::kParams), 20);
    // rrr3's 9000 N·m and planar2's 2000 N·m need more than 11 integer bits; rprp4's 1/0.000625 kg m² too.
    assert_int_equal(model::control_frac_bits(r::rrr3::kParams), 16);
    assert_int_equal(model::control_frac_bits(r::planar2::kParams), 16);
    assert_int_equal(model::control_frac_bits(r::rprp4::kParams), 16);
    const model::RangeBounds b = model::range_bounds(r::iiwa14::kParams);
    assert_true(b.torque == 320 && std::fabs(b.inv_inertia - 1000) < 1e-9);
    assert_true(b.required() < model::format_range(20) && b.required() > model::format_range(21));
}

// The image's compile-time conversion rounds as the host's from_double.
void test_table_value_rounds_like_host(void**) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2100, 2100);
    const double lsb = 1.0 / Fine::kOneRaw;
    const double edges[] = {0, lsb / 2, -lsb / 2, 1.5 * lsb, -1.5 * lsb, 2047.9999990463, -2048, 3000, -3000, 1e-3};
    for (double v : edges) assert_int_equal(model::table_value<Fine>(v).raw(), Fine::from_double(v).raw());
    for (int k = 0; k < 100000; ++k) {
        const double v = u(rng) * (k % 2 ? 1 : 1e-4);
        assert_int_equal(model::table_value<Fine>(v).raw(), Fine::from_double(v).raw());
        assert_int_equal(model::table_value<fx::q16>(v).raw(), fx::q16::from_double(v).raw());
    }
}

template <int N>
void proof(const char* name, const model::ChainParams<double, N>& pd) {
    const std::string urdf = std::string("plant/robots/") + name + ".urdf";
    auto fine = test::model_fx_error<N, Fine>(urdf, 2000, 11);
    auto coarse = test::model_fx_error<N, fx::q16>(urdf, 2000, 11);
    const double fine95 = fine.tau_rel.quantile(0.95), coarse95 = coarse.tau_rel.quantile(0.95);
    const double fine_ee = fine.ee_pos.quantile(1.0), coarse_ee = coarse.ee_pos.quantile(1.0);
    print_message("%s: RNEA rel. err p95 %.2e (Q16.16 %.2e), EE max %.2e m (Q16.16 %.2e), %u saturated\n", name,
                  fine95, coarse95, fine_ee, coarse_ee, fine.saturations);
    assert_int_equal(fine.saturations, 0);
    // 4 more fraction bits, and sin/cos to 0.54 LSB (fx/trig.hpp's second-order step; its linear
    // interpolation, 4.7e-6 = 5 LSB, had held these to 2.4x (iiwa14's torque) and 6-7x (EE)):
    // measured 16.8x (iiwa14) and 7.6x (omni3, unchanged: its parameters' rounding) on the torque,
    // 19x and 16x on the EE.
    if (!(fine95 < coarse95 / 4)) fail_msg("%s: p95 %.3g not below Q16.16's %.3g / 4", name, fine95, coarse95);
    if (!(fine_ee < coarse_ee / 10)) fail_msg("%s: EE %.3g not below Q16.16's %.3g / 10", name, fine_ee, coarse_ee);
    // First-order EE bound, per joint: its offset rounded (sqrt(3)/2 LSB) and the position sum's
    // rounding (as much), and its rotation's entries (sin/cos 0.54 LSB, the product's 0.5) over the reach.
    const double lsb = 1.0 / Fine::kOneRaw;
    const double ee_bound = N * lsb * (std::sqrt(3.0) + 1.04 * model::range_bounds(pd).reach);
    if (!(fine_ee < ee_bound)) fail_msg("%s: EE %.3g beyond the first-order bound %.3g", name, fine_ee, ee_bound);
    // The inverse-inertia estimate: M⁻¹'s largest entry over random poses and the limits' corners.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0, 1);
    double worst = 0;
    for (int s = 0; s < 2000 + (1 << N); ++s) {
        model::VecN<double, N> q;
        for (int i = 0; i < N; ++i) {
            const auto& j = pd.joints[i];
            const double t = s < (1 << N) ? ((s >> i) & 1) : unit(rng);
            q(i) = j.q_min + (j.q_max - j.q_min) * t;
        }
        worst = std::fmax(worst, model::mass_matrix(pd, q).inverse().cwiseAbs().maxCoeff());
    }
    print_message("%s: max |M^-1| %.1f, bound %.1f, range %.0f\n", name, worst, model::range_bounds(pd).inv_inertia,
                  model::format_range(model::kFineFracBits));
    if (!(worst <= model::kCoupling * model::range_bounds(pd).inv_inertia))
        fail_msg("%s: M^-1 reaches %.1f, beyond the estimate times kCoupling", name, worst);
    if (!(worst < model::format_range(model::kFineFracBits))) fail_msg("%s: M^-1 reaches %.1f", name, worst);
}

void test_proof_iiwa14(void**) { proof<7>("iiwa14", robots::iiwa14::kParams); }

// The pose controllers' end-effector position (model/fine_kinematics.hpp) over
// 2000 random poses inside the limits, against double: its own arithmetic
// (Q4.27, against double at the same rounded parameters and the same q) and
// in all (the parameters' Q11.20 rounding, against the exact model at the
// exact q, the fine angle given as the encoder's Q0.32), against the Q11.20
// forward kinematics at the same q.
void test_fine_ee_position_iiwa14(void**) {
    constexpr int N = 7;
    using K = model::KinematicT<Fine>;
    const auto& pd = robots::iiwa14::kParams;
    const auto pf = model::convert_params<Fine>(pd, [](double v) { return Fine::from_double(v); });
    const auto pfd = model::convert_params<double>(pf, [](Fine v) { return v.to_double(); });
    assert_true(model::fine_position_fits(pf));
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0, 1);
    double own = 0, fine = 0, coarse = 0, fine2 = 0, coarse2 = 0, params = 0, excess = 0;
    for (int s = 0; s < 2000; ++s) {
        model::VecN<double, N> q;
        model::VecN<Fine, N> q20;
        uint32_t frac[N];
        for (int i = 0; i < N; ++i) {
            const auto& j = pd.joints[i];
            q(i) = j.q_min + (j.q_max - j.q_min) * unit(rng);
            q20(i) = Fine::from_double(q(i));
            frac[i] = static_cast<uint32_t>(static_cast<int64_t>(std::llround(std::ldexp(q(i), 32))));
        }
        const model::VecN<K, N> qk = model::fine_angles<K>(q20, frac);
        model::VecN<double, N> qkd;
        for (int i = 0; i < N; ++i) qkd(i) = qk(i).to_double();
        for (int i = 0; i < N; ++i)  // half a Q4.27 LSB and Q0.32's
            if (!(std::fabs(qkd(i) - q(i)) <= std::ldexp(1.0, -28) + std::ldexp(1.0, -33)))
                fail_msg("fine angle %d: %.3g rad off", i, qkd(i) - q(i));
        const model::Vec3<K> xk = model::fine_ee_position(pf, qk);
        const model::Vec3<Fine> x20 = model::fine_ee_position_in(pf, q20, frac);
        Eigen::Vector3d a, b, c;
        for (int k = 0; k < 3; ++k) a(k) = xk(k).to_double(), b(k) = x20(k).to_double();
        const model::Vec3<Fine> xc = model::forward_kinematics(pf, q20).ee_pos;
        for (int k = 0; k < 3; ++k) c(k) = xc(k).to_double();
        own = std::fmax(own, (a - model::forward_kinematics(pfd, qkd).ee_pos).norm());
        const Eigen::Vector3d exact = model::forward_kinematics(pd, q).ee_pos;
        fine = std::fmax(fine, (b - exact).norm());
        coarse = std::fmax(coarse, (c - exact).norm());
        fine2 += (b - exact).squaredNorm();
        coarse2 += (c - exact).squaredNorm();
        const double of_params = (Eigen::Vector3d(model::forward_kinematics(pfd, q).ee_pos) - exact).norm();
        params = std::fmax(params, of_params);
        excess = std::fmax(excess, (b - exact).norm() - of_params);
    }
    const double fine_rms = std::sqrt(fine2 / 2000), coarse_rms = std::sqrt(coarse2 / 2000);
    print_message("iiwa14 EE position, 2000 poses: Q4.27 recursion's own max %.3g m; in all max %.3g, RMS %.3g m "
                  "(Q11.20 FK %.3g, %.3g m; the Q11.20 parameters alone, in double: max %.3g m)\n",
                  own, fine, fine_rms, coarse, coarse_rms, params);
    // Per joint two Q4.27 roundings and sin/cos's, over a lever under 1.3 m: 8 LSB of Q4.27 in all (6e-8 m).
    if (!(own < 8 * std::ldexp(1.0, -27) * N)) fail_msg("recursion's own error %.3g m", own);
    // The 8 offsets' Q11.20 rounding (sqrt(3)/2 LSB each at most) and the result's: 9 sqrt(3)/2 LSB = 7.4e-6 m
    // at worst; the roundings are independent, measured a quarter of that.
    const double lsb = 1.0 / Fine::kOneRaw;
    if (!(fine < 9 * std::sqrt(3.0) / 2 * lsb)) fail_msg("EE %.3g m beyond the offsets' rounding", fine);
    // Per pose, beyond the parameters' own error: the result's rounding (sqrt(3)/2 LSB) and the recursion's.
    if (!(excess < std::sqrt(3.0) / 2 * lsb + own)) fail_msg("EE %.3g m beyond the parameters' error", excess);
    // Over random poses the parameters' rounding is most of what is left (measured 1.74x below the Q11.20 FK's RMS;
    // along iiwa14_os_circle_cubic 3.8x, docs/fixed-point.md).
    if (!(fine_rms < coarse_rms / 1.5)) fail_msg("EE RMS %.3g m not below the Q11.20 FK's %.3g / 1.5", fine_rms, coarse_rms);
}
void test_proof_omni3(void**) { proof<3>("omni3", robots::omni3::kParams); }

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_formats_per_robot),
        cmocka_unit_test(test_table_value_rounds_like_host),
        cmocka_unit_test(test_proof_iiwa14),
        cmocka_unit_test(test_fine_ee_position_iiwa14),
        cmocka_unit_test(test_proof_omni3),
    };
    return cmocka_run_group_tests_name("per-robot number format", tests, nullptr, nullptr);
}
