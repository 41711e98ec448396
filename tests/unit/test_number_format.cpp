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

#include "model/number_format.hpp"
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
void test_proof_omni3(void**) { proof<3>("omni3", robots::omni3::kParams); }

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_formats_per_robot),
        cmocka_unit_test(test_table_value_rounds_like_host),
        cmocka_unit_test(test_proof_iiwa14),
        cmocka_unit_test(test_proof_omni3),
    };
    return cmocka_run_group_tests_name("per-robot number format", tests, nullptr, nullptr);
}
